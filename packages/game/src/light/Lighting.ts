/**
 * The lightmap: darkness over the whole world, the flashlight's occluded beam, a dim glow at the player's feet
 * and a faint green glow at the exits, rendered each frame into a texture that multiplies the world beneath it.
 *
 * It draws only with what both of Pixi's WebGL and canvas renderers support: a RenderTexture cleared to the
 * ambient colour, sprites and `Graphics` texture fills drawn with `blendMode = 'add'` ('lighter' on canvas),
 * and the result over the world twice: with `blendMode = 'multiply'` (the light falling on things) and faintly
 * with `'add'` (the beam seen in the air). The canvas renderer has no `Mesh`
 * pipe, so the beam is one `Graphics` that is cleared and refilled every frame (never recreated).
 */
import { Container, Graphics, Matrix, type Renderer, RenderTexture, Sprite, Texture } from 'pixi.js';
import type { RandomFn, Vec2Like } from 'procanim';
import type { Segment } from '../level/tileEdges';
import { Flicker } from './Flicker';
import { createBeamTexture, createGlowTexture } from './lightTextures';
import { type VisibilityCone, VisibilityPolygon } from './visibility';

/** Creation options of {@link Lighting}. Lengths in metres, angles in radians, times in seconds. */
export interface LightingOptions {
  renderer: Renderer;
  /** Occluders of the beam: the level's merged tile edges (`mergeTileEdges`). */
  occluders: readonly Segment[];
  /** Centres of the exits, which glow faintly green. [default: none] */
  exits?: readonly Vec2Like[];
  /** Seeded random source (flicker). */
  random: RandomFn;
  /** Half the beam's opening. [default: 0.7 (≈ 80° wide)] */
  halfWidth?: number;
  /** Reach of the beam. [default: 12] */
  range?: number;
  /** Radius of the glow around the player. [default: 2.2] */
  playerGlowRadius?: number;
  /** Radius of an exit's glow. [default: 3.5] */
  exitGlowRadius?: number;
  /** Strength of the light scattered by the air, added over the world: 0 for none. [default: 0.16] */
  haze?: number;
  /** Lightmap pixels per screen pixel: the lights are smooth, so half resolution loses nothing. [default: 0.5] */
  resolution?: number;
}

/** What the light depends on each frame; a plain object the caller may keep and update. */
export interface LightFrame {
  /** The lens: the hand holding the flashlight, metres. */
  origin: Vec2Like;
  /** Aim, radians, y down (`Math.atan2(dy, dx)`). */
  angle: number;
  /** Centre of the player's glow (around the body and feet), metres. */
  player: Vec2Like;
  /** The world rectangle shown on screen, metres; it maps onto the size given to {@link Lighting.resize}. */
  view: { x: number; y: number; width: number; height: number };
  /** Flashlight switched on. [default: true] */
  on?: boolean;
  /**
   * Draw the lightmap at the end of {@link Lighting.update}. `false` leaves it to a later
   * {@link Lighting.render} call, so that a timed update can keep rasterisation out of its figure. [default: true]
   */
  render?: boolean;
}

/** Near-black, a touch blue: what the world is multiplied by where no light falls. */
const AMBIENT: [number, number, number, number] = [0.05, 0.055, 0.075, 1];
/** Polygons that make up the beam: the lens spread across a few centimetres gives shadows soft edges. */
const LENS_OFFSETS = [-0.07, 0, 0.07] as const;
const BEAM_TEXTURE_SIZE = 512;
/** Metres of a wall's face lit where the beam stops at it (tiles are seen face-on in a side view). */
const WALL_DEPTH = 0.4;

/**
 * @example
 * const lighting = new Lighting({ renderer: app.renderer, occluders: level.edges, exits: [exitCentre], random });
 * app.stage.addChild(world, lighting.view); // above the world, below the HUD
 * lighting.resize(app.screen.width, app.screen.height); // and on every window resize
 * // each frame, before the stage is rendered:
 * lighting.update(dt, { origin: hand, angle: aim, player: position, view: { x: left, y: top, width, height } });
 */
