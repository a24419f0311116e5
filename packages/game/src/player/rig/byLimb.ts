/**
 * One rule drives all four limbs of the rig's director (so a state change blends them together and the gait can
 * pair a hand with the opposite foot); these give legs and arms their own part within it.
 */
import type { Target, Transition } from 'procanim';
import { ARM_NEAR } from './RigPose';

/**
 * A selector or update condition that runs `leg` for the legs and `arm` for the arms.
 *
 * @example
 * targetSelector: byLimb(walkSelector, gripSelector)
 */
export function byLimb(leg: (t: Target) => boolean, arm: (t: Target) => boolean): (t: Target) => boolean {
  return (t) => (t.index < ARM_NEAR ? leg(t) : arm(t));
}

/** A transition that runs `leg` for the legs and `arm` for the arms. */
export function byLimbTransition(leg: Transition, arm: Transition): Transition {
  return (t, dt) => {
    if (t.index < ARM_NEAR) leg(t, dt);
    else arm(t, dt);
  };
}

/** An update condition that never adopts the next target (the part moves the limb itself). */
export const never = (_t: Target): boolean => false;
