/**
 * The legs' rule parts: walking (ground found by a ray a stride ahead in the direction of travel, with a random
 * spread, reached in a parabolic step arc timed to the speed) and dangling (falling, or no ground in reach).
 *
 * The walk cycle in numbers: a foot lands `LAND_AHEAD` ahead of the hip and lifts when it has fallen
 * `LIFT_BEHIND` behind it, so every foot stays within [−0.3, +0.26] m of the hip and the hip can stay high. The
 * stride (foot travel per step) is then T = LAND_AHEAD + LIFT_BEHIND + v·D, and a step lasts D = 0.45·T / v: each
 * foot is in the air 45% of its cycle, so with the partner's 45% there is always a foot down (the gait also
 * enforces that). D is clamped to [0.08, 0.25] s.
 */
import {
  copy,
  createRayHit,
  type PhysicsAdapter,
  type QueryFilter,
  type RandomFn,
  spring,
  stepArc,
  type Target,
  type Transition,
} from 'procanim';
import { ANKLE_HEIGHT, SHIN, STANCE, THIGH } from './proportions';
import { CONTACT_GROUND, CONTACT_NONE, LEG_NEAR, type RigPose } from './RigPose';

/** Below this horizontal speed the feet stand under the hips, m/s. */
export const MIN_WALK_SPEED = 0.15;
/** Where a foot lands, ahead of the hip, m. */
export const LAND_AHEAD = 0.26;
/** How far behind the hip a foot may fall before it lifts, m. */
export const LIFT_BEHIND = 0.3;
/** Random ± on the landing point, m: steps vary. */
export const STEP_SPREAD = 0.06;
/** Standing still, a foot more than this from its stance point steps back under the body, m. */
export const RESTANCE = 0.1;
const MIN_STEP = 0.08;
const MAX_STEP = 0.25;
const AIR_SHARE = 0.45;
/** Rays start this far above the hip (to find a slightly higher floor) and reach 1.3 legs below it. */
const RAY_ABOVE = 0.3;
const RAY_BELOW = 1.3 * (THIGH + SHIN);
/** A surface counts as ground when its normal points up this much (y down: normal.y ≤ −this). */
const GROUND_NORMAL = 0.6;

/**
 * Writes the speed, step duration and stride of this frame into `pose` (once per frame, not per leg): a step lasts
 * D = 0.45·T / v clamped to [0.08, 0.25] s at speed v (standing: the longest), and the stride is
 * T = LAND_AHEAD + LIFT_BEHIND + v·D (standing: RESTANCE).
 */
export function updateGait(pose: RigPose): void {
  const vx = pose.velocity.x;
  const speed = vx < 0 ? -vx : vx;
  pose.speed = speed;
  // Written into the pose here, not returned by helpers: a double returned from a call V8 does not inline is boxed.
  if (!(speed > MIN_WALK_SPEED)) {
    pose.walkStep = MAX_STEP;
    pose.stride = RESTANCE;
    return;
  }
  const d = (AIR_SHARE * (LAND_AHEAD + LIFT_BEHIND)) / ((1 - AIR_SHARE) * speed);
  pose.walkStep = d < MIN_STEP ? MIN_STEP : Math.min(d, MAX_STEP);
  pose.stride = LAND_AHEAD + LIFT_BEHIND + speed * pose.walkStep;
}

/** Draws the random offset of leg `index`'s next landing point. */
export function rollSpread(pose: RigPose, index: number, random: RandomFn): void {
  pose.spread[index] = STEP_SPREAD * (2 * random() - 1);
}

/** Horizontal stance offset of a leg's foot from the pelvis when standing, m. */
export function stanceOffset(index: number, facing: number): number {
  return index === LEG_NEAR ? facing * STANCE : -facing * STANCE;
}

/** What the walking parts need: the rig's pose, the physics to ray cast, and which shapes are ground. */
export interface LegPartsDef<H> {
  pose: RigPose;
  physics: PhysicsAdapter<H>;
  /** Which shapes are ground (leave the player's own body out). */
  ground?: QueryFilter<H>;
  /** How far the rig may lower the pelvis to reach a foothold, m. */
  maxDrop: number;
}

/** @internal */
const from = { x: 0, y: 0 };
/** @internal */
const to = { x: 0, y: 0 };

/**
 * The walk selector: the ground under the point where the foot should land — a stride ahead of where the hip
 * will be when the step ends, in the direction of travel, with a random spread — or under its stance point when
 * standing (always, with `stance`: the rule a foot falls back on at a wall or a ledge). Fails when there is no
 * ground within the leg's reach, so the director falls back.
 */
