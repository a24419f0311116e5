/**
 * Tuning of the player's body and controller. Metres and seconds; gravity is the world's.
 */
export interface PlayerDef {
  /** Body width, m. [default: 0.6] */
  width?: number;
  /** Body height, head to soles, m. [default: 1.5] */
  height?: number;
  /** Top running speed, m/s. [default: 6] */
  runSpeed?: number;
  /** Acceleration toward the input's speed on the ground, m/s². [default: 60] */
  groundAccel?: number;
  /** Deceleration on the ground with no input (or against the motion), m/s². [default: 80] */
  groundDecel?: number;
  /** Horizontal acceleration in the air, m/s². [default: 30] */
  airAccel?: number;
  /** Upward speed at the start of a jump, m/s. With gravity 30 this rises about 2.7 m. [default: 12.7] */
  jumpSpeed?: number;
  /** Releasing jump while rising multiplies the upward speed by this (variable jump height). [default: 0.45] */
  jumpCut?: number;
  /** A jump still works this long after walking off a ledge, s. [default: 0.1] */
  coyoteTime?: number;
  /** A jump pressed this long before landing happens on landing, s. [default: 0.1] */
  jumpBuffer?: number;
  /** Fastest fall, m/s. [default: 22] */
  maxFallSpeed?: number;
  /** Climbing speed on a ladder, m/s. [default: 3.5] */
  climbSpeed?: number;
  /** Sideways speed on a ladder (stepping off the side), m/s. [default: 2.5] */
  ladderSideSpeed?: number;
}

/** A {@link PlayerDef} with every default filled in and checked. */
export type ResolvedPlayerDef = Required<PlayerDef>;

const DEFAULTS: ResolvedPlayerDef = {
  width: 0.6,
  height: 1.5,
  runSpeed: 6,
  groundAccel: 60,
  groundDecel: 80,
  airAccel: 30,
  jumpSpeed: 12.7,
  jumpCut: 0.45,
  coyoteTime: 0.1,
  jumpBuffer: 0.1,
  maxFallSpeed: 22,
  climbSpeed: 3.5,
  ladderSideSpeed: 2.5,
};

/** Fills defaults and checks every value once, naming the field and value that is wrong. */
export function resolvePlayerDef(def: PlayerDef = {}): ResolvedPlayerDef {
  const out = { ...DEFAULTS, ...def };
  for (const key of Object.keys(DEFAULTS) as (keyof ResolvedPlayerDef)[]) {
    const v = out[key];
    const min = key === 'jumpCut' || key === 'coyoteTime' || key === 'jumpBuffer' ? 0 : Number.MIN_VALUE;
    if (typeof v !== 'number' || !Number.isFinite(v) || v < min)
      throw new Error(
        `PlayerDef.${key} must be a finite number ≥ ${min === 0 ? 0 : '> 0'}, got ${String(v)}`,
      );
  }
  if (out.jumpCut > 1) throw new Error(`PlayerDef.jumpCut must be in [0, 1], got ${out.jumpCut}`);
  return out;
}