export class Lighting {
  /** The layer to add above the world, in screen pixels (not scaled by the camera). */
  readonly view = new Container({ label: 'lighting' });
  /** The beam's brightness this frame, in (0, 1] (flicker included); 0 when off. */
  beamLevel = 0;
  private readonly renderer: Renderer;
  private readonly visibility: VisibilityPolygon;
  private readonly cone: VisibilityCone;
  private readonly vertices: Float64Array;
  private readonly flicker: Flicker;
  private readonly scene = new Container();
  private readonly world = new Container();
  private readonly beam = new Graphics();
  private readonly playerGlow: Sprite;
  private readonly exitGlows: Sprite[] = [];
  private readonly beamTexture: Texture;
  private readonly glowTexture: Texture;
  private readonly matrices = LENS_OFFSETS.map(() => new Matrix());
  private readonly lightmap: RenderTexture;
  private readonly overlay: Sprite;
  private readonly haze: Sprite;
  private readonly resolution: number;
  private readonly range: number;
  private readonly playerGlowRadius: number;
  private readonly exitGlowRadius: number;
  private screenWidth = 1;
  private screenHeight = 1;
  private time = 0;

  /** @throws Error naming the option when a size or angle is out of range. */
  constructor(options: LightingOptions) {
    const halfWidth = options.halfWidth ?? 0.7;
    this.range = options.range ?? 12;
    this.playerGlowRadius = options.playerGlowRadius ?? 2.2;
    this.exitGlowRadius = options.exitGlowRadius ?? 3.5;
    this.resolution = options.resolution ?? 0.5;
    if (!(halfWidth > 0 && halfWidth < Math.PI / 2)) {
      throw new Error(`LightingOptions.halfWidth must be in (0, π/2) radians, got ${halfWidth}`);
    }
    for (const key of ['range', 'playerGlowRadius', 'exitGlowRadius'] as const) {
      if (!(this[key] > 0 && Number.isFinite(this[key]))) {
        throw new Error(`LightingOptions.${key} must be a positive number of metres, got ${this[key]}`);
      }
    }
    if (!(this.resolution > 0 && this.resolution <= 2)) {
      throw new Error(`LightingOptions.resolution must be in (0, 2], got ${this.resolution}`);
    }
    this.renderer = options.renderer;
    this.visibility = new VisibilityPolygon(options.occluders);
    this.cone = { x: 0, y: 0, angle: 0, halfWidth, range: this.range };
    this.vertices = new Float64Array(this.visibility.maxVertices(halfWidth) * 2);
    this.flicker = new Flicker(options.random);

    this.beamTexture = createBeamTexture(BEAM_TEXTURE_SIZE, halfWidth);
    this.glowTexture = createGlowTexture(128);
    this.beam.blendMode = 'add';
    this.playerGlow = this.glow(0x8c8272, this.playerGlowRadius);
    for (const exit of options.exits ?? []) {
      const g = this.glow(0x1f9a4c, this.exitGlowRadius);
      g.position.set(exit.x, exit.y);
      this.exitGlows.push(g);
    }
    this.world.addChild(...this.exitGlows, this.playerGlow, this.beam);
    // The canvas renderer remembers one blend mode for all its 2D contexts and skips setting it again; a
    // lightmap canvas that was just resized (or created) has lost its state, so the first 'add' would be drawn
    // as 'normal' (black squares). One ambient-coloured pixel drawn 'normal' first makes the next 'add' set it.
    const primer = new Sprite(Texture.WHITE);
    primer.tint = ((AMBIENT[0] * 255) << 16) | ((AMBIENT[1] * 255) << 8) | (AMBIENT[2] * 255);
    primer.setSize(1, 1);
    this.scene.addChild(primer, this.world);

    // dynamic: sprites showing it follow its size when resize() changes it after it was first drawn.
    this.lightmap = RenderTexture.create({ width: 2, height: 2, resolution: 1, dynamic: true });
    this.overlay = new Sprite(this.lightmap);
    this.overlay.blendMode = 'multiply';
    // Multiplying cannot lighten: over the near-black air the beam would vanish. A faint additive copy of the
    // same lightmap is the dust in the air that the beam lights (and lifts lit walls a little).
    this.haze = new Sprite(this.lightmap);
    this.haze.blendMode = 'add';
    this.haze.alpha = options.haze ?? 0.16;
    if (!(this.haze.alpha >= 0 && this.haze.alpha <= 1)) {
      throw new Error(`LightingOptions.haze must be in [0, 1], got ${options.haze}`);
    }
    this.view.addChild(this.overlay, this.haze);
  }

  private glow(tint: number, radius: number): Sprite {
    const s = new Sprite(this.glowTexture);
    s.anchor.set(0.5);
    s.tint = tint;
    s.blendMode = 'add';
    s.scale.set((2 * radius) / this.glowTexture.width);
    return s;
  }

