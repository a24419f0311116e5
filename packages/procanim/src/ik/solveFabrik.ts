/**
 * FABRIK (Aristidou & Lasenby, 2011): Forward And Backward Reaching IK. Each iteration drags the chain from
 * the effector to the target (forward pass), then back from the root to where the root belongs (backward
 * pass), re-placing each joint on the line to its neighbour at the bone's length, and finally swings the
 * chain about the root toward the target. Only square roots: no angles, no trigonometry.
 *
 * Limits are enforced inside both passes, which is what most FABRIK implementations get wrong: the forward
 * pass keeps each bone inside the cone its child's limit allows (read backwards, from the child), the
 * backward pass keeps each bone inside its own limit relative to the parent just placed. The backward pass
 * runs last and places every joint from the root outward, so the pose a solve returns never breaks a limit.
 */
import type { Vec2Like } from '../math/Vec2';
import { savePose } from './blend';
import type { Chain } from './Chain';
import type { IterativeIkOptions } from './IkOptions';
import { type IkResult, writeResult } from './IkResult';
import { applyLimits, clampDirection, TINY_SQ } from './limits';
import { turnToward } from './solveCcd';
import { beginSolve, finishSolve, pointAtOutOfReach } from './solveSteps';

/** Options of {@link solveFabrik}. */
export interface FabrikOptions extends IterativeIkOptions {}

/**
 * Solves any chain toward `target` with FABRIK. Starts from the current pose (a warm start from the last
 * frame converges in one to three iterations), stops early within `tolerance`, and points a free chain
 * straight at a target beyond its reach (a limited one as straight as its limits allow, then iterates on). A
 * straight chain with the target on its own line, FABRIK's fixed point, is curled out of it. A NaN or
 * infinite target leaves the pose unchanged and returns `solved: false`. Allocates nothing.
 *
 * @example
 * const tail = new Chain({ root: { x: 0, y: 0 }, lengths: [1, 1, 1, 1], limits: [null, ...Array(3).fill({ min: -0.8, max: 0.8 })] });
 * const options = { iterations: 10, tolerance: 0.01 }; // made once, reused every frame
 * const r = solveFabrik(tail, { x: 2, y: 2 }, options);
 * r.reached; // true; tail.withinLimits() is true as well
 */
export function solveFabrik(
  chain: Chain,
  target: Vec2Like,
  options?: FabrikOptions,
  out: IkResult = chain.result,
): IkResult {
  const maxIterations = beginSolve(chain, target, options);
  if (maxIterations < 0) return writeResult(out, false, false, Number.POSITIVE_INFINITY, 0);
  const tx = chain.tx;
  const ty = chain.ty;
  const weight = chain.weight;
  const tolerance = chain.tolerance;
  chain.velocity = 1;
  if (weight === 0) {
    chain.weight = 1;
    return finishSolve(chain, 0, out);
  }
  // A pose set by hand may break the limits; every pass below assumes the start respects them.
  if (chain.hasLimits) applyLimits(chain);
  if (weight < 1) savePose(chain);
  let iterations = 0;
  const n = chain.boneCount;
  const xs = chain.xs;
  const ys = chain.ys;
  const tolSq = chain.tolSq;
  let ex = xs[n]! - tx;
  let ey = ys[n]! - ty;
  if (ex * ex + ey * ey > tolSq) {
    // The forward pass moves joint 0, and the root must come back to exactly where it was.
    const rootX = xs[0]!;
    const rootY = ys[0]!;
    chain.rootX = rootX;
    chain.rootY = rootY;
    const rx = tx - rootX;
    const ry = ty - rootY;
    // Within tolerance of full reach the straight chain is already an answer (and FABRIK's slowest case).
    const straight = chain.reach - tolerance;
    if (rx * rx + ry * ry >= straight * straight && pointAtOutOfReach(chain)) {
      iterations = 1;
    } else {
      let lastSq = ex * ex + ey * ey;
      while (iterations < maxIterations) {
        iterations++;
        forwardPass(chain);
        backwardPass(chain);
        ex = xs[n]! - tx;
        ey = ys[n]! - ty;
        if (ex * ex + ey * ey <= tolSq) break;
        // Swing the whole chain about the root onto the root→target line (a CCD step at joint 0, clamped to
        // bone 0's limit). What is left is a distance error, which the passes remove far faster than a
        // sideways one: on 10-bone chains from a straight pose this halves the mean iteration count.
        turnToward(chain, 0);
        ex = xs[n]! - tx;
        ey = ys[n]! - ty;
        const errSq = ex * ex + ey * ey;
        if (errSq <= tolSq) break;
        // A straight or flat-folded chain with the target on its line is a fixed point of FABRIK: every joint is
        // pulled along the line and none can leave it. When an iteration gains nothing and the chain is on a
        // line, curl it slightly (in the facing's sense, so mirrored chains curl the mirrored way) and go on.
        if (errSq > lastSq * 0.9999 && isFlat(chain)) {
          curl(chain);
          if (chain.hasLimits) applyLimits(chain);
        }
        lastSq = errSq;
      }
    }
  }
  return finishSolve(chain, iterations, out);
}