export function walkSelector<H>(def: LegPartsDef<H>, stance = false): (t: Target) => boolean {
  const { pose, physics, ground, maxDrop } = def;
  const hit = createRayHit();
  const reach = THIGH + SHIN;
  return (t) => {
    const vx = pose.velocity.x;
    const hip = pose.pelvis;
    let x: number;
    let lead = 0;
    if (!stance && pose.speed > MIN_WALK_SPEED) {
      const dir = vx > 0 ? 1 : -1;
      lead = vx * pose.walkStep;
      x = hip.x + lead + dir * (LAND_AHEAD + pose.spread[t.index]!);
    } else x = hip.x + STANCE * (t.index === LEG_NEAR ? pose.facing : -pose.facing); // see stanceOffset
    from.x = x;
    from.y = hip.y - RAY_ABOVE;
    to.x = x;
    to.y = hip.y + RAY_BELOW;
    if (!physics.rayCast(from, to, hit, ground) || hit.normal.y > -GROUND_NORMAL) return false;
    const ankleY = hit.point.y - ANKLE_HEIGHT;
    // In reach of the hip as it will be when the foot lands, lowered by up to `maxDrop` (the rig's bob).
    const dx = x - (hip.x + lead);
    const dy = Math.max(0, ankleY - hip.y - maxDrop);
    if (dx * dx + dy * dy > reach * reach) return false;
    t.nextTarget.x = x;
    t.nextTarget.y = ankleY;
    t.memory = CONTACT_GROUND;
    return true;
  };
}

/**
 * Step when the landing point has moved a stride away from where the foot is (a small re-stance standing, or
 * always with `stance`).
 */
export function walkCondition(pose: RigPose, stance = false): (t: Target) => boolean {
  return (t) => {
    // Not `stance ? RESTANCE : pose.stride`: a branch between the exported number and a field makes V8 box the field.
    const limit = stance ? RESTANCE + 0 : pose.stride;
    const dx = t.nextTarget.x - t.currentTarget.x;
    const dy = t.nextTarget.y - t.currentTarget.y;
    return dx * dx + dy * dy > limit * limit;
  };
}

/**
 * `stepArc` (a parabola over a smoothstep) with a duration chosen per step: the library's arc runs on a
 * one-second clock, and the step's time is rescaled by the duration stored when the limb lifted.
 */
export function timedArc(pose: RigPose, arc: Transition): Transition {
  return (t, dt) => {
    const real = t.stepTime;
    t.stepTime = real / pose.stepDuration[t.index]!;
    arc(t, dt);
    t.stepTime = real;
  };
}

/** The walking step: lifts by 30% of its length, between 4 and 16 cm. */
export function walkTransition(pose: RigPose): Transition {
  return timedArc(
    pose,
    stepArc({ duration: 1, height: 0.3, minHeight: 0.04, maxHeight: 0.16, up: { x: 0, y: -1 } }),
  );
}

/**
 * Dangling: the near foot a little forward, the far one back, knees tucked while rising and reaching down while
 * falling, trailing the horizontal motion. Always succeeds: it is the end of every fallback chain.
 */
export function dangleSelector(pose: RigPose): (t: Target) => boolean {
  return (t) => {
    const v = pose.velocity;
    const forward = t.index === LEG_NEAR ? 0.12 : -0.05;
    const drop = v.y < -1 ? 0.46 : v.y > 4 ? 0.64 : 0.56;
    const trail = Math.max(-0.12, Math.min(0.12, v.x * 0.02));
    t.nextTarget.x = pose.pelvis.x + pose.facing * forward - trail;
    t.nextTarget.y = pose.pelvis.y + drop;
    t.memory = CONTACT_NONE;
    return true;
  };
}

/**
 * A damped spring toward the dangling point, in the body's frame: the foot is first carried along with the body
 * (so a jump does not leave the legs reaching back to the floor), then the spring pulls it to the dangling
 * point. A limb that was mid-step when it fell back finishes the step it started (its `currentTarget` is kept
 * until it lands), so the gait is never held by a foot stuck in the air.
 */
export function dangleTransition(pose: RigPose): Transition {
  const follow = spring({ frequency: 8, damping: 0.8 });
  return (t, dt) => {
    if (!t.stepping) {
      copy(t.currentTarget, t.nextTarget);
      t.solverTarget.x += pose.velocity.x * dt;
      t.solverTarget.y += pose.velocity.y * dt;
    }
    follow(t, dt);
  };
}
