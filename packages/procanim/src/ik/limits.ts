/**
 * Joint limits as vector tests, so solvers clamp directions without `atan2`, `sin` or `cos` in their loops.
 *
 * A limit [lo, hi] around a reference direction u is stored as the unit vectors at lo, at hi and at the middle
 * m = (lo + hi) / 2. A direction d, written in u's frame as l = (d·u, side·(u×d)), is inside when
 * - the range is at most π wide: l is counter-clockwise of lo (lo × l ≥ 0), clockwise of hi (l × hi ≥ 0)
 *   and on m's half (l·m ≥ 0, which rules out the antipode of a zero-width range);
 * - the range is wider than π: either half-plane test passes (their union is exactly [lo, hi]).
 * Sign tests on cross products stay exact near the bounds, where a cosine test would lose half its digits.
 * Outside, the nearer bound is the one on the same side of m as l (the sign of m × l).
 */
import type { Chain } from './Chain';

/**
 * @internal
 * Squared lengths at or below this count as zero: their components' squares have underflowed, so a square
 * root of them no longer normalises a vector to unit length.
 */
export const TINY_SQ = 1e-200;

/** @internal Stride of `Chain.limitData`. */
export const LIMIT_STRIDE = 7;

/** @internal Writes bone i's limit [min, max] into `data`. */
export function packLimits(data: Float64Array, i: number, min: number, max: number): void {
  const k = i * LIMIT_STRIDE;
  const mid = (min + max) / 2;
  data[k] = Math.cos(min);
  data[k + 1] = Math.sin(min);
  data[k + 2] = Math.cos(max);
  data[k + 3] = Math.sin(max);
  data[k + 4] = Math.cos(mid);
  data[k + 5] = Math.sin(mid);
  data[k + 6] = max - min > Math.PI ? 1 : 0;
}

/**
 * @internal
 * Clamps the direction in registers (dirX, dirY) so that its angle from the unit reference (refX, refY), read with
 * `sign` (+1 counter-clockwise, −1 clockwise), lies within bone j's limit. Writes (outX, outY): the
 * direction itself when inside, else the unit vector at the nearer bound. Returns true when it clamped.
 */
export function clampDirection(chain: Chain, j: number, sign: number): boolean {
  const L = chain.limitData;
  const k = j * LIMIT_STRIDE;
  const ux = chain.refX;
  const uy = chain.refY;
  const dx = chain.dirX;
  const dy = chain.dirY;
  const lx = ux * dx + uy * dy;
  const ly = sign * (ux * dy - uy * dx);
  const cLo = L[k]!;
  const sLo = L[k + 1]!;
  const cHi = L[k + 2]!;
  const sHi = L[k + 3]!;
  const cM = L[k + 4]!;
  const sM = L[k + 5]!;
  const aboveLo = cLo * ly - sLo * lx >= 0;
  const belowHi = lx * sHi - ly * cHi >= 0;
  const inside = L[k + 6] === 1 ? aboveLo || belowHi : aboveLo && belowHi && lx * cM + ly * sM >= 0;
  if (inside) {
    chain.outX = dx;
    chain.outY = dy;
    return false;
  }
  let cx = cLo;
  let cy = sLo;
  if (cM * ly - sM * lx > 0) {
    cx = cHi;
    cy = sHi;
  }
  // Back to world: local (cx, cy) in the frame (u, side-signed perpendicular of u).
  const sy = sign * cy;
  chain.outX = ux * cx - uy * sy;
  chain.outY = uy * cx + ux * sy;
  return true;
}

/**
 * @internal
 * Writes into (outX, outY) the unit direction at bone j's upper (`upper`) or lower bound, measured from the
 * unit reference (refX, refY) read with `sign`.
 */
export function boundDirection(chain: Chain, j: number, upper: boolean, sign: number): void {
  const L = chain.limitData;
  const k = j * LIMIT_STRIDE + (upper ? 2 : 0);
  const ux = chain.refX;
  const uy = chain.refY;
  const cx = L[k]!;
  const sy = sign * L[k + 1]!;
  chain.outX = ux * cx - uy * sy;
  chain.outY = uy * cx + ux * sy;
}

/**
 * Re-poses the chain from the root so every limit holds: each limited bone outside its range is turned to the
 * nearer bound (and its children with it, rigidly). Lengths are kept exactly; unlimited chains are untouched.
 *
 * @returns true when any bone moved.
 */
export function applyLimits(chain: Chain): boolean {
  if (!chain.hasLimits) return false;
  const xs = chain.xs;
  const ys = chain.ys;
  const n = chain.boneCount;
  let ux = chain.baseCos;
  let uy = chain.baseSin;
  let moved = false;
  for (let i = 0; i < n; i++) {
    let dx = xs[i + 1]! - xs[i]!;
    let dy = ys[i + 1]! - ys[i]!;
    const l = chain.lengths[i]!;
    const d2 = dx * dx + dy * dy;
    if (d2 > TINY_SQ) {
      const inv = 1 / Math.sqrt(d2);
      dx *= inv;
      dy *= inv;
    } else {
      // Two joints on top of each other (set by hand): continue the parent's direction.
      dx = ux;
      dy = uy;
    }
    chain.refX = ux;
    chain.refY = uy;
    chain.dirX = dx;
    chain.dirY = dy;
    if (chain.limited[i] === 1 && clampDirection(chain, i, chain.side)) {
      // Turn the rest of the chain rigidly with the clamped bone: the children's local angles are kept.
      const ox = chain.outX;
      const oy = chain.outY;
      const c = dx * ox + dy * oy;
      const s = dx * oy - dy * ox;
      const px = xs[i]!;
      const py = ys[i]!;
      for (let j = i + 1; j <= n; j++) {
        const rx = xs[j]! - px;
        const ry = ys[j]! - py;
        xs[j] = px + rx * c - ry * s;
        ys[j] = py + rx * s + ry * c;
      }
      dx = ox;
      dy = oy;
      moved = true;
    }
    // Re-place the joint at the exact length, so rounding never accumulates along the chain.
    xs[i + 1] = xs[i]! + dx * l;
    ys[i + 1] = ys[i]! + dy * l;
    ux = dx;
    uy = dy;
  }
  return moved;
}
