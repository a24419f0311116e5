/**
 * CCD (cyclic coordinate descent): from the last joint back to the root, turn the rest of the chain about the
 * joint so the effector swings onto the line from the joint to the target. The turn is computed as a unit
 * complex number from a dot and a cross product (one square root), so the undamped solve needs no
 * trigonometry. Each turn is clamped to the turning bone's limit relative to its parent and carries the
 * children rigidly, so their local angles, and so their limits, never change: every intermediate pose, and
 * the final one, respects the limits.
 */
import type { Vec2Like } from '../math/Vec2';
import { savePose } from './blend';
import type { Chain } from './Chain';
import { type IterativeIkOptions, resolveIterations, resolveTolerance, resolveWeight } from './IkOptions';
import { type IkResult, writeResult } from './IkResult';
import { applyLimits } from './limits';
import { errorSq, finishSolve, pointAt, restoreLengths, turnToward } from './solveSteps';

/** Options of {@link solveCcd}. */
export interface CcdOptions extends IterativeIkOptions {
  /**
   * Fraction, 0..1, of each joint's turn toward the target applied per step (Unity's CCD "velocity"). Below 1
   * the chain spreads the bend over more joints and settles more smoothly, at the price of more iterations;
   * 1 turns fully and needs no trigonometry. [default: 1]
   */
  velocity?: number;
}

/**
 * Solves any chain toward `target` with CCD. Starts from the current pose, stops as soon as the effector is
 * within `tolerance` (also mid-iteration), and points the chain straight at targets beyond its reach. A target
 * at rest that was reached is not touched again, so a settled chain does not jitter. A NaN or infinite target
 * leaves the pose unchanged and returns `solved: false`. Allocates nothing.
 *
 * @example
 * const tentacle = new Chain({ root: { x: 0, y: 0 }, lengths: [0.5, 0.5, 0.5, 0.5, 0.5] });
 * const options = { iterations: 20, velocity: 0.5 };
 * solveCcd(tentacle, { x: 1, y: 1.5 }, options).reached; // true
 */
export function solveCcd(
  chain: Chain,
  target: Vec2Like,
  options?: CcdOptions,
  out: IkResult = chain.result,
): IkResult {
  const tx = target.x;
  const ty = target.y;
  if (!Number.isFinite(tx) || !Number.isFinite(ty)) {
    return writeResult(out, false, false, Number.POSITIVE_INFINITY, 0);
  }
  const weight = resolveWeight(options?.weight);
  const tolerance = resolveTolerance(chain, options?.tolerance);
  const maxIterations = resolveIterations(options?.iterations, 10);
  let velocity = options?.velocity ?? 1;
  if (!(velocity > 0)) velocity = velocity === 0 ? 0 : 1;
  else if (velocity > 1) velocity = 1;
  if (weight === 0) return finishSolve(chain, tx, ty, 1, tolerance, 0, out);
  applyLimits(chain);
  if (weight < 1) savePose(chain);
  const tolSq = tolerance * tolerance;
  let iterations = 0;
  if (errorSq(chain, tx, ty) > tolSq) {
    const rx = tx - chain.xs[0]!;
    const ry = ty - chain.ys[0]!;
    const straight = chain.reach - tolerance;
    if (rx * rx + ry * ry >= straight * straight) {
      pointAt(chain, tx, ty);
      iterations = 1;
    } else if (velocity > 0) {
      while (iterations < maxIterations) {
        iterations++;
        if (sweep(chain, tx, ty, velocity, tolSq)) break;
      }
      restoreLengths(chain);
    }
  }
  return finishSolve(chain, tx, ty, weight, tolerance, iterations, out);
}

/** One CCD iteration, last joint first. Returns true as soon as the effector is within tolerance. */
function sweep(chain: Chain, tx: number, ty: number, velocity: number, tolSq: number): boolean {
  for (let i = chain.boneCount - 1; i >= 0; i--) {
    turnToward(chain, i, tx, ty, velocity);
    if (errorSq(chain, tx, ty) <= tolSq) return true;
  }
  return false;
}
