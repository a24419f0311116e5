/**
 * The flashlight's brightness across its cone: the profile painted into the beam texture. Pure, so it can be
 * tested and tuned without a renderer.
 */

/** Hermite step from 0 at `a` to 1 at `b`. */
function smoothstep(a: number, b: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
}

/**
 * Brightness of the beam at distance fraction `r` (0 at the lens, 1 at the reach) and angle fraction `a`
 * (0 on the axis, 1 at the cone's side), in [0, 1].
 *
 * Radially a lamp's inverse-square spread, softened so the lens is not a white blot, times a window that
 * reaches 0 at the reach; across the beam a bright core and edges that fade over their outer 45 %.
 */
export function beamIntensity(r: number, a: number): number {
  if (r >= 1 || a >= 1) return 0;
  const spread = 1 / (1 + 5 * r * r);
  const window = (1 - r * r) * (1 - r * r);
  const radial = (0.35 + 0.65 * spread) * window;
  const across = (1 - smoothstep(0.55, 1, a)) * (0.78 + 0.22 * (1 - smoothstep(0, 0.45, a)));
  return radial * across;
}
