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

/** Local angle of bone i of the pose in (xs, ys), read like `Chain.localAngle`. */
function localOf(chain: Chain, xs: Float64Array, ys: Float64Array, i: number): number {
  let ux = chain.baseCos;
  let uy = chain.baseSin;
  if (i > 0) {
    ux = xs[i]! - xs[i - 1]!;
    uy = ys[i]! - ys[i - 1]!;
  }
  const dx = xs[i + 1]! - xs[i]!;
  const dy = ys[i + 1]! - ys[i]!;
  return readLocal(chain.side, ux * dy - uy * dx, ux * dx + uy * dy);
}

/**
 * side·atan2(cross, dot), in (−π, π]. An exact fold (cross = 0, dot < 0) reads π on both facings: the
 * subtraction that forms cross gives +0 either way, and atan2(+0, −1) = π would read as −π when mirrored, so a
 * blend would turn the mirrored fold the other way.
 */
function readLocal(side: number, cross: number, dot: number): number {
  const a = side * Math.atan2(cross, dot);
  return a === -Math.PI ? Math.PI : a;
}

/** Brings a local angle read in (−π, π] into [min, max] when it is a bound seen across the ±π cut. */
function unwrapInto(a: number, min: number, max: number): number {
  if (a > max) return a - TAU >= min - 1e-9 ? a - TAU : a;
  if (a < min) return a + TAU <= max + 1e-9 ? a + TAU : a;
  return a;
}

/** @internal Blends the saved pose (weight 0) toward the current one (weight 1), keeping the root. */
export function blendPose(chain: Chain, w: number): void {
  const xs = chain.xs;
  const ys = chain.ys;
  const px = chain.prevXs;
  const py = chain.prevYs;
  const n = chain.boneCount;
  const side = chain.side;
  let world = chain.baseAngle;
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
    let to = readLocal(side, ux * by - uy * bx, ux * bx + uy * by);
    let local = localOf(chain, px, py, i);
    if (chain.limited[i] === 1) {
      const min = chain.limitMin[i]!;
      const max = chain.limitMax[i]!;
      local = unwrapInto(local, min, max);
      to = unwrapInto(to, min, max);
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
