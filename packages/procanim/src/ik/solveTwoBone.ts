/**
 * The analytic two-bone solve (a leg or an arm): the law of cosines gives the middle joint in closed form, so
 * there is nothing to iterate, and with vector rotations instead of angles it needs three square roots and no
 * trigonometry.
 */
import type { Vec2Like } from '../math/Vec2';
import { blendPose, savePose } from './blend';
import type { Chain } from './Chain';
import { type IkOptions, resolveTolerance, resolveWeight } from './IkOptions';
import { type IkResult, writeResult } from './IkResult';
import { clampDirection, clamped } from './limits';
import { solveFabrik } from './solveFabrik';

export interface TwoBoneOptions extends IkOptions {
  /**
   * Bend to the other side. Unflipped, bone 0 turns from the root→target line toward positive angles
   * (counter-clockwise with y up, clockwise on a y-down screen); mirrored chains swap this themselves.
   * [default: false]
   */
  flip?: boolean;
  /**
   * Fraction of the reach, 0..1, over which a nearly straight limb eases into straight instead of snapping:
   * targets farther than (1 − softness) × reach are pulled in along an exponential, so the knee never
   * locks with a jolt. 0 is the plain solve. [default: 0]
   */
  softness?: number;
}

/**
 * Solves a two-bone chain toward `target` analytically. Joint limits are respected: a bend side that breaks
 * the middle joint's limit gives way to the other side, and when bone 0 must be clamped bone 1 re-aims at the
 * target. Out-of-reach targets straighten the limb toward them; a NaN or infinite target leaves the pose
 * unchanged and returns `solved: false`. A chain of any other bone count is solved by {@link solveFabrik}.
 *
 * @example
 * const arm = new Chain({ root: { x: 0, y: 0 }, lengths: [0.3, 0.3] });
 * const r = solveTwoBone(arm, { x: 0.2, y: 0.4 }, { flip: true });
 * r.reached; // true
 */
export function solveTwoBone(
  chain: Chain,
  target: Vec2Like,
  options?: TwoBoneOptions,
  out: IkResult = chain.result,
): IkResult {
  const tx = target.x;
  const ty = target.y;
  // Any other bone count has no closed form: hand it to FABRIK rather than fail.
  if (chain.boneCount !== 2) return solveFabrik(chain, target, options, out);
  if (!Number.isFinite(tx) || !Number.isFinite(ty)) {
    return writeResult(out, false, false, Number.POSITIVE_INFINITY, 0);
  }
  const xs = chain.xs;
  const ys = chain.ys;
  const weight = resolveWeight(options?.weight);
  const tolerance = resolveTolerance(chain, options?.tolerance);
  if (weight === 0) {
    const err = Math.sqrt((xs[2]! - tx) ** 2 + (ys[2]! - ty) ** 2);
    return writeResult(out, true, err <= tolerance, err, 0);
  }
  if (weight < 1) savePose(chain);
  const side = chain.side;
  // σ: +1 turns bone 0 counter-clockwise (in atan2's sense) off the root→target line.
  const sigma = options?.flip === true ? -side : side;
  const a = chain.lengths[0]!;
  const b = chain.lengths[1]!;
  const x0 = xs[0]!;
  const y0 = ys[0]!;
  let ux = tx - x0;
  let uy = ty - y0;
  let d = Math.sqrt(ux * ux + uy * uy);
  if (d > 0) {
    ux /= d;
    uy /= d;
  } else {
    // Target on the root: any direction solves it; keep bone 0 where it is.
    ux = xs[1]! - x0;
    uy = ys[1]! - y0;
    const l = Math.sqrt(ux * ux + uy * uy);
    ux = l > 0 ? ux / l : chain.baseCos;
    uy = l > 0 ? uy / l : chain.baseSin;
  }
  const reach = a + b;
  const soft = options?.softness;
  if (soft !== undefined && soft > 0) {
    // Soft IK: past d₀ = reach − s the distance follows d₀ + s·(1 − e^(−(d − d₀)/s)), approaching reach
    // smoothly instead of hitting it with a kink.
    const s = Math.min(soft, 1) * reach;
    const d0 = reach - s;
    if (d > d0) d = d0 + s * (1 - Math.exp(-(d - d0) / s));
  }
  const inner = a > b ? a - b : b - a;
  if (d > reach) d = reach;
  else if (d < inner) d = inner;
  // Law of cosines for the middle joint's turn φ (bone 1 relative to bone 0): d² = a² + b² + 2ab·cos φ.
  let c1 = (d * d - a * a - b * b) / (2 * a * b);
  if (c1 > 1) c1 = 1;
  else if (c1 < -1) c1 = -1;
  // Bone 0 turning by +σ off the line means the middle joint turns back by −σ.
  let s1 = -sigma * Math.sqrt(1 - c1 * c1);
  if (chain.limited[1] === 1 && clampDirection(chain, 1, 1, 0, c1, s1, side)) {
    // This side breaks the middle joint's limit: take the other side if it fits, else the nearer bound.
    if (!clampDirection(chain, 1, 1, 0, c1, -s1, side)) s1 = -s1;
    else {
      c1 = clamped.x;
      s1 = clamped.y;
    }
  }
  // The effector in bone 0's frame is e = (a + b·cos φ, b·sin φ); bone 0 points along u turned back by e's angle.
  const ex = a + b * c1;
  const ey = b * s1;
  const el = Math.sqrt(ex * ex + ey * ey);
  let dx = ux;
  let dy = uy;
  if (el > 0) {
    dx = (ux * ex + uy * ey) / el;
    dy = (uy * ex - ux * ey) / el;
  }
  let bx: number;
  let by: number;
  if (chain.limited[0] === 1 && clampDirection(chain, 0, chain.baseCos, chain.baseSin, dx, dy, side)) {
    dx = clamped.x;
    dy = clamped.y;
    // Bone 0 is held by its limit: bone 1 aims straight at the target from where the middle joint now is.
    bx = tx - (x0 + a * dx);
    by = ty - (y0 + a * dy);
    const bl = Math.sqrt(bx * bx + by * by);
    if (bl > 0) {
      bx /= bl;
      by /= bl;
    } else {
      bx = dx;
      by = dy;
    }
    if (chain.limited[1] === 1 && clampDirection(chain, 1, dx, dy, bx, by, side)) {
      bx = clamped.x;
      by = clamped.y;
    }
  } else {
    bx = dx * c1 - dy * s1;
    by = dy * c1 + dx * s1;
  }
  const x1 = x0 + a * dx;
  const y1 = y0 + a * dy;
  xs[1] = x1;
  ys[1] = y1;
  xs[2] = x1 + b * bx;
  ys[2] = y1 + b * by;
  if (weight < 1) blendPose(chain, weight);
  const ex2 = xs[2]! - tx;
  const ey2 = ys[2]! - ty;
  const err = Math.sqrt(ex2 * ex2 + ey2 * ey2);
  return writeResult(out, true, err <= tolerance, err, 1);
}
