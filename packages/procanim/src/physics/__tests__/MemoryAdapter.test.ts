import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MemoryAdapter } from '../MemoryAdapter';
import { createRayHit } from '../PhysicsAdapter';

describe('MemoryAdapter', () => {
  it('finds the top of a floor box with an upward normal', () => {
    const physics = new MemoryAdapter();
    physics.addBox(0, -0.5, 10, 0.5);
    const hit = createRayHit();
    expect(physics.rayCast({ x: 1, y: 2 }, { x: 1, y: -2 }, hit)).toBe(true);
    expect(hit.point.x).toBeCloseTo(1, 12);
    expect(hit.point.y).toBeCloseTo(0, 12);
    expect(hit.normal).toEqual({ x: 0, y: 1 });
    expect(hit.fraction).toBeCloseTo(0.5, 12);
  });

  it('returns the closest of several hits and leaves out untouched on a miss', () => {
    const physics = new MemoryAdapter();
    physics.addBox(0, -5, 10, 0.5);
    physics.addSegment(-1, 1, 1, 1);
    physics.addCircle(0, 3, 0.5);
    const hit = createRayHit();
    expect(physics.rayCast({ x: 0, y: 10 }, { x: 0, y: -10 }, hit)).toBe(true);
    expect(hit.point.y).toBeCloseTo(3.5, 12);
    expect(hit.normal.y).toBeCloseTo(1, 12);
    hit.fraction = 42;
    expect(physics.rayCast({ x: 5, y: 10 }, { x: 5, y: 0 }, hit)).toBe(false);
    expect(hit.fraction).toBe(42);
  });

  it('reports segment normals facing the ray start from either side', () => {
    const physics = new MemoryAdapter();
    physics.addSegment(-1, 0, 1, 0);
    const hit = createRayHit();
    physics.rayCast({ x: 0, y: -1 }, { x: 0, y: 1 }, hit);
    expect(hit.normal.y).toBeCloseTo(-1, 12);
    physics.rayCast({ x: 0, y: 1 }, { x: 0, y: -1 }, hit);
    expect(hit.normal.y).toBeCloseTo(1, 12);
  });

  it('tests rotated boxes exactly, not by their bounds', () => {
    const physics = new MemoryAdapter();
    // A diamond: a unit box turned 45°, so its bounding box corners are empty.
    physics.addBox(0, 0, 1, 1, { angle: Math.PI / 4 });
    expect(physics.containsPoint({ x: 0, y: 1.4 })).toBe(true);
    expect(physics.containsPoint({ x: 1.2, y: 1.2 })).toBe(false);
    expect(physics.overlapCircle({ x: 1.2, y: 1.2 }, 0.1)).toBe(false);
    expect(physics.overlapCircle({ x: 1.2, y: 1.2 }, 0.75)).toBe(true); // edge x + y = √2 lies 0.697 away
  });

  it('has no inside for segments but overlaps circles that touch them', () => {
    const physics = new MemoryAdapter();
    physics.addSegment(0, 0, 4, 0);
    expect(physics.containsPoint({ x: 2, y: 0 })).toBe(false);
    expect(physics.overlapCircle({ x: 2, y: 0.3 }, 0.31)).toBe(true);
    expect(physics.overlapCircle({ x: 2, y: 0.3 }, 0.29)).toBe(false);
  });

  it('ignores sensors unless asked, and honours the filter', () => {
    const physics = new MemoryAdapter();
    const sensor = physics.addBox(0, 0, 1, 1, { sensor: true });
    const ladder = physics.addBox(5, 0, 1, 1, { userData: 'ladder' });
    expect(physics.containsPoint({ x: 0, y: 0 })).toBe(false);
    expect(new MemoryAdapter({ includeSensors: true }).containsPoint({ x: 0, y: 0 })).toBe(false);
    const withSensors = new MemoryAdapter({ includeSensors: true });
    withSensors.addBox(0, 0, 1, 1, { sensor: true });
    expect(withSensors.containsPoint({ x: 0, y: 0 })).toBe(true);
    expect(physics.containsPoint({ x: 5, y: 0 }, (s) => s.userData !== 'ladder')).toBe(false);
    expect(physics.containsPoint({ x: 5, y: 0 }, (s) => s === ladder)).toBe(true);
    expect(sensor.sensor).toBe(true);
  });

  it('does not hit a solid shape from inside it', () => {
    const physics = new MemoryAdapter();
    physics.addBox(0, 0, 1, 1);
    physics.addCircle(5, 0, 1);
    const hit = createRayHit();
    expect(physics.rayCast({ x: 0, y: 0 }, { x: 0, y: 5 }, hit)).toBe(false);
    expect(physics.rayCast({ x: 5, y: 0 }, { x: 5, y: 5 }, hit)).toBe(false);
  });

  it('answers NaN and degenerate queries with "nothing", never throwing', () => {
    const physics = new MemoryAdapter();
    physics.addBox(0, 0, 1, 1);
    const hit = createRayHit();
    expect(physics.rayCast({ x: Number.NaN, y: 0 }, { x: 0, y: 5 }, hit)).toBe(false);
    expect(physics.rayCast({ x: 3, y: 3 }, { x: 3, y: 3 }, hit)).toBe(false);
    expect(physics.overlapCircle({ x: 0, y: Number.NaN }, 1)).toBe(false);
    expect(physics.containsPoint({ x: Infinity, y: 0 })).toBe(false);
  });

  it('rejects bad shapes with an error naming the field', () => {
    const physics = new MemoryAdapter();
    expect(() => physics.addBox(0, Number.NaN, 1, 1)).toThrow(/'y'.*NaN/);
    expect(() => physics.addCircle(0, 0, -1)).toThrow(/'radius'/);
    expect(() =>
      physics.addPolygon([
        { x: 0, y: 0 },
        { x: 2, y: 0 },
        { x: 1, y: 0.2 },
        { x: 2, y: 2 },
        { x: 0, y: 2 },
      ]),
    ).toThrow(/not convex/);
  });

  it('accepts clockwise polygons', () => {
    const physics = new MemoryAdapter();
    physics.addPolygon([
      { x: 0, y: 0 },
      { x: 0, y: 2 },
      { x: 2, y: 2 },
      { x: 2, y: 0 },
    ]);
    const hit = createRayHit();
    expect(physics.rayCast({ x: 1, y: 5 }, { x: 1, y: -5 }, hit)).toBe(true);
    expect(hit.point.y).toBeCloseTo(2, 12);
    expect(hit.normal.y).toBeCloseTo(1, 12);
  });

  it('hit points lie on the ray and nothing solid lies before them (property)', () => {
    const physics = new MemoryAdapter();
    physics.addBox(0, 0, 2, 1, { angle: 0.3 });
    physics.addCircle(4, 3, 1.5);
    physics.addSegment(-6, -2, 6, -4);
    const hit = createRayHit();
    const coord = fc.double({ min: -10, max: 10, noNaN: true });
    fc.assert(
      fc.property(coord, coord, coord, coord, (x1, y1, x2, y2) => {
        const from = { x: x1, y: y1 };
        if (physics.containsPoint(from)) return;
        if (!physics.rayCast(from, { x: x2, y: y2 }, hit)) {
          // No hit: the end point is not inside a solid shape either (it would have been entered).
          expect(physics.containsPoint({ x: x2, y: y2 })).toBe(false);
          return;
        }
        expect(hit.point.x).toBeCloseTo(x1 + (x2 - x1) * hit.fraction, 9);
        expect(hit.point.y).toBeCloseTo(y1 + (y2 - y1) * hit.fraction, 9);
        expect(Math.hypot(hit.normal.x, hit.normal.y)).toBeCloseTo(1, 9);
        // The normal faces the ray's start.
        expect(hit.normal.x * (x2 - x1) + hit.normal.y * (y2 - y1)).toBeLessThanOrEqual(1e-9);
        // Just before the hit the ray is still in free space.
        const back = Math.max(0, hit.fraction - 1e-3);
        expect(physics.containsPoint({ x: x1 + (x2 - x1) * back, y: y1 + (y2 - y1) * back })).toBe(false);
      }),
    );
  });
});
