/**
 * The steps the iterative solvers share: pointing an out-of-reach chain at its target, snapping lengths back
 * after rigid rotations, and finishing (weight blend, result). The target, velocity, weight and tolerance
 * travel in the chain's registers (see `Chain`), so no step boxes a number.
 */
import type { Vec2Like } from '../math/Vec2';
import { blendPose, savePose } from './blend';
import type { Chain } from './Chain';
import { type IterativeIkOptions, readOptions } from './IkOptions';
import type { IkResult } from './IkResult';
import { clampDirection, TINY_SQ } from './limits';

/**
 * @internal
 * The start of an iterative solve: stores the target in the chain's registers and reads the options (omitted
 * options inline, without a call). Returns the iteration cap, or −1 for a NaN or infinite target, in which
 * case nothing has been touched.
 */
export function beginSolve(chain: Chain, target: Vec2Like, options: IterativeIkOptions | undefined): number {
  const tx = target.x;
  const ty = target.y;
  if (!Number.isFinite(tx) || !Number.isFinite(ty)) return -1;
  chain.tx = tx;
  chain.ty = ty;
  if (options !== undefined) return readOptions(chain, options, 10);
  chain.weight = 1;
  chain.tolerance = chain.reach * 1e-3;
  chain.tolSq = chain.tolerance * chain.tolerance;
  return 10;
}

/**
 * @internal
 * One pass from the root that points every bone at the target, each turned only as far as its limit allows.
 * For a free chain this is the straight line from the root to the target: the answer for out-of-reach
 * targets, reached in one step whatever the starting pose, so it cannot jitter.
 */
export function pointAt(chain: Chain): void {
  const xs = chain.xs;
  const ys = chain.ys;
  const side = chain.side;
  const tx = chain.tx;
  const ty = chain.ty;
  let ux = chain.baseCos;
  let uy = chain.baseSin;
  for (let i = 0; i < chain.boneCount; i++) {
    let dx = tx - xs[i]!;
    let dy = ty - ys[i]!;
    const d2 = dx * dx + dy * dy;
    if (d2 > TINY_SQ) {
      const inv = 1 / Math.sqrt(d2);
      dx *= inv;
      dy *= inv;
    } else {
      dx = ux;
      dy = uy;
    }
    if (chain.limited[i] === 1) {
      chain.refX = ux;
      chain.refY = uy;
      chain.dirX = dx;
      chain.dirY = dy;
      if (clampDirection(chain, i, side)) {
        dx = chain.outX;
        dy = chain.outY;
      }
    }
    const l = chain.lengths[i]!;
    xs[i + 1] = xs[i]! + dx * l;
    ys[i + 1] = ys[i]! + dy * l;
    ux = dx;
    uy = dy;
  }
}

/**
 * @internal
 * The start of a solve toward a target beyond reach. A free chain is pointed straight at it and is done
 * (returns true). A limited chain is pointed as straight as its limits allow, a greedy pose that is not always
 * closer than the pose it started from: the closer of the two is kept, and the solver iterates on from there
 * (returns false), so no solve ever ends farther from the target than it began.
 */
export function pointAtOutOfReach(chain: Chain): boolean {
  if (!chain.hasLimits) {
    pointAt(chain);
    return true;
  }
  // With weight < 1 the solve has saved this very pose already; with weight 1 the scratch is free.
  if (chain.weight === 1) savePose(chain);
  const n = chain.boneCount;
  const xs = chain.xs;
  const ys = chain.ys;
  let dx = xs[n]! - chain.tx;
  let dy = ys[n]! - chain.ty;
  const before = dx * dx + dy * dy;
  pointAt(chain);
  dx = xs[n]! - chain.tx;
  dy = ys[n]! - chain.ty;
  if (dx * dx + dy * dy > before) {
    xs.set(chain.prevXs);
    ys.set(chain.prevYs);
  }
  return false;
}

/**
 * @internal
 * Re-places every joint at its bone's exact length along the bone's current direction, so rounding from
 * repeated rotations never accumulates across frames.
 */
export function restoreLengths(chain: Chain): void {
  const xs = chain.xs;
  const ys = chain.ys;
  let ux = chain.baseCos;
  let uy = chain.baseSin;
  // Directions come from the joints as they were: (ox, oy) is joint i before it was moved.
  let ox = xs[0]!;
  let oy = ys[0]!;
  for (let i = 0; i < chain.boneCount; i++) {
    const nx = xs[i + 1]!;
    const ny = ys[i + 1]!;
    const dx = nx - ox;
    const dy = ny - oy;
    const d2 = dx * dx + dy * dy;
    if (d2 > TINY_SQ) {
      const inv = 1 / Math.sqrt(d2);
      ux = dx * inv;
      uy = dy * inv;
    }
    const l = chain.lengths[i]!;
    xs[i + 1] = xs[i]! + ux * l;
    ys[i + 1] = ys[i]! + uy * l;
    ox = nx;
    oy = ny;
  }
}

/** @internal Applies the weight blend (`weight` < 1) and writes the result against the target and `tolerance`. */
export function finishSolve(chain: Chain, iterations: number, out: IkResult): IkResult {
  if (chain.weight < 1) blendPose(chain);
  const n = chain.boneCount;
  const dx = chain.xs[n]! - chain.tx;
  const dy = chain.ys[n]! - chain.ty;
  const err = Math.sqrt(dx * dx + dy * dy);
  out.solved = true;
  out.reached = err <= chain.tolerance;
  out.error = err;
  out.iterations = iterations;
  return out;
}