  /** Screen size in the stage's units (CSS pixels): the lightmap covers it. Call on every window resize. */
  resize(width: number, height: number): void {
    if (!(width > 0 && height > 0 && Number.isFinite(width) && Number.isFinite(height))) return;
    this.screenWidth = width;
    this.screenHeight = height;
    const w = Math.max(1, Math.ceil(width * this.resolution));
    const h = Math.max(1, Math.ceil(height * this.resolution));
    this.lightmap.resize(w, h, 1);
    for (const s of [this.overlay, this.haze]) {
      s.texture = this.lightmap;
      s.width = width;
      s.height = height;
    }
  }

  /**
   * Rebuilds the light for this frame: advances the flicker by `dt` seconds, casts the beam from
   * `frame.origin` along `frame.angle`, moves the glows, and (unless `frame.render === false`) draws the
   * lightmap. Non-finite input leaves the beam dark for the frame
   * rather than throwing.
   */
  update(dt: number, frame: LightFrame): void {
    this.time += Number.isFinite(dt) && dt > 0 ? Math.min(dt, 0.25) : 0;
    const level = this.flicker.update(dt);
    const { view } = frame;
    const scale = (this.screenWidth * this.resolution) / view.width;
    if (!(scale > 0 && Number.isFinite(scale) && Number.isFinite(view.x) && Number.isFinite(view.y))) return;
    this.world.scale.set(scale);
    this.world.position.set(-view.x * scale, -view.y * scale);

    this.playerGlow.position.set(frame.player.x, frame.player.y);
    // The exits breathe slowly (about every 3 s), out of step with one another.
    for (let i = 0; i < this.exitGlows.length; i++) {
      this.exitGlows[i]!.alpha = 0.75 + 0.25 * Math.sin(this.time * 2.1 + i * 1.7);
    }

    this.beam.clear();
    this.beamLevel = frame.on === false ? 0 : level;
    if (this.beamLevel > 0) this.drawBeam(frame.origin, frame.angle);
    if (frame.render !== false) this.render();
  }

  /**
   * Draws the light scene built by the last {@link Lighting.update} into the lightmap (rendering work: on the
   * canvas renderer about 1–3 ms at 1280×720 in headless Chromium). Call before the stage is rendered.
   */
  render(): void {
    this.renderer.render({ container: this.scene, target: this.lightmap, clear: true, clearColor: AMBIENT });
  }

  /** One polygon per lens offset, each filled with the beam texture turned to the aim, summed additively. */
  private drawBeam(origin: Vec2Like, angle: number): void {
    const cone = this.cone;
    const out = this.vertices;
    const half = this.beamTexture.width / 2;
    const alpha = this.beamLevel / LENS_OFFSETS.length;
    // Perpendicular to the aim (y down): the lens spread runs across the beam.
    const px = -Math.sin(angle);
    const py = Math.cos(angle);
    for (let k = 0; k < LENS_OFFSETS.length; k++) {
      cone.x = origin.x + px * LENS_OFFSETS[k]!;
      cone.y = origin.y + py * LENS_OFFSETS[k]!;
      cone.angle = angle;
      const n = this.visibility.compute(out, cone);
      if (n < 3) continue;
      this.beam.beginPath();
      this.beam.moveTo(out[0]!, out[1]!);
      for (let i = 1; i < n; i++) {
        // Seen from the side, a wall's face is what the beam lights: carry each hit a little into the wall.
        const dx = out[i * 2]! - cone.x;
        const dy = out[i * 2 + 1]! - cone.y;
        const d = Math.hypot(dx, dy);
        const push = d > 1e-6 && d < this.range - 1e-3 ? WALL_DEPTH / d : 0;
        this.beam.lineTo(out[i * 2]! + dx * push, out[i * 2 + 1]! + dy * push);
      }
      this.beam.closePath();
      // Texture pixels → metres: centre on the lens, one half-side = the reach, turned to the aim.
      const m = this.matrices[k]!;
      m.identity()
        .translate(-half, -half)
        .scale(this.range / half, this.range / half)
        .rotate(angle)
        .translate(cone.x, cone.y);
      this.beam.fill({ texture: this.beamTexture, matrix: m, alpha, textureSpace: 'global' });
    }
  }

  /** Frees the textures and display objects; the instance is unusable afterwards. */
  destroy(): void {
    this.view.destroy({ children: true });
    this.scene.destroy({ children: true });
    this.lightmap.destroy(true);
    this.beamTexture.destroy(true);
    this.glowTexture.destroy(true);
  }
}
