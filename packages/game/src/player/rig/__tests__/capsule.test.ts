import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { capsulePoints, circlePoints } from '../capsule';

/** Distance from (px, py) to the segment a–b and the segment parameter of the closest point. */
function toSegment(px: number, py: number, ax: number, ay: number, bx: number, by: number): [number, number] {
  const dx = bx - ax;
  const dy = by - ay;
  const u = Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)));
  return [Math.hypot(px - ax - u * dx, py - ay - u * dy), u];
}

describe('capsulePoints', () => {
  it('traces the hull of the two end circles: every point on a circle or their tangent, the ends reached', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: 0.2, max: 2, noNaN: true }),
        fc.double({ min: 0.01, max: 0.09, noNaN: true }),
        fc.double({ min: 0.01, max: 0.09, noNaN: true }),
        (ax, ay, angle, length, r0, r1) => {
          const bx = ax + Math.cos(angle) * length;
          const by = ay + Math.sin(angle) * length;
          const pts = capsulePoints(ax, ay, bx, by, r0, r1);
          let far = Number.NEGATIVE_INFINITY;
          let back = Number.POSITIVE_INFINITY;
          for (let i = 0; i < pts.length; i += 2) {
            const x = pts[i]!;
            const y = pts[i + 1]!;
            const [d, u] = toSegment(x, y, ax, ay, bx, by);
            // On the hull the distance to the axis tapers from r0 to r1 (never more than the larger radius).
            expect(d).toBeLessThanOrEqual(Math.max(r0, r1) + 1e-9);
            expect(d).toBeGreaterThanOrEqual(Math.min(r0, r1) * 0.9 * (u > 0 && u < 1 ? 1 : 0) - 1e-9);
            const along = (x - ax) * Math.cos(angle) + (y - ay) * Math.sin(angle);
            far = Math.max(far, along);
            back = Math.min(back, along);
          }
          expect(far).toBeCloseTo(length + r1, 6);
          expect(back).toBeCloseTo(-r0, 6);
        },
      ),
    );
  });

  it('refuses radii that do not fit the length, naming the values', () => {
    expect(() => capsulePoints(0, 0, 0.1, 0, 0.3, 0.1)).toThrow(/must be < the length 0\.1/);
    expect(() => capsulePoints(0, 0, 1, 0, 0, 0.1)).toThrow(/radii must be > 0, got 0, 0\.1/);
  });
});

describe('circlePoints', () => {
  it('puts every point on the circle', () => {
    const pts = circlePoints(1, 2, 0.5, 12);
    expect(pts).toHaveLength(24);
    for (let i = 0; i < pts.length; i += 2)
      expect(Math.hypot(pts[i]! - 1, pts[i + 1]! - 2)).toBeCloseTo(0.5, 12);
  });
});
