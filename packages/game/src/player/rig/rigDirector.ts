/**
 * Builds the rig's chains and its motion director: four limbs (near leg, far leg, near arm, far arm) and one
 * rule per state, with the fallback chain climb → default → stand → fall and the gait that pairs each hand with
 * the opposite foot (so the legs always alternate).
 */
import {
  Chain,
  MotionDirector,
  type PhysicsAdapter,
  type QueryFilter,
  type RandomFn,
  solveTwoBone,
  type TwoBoneOptions,
  type Vec2Like,
} from 'procanim';
import { gripSelector, holdGrip } from './armParts';
import { byLimb, byLimbTransition, never } from './byLimb';
import { CLIMB_STEP, rungCondition, rungSelector, rungTransition } from './climbParts';
import {
  dangleSelector,
  dangleTransition,
  rollSpread,
  walkCondition,
  walkSelector,
  walkTransition,
} from './legParts';
import { FOREARM, MAX_BOB, SHIN, THIGH, UPPER_ARM } from './proportions';
import { ARM_FAR, ARM_NEAR, CONTACT_RUNG, LEG_FAR, LEG_NEAR, type RigPose } from './RigPose';

/** Legs bend the knee forward: with y down that is the flipped side of `solveTwoBone`. */
const LEG_OPTIONS: TwoBoneOptions = { flip: true };
const ARM_OPTIONS: TwoBoneOptions = {};
const DOWN = Math.PI / 2;

/** Hip → knee → ankle, defined facing right; the knee bends forward only. */
export function legChain(): Chain {
  return new Chain({
    root: { x: 0, y: 0 },
    lengths: [THIGH, SHIN],
    baseAngle: DOWN,
    // The shin turns clockwise (y down) off the thigh: the knee points forward.
    limits: [null, { min: 0.02, max: 2.6 }],
    restAngles: [0, 0.1],
  });
}

/** Shoulder → elbow → wrist, defined facing right; the elbow bends the other way from the knee. */
export function armChain(): Chain {
  return new Chain({
    root: { x: 0, y: 0 },
    lengths: [UPPER_ARM, FOREARM],
    baseAngle: DOWN,
    limits: [null, { min: -2.7, max: -0.02 }],
    restAngles: [0, -0.3],
  });
}

/** What the director's parts need from the rig's definition. */
export interface RigDirectorDef<H> {
  physics: PhysicsAdapter<H>;
  ground?: QueryFilter<H>;
  random: RandomFn;
}

/**
 * @example
 * const director = createRigDirector(pose, [legChain(), legChain()], [armChain(), armChain()], { physics, random });
 * director.setState('climb');
 */
export function createRigDirector<H>(
  pose: RigPose,
  legs: readonly [Chain, Chain],
  arms: readonly [Chain, Chain],
  def: RigDirectorDef<H>,
): MotionDirector {
  const limb = (name: string, chain: Chain, options: TwoBoneOptions, anchor: Vec2Like) => ({
    name,
    chain,
    solve: solveTwoBone,
    solveOptions: options,
    anchor,
  });
  const director = new MotionDirector({
    targets: [
      limb('leg near', legs[0], LEG_OPTIONS, pose.pelvis),
      limb('leg far', legs[1], LEG_OPTIONS, pose.pelvis),
      limb('arm near', arms[0], ARM_OPTIONS, pose.shoulders[0]),
      limb('arm far', arms[1], ARM_OPTIONS, pose.shoulders[1]),
    ],
    blendTime: 0.15,
  });
  const random = def.random;
  const ground = { pose, physics: def.physics, ground: def.ground, maxDrop: MAX_BOB };
  const grip = gripSelector(pose);
  director
    .addRule('default', {
      targetSelector: byLimb(walkSelector(ground), grip),
      updateCondition: byLimb(walkCondition(pose), never),
      transition: byLimbTransition(walkTransition(pose), holdGrip),
    })
    .addRule('stand', {
      targetSelector: byLimb(walkSelector(ground, true), grip),
      updateCondition: byLimb(walkCondition(pose, true), never),
      transition: byLimbTransition(walkTransition(pose), holdGrip),
    })
    .addRule('climb', {
      targetSelector: rungSelector(pose),
      updateCondition: rungCondition,
      transition: rungTransition(pose),
    })
    .addRule('fall', {
      targetSelector: byLimb(dangleSelector(pose), grip),
      updateCondition: never,
      transition: byLimbTransition(dangleTransition(pose), holdGrip),
    })
    .addFallback('climb', 'default')
    .addFallback('default', 'stand')
    .addFallback('stand', 'fall')
    // A leg never lifts while the other is in the air; on a ladder each hand moves with the opposite foot.
    .alternate([LEG_NEAR, ARM_FAR], [LEG_FAR, ARM_NEAR]);
  director.onLifted.add((e) => {
    const t = e.target;
    // The step's duration is fixed when it begins (this frame's, see updateGait); each leg's next landing point
    // gets a new random spread.
    // `CLIMB_STEP + 0`: a branch between the imported number and a field makes V8 box the field.
    pose.stepDuration[t.index] = t.memory === CONTACT_RUNG ? CLIMB_STEP + 0 : pose.walkStep;
    if (t.index <= LEG_FAR) rollSpread(pose, t.index, random);
  });
  return director;
}
