/**
 * Which ladder the player can hold: the one whose column contains the body's centre line and whose span
 * contains the feet.
 */
import type { Rect } from '../level/Level';

/** How far off the ladder's centre line the body may be and still grab it, m. */
export const LADDER_REACH = 0.45;

/**
 * @param x body centre x, m
 * @param feetY y of the soles, m
 * @param slack extra metres above the ladder's top and below its bottom that still count
 * @returns the ladder, or `undefined`
 */
export function findLadder(
  ladders: readonly Rect[],
  x: number,
  feetY: number,
  slack = 0.05,
): Rect | undefined {
  for (const l of ladders) {
    if (Math.abs(x - (l.x + l.width / 2)) > Math.max(LADDER_REACH, l.width / 2 - 0.05)) continue;
    if (feetY < l.y - slack || feetY > l.y + l.height + slack) continue;
    return l;
  }
  return undefined;
}
