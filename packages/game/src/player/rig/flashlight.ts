/**
 * The flashlight in the player's hands: the aim direction from the near shoulder, where the two hands grip the
 * lamp, and where its lens (the beam's origin) ends up once the arms are solved.
 */
import type { Chain, Vec2Like } from 'procanim';
import { AIM_REACH, LAMP_GRIP_GAP, LAMP_LENGTH } from './proportions';
import type { RigPose } from './RigPose';

/** Sets `pose.aimX/aimY` to the unit direction shoulder → point; kept when the point is not finite or on it. */
export function aimFrom(pose: RigPose, shoulder: Vec2Like, point: Vec2Like): void {
  const dx = point.x - shoulder.x;
  const dy = point.y - shoulder.y;
  const d = Math.sqrt(dx * dx + dy * dy);
  if (!(d > 1e-6) || !Number.isFinite(d)) return;
  pose.aimX = dx / d;
  pose.aimY = dy / d;
}

/** The near hand holds the lamp out along the aim; the far hand grips its tail. */
export function placeGrips(pose: RigPose): void {
  const s = pose.shoulders[0];
  const near = pose.grips[0];
  const far = pose.grips[1];
  near.x = s.x + pose.aimX * AIM_REACH;
  near.y = s.y + pose.aimY * AIM_REACH;
  far.x = near.x - pose.aimX * LAMP_GRIP_GAP;
  far.y = near.y - pose.aimY * LAMP_GRIP_GAP;
}

/** Where the lamp's beam starts and which way it points (radians, atan2, y down). */
export interface Lamp {
  readonly lens: Vec2Like;
  beamAngle: number;
}

/**
 * Points the lamp held by `arm`'s hand at `aim` and puts its lens at the front of the lamp. On a ladder the hand
 * is on a rung, so the angle is taken from the hand, not the shoulder. An unusable aim keeps the angle.
 */
export function pointLamp(lamp: Lamp, arm: Chain, aim: Vec2Like): void {
  const hx = arm.xs[2]!;
  const hy = arm.ys[2]!;
  const dx = aim.x - hx;
  const dy = aim.y - hy;
  if (Number.isFinite(dx) && Number.isFinite(dy) && dx * dx + dy * dy > 1e-6)
    lamp.beamAngle = Math.atan2(dy, dx);
  lamp.lens.x = hx + Math.cos(lamp.beamAngle) * LAMP_LENGTH;
  lamp.lens.y = hy + Math.sin(lamp.beamAngle) * LAMP_LENGTH;
}
