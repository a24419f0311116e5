/**
 * The analytic two-bone solve (a leg or an arm): the law of cosines gives the middle joint in closed form, so
 * there is nothing to iterate, and with vector rotations instead of angles it needs three square roots and no
 * trigonometry.
 */
import type { Vec2Like } from '../math/Vec2';
import { blendPose, savePose } from './blend';
import type { Chain } from './Chain';
import { type IkOptions, readOptions } from './IkOptions';
import { type IkResult, writeResult } from './IkResult';
import { clampDirection, TINY_SQ } from './limits';
import { solveFabrik } from './solveFabrik';

/** Lengths at or below this count as zero (see TINY_SQ). */
const TINY = 1e-100;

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
  // Through the chain's fields on both branches: a local merging a constant with a double read from the
  // options would be kept boxed, and allocate.
  if (options === undefined) {
    chain.weight = 1;
    chain.tolerance = chain.reach * 1e-3;
  } else readOptions(chain, options, 0);
  const weight = chain.weight;
  const tolerance = chain.tolerance;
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
  const d2 = ux * ux + uy * uy;
  const soft = options?.softness;
  if (
    weight === 1 &&
    !chain.hasLimits &&
    (soft === undefined || !(soft > 0)) &&
    d2 < chain.reachSq &&
    d2 > chain.innerSq &&
    d2 > chain.smallSq
  ) {
    // The common case, a free limb and a target within reach: the same law of cosines on d² itself, and bone 0
    // as r·e/(|r||e|) with |r||e| = d², so one square root and one division in all (the general path below
    // needs d itself for softness, clamping and limits).
    const invAb2 = chain.invTwoAb;
    const onePlus = (d2 - chain.innerSq) * invAb2;
    const oneMinus = (chain.reachSq - d2) * invAb2;
    const c = (onePlus - oneMinus) * 0.5;
    const s = -sigma * Math.sqrt(onePlus * oneMinus);
    const ex = a + b * c;
    const ey = b * s;
    const k = 1 / d2;
    const dx = (ux * ex + uy * ey) * k;
    const dy = (uy * ex - ux * ey) * k;
    const x1 = x0 + a * dx;
    const y1 = y0 + a * dy;
    xs[1] = x1;
    ys[1] = y1;
    xs[2] = x1 + b * (dx * c - dy * s);
    ys[2] = y1 + b * (dy * c + dx * s);
    // The effector is on the target by construction (to rounding).
    out.solved = true;
    out.reached = true;
    out.error = 0;
    out.iterations = 1;
    return out;
  }
  const dTarget = Math.sqrt(d2);
  let d = dTarget;
  let invD = 0;
  if (d2 > TINY_SQ) {
    invD = 1 / d;
    ux *= invD;
    uy *= invD;
  } else {
    // Target on the root: any direction solves it; keep bone 0 where it is.
    ux = xs[1]! - x0;
    uy = ys[1]! - y0;
    const l2 = ux * ux + uy * uy;
    const l = Math.sqrt(l2);
    ux = l2 > TINY_SQ ? ux / l : chain.baseCos;
    uy = l2 > TINY_SQ ? uy / l : chain.baseSin;
  }
  const reach = a + b;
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
  // 1 + cos φ and 1 − cos φ are formed as products of differences, (d − |a−b|)(d + |a−b|)/2ab and
  // (a+b − d)(a+b + d)/2ab, so sin φ = √((1 + cos φ)(1 − cos φ)) keeps its digits near straight and folded,
  // where √(1 − cos²φ) would lose half of them.
  const invAb2 = chain.invTwoAb;
  const onePlus = (d - inner) * (d + inner) * invAb2;
  const oneMinus = (reach - d) * (reach + d) * invAb2;
  let c1 = (onePlus - oneMinus) / 2;
  if (c1 < -1) c1 = -1;
  else if (c1 > 1) c1 = 1;
  // Bone 0 turning by +σ off the line means the middle joint turns back by −σ.
  let s1 = -sigma * Math.sqrt(onePlus * oneMinus);
  // While no limit bites, the effector lands on the root→target line at distance d: |e| = d and the error is
  // |dTarget − d|, which saves two square roots.
  let exact = true;
  if (chain.limited[1] === 1) {
    // Limit tests take their vectors in the chain's registers; bone 1 is tested in bone 0's frame.
    chain.refX = 1;
    chain.refY = 0;
    chain.dirX = c1;
    chain.dirY = s1;
    if (clampDirection(chain, 1, side)) {
      // This side breaks the middle joint's limit: take the other side if it fits, else the nearer bound.
      const nearC = chain.outX;
      const nearS = chain.outY;
      chain.dirY = -s1;
      if (!clampDirection(chain, 1, side)) s1 = -s1;
      else {
        c1 = nearC;
        s1 = nearS;
        exact = false;
      }
    }
  }
  // The effector in bone 0's frame is e = (a + b·cos φ, b·sin φ); bone 0 points along u turned back by e's
  // angle: d = u·ê + u⊥·(−ê_y) with ê = e/|e|. Without limits |e| = d; dividing by |e| keeps d a unit vector.
  const ex = a + b * c1;
  let ey = b * s1;
  // While exact, |e| is d itself, unless d is so small that rounding in e dominates it; reuse 1/d when d was
  // not moved by softness or the reach clamps.
  const small = chain.reach * 1e-4;
  const el = exact && d > small ? d : Math.sqrt(ex * ex + ey * ey);
  // |e| ≥ |a − b|; when that is next to nothing (equal bones folded flat) e has no direction worth the name
  // and bone 0 keeps u.
  let dx = ux;
  let dy = uy;
  if (el > chain.reach * 1e-12) {
    const invEl = exact && d > small && d === dTarget && invD > 0 ? invD : 1 / el;
    dx = (ux * ex + uy * ey) * invEl;
    dy = (uy * ex - ux * ey) * invEl;
  }
  let bx = dx * c1 - dy * s1;
  let by = dy * c1 + dx * s1;
  let held = false;
  if (chain.limited[0] === 1) {
    chain.refX = chain.baseCos;
    chain.refY = chain.baseSin;
    chain.dirX = dx;
    chain.dirY = dy;
    held = clampDirection(chain, 0, side);
  }
  if (held) {
    // Bone 0's limit rules this side out. The mirror-image bend reaches the same point: take it if both
    // joints allow it.
    const heldX = chain.outX;
    const heldY = chain.outY;
    let solvedOther = false;
    let kneeFits = chain.limited[1] === 0;
    if (!kneeFits) {
      chain.refX = 1;
      chain.refY = 0;
      chain.dirX = c1;
      chain.dirY = -s1;
      kneeFits = !clampDirection(chain, 1, side);
    }
    if (s1 !== 0 && kneeFits) {
      // Same |e|: only its y changes sign.
      ey = -ey;
      const ox = el > chain.reach * 1e-12 ? (ux * ex + uy * ey) / el : ux;
      const oy = el > chain.reach * 1e-12 ? (uy * ex - ux * ey) / el : uy;
      chain.refX = chain.baseCos;
      chain.refY = chain.baseSin;
      chain.dirX = ox;
      chain.dirY = oy;
      if (!clampDirection(chain, 0, side)) {
        dx = ox;
        dy = oy;
        s1 = -s1;
        bx = dx * c1 - dy * s1;
        by = dy * c1 + dx * s1;
        solvedOther = true;
      }
    }
    if (!solvedOther) {
      exact = false;
      // Bone 0 is held by its limit: bone 1 aims straight at the target from where the middle joint now is.
      dx = heldX;
      dy = heldY;
      bx = tx - (x0 + a * dx);
      by = ty - (y0 + a * dy);
      const bl = Math.sqrt(bx * bx + by * by);
      if (bl > TINY) {
        bx /= bl;
        by /= bl;
      } else {
        bx = dx;
        by = dy;
      }
      if (chain.limited[1] === 1) {
        chain.refX = dx;
        chain.refY = dy;
        chain.dirX = bx;
        chain.dirY = by;
        if (clampDirection(chain, 1, side)) {
          bx = chain.outX;
          by = chain.outY;
        }
      }
    }
  }
  const x1 = x0 + a * dx;
  const y1 = y0 + a * dy;
  xs[1] = x1;
  ys[1] = y1;
  xs[2] = x1 + b * bx;
  ys[2] = y1 + b * by;
  let err = dTarget > d ? dTarget - d : d - dTarget;
  if (weight < 1) {
    blendPose(chain);
    exact = false;
  }
  if (!exact) {
    const ex2 = xs[2]! - tx;
    const ey2 = ys[2]! - ty;
    err = Math.sqrt(ex2 * ex2 + ey2 * ey2);
  }
  out.solved = true;
  out.reached = err <= tolerance;
  out.error = err;
  out.iterations = 1;
  return out;
}
