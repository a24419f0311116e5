/**
 * The camera: a view rectangle in metres that follows a target smoothly, with a dead zone (small moves of the
 * player don't move the view) and clamped to the map so it never shows outside it.
 */
import type { Vec2Like } from 'procanim';

/** Options of a {@link Camera}. */
export interface CameraDef {
  /** Half-size of the dead zone around the view centre, m. [default: {x: 1.5, y: 1}] */
  deadZone?: Vec2Like;
  /** Rate of the exponential follow, 1/s: the gap closes by 1 − e^(−rate·dt) per update. [default: 6] */
  followRate?: number;
}

/**
 * @example
 * const camera = new Camera(level.width, level.height);
 * camera.resize(screenW / ppm, screenH / ppm);
 * camera.snapTo(player);            // on spawn
 * camera.update(player, dt);        // each frame
 * world.position.set(-camera.left * ppm, -camera.top * ppm);
 */
export class Camera {
  /** View centre, m. */
  readonly centre = { x: 0, y: 0 };
  /** View size, m. */
  viewWidth = 1;
  viewHeight = 1;
  private readonly deadZone: Vec2Like;
  private readonly followRate: number;
  private readonly goal = { x: 0, y: 0 };

  constructor(
    readonly mapWidth: number,
    readonly mapHeight: number,
    def: CameraDef = {},
  ) {
    this.deadZone = { x: def.deadZone?.x ?? 1.5, y: def.deadZone?.y ?? 1 };
    this.followRate = def.followRate ?? 6;
    if (!(this.followRate > 0)) throw new Error(`CameraDef.followRate must be > 0, got ${this.followRate}`);
    if (!(this.deadZone.x >= 0 && this.deadZone.y >= 0))
      throw new Error(`CameraDef.deadZone must be ≥ 0, got (${this.deadZone.x}, ${this.deadZone.y})`);
  }

  get left(): number {
    return this.centre.x - this.viewWidth / 2;
  }

  get top(): number {
    return this.centre.y - this.viewHeight / 2;
  }

  /** Sets the view size in metres (screen size / pixels per metre) and re-clamps. */
  resize(viewWidth: number, viewHeight: number): void {
    if (viewWidth > 0 && viewHeight > 0 && Number.isFinite(viewWidth) && Number.isFinite(viewHeight)) {
      this.viewWidth = viewWidth;
      this.viewHeight = viewHeight;
    }
    this.clamp(this.centre);
    this.clamp(this.goal);
  }

  /** Centres on `target` at once (spawn, teleport). */
  snapTo(target: Vec2Like): void {
    if (!Number.isFinite(target.x) || !Number.isFinite(target.y)) return;
    this.goal.x = target.x;
    this.goal.y = target.y;
    this.clamp(this.goal);
    this.centre.x = this.goal.x;
    this.centre.y = this.goal.y;
  }

  /** Follows `target` for `dt` seconds. Non-finite input leaves the camera where it is. */
  update(target: Vec2Like, dt: number): void {
    if (!Number.isFinite(target.x) || !Number.isFinite(target.y) || !(dt >= 0) || !Number.isFinite(dt))
      return;
    // The goal moves only when the target leaves the dead zone around it, by the amount it left.
    const dx = target.x - this.goal.x;
    const dy = target.y - this.goal.y;
    if (dx > this.deadZone.x) this.goal.x = target.x - this.deadZone.x;
    else if (dx < -this.deadZone.x) this.goal.x = target.x + this.deadZone.x;
    if (dy > this.deadZone.y) this.goal.y = target.y - this.deadZone.y;
    else if (dy < -this.deadZone.y) this.goal.y = target.y + this.deadZone.y;
    this.clamp(this.goal);
    const k = 1 - Math.exp(-this.followRate * dt);
    this.centre.x += (this.goal.x - this.centre.x) * k;
    this.centre.y += (this.goal.y - this.centre.y) * k;
    this.clamp(this.centre);
  }

  /** Screen position (pixels, relative to the canvas) → world metres, at `pixelsPerMetre`. */
  screenToWorld(screen: Vec2Like, pixelsPerMetre: number, out: Vec2Like): Vec2Like {
    out.x = this.left + screen.x / pixelsPerMetre;
    out.y = this.top + screen.y / pixelsPerMetre;
    return out;
  }

  /** Keeps the view inside the map; a map smaller than the view is centred. */
  private clamp(p: { x: number; y: number }): void {
    const hw = this.viewWidth / 2;
    const hh = this.viewHeight / 2;
    p.x =
      this.mapWidth <= this.viewWidth ? this.mapWidth / 2 : Math.min(Math.max(p.x, hw), this.mapWidth - hw);
    p.y =
      this.mapHeight <= this.viewHeight
        ? this.mapHeight / 2
        : Math.min(Math.max(p.y, hh), this.mapHeight - hh);
  }
}
