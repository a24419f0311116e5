/**
 * The steps the iterative solvers share: measuring the error, pointing an out-of-reach chain at its target,
 * snapping lengths back after rigid rotations, and finishing (weight blend, result).
 */
import { blendPose } from './blend';
import type { Chain } from './Chain';
import { type IkResult, writeResult } from './IkResult';
import { boundDirection, clampDirection, clamped, TINY_SQ } from './limits';

/** @internal Squared distance from the effector to (tx, ty). */
export function errorSq(chain: Chain, tx: number, ty: number): number {
  const n = chain.boneCount;
  const dx = chain.xs[n]! - tx;
  const dy = chain.ys[n]! - ty;
  return dx * dx + dy * dy;
}

/**
 * @internal
 * One pass from the root that points every bone at the target, each turned only as far as its limit allows.
 * For a free chain this is the straight line from the root to the target: the answer for out-of-reach
 * targets, reached in one step whatever the starting pose, so it cannot jitter.
 */
export function pointAt(chain: Chain, tx: number, ty: number): void {
  const xs = chain.xs;
  const ys = chain.ys;
  const side = chain.side;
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
    if (chain.limited[i] === 1 && clampDirection(chain, i, ux, uy, dx, dy, side)) {
      dx = clamped.x;
      dy = clamped.y;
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

/**
 * @internal
 * One CCD step: turns the chain beyond joint i about joint i so the effector swings toward the line from the
 * joint to the target, by the fraction `velocity` of the full turn, clamped to bone i's limit. The children
 * turn rigidly, so their local angles and limits are untouched.
 */
export function turnToward(chain: Chain, i: number, tx: number, ty: number, velocity: number): void {
  const xs = chain.xs;
  const ys = chain.ys;
  const n = chain.boneCount;
  const jx = xs[i]!;
  const jy = ys[i]!;
  const ax = xs[n]! - jx;
  const ay = ys[n]! - jy;
  const bx = tx - jx;
  const by = ty - jy;
  // The turn taking a onto b's direction: (a·b, a×b) / (|a||b|), a unit complex number (c, s).
  const dot = ax * bx + ay * by;
  const crs = ax * by - ay * bx;
  const m2 = dot * dot + crs * crs;
  if (m2 <= TINY_SQ) return;
  const m = Math.sqrt(m2);
  let c = dot / m;
  let s = crs / m;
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
    if (clampDirection(chain, i, ux, uy, ox * c - oy * s, oy * c + ox * s, chain.side)) {
      // Stop at the bound the turn runs into (the upper one when it turns toward positive local angles), not
      // the one nearer the wished-for direction: a bone inside its range turning less than π crosses that
      // bound, and stopping there keeps every CCD step from increasing the error. A bone a rounding error
      // outside (sitting on a bound) keeps the nearer bound.
      const nearX = clamped.x;
      const nearY = clamped.y;
      if (!clampDirection(chain, i, ux, uy, ox, oy, chain.side)) {
        boundDirection(chain, i, ux, uy, chain.side * s > 0, chain.side);
      } else {
        clamped.x = nearX;
        clamped.y = nearY;
      }
      // The turn actually allowed: from the bone's old direction to the bound.
      c = ox * clamped.x + oy * clamped.y;
      s = ox * clamped.y - oy * clamped.x;
    }
  }
  for (let k = i + 1; k <= n; k++) {
    const rx = xs[k]! - jx;
    const ry = ys[k]! - jy;
    xs[k] = jx + rx * c - ry * s;
    ys[k] = jy + rx * s + ry * c;
  }
}

/** @internal Applies the weight blend (when w < 1) and writes the result. */
export function finishSolve(
  chain: Chain,
  tx: number,
  ty: number,
  weight: number,
  tolerance: number,
  iterations: number,
  out: IkResult,
): IkResult {
  if (weight < 1) blendPose(chain, weight);
  const err = Math.sqrt(errorSq(chain, tx, ty));
  return writeResult(out, true, err <= tolerance, err, iterations);
}
