/**
 * The level's tiles, drawn once: the map is cut into chunks, each drawn by {@link drawTiles} into a
 * RenderTexture and shown as a sprite. Nothing is redrawn per frame; chunks keep each texture under GPU size
 * limits however large the map is.
 */
import { Container, Graphics, type Renderer, RenderTexture, Sprite } from 'pixi.js';
import type { Level } from '../level/Level';
import { drawTiles } from './drawTiles';

/** Tiles per chunk side. */
const CHUNK = 32;
/** Texture pixels per tile (the sprites are scaled to 1 m per tile). */
const TEXTURE_PX = 32;

/**
 * @example
 * const tiles = new TileLayer(app.renderer, level);
 * world.addChild(tiles.view); // `world` is scaled to pixels per metre
 */
export class TileLayer {
  /** In metres: add it to a container scaled by pixels per metre. */
  readonly view = new Container({ label: 'tiles' });
  private readonly textures: RenderTexture[] = [];

  constructor(renderer: Renderer, level: Level) {
    for (let cy = 0; cy < level.height; cy += CHUNK) {
      for (let cx = 0; cx < level.width; cx += CHUNK) {
        const w = Math.min(CHUNK, level.width - cx);
        const h = Math.min(CHUNK, level.height - cy);
        const g = new Graphics();
        drawTiles(g, level, cx, cy, cx + w, cy + h, TEXTURE_PX);
        const texture = RenderTexture.create({
          width: w * TEXTURE_PX,
          height: h * TEXTURE_PX,
          resolution: 1,
        });
        renderer.render({ container: g, target: texture, clear: true });
        g.destroy();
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
