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
import type { IterativeIkOptions } from './IkOptions';
import { type IkResult, writeResult } from './IkResult';
import { applyLimits, boundDirection, clampDirection, TINY_SQ } from './limits';
import { beginSolve, finishSolve, pointAtOutOfReach, restoreLengths } from './solveSteps';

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
 * within `tolerance` (also mid-iteration), and points a free chain straight at a target beyond its reach (a
 * limited one as straight as its limits allow, then iterates on). No step moves the effector away from the
 * target, and a target at rest that was reached is not touched again, so a settled chain does not jitter. A
 * NaN or infinite target leaves the pose unchanged and returns `solved: false`. Allocates nothing.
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
  const maxIterations = beginSolve(chain, target, options);
  if (maxIterations < 0) return writeResult(out, false, false, Number.POSITIVE_INFINITY, 0);
  const tx = chain.tx;
  const ty = chain.ty;
  const weight = chain.weight;
  const tolerance = chain.tolerance;
  // Through the chain's field on both branches, so no local mixes a constant with a double (see two-bone).
  chain.velocity = 1;
  if (options !== undefined) {
    const v = options.velocity;
    if (v !== undefined && v >= 0 && v <= 1) chain.velocity = v;
    else if (v !== undefined && v > 1) chain.velocity = 1;
  }
  const velocity = chain.velocity;
  if (weight === 0) {
    chain.weight = 1;
    return finishSolve(chain, 0, out);
  }
  if (chain.hasLimits) applyLimits(chain);
  if (weight < 1) savePose(chain);
  let iterations = 0;
  const n = chain.boneCount;
  const ex = chain.xs[n]! - tx;
  const ey = chain.ys[n]! - ty;
  if (ex * ex + ey * ey > chain.tolSq) {
    const rx = tx - chain.xs[0]!;
    const ry = ty - chain.ys[0]!;
    const straight = chain.reach - tolerance;
    if (rx * rx + ry * ry >= straight * straight && pointAtOutOfReach(chain)) {
      iterations = 1;
    } else if (velocity > 0) {
      while (iterations < maxIterations) {
        iterations++;
        if (sweep(chain)) break;
      }
      // Rotations by unit complex numbers change lengths by an ulp or so; re-placing the joints at their exact
      // lengths every 16th solve keeps that from ever adding up, for a fraction of the cost.
      chain.ccdSolves = (chain.ccdSolves + 1) & 15;
      if (chain.ccdSolves === 0) restoreLengths(chain);
    }
  }
  return finishSolve(chain, iterations, out);
}

/** One CCD iteration, last joint first. Returns true as soon as the effector is within tolerance. */
function sweep(chain: Chain): boolean {
  const n = chain.boneCount;
  const xs = chain.xs;
  const ys = chain.ys;
  const tolSq = chain.tolSq;
  for (let i = n - 1; i >= 0; i--) {
    turnToward(chain, i);
    const dx = xs[n]! - chain.tx;
    const dy = ys[n]! - chain.ty;
    if (dx * dx + dy * dy <= tolSq) return true;
  }
  return false;
}

/**
 * @internal
 * One CCD step: turns the chain beyond joint i about joint i so the effector swings toward the line from the
 * joint to the target, by the fraction `velocity` of the full turn, clamped to bone i's limit. The children
 * turn rigidly, so their local angles and limits are untouched.
 */
export function turnToward(chain: Chain, i: number): void {
  const xs = chain.xs;
  const ys = chain.ys;
  const n = chain.boneCount;
  const jx = xs[i]!;
  const jy = ys[i]!;
  const ax = xs[n]! - jx;
  const ay = ys[n]! - jy;
  const bx = chain.tx - jx;
  const by = chain.ty - jy;
  // The turn taking a onto b's direction: (a·b, a×b) / (|a||b|), a unit complex number (c, s).
  const dot = ax * bx + ay * by;
  const crs = ax * by - ay * bx;
  const m2 = dot * dot + crs * crs;
  if (m2 <= TINY_SQ) return;
  const m = Math.sqrt(m2);
  let c = dot / m;
  let s = crs / m;
  const velocity = chain.velocity;
  if (velocity < 1) {
    const turn = Math.atan2(s, c) * velocity;
    c = Math.cos(turn);
    s = Math.sin(turn);
  }
  if (chain.limited[i] === 1) {
    // Unit vectors from the actual joints, not from the nominal lengths: a rotation built from a vector a
    // hair too long would scale the chain, and the scaling would compound from frame to frame.
    let ox = xs[i + 1]! - jx;
    let oy = ys[i + 1]! - jy;
    const inv = 1 / Math.sqrt(ox * ox + oy * oy);
    ox *= inv;
    oy *= inv;
    let ux = chain.baseCos;
    let uy = chain.baseSin;
    if (i > 0) {
      ux = jx - xs[i - 1]!;
      uy = jy - ys[i - 1]!;
      const invP = 1 / Math.sqrt(ux * ux + uy * uy);
      ux *= invP;
      uy *= invP;
    }
    const side = chain.side;
    chain.refX = ux;
    chain.refY = uy;
    chain.dirX = ox * c - oy * s;
    chain.dirY = oy * c + ox * s;
    if (clampDirection(chain, i, side)) {
      // Stop at the bound the turn runs into (the upper one when it turns toward positive local angles), not
      // the one nearer the wished-for direction: a bone inside its range turning less than π crosses that
      // bound, and stopping there keeps every CCD step from increasing the error. A bone a rounding error
      // outside (sitting on a bound) keeps the nearer bound.
      const nearX = chain.outX;
      const nearY = chain.outY;
      chain.dirX = ox;
      chain.dirY = oy;
      if (!clampDirection(chain, i, side)) {
        boundDirection(chain, i, side * s > 0, side);
      } else {
        chain.outX = nearX;
        chain.outY = nearY;
      }
      // The turn actually allowed: from the bone's old direction to the bound.
      const px = chain.outX;
      const py = chain.outY;
      c = ox * px + oy * py;
      s = ox * py - oy * px;
    }
  }
  for (let k = i + 1; k <= n; k++) {
    const rx = xs[k]! - jx;
    const ry = ys[k]! - jy;
    xs[k] = jx + rx * c - ry * s;
    ys[k] = jy + rx * s + ry * c;
  }
}
