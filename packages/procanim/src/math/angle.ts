/** Angle helpers. Radians throughout; angles grow counter-clockwise in a y-up frame. */

const TAU = Math.PI * 2;

/** Wraps an angle into (−π, π]. */
export function wrapAngle(a: number): number {
  a = (a + Math.PI) % TAU;
  if (a <= 0) a += TAU;
  return a - Math.PI;
}

/** Signed shortest difference b − a, in (−π, π]. */
export function angleDelta(a: number, b: number): number {
  return wrapAngle(b - a);
}

/** Interpolates along the shortest arc from a to b. */
export function lerpAngle(a: number, b: number, t: number): number {
  return a + wrapAngle(b - a) * t;
}

export function clamp(v: number, min: number, max: number): number {
  // NaN passes through unchanged, so callers can still detect it.
  if (v < min) return min;
  if (v > max) return max;
  return v;
}
