/**
 * Options every solver shares. Plain objects: pass one literal made at set-up time and reuse it, so a solve
 * allocates nothing.
 */
import type { Chain } from './Chain';

export interface IkOptions {
  /**
   * How far to move from the current pose toward the solution, 0..1, blended by joint angle (as Unity's IK
   * manager weights a solver). 0 leaves the pose as it is. [default: 1]
   */
  weight?: number;
  /** Distance to the target that counts as reached, in world units. [default: 0.001 × chain.reach] */
  tolerance?: number;
}

/** Options of the iterative solvers. */
export interface IterativeIkOptions extends IkOptions {
  /** Most iterations per solve; the solve stops early within `tolerance`. [default: 10] */
  iterations?: number;
}

/** @internal Weight in [0, 1]; anything not finite reads as the default 1. */
export function resolveWeight(w: number | undefined): number {
  if (w === undefined || !Number.isFinite(w)) return 1;
  return w < 0 ? 0 : w > 1 ? 1 : w;
}

/** @internal Tolerance ≥ 0; anything not finite or negative reads as 0.001 × reach. */
export function resolveTolerance(chain: Chain, t: number | undefined): number {
  return t !== undefined && t >= 0 && Number.isFinite(t) ? t : chain.reach * 1e-3;
}

/** @internal Iterations as a non-negative integer; anything else reads as `fallback`. */
export function resolveIterations(it: number | undefined, fallback: number): number {
  return it !== undefined && it >= 0 && Number.isFinite(it) ? Math.floor(it) : fallback;
}
