/**
 * The level's tiles, drawn once: the map is cut into chunks, each drawn by {@link drawTiles} onto a 2D canvas
 * that becomes a texture, shown as a sprite (the 2D canvas draws thousands of small rectangles far faster than
 * tessellating them as Graphics, on both renderers). Nothing is redrawn per frame; chunks keep each texture under GPU size
 * limits however large the map is.
 */
import { Container, Sprite, Texture } from 'pixi.js';
import type { Level } from '../level/Level';
import { drawTiles } from './drawTiles';

/** Tiles per chunk side. */
const CHUNK = 32;
/** Texture pixels per tile (the sprites are scaled to 1 m per tile). */
const TEXTURE_PX = 32;

/**
 * @example
 * const tiles = new TileLayer(level);
 * world.addChild(tiles.view); // `world` is scaled to pixels per metre
 */
export class TileLayer {
  /** In metres: add it to a container scaled by pixels per metre. */
  readonly view = new Container({ label: 'tiles' });
  private readonly textures: Texture[] = [];

  constructor(level: Level) {
    for (let cy = 0; cy < level.height; cy += CHUNK) {
      for (let cx = 0; cx < level.width; cx += CHUNK) {
        const w = Math.min(CHUNK, level.width - cx);
        const h = Math.min(CHUNK, level.height - cy);
        const canvas = document.createElement('canvas');
        canvas.width = w * TEXTURE_PX;
        canvas.height = h * TEXTURE_PX;
        const ctx = canvas.getContext('2d');
        if (!ctx) throw new Error('TileLayer: the browser gave no 2D canvas context');
        drawTiles(ctx, level, cx, cy, cx + w, cy + h, TEXTURE_PX);
        const texture = Texture.from(canvas);
        const sprite = new Sprite(texture);
        sprite.position.set(cx, cy);
        sprite.scale.set(1 / TEXTURE_PX);
        this.view.addChild(sprite);
        this.textures.push(texture);
      }
    }
  }

  destroy(): void {
    this.view.destroy({ children: true });
    for (const t of this.textures) t.destroy(true);
  }
}
