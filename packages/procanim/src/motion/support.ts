/**
 * How well a body is held up: the count (or share) of limbs holding on. Rain World scales a creature's gravity
 * by it, so a spider with most legs planted hangs on walls and one with none falls.
 */
import type { MotionDirector } from './MotionDirector';

/** Limbs planted and holding (not in the air, and their last selection found somewhere to be). */
export function supportCount(director: MotionDirector): number {
  const targets = director.targets;
  let n = 0;
  for (let i = 0; i < targets.length; i++) {
    const t = targets[i]!;
    if (t.holding && !t.stepping) n++;
  }
  return n;
}

/**
 * {@link supportCount} as a share of all limbs, 0..1.
 *
 * @example
 * body.setGravityScale(1 - 0.8 * supportFraction(legs)); // held up by its legs, falls when they let go
 */
export function supportFraction(director: MotionDirector): number {
  return supportCount(director) / director.targets.length;
}
