/**
 * Options every solver shares. Plain objects: make one at set-up time per limb (or per call site) and reuse
 * it, so a solve allocates nothing. Omitting options is the fastest path. (A call site that is handed option
 * objects of several different shapes may box one number per solve: V8 then reads the fields generically.)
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

/**
 * @internal
 * Reads the shared options into the chain's registers: `weight` in [0, 1] (anything not finite reads 1),
 * `tolerance` ≥ 0 (anything not finite or negative reads 0.001 × reach) and `tolSq`. Returns the iteration
 * cap, a non-negative integer (anything else reads `fallback`). Numbers go through the registers, not
 * arguments or return values, so nothing is boxed even when this call is not inlined.
 */
export function readOptions(chain: Chain, options: IterativeIkOptions | undefined, fallback: number): number {
  let w = 1;
  let t = chain.reach * 1e-3;
  let it = fallback;
  if (options !== undefined) {
    const ow = options.weight;
    if (ow !== undefined && Number.isFinite(ow)) w = ow < 0 ? 0 : Math.min(ow, 1);
    const ot = options.tolerance;
    if (ot !== undefined && ot >= 0 && Number.isFinite(ot)) t = ot;
    const oi = options.iterations;
    if (oi !== undefined && oi >= 0 && Number.isFinite(oi)) it = Math.floor(oi);
  }
  chain.weight = w;
  chain.tolerance = t;
  chain.tolSq = t * t;
  return it;
}
