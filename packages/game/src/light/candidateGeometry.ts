/**
 * The narrow phase of {@link VisibilityPolygon}: geometry over its candidate buffer, where candidate `c` is the
 * segment `a → a + e` relative to the light's origin, stored as `cand[4c..4c+3] = ax, ay, ex, ey`. Per-call
 * values travel in a Float64Array `p` (slots below) rather than as arguments, because V8 boxes a double
 * argument of a call it does not inline.
 * @internal
 */

/** 2π. */
export const TWO_PI = Math.PI * 2;
/** Slot of `p`: the origin's x, metres (then y). */
export const OX = 0;
/** Slot of `p`: the origin's y. */
export const OY = 1;
/** Slot of `p`: the cone's start angle, wrapped into [0, 2π). */
export const START = 2;
/** Slot of `p`: the cone's opening, radians, ≤ 2π. */
export const SPAN = 3;
/** Slot of `p`: the reach, metres. */
export const RANGE = 4;
/** Slot of `p`: the current ray's unit direction, x (then y). */
export const DX = 5;
/** Slot of `p`: the current ray's unit direction, y. */
export const DY = 6;
/** Slot of `p`: how far the current ray looks, metres. */
export const REACH = 7;
/** Slot of `p`: the vertex about to be emitted, x (then y). */
export const VX = 8;
/** Slot of `p`: the vertex about to be emitted, y. */
export const VY = 9;
/** Distances (metres) below which the origin counts as lying on a segment's line. */
export const EPS = 1e-7;
/** Tolerance on the segment parameter u, so a ray through a shared corner hits one of the two segments. */
export const U_EPS = 1e-9;

/**
 * Fills `angles` with the critical angles of candidates `[0, m)`, relative to the cone's start, in [0, span]:
 * the cone's sides, the endpoints (or, for a line through the origin, its two directions) and the crossings of
 * the range circle. Returns how many.
 */
export function criticalAngles(cand: Float64Array, m: number, p: Float64Array, angles: Float64Array): number {
  const start = p[START]!;
  const span = p[SPAN]!;
  const range = p[RANGE]!;
  const r2 = range * range;
  angles[0] = 0;
  angles[1] = span;
  let k = 2;
  for (let c = 0; c < m; c++) {
    const ax = cand[c * 4]!;
    const ay = cand[c * 4 + 1]!;
    const ex = cand[c * 4 + 2]!;
    const ey = cand[c * 4 + 3]!;
    const ee = ex * ex + ey * ey;
    if (Math.abs(ax * ey - ay * ex) / Math.sqrt(ee) <= EPS) {
      // The origin is on the line: the segment blocks a half-plane bounded by the line's two directions.
      const dir = Math.atan2(ey, ex);
      angles[k++] = dir;
      angles[k++] = dir + Math.PI;
    } else {
      angles[k++] = Math.atan2(ay, ax);
      angles[k++] = Math.atan2(ay + ey, ax + ex);
    }
    // Crossings of the range circle: |a + u·e|² = r², roots u in (0, 1).
    const b = ax * ex + ay * ey;
    const cc = ax * ax + ay * ay - r2;
    const disc = b * b - ee * cc;
    if (disc <= 0) continue;
    const sq = Math.sqrt(disc);
    const u1 = (-b - sq) / ee;
    const u2 = (-b + sq) / ee;
    if (u1 > 0 && u1 < 1) angles[k++] = Math.atan2(ay + u1 * ey, ax + u1 * ex);
    if (u2 > 0 && u2 < 1) angles[k++] = Math.atan2(ay + u2 * ey, ax + u2 * ex);
  }
  // Absolute angles to angles from the cone's start in [0, 2π); keep those strictly inside the cone.
  let w = 2;
  for (let j = 2; j < k; j++) {
    // atan2 (or a line direction + π) lies in [−π, 2π], start in [0, 2π): rel starts in [−3π, 2π].
    let rel = angles[j]! - start;
    while (rel < 0) rel += TWO_PI;
    while (rel >= TWO_PI) rel -= TWO_PI;
    if (rel > 0 && rel < span) angles[w++] = rel;
  }
  return w;
}

/** Whether candidate `c` (off the origin's line) overlaps the cone [start, start + span] in angle. */
export function inCone(cand: Float64Array, c: number, p: Float64Array): boolean {
  const span = p[SPAN]!;
  if (span >= TWO_PI) return true;
  const ax = cand[c * 4]!;
  const ay = cand[c * 4 + 1]!;
  const aa = Math.atan2(ay, ax);
  let ra = aa - p[START]!;
  while (ra < 0) ra += TWO_PI;
  let d = Math.atan2(ay + cand[c * 4 + 3]!, ax + cand[c * 4 + 2]!) - aa;
  // The segment subtends less than π from a point off its line: take the short way round.
  d = d > Math.PI ? d - TWO_PI : d < -Math.PI ? d + TWO_PI : d;
  const lo = ra + Math.min(0, d);
  const hi = ra + Math.max(0, d);
  return (
    (lo <= span && hi >= 0) ||
    (lo + TWO_PI <= span && hi + TWO_PI >= 0) ||
    (lo - TWO_PI <= span && hi - TWO_PI >= 0)
  );
}

/**
 * Index of the candidate nearest along the ray `p[DX], p[DY]` that blocks it, or −1 if none does within
 * `p[REACH]`. With `anySide`, the nearest crossing of either face (the inside-solid probe).
 */
export function nearest(cand: Float64Array, m: number, p: Float64Array, anySide: 0 | 1): number {
  const dx = p[DX]!;
  const dy = p[DY]!;
  let best = -1;
  let bestT = p[REACH]!;
  for (let c = 0; c < m; c++) {
    const ax = cand[c * 4]!;
    const ay = cand[c * 4 + 1]!;
    const ex = cand[c * 4 + 2]!;
    const ey = cand[c * 4 + 3]!;
    // origin + t·d = a + u·e  ⇒  t = (a × e) / (d × e), u = (a × d) / (d × e).
    const denom = dx * ey - dy * ex;
    if (denom === 0) continue;
    const t = (ax * ey - ay * ex) / denom;
    if (t > bestT) continue;
    const u = (ax * dy - ay * dx) / denom;
    if (u < -U_EPS || u > 1 + U_EPS) continue;
    // d × e < 0: the ray enters solid (crosses the front face), blocked from t = 0 on; else it leaves solid,
    // blocked only past EPS so a light resting on a wall still shines away from it.
    if (anySide === 1 ? t <= EPS : denom < 0 ? t < -EPS : t <= EPS) continue;
    best = c;
    bestT = t;
  }
  return best;
}
