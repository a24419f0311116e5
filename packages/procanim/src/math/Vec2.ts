/**
 * Plain-data 2D vectors and out-parameter helpers. Every function writes into `out` and returns it, so hot
 * paths reuse scratch objects instead of allocating. A Pixi `Point`, a planck `Vec2` and an object posted from a
 * worker all satisfy {@link Vec2Like}.
 */

/** Anything with numeric `x` and `y`. */
export interface Vec2Like {
  x: number;
  y: number;
}

/** Creates a new plain vector. Use at set-up time, not per frame. */
export function vec2(x = 0, y = 0): Vec2Like {
  return { x, y };
}

export function set(out: Vec2Like, x: number, y: number): Vec2Like {
  out.x = x;
  out.y = y;
  return out;
}

export function copy(out: Vec2Like, a: Vec2Like): Vec2Like {
  out.x = a.x;
  out.y = a.y;
  return out;
}

export function add(out: Vec2Like, a: Vec2Like, b: Vec2Like): Vec2Like {
  out.x = a.x + b.x;
  out.y = a.y + b.y;
  return out;
}

export function sub(out: Vec2Like, a: Vec2Like, b: Vec2Like): Vec2Like {
  out.x = a.x - b.x;
  out.y = a.y - b.y;
  return out;
}

export function scale(out: Vec2Like, a: Vec2Like, s: number): Vec2Like {
  out.x = a.x * s;
  out.y = a.y * s;
  return out;
}

/** out = a + b·s */
export function addScaled(out: Vec2Like, a: Vec2Like, b: Vec2Like, s: number): Vec2Like {
  out.x = a.x + b.x * s;
  out.y = a.y + b.y * s;
  return out;
}

/** Linear interpolation: t = 0 gives a, t = 1 gives b. */
export function lerp(out: Vec2Like, a: Vec2Like, b: Vec2Like, t: number): Vec2Like {
  out.x = a.x + (b.x - a.x) * t;
  out.y = a.y + (b.y - a.y) * t;
  return out;
}

export function dot(a: Vec2Like, b: Vec2Like): number {
  return a.x * b.x + a.y * b.y;
}

/** z of the 3D cross product: positive when b is counter-clockwise from a. */
export function cross(a: Vec2Like, b: Vec2Like): number {
  return a.x * b.y - a.y * b.x;
}

// Math.sqrt rather than Math.hypot: V8 does not inline hypot, so its arguments and result are boxed (allocated)
// on hot paths. The components here are world coordinates, far from hypot's overflow range.
export function length(a: Vec2Like): number {
  return Math.sqrt(a.x * a.x + a.y * a.y);
}

export function distance(a: Vec2Like, b: Vec2Like): number {
  const dx = b.x - a.x;
  const dy = b.y - a.y;
  return Math.sqrt(dx * dx + dy * dy);
}

export function distanceSq(a: Vec2Like, b: Vec2Like): number {
  const dx = b.x - a.x;
  const dy = b.y - a.y;
  return dx * dx + dy * dy;
}

/** Unit vector along a; a zero vector stays zero (never NaN). */
export function normalize(out: Vec2Like, a: Vec2Like): Vec2Like {
  const len = Math.sqrt(a.x * a.x + a.y * a.y);
  if (len > 0) {
    out.x = a.x / len;
    out.y = a.y / len;
  } else {
    out.x = 0;
    out.y = 0;
  }
  return out;
}

/** Rotates a by `angle` radians counter-clockwise (y up) about the origin. */
export function rotate(out: Vec2Like, a: Vec2Like, angle: number): Vec2Like {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const x = a.x * c - a.y * s;
  out.y = a.x * s + a.y * c;
  out.x = x;
  return out;
}

/** True when both components are finite numbers (not NaN, not ±Infinity). */
export function isFiniteVec(a: Vec2Like): boolean {
  return Number.isFinite(a.x) && Number.isFinite(a.y);
}
