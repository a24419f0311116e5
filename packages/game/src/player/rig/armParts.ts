/**
 * The arms' rule parts while not climbing: both hands hold the flashlight, which points at the aim. The rig
 * works out the grips each frame (see `RigPose.grips`); the selector offers them and the transition holds the
 * hand there, so the arms never "step".
 */
import type { Target, Transition } from 'procanim';
import { ARM_NEAR, CONTACT_NONE, type RigPose } from './RigPose';

/** Offers each hand its grip on the flashlight (`pose.grips`); never fails. */
export function gripSelector(pose: RigPose): (t: Target) => boolean {
  return (t) => {
    const g = pose.grips[t.index - ARM_NEAR]!;
    t.nextTarget.x = g.x;
    t.nextTarget.y = g.y;
    t.memory = CONTACT_NONE;
    return true;
  };
}

/** Holds the hand on the grip chosen this frame. */
export const holdGrip: Transition = (t) => {
  t.currentTarget.x = t.nextTarget.x;
  t.currentTarget.y = t.nextTarget.y;
  t.solverTarget.x = t.nextTarget.x;
  t.solverTarget.y = t.nextTarget.y;
};