/**
 * Effector to root: put the effector on the target, then each joint on the line toward its old position at
 * its bone's length. With limits, bone i is held in the cone that bone i + 1's limit allows relative to it.
 */
function forwardPass(chain: Chain): void {
  const xs = chain.xs;
  const ys = chain.ys;
  const n = chain.boneCount;
  // The reference for a clamp is the child bone just placed, read from the child: −side flips the sense.
  const sign = -chain.side;
  // Unit direction of bone i + 1 (joint i + 1 → i + 2); starts as the last bone's current direction.
  let cx = xs[n]! - xs[n - 1]!;
  let cy = ys[n]! - ys[n - 1]!;
  let inv = 1 / Math.sqrt(cx * cx + cy * cy);
  cx *= inv;
  cy *= inv;
  let px = chain.tx;
  let py = chain.ty;
  xs[n] = px;
  ys[n] = py;
  for (let i = n - 1; i >= 0; i--) {
    // f: bone i's new direction (joint i → joint i + 1), from the old joint i to the placed joint i + 1.
    let fx = px - xs[i]!;
    let fy = py - ys[i]!;
    const d2 = fx * fx + fy * fy;
    if (d2 > TINY_SQ) {
      inv = 1 / Math.sqrt(d2);
      fx *= inv;
      fy *= inv;
    } else {
      fx = cx;
      fy = cy;
    }
    if (i + 1 < n && chain.limited[i + 1] === 1) {
      chain.refX = cx;
      chain.refY = cy;
      chain.dirX = fx;
      chain.dirY = fy;
      if (clampDirection(chain, i + 1, sign)) {
        fx = chain.outX;
        fy = chain.outY;
      }
    }
    const l = chain.lengths[i]!;
    px -= fx * l;
    py -= fy * l;
    xs[i] = px;
    ys[i] = py;
    cx = fx;
    cy = fy;
  }
}

/**
 * Root to effector: put the root back, then each joint on the line toward its forward-pass position, bone i
 * held inside its own limit relative to the bone before it (or to the base angle).
 */
function backwardPass(chain: Chain): void {
  const xs = chain.xs;
  const ys = chain.ys;
  const n = chain.boneCount;
  const side = chain.side;
  let px = chain.rootX;
  let py = chain.rootY;
  xs[0] = px;
  ys[0] = py;
  let ux = chain.baseCos;
  let uy = chain.baseSin;
  for (let i = 0; i < n; i++) {
    let dx = xs[i + 1]! - px;
    let dy = ys[i + 1]! - py;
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
    px += dx * l;
    py += dy * l;
    xs[i + 1] = px;
    ys[i + 1] = py;
    ux = dx;
    uy = dy;
  }
}

/** Whether every bone is parallel or antiparallel to the one before it (|sin| below 10⁻⁶). */
function isFlat(chain: Chain): boolean {
  const xs = chain.xs;
  const ys = chain.ys;
  for (let i = 1; i < chain.boneCount; i++) {
    const ax = xs[i]! - xs[i - 1]!;
    const ay = ys[i]! - ys[i - 1]!;
    const bx = xs[i + 1]! - xs[i]!;
    const by = ys[i + 1]! - ys[i]!;
    const c = ax * by - ay * bx;
    if (c * c > 1e-12 * (ax * ax + ay * ay) * (bx * bx + by * by)) return false;
  }
  return true;
}

/** Turns every joint after the first by 0.1 rad (× the facing's sign), carrying the rest of the chain. */
function curl(chain: Chain): void {
  const xs = chain.xs;
  const ys = chain.ys;
  const n = chain.boneCount;
  // cos 0.1 and sin 0.1.
  const c = 0.9950041652780258;
  const s = chain.side * 0.09983341664682815;
  for (let i = 1; i < n; i++) {
    const jx = xs[i]!;
    const jy = ys[i]!;
    for (let k = i + 1; k <= n; k++) {
      const rx = xs[k]! - jx;
      const ry = ys[k]! - jy;
      xs[k] = jx + rx * c - ry * s;
      ys[k] = jy + rx * s + ry * c;
    }
  }
}
