/**
 * Torso, neck and head over the pelvis: upright, leaning toward the aim with a low weight and a little into the
 * run, eased so the body does not snap when the mouse jumps; the head looks toward the aim more than the torso.
 * Shoulders follow the torso (the far one a little behind the near one).
 */
import { aimAngle, angleDelta, clamp, type Vec2Like } from 'procanim';
import { HEAD_CENTRE, NECK, SHOULDER_DEPTH, TORSO } from './proportions';
import type { RigPose } from './RigPose';

/** The torso's joints (m) and angles (radians, atan2, y down). */
export interface TorsoPose {
  readonly pelvis: Vec2Like;
  /** Between the shoulders, on the torso line. */
  readonly shoulder: Vec2Like;
  readonly neck: Vec2Like;
  readonly head: Vec2Like;
  /** Direction pelvis → shoulders; −π/2 is upright. */
  angle: number;
  /** Tilt of the head from upright, radians (positive: clockwise on screen). */
  headAngle: number;
}

const UP = -Math.PI / 2;
/** Share of the aim's angle the torso follows. */
const LEAN_WEIGHT = 0.12;
const MAX_LEAN = 0.28;
/** Lean into the run per m/s, radians. */
const RUN_LEAN = 0.022;
const HEAD_WEIGHT = 0.35;
const MAX_HEAD = 0.45;
/** Easing rate of the lean, 1/s. */
const EASE = 10;

/**
 * Places torso, neck, head and shoulders, easing the lean over `dt` seconds (`snap`: at once, the first frame).
 */
export function placeTorso(
  out: TorsoPose,
  pose: RigPose,
  aim: Vec2Like,
  climbing: boolean,
  dt: number,
  snap: boolean,
): void {
  const k = snap ? 1 : 1 - Math.exp(-EASE * dt);
  const p = out.pelvis;
  // The aim is on the facing side, so the lean is measured toward the facing side of upright.
  let lean = climbing ? 0.06 * pose.facing : angleDelta(UP, aimAngle(UP, p, aim, LEAN_WEIGHT));
  if (!climbing) lean += clamp(pose.velocity.x * RUN_LEAN, -0.14, 0.14);
  lean = clamp(lean, -MAX_LEAN, MAX_LEAN);
  out.angle += angleDelta(out.angle, UP + lean) * k;
  const c = Math.cos(out.angle);
  const s = Math.sin(out.angle);
  out.shoulder.x = p.x + c * TORSO;
  out.shoulder.y = p.y + s * TORSO;
  out.neck.x = p.x + c * NECK;
  out.neck.y = p.y + s * NECK;
  out.head.x = p.x + c * HEAD_CENTRE;
  out.head.y = p.y + s * HEAD_CENTRE;
  const near = pose.shoulders[0];
  const far = pose.shoulders[1];
  near.x = out.shoulder.x;
  near.y = out.shoulder.y;
  far.x = out.shoulder.x - pose.facing * SHOULDER_DEPTH;
  far.y = out.shoulder.y;
}

/** Tilts the head toward the aim direction (`pose.aimX/aimY`), more than the torso leans; level on a ladder. */
export function turnHead(out: TorsoPose, pose: RigPose, climbing: boolean, dt: number, snap: boolean): void {
  const k = snap ? 1 : 1 - Math.exp(-EASE * dt);
  const facing = pose.facing;
  const head = climbing
    ? 0
    : clamp(Math.atan2(pose.aimY, pose.aimX * facing) * HEAD_WEIGHT, -MAX_HEAD, MAX_HEAD);
  out.headAngle += (head * facing - out.headAngle) * k;
}
