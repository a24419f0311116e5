/**
 * The ladder rule's parts: hands and feet grip rungs. Each limb takes the rung nearest an ideal point (hands a
 * little above the shoulder, feet below the hip, led by the climbing speed), and moves when that rung changes;
 * the rig's gait pairs each hand with the opposite foot, so the pairs take turns the way people climb.
 */
import { stepArc, type Target, type Transition } from 'procanim';
import type { Rect } from '../../level/Level';
import { RUNG_FIRST, RUNG_SPACING, RUNG_THICKNESS } from '../../level/ladderRungs';
import { ANKLE_HEIGHT, FOREARM, MAX_BOB, SHIN, THIGH, UPPER_ARM } from './proportions';
import { ARM_FAR, ARM_NEAR, CONTACT_RUNG, LEG_NEAR, type RigPose } from './RigPose';

/** Seconds a hand or foot takes from rung to rung. */
export const CLIMB_STEP = 0.12;
/** Seconds of climbing speed the ideal grip leads by. */
const LEAD = 0.1;
/**
 * Ideal grips, m above the shoulder and below the hip. Each hand goes with the opposite foot, and the pairs are
 * staggered: the far hand and near foot reach high (knee bent), the near hand and far foot low (leg long), as in
 * the middle of a climb.
 */
const HIGH_HAND = 0.38;
const LOW_HAND = 0.1;
const HIGH_FOOT = 0.42;
const LOW_FOOT = 0.66;

/**
 * y of the top of the rung nearest `y` on `ladder` (the ladder's bottom, the floor, counts as a rung for feet),
 * or with `above` the nearest one at or above `y` (hands reach up to the rung over them).
 */
export function nearestRung(ladder: Rect, y: number, withFloor: boolean, above = false): number {
  const top = ladder.y + RUNG_FIRST;
  const bottom = ladder.y + ladder.height;
  const last = Math.max(0, Math.ceil((bottom - top) / RUNG_SPACING) - 1);
  let k = above ? Math.floor((y - top) / RUNG_SPACING) : Math.round((y - top) / RUNG_SPACING);
  k = k < 0 ? 0 : Math.min(k, last);
  const rung = top + k * RUNG_SPACING;
  if (withFloor && Math.abs(y - bottom) < Math.abs(y - rung)) return bottom;
  return rung;
}

/**
 * Selects the rung for a limb: feet stand on a rung's top, hands hold its middle, each near its staggered ideal. Fails when the limb is off
 * the ladder or the rung is out of its reach (climbing out over the top): the director falls back.
 */
export function rungSelector(pose: RigPose): (t: Target) => boolean {
  return (t) => {
    const ladder = pose.ladder;
    if (!ladder) return false;
    const centre = ladder.x + ladder.width / 2;
    const lead = pose.velocity.y * LEAD;
    const arm = t.index >= ARM_NEAR;
    let rootX: number;
    let rootY: number;
    let x: number;
    let y: number;
    let reach: number;
    if (arm) {
      const s = pose.shoulders[t.index - ARM_NEAR]!;
      rootX = s.x;
      rootY = s.y;
      x = centre + pose.facing * (t.index === ARM_NEAR ? 0.16 : 0.11);
      y =
        nearestRung(ladder, s.y - (t.index === ARM_FAR ? HIGH_HAND : LOW_HAND) + lead, false) +
        RUNG_THICKNESS / 2;
      reach = UPPER_ARM + FOREARM;
    } else {
      const hip = pose.pelvis;
      rootX = hip.x;
      rootY = hip.y - pose.bob; // the hip before the bob: reach is checked with the bob's room below
      x = centre + pose.facing * (t.index === LEG_NEAR ? 0.1 : 0.05);
      y =
        nearestRung(ladder, hip.y + (t.index === LEG_NEAR ? HIGH_FOOT : LOW_FOOT) + lead, true) -
        ANKLE_HEIGHT;
      reach = THIGH + SHIN;
    }
    const dx = x - rootX;
    let dy = y - rootY;
    if (arm) {
      if (dx * dx + dy * dy > reach * reach * 1.1) return false;
    } else {
      // Feet may be reached by lowering the pelvis (the rig's bob); a rung too low gives way to the one above.
      if (dx * dx + (dy - MAX_BOB) ** 2 > reach * reach && dy > 0.2 + RUNG_SPACING) {
        y -= RUNG_SPACING;
        dy -= RUNG_SPACING;
      }
      if (dx * dx + Math.max(0, dy - MAX_BOB) ** 2 > reach * reach) return false;
    }
    t.nextTarget.x = x;
    t.nextTarget.y = y;
    t.memory = CONTACT_RUNG;
    return true;
  };
}

/** Move when the chosen rung is another one. */
export function rungCondition(t: Target): boolean {
  const dx = t.nextTarget.x - t.currentTarget.x;
  const dy = t.nextTarget.y - t.currentTarget.y;
  return dx * dx + dy * dy > 0.2 * 0.2;
}

/** Rung to rung in {@link CLIMB_STEP} s, the arc bulging forward (toward the facing side), at most 10 cm. */
export function rungTransition(pose: RigPose): Transition {
  const def = { duration: CLIMB_STEP, height: 0.25, maxHeight: 0.1 };
  const right = stepArc({ ...def, up: { x: 1, y: 0 } });
  const left = stepArc({ ...def, up: { x: -1, y: 0 } });
  return (t, dt) => (pose.facing > 0 ? right : left)(t, dt);
}
