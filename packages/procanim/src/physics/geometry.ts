/**
 * Exact ray, point and circle tests against segments, circles and convex polygons, on plain numbers so that
 * both adapters (the in-memory one and the planck one) share them and nothing allocates. Polygons are given in
 * their local frame together with a rigid transform (translation `tx, ty`, rotation `cos, sin`).
 *
 * Rays follow Box2D's convention: a ray that starts inside a solid shape (circle, polygon) does not hit it;
 * segments are two-sided and report the normal facing the ray's start.
 * @internal
 */
import type { Vec2Like } from '../math/Vec2';

/**
 * Result of the last successful ray test: the fraction along the ray and the unit normal at the hit.
 * @internal
 */
export const rayResult = { fraction: 1, nx: 0, ny: 0 };

/**
 * Ray p + t·d (t ∈ [0, maxT]) against the segment a–b. Returns t, or −1 for no hit; on a hit writes
 * {@link rayResult}.
 * @internal
 */
export function rayVsSegment(
  px: number,
  py: number,
  dx: number,
  dy: number,
  maxT: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
): number {
  const ex = bx - ax;
  const ey = by - ay;
  // Solve p + t·d = a + s·e with Cramer's rule; denom = cross(d, e).
  const denom = dx * ey - dy * ex;
  if (denom === 0) return -1;
  const wx = ax - px;
  const wy = ay - py;
  const t = (wx * ey - wy * ex) / denom;
  if (t < 0 || t > maxT) return -1;
  const s = (wx * dy - wy * dx) / denom;
  if (s < 0 || s > 1) return -1;
  const len = Math.sqrt(ex * ex + ey * ey);
  if (len === 0) return -1;
  // Normal perpendicular to the segment, turned toward the ray's start (against d).
  let nx = ey / len;
  let ny = -ex / len;
  if (nx * dx + ny * dy > 0) {
    nx = -nx;
    ny = -ny;
  }
  rayResult.fraction = t;
  rayResult.nx = nx;
  rayResult.ny = ny;
  return t;
}

/**
 * Ray against a solid circle. A ray that starts inside does not hit (Box2D's convention).
 * @internal
 */
export function rayVsCircle(
  px: number,
  py: number,
  dx: number,
  dy: number,
  maxT: number,
  cx: number,
  cy: number,
  r: number,
): number {
  // |p + t·d − c|² = r²  →  a·t² + 2b·t + c0 = 0
  const sx = px - cx;
  const sy = py - cy;
  const c0 = sx * sx + sy * sy - r * r;
  if (c0 < 0) return -1;
  const a = dx * dx + dy * dy;
  if (a === 0) return -1;
  const b = sx * dx + sy * dy;
  const disc = b * b - a * c0;
  if (disc < 0) return -1;
  const t = (-b - Math.sqrt(disc)) / a;
  if (t < 0 || t > maxT) return -1;
  const hx = sx + dx * t;
  const hy = sy + dy * t;
  const len = Math.sqrt(hx * hx + hy * hy);
  rayResult.fraction = t;
  rayResult.nx = len > 0 ? hx / len : 0;
  rayResult.ny = len > 0 ? hy / len : 0;
  return t;
}

/**
 * Ray against a convex polygon given by local `vertices` and outward unit `normals`, placed by the transform.
 * Box2D's slab clipping: the ray is clipped by every edge's half-plane.
 * @internal
 */
export function rayVsPolygon(
  px: number,
  py: number,
  dx: number,
  dy: number,
  maxT: number,
  vertices: readonly Vec2Like[],
  normals: readonly Vec2Like[],
  count: number,
  tx: number,
  ty: number,
  cos: number,
  sin: number,
): number {
  // Into the polygon's frame: local = Rᵀ (world − t)
  const rx = px - tx;
  const ry = py - ty;
  const lpx = cos * rx + sin * ry;
  const lpy = -sin * rx + cos * ry;
  const ldx = cos * dx + sin * dy;
  const ldy = -sin * dx + cos * dy;
  let lower = 0;
  let upper = maxT;
  let index = -1;
  for (let i = 0; i < count; i++) {
    const n = normals[i]!;
    const v = vertices[i]!;
    // Half-plane n·(x − v) ≤ 0: numerator = n·(v − p), denominator = n·d
    const numerator = n.x * (v.x - lpx) + n.y * (v.y - lpy);
    const denominator = n.x * ldx + n.y * ldy;
    if (denominator === 0) {
      if (numerator < 0) return -1;
    } else if (denominator < 0 && numerator < lower * denominator) {
      lower = numerator / denominator;
      index = i;
    } else if (denominator > 0 && numerator < upper * denominator) {
      upper = numerator / denominator;
    }
    if (upper < lower) return -1;
  }
  if (index < 0) return -1;
  const n = normals[index]!;
  rayResult.fraction = lower;
  rayResult.nx = cos * n.x - sin * n.y;
  rayResult.ny = sin * n.x + cos * n.y;
  return lower;
}

/** Squared distance from point p to the segment a–b. @internal */
export function distSqPointSegment(
  px: number,
  py: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
): number {
  const ex = bx - ax;
  const ey = by - ay;
  const ee = ex * ex + ey * ey;
  let s = ee > 0 ? ((px - ax) * ex + (py - ay) * ey) / ee : 0;
  if (s < 0) s = 0;
  else if (s > 1) s = 1;
  const qx = ax + ex * s - px;
  const qy = ay + ey * s - py;
  return qx * qx + qy * qy;
}

/**
 * Whether a circle (world centre, radius) overlaps a convex polygon, or with `radius = 0` whether the point is
 * inside it. Inside counts as overlap; otherwise the closest edge must come within the radius.
 * @internal
 */
export function circleVsPolygon(
  cx: number,
  cy: number,
  radius: number,
  vertices: readonly Vec2Like[],
  normals: readonly Vec2Like[],
  count: number,
  tx: number,
  ty: number,
  cos: number,
  sin: number,
): boolean {
  const rx = cx - tx;
  const ry = cy - ty;
  const lx = cos * rx + sin * ry;
  const ly = -sin * rx + cos * ry;
  let inside = true;
  for (let i = 0; i < count; i++) {
    const n = normals[i]!;
    const v = vertices[i]!;
    if (n.x * (lx - v.x) + n.y * (ly - v.y) > 0) {
      inside = false;
      break;
    }
  }
  if (inside) return true;
  if (radius <= 0) return false;
  const r2 = radius * radius;
  for (let i = 0; i < count; i++) {
    const a = vertices[i]!;
    const b = vertices[i + 1 < count ? i + 1 : 0]!;
    if (distSqPointSegment(lx, ly, a.x, a.y, b.x, b.y) <= r2) return true;
  }
  return false;
}
