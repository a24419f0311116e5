/**
 * Weight blending: a solve with weight w < 1 saves the pose, solves fully, then moves each joint's local angle
 * the fraction w of the way from the saved pose to the solution. Blending angles (not positions) keeps bone
 * lengths exact, and limited angles are blended linearly inside their range, which is convex, so a blend of
 * two poses within limits stays within limits.
 */
import type { Chain } from './Chain';

const TAU = Math.PI * 2;

/** @internal Copies the pose into the chain's scratch arrays. */
export function savePose(chain: Chain): void {
  chain.prevXs.set(chain.xs);
  chain.prevYs.set(chain.ys);
}

/** @internal Blends the saved pose (weight 0) toward the current one (weight 1) by `chain.weight`, keeping the root. */
export function blendPose(chain: Chain): void {
  const w = chain.weight;
  const xs = chain.xs;
  const ys = chain.ys;
  const px = chain.prevXs;
  const py = chain.prevYs;
  const n = chain.boneCount;
  const side = chain.side;
  let world = chain.base;
  // The solved pose is overwritten joint by joint, so its previous joint and bone are carried along.
  let jx = xs[0]!;
  let jy = ys[0]!;
  let ux = chain.baseCos;
  let uy = chain.baseSin;
  for (let i = 0; i < n; i++) {
    const sx = xs[i + 1]!;
    const sy = ys[i + 1]!;
    const bx = sx - jx;
    const by = sy - jy;
    let to = side * Math.atan2(ux * by - uy * bx, ux * bx + uy * by);
    // An exact fold (cross = 0, dot < 0) reads π on both facings: the subtraction forming the cross product
    // gives +0 either way, and atan2(+0, −1) = π would read −π when mirrored and blend the other way round.
    if (to === -Math.PI) to = Math.PI;
    // The saved pose's local angle of bone i, read like Chain.localAngle.
    let pux = chain.baseCos;
    let puy = chain.baseSin;
    if (i > 0) {
      pux = px[i]! - px[i - 1]!;
      puy = py[i]! - py[i - 1]!;
    }
    const pbx = px[i + 1]! - px[i]!;
    const pby = py[i + 1]! - py[i]!;
    let local = side * Math.atan2(pux * pby - puy * pbx, pux * pbx + puy * pby);
    if (local === -Math.PI) local = Math.PI;
    if (chain.limited[i] === 1) {
      const min = chain.limitMin[i]!;
      const max = chain.limitMax[i]!;
      // A limit touching ±π may see its own bound read from across the cut: bring both into [min, max].
      if (local > max && local - TAU >= min - 1e-9) local -= TAU;
      else if (local < min && local + TAU <= max + 1e-9) local += TAU;
      if (to > max && to - TAU >= min - 1e-9) to -= TAU;
      else if (to < min && to + TAU <= max + 1e-9) to += TAU;
      local += (to - local) * w;
    } else {
      let delta = to - local;
      if (delta > Math.PI) delta -= TAU;
      else if (delta < -Math.PI) delta += TAU;
      local += delta * w;
    }
    world += side * local;
    const l = chain.lengths[i]!;
    xs[i + 1] = xs[i]! + l * Math.cos(world);
    ys[i + 1] = ys[i]! + l * Math.sin(world);
    jx = sx;
    jy = sy;
    ux = bx;
    uy = by;
  }
}
