/**
 * Seeing a target: inside the field of view, within the view distance, and with nothing in between (a ray
 * through the grid or the physics engine), as the original design's Sight did with a ray cast.
 */
import type { Vec2Like } from '../../math/Vec2';
import type { LineTest } from './lineTests';

/** Options of a {@link Sight}. */
export interface SightDef {
  /** Full field-of-view angle in radians, in [0, 2π]. [default: 2π/3, 120°] */
  fov?: number;
  /** How far the eye sees, in world units. [default: 8] */
  distance?: number;
  /** Occlusion test; without one, nothing blocks the view. */
  lineTest?: LineTest;
}

/**
 * A field of view with occlusion.
 *
 * @example
 * const sight = new Sight({ fov: Math.PI / 2, distance: 10, lineTest: gridLineTest(grid) });
 * if (sight.canSee(creature.eye, creature.facing, player.position)) blackboard.set(PLAYER_SEEN, true);
 */
export class Sight {
  readonly fov: number;
  readonly distance: number;
  private readonly cosHalf: number;
  private readonly lineTest: LineTest | undefined;

  constructor(def: SightDef = {}) {
    const fov = def.fov ?? (Math.PI * 2) / 3;
    const distance = def.distance ?? 8;
    if (!(fov >= 0 && fov <= Math.PI * 2))
      throw new RangeError(`Sight: fov must be in [0, 2π] radians, got ${fov}`);
    if (!(distance >= 0) || !Number.isFinite(distance))
      throw new RangeError(`Sight: distance must be a finite number ≥ 0, got ${distance}`);
    this.fov = fov;
    this.distance = distance;
    this.cosHalf = Math.cos(fov / 2);
    this.lineTest = def.lineTest;
  }

  /**
   * Whether an eye at `eye` looking along `facing` (any length; zero means no direction, so only a 360° view
   * sees) sees `target`. Non-finite input sees nothing.
   */
  canSee(eye: Vec2Like, facing: Vec2Like, target: Vec2Like): boolean {
    const dx = target.x - eye.x;
    const dy = target.y - eye.y;
    const d2 = dx * dx + dy * dy;
    if (!(d2 <= this.distance * this.distance)) return false;
    if (this.fov < Math.PI * 2 && d2 > 0) {
      // angle test without acos: cos θ = f·d / (|f||d|) ≥ cos(fov/2)
      const fl = Math.hypot(facing.x, facing.y);
      if (!(fl > 0)) return false;
      if ((facing.x * dx + facing.y * dy) / (fl * Math.sqrt(d2)) < this.cosHalf) return false;
    }
    return this.lineTest === undefined || this.lineTest(eye, target);
  }
}
