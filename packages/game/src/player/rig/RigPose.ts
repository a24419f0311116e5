/**
 * The rig's shared per-frame state: what the rule parts (legs, arms, ladder) read to choose their targets. The
 * rig writes it at the start of each update, before the motion director runs; parts never write it.
 */
import type { Vec2Like } from 'procanim';
import type { Rect } from '../../level/Level';

/** Limb indices in the rig's motion director. */
export const LEG_NEAR = 0;
export const LEG_FAR = 1;
export const ARM_NEAR = 2;
export const ARM_FAR = 3;

/** What a limb's last selection found, kept in `Target.memory`. */
export const CONTACT_NONE = 0;
export const CONTACT_GROUND = 1;
export const CONTACT_RUNG = 2;

/** The per-frame state the rule parts read (see the file comment). */
export interface RigPose {
  /** `1` facing right, `-1` facing left. */
  facing: 1 | -1;
  /** Pelvis (both hips), m. */
  readonly pelvis: Vec2Like;
  /** Shoulder of each arm: near (index 0), far (index 1), m. */
  readonly shoulders: readonly [Vec2Like, Vec2Like];
  /** Body velocity, m/s. */
  readonly velocity: Vec2Like;
  /** Where each hand grips the flashlight this frame: near, far, m. */
  readonly grips: readonly [Vec2Like, Vec2Like];
  /** The ladder being climbed, if any. */
  ladder: Rect | undefined;
  /** Seconds the current step of each limb lasts (written when the limb lifts). */
  readonly stepDuration: Float64Array;
  /** Horizontal speed, m/s; a walking step's duration (s) and stride (m) at that speed (see `updateGait`). */
  speed: number;
  walkStep: number;
  stride: number;
  /** Random offset of each leg's next landing point, m: drawn once per step (steps vary). */
  readonly spread: Float64Array;
  /** How far the pelvis is lowered this frame (the bob), m. */
  bob: number;
  /** Unit aim direction from the near shoulder (kept when the aim is unusable). */
  aimX: number;
  aimY: number;
}

/** A pose at the origin, facing right. */
export function createRigPose(): RigPose {
  return {
    facing: 1,
    pelvis: { x: 0, y: 0 },
    shoulders: [
      { x: 0, y: 0 },
      { x: 0, y: 0 },
    ],
    velocity: { x: 0, y: 0 },
    grips: [
      { x: 0, y: 0 },
      { x: 0, y: 0 },
    ],
    ladder: undefined,
    stepDuration: new Float64Array(4).fill(0.2),
    speed: 0,
    walkStep: 0.25,
    stride: 0.1,
    spread: new Float64Array(2),
    bob: 0,
    aimX: 1,
    aimY: 0,
  };
}
