/**
 * Outline of a tapered capsule: two circles (radius `r0` at the root, `r1` at the tip) joined by their outer
 * tangents, as a flat polygon `[x0, y0, x1, y1, …]`. Built once per bone at set-up, so the drawing is one
 * polygon fill and a bone's joint hides under the next bone's round end.
 */

/**
 * The capsule from (ax, ay) to (bx, by).
 *
 * The outer tangents touch both circles where their normal n makes angle θ with the axis: cos θ = (r0 − r1)/L,
 * because the tangent line is at distance r0 from one centre and r1 from the other. The polygon runs over the
 * root's far side (θ … 2π − θ) and the tip's far side (−θ … θ).
 *
 * @param segments points per half turn of arc [default: 10]
 * @throws Error when a radius is not positive or the circles do not fit the length (|r0 − r1| ≥ L)
 *
 * @example
 * new Graphics().poly(capsulePoints(0, 0, 0.34, 0, 0.07, 0.05)).fill(0x3b4556);
 */
export function capsulePoints(
  ax: number,
  ay: number,
  bx: number,
  by: number,
  r0: number,
  r1: number,
  segments = 10,
): number[] {
  const length = Math.hypot(bx - ax, by - ay);
  if (!(r0 > 0) || !(r1 > 0)) throw new Error(`capsulePoints: radii must be > 0, got ${r0}, ${r1}`);
  if (!(Math.abs(r0 - r1) < length))
    throw new Error(`capsulePoints: |r0 − r1| = ${Math.abs(r0 - r1)} must be < the length ${length}`);
  const axis = Math.atan2(by - ay, bx - ax);
  const theta = Math.acos((r0 - r1) / length);
  const out: number[] = [];
  const arc = (cx: number, cy: number, r: number, from: number, to: number): void => {
    // An even count puts a point exactly on the axis at both ends.
    const n = 2 * Math.max(1, Math.ceil((segments * (to - from)) / (2 * Math.PI)));
    for (let i = 0; i <= n; i++) {
      const a = axis + from + ((to - from) * i) / n;
      out.push(cx + r * Math.cos(a), cy + r * Math.sin(a));
    }
  };
  arc(ax, ay, r0, theta, 2 * Math.PI - theta);
  arc(bx, by, r1, -theta, theta);
  return out;
}

/** A circle as a polygon (canvas and WebGL tessellate it alike). */
export function circlePoints(cx: number, cy: number, r: number, segments = 16): number[] {
  const out: number[] = [];
  for (let i = 0; i < segments; i++) {
    const a = (2 * Math.PI * i) / segments;
    out.push(cx + r * Math.cos(a), cy + r * Math.sin(a));
  }
  return out;
}
