import fc from 'fast-check';
import { Box, Chain, Circle, Edge, Vec2, World } from 'planck';
import { describe, expect, it } from 'vitest';
import { MemoryAdapter } from '../../physics/MemoryAdapter';
import { createRayHit } from '../../physics/PhysicsAdapter';
import { PlanckAdapter } from '../PlanckAdapter';

/** The same little scene in planck and in memory: a rotated box, a circle, a ground chain. */
function scene() {
  const world = new World({ gravity: new Vec2(0, -10) });
  world.createBody({ position: new Vec2(0, 0), angle: 0.3 }).createFixture(new Box(2, 1));
  world.createBody({ position: new Vec2(4, 3) }).createFixture(new Circle(1.5));
  const ground = [new Vec2(-8, -3), new Vec2(-2, -4), new Vec2(3, -3.5), new Vec2(8, -5)];
  world.createBody().createFixture(new Chain(ground, false));
  const memory = new MemoryAdapter();
  memory.addBox(0, 0, 2, 1, { angle: 0.3 });
  memory.addCircle(4, 3, 1.5);
  for (let i = 0; i + 1 < ground.length; i++)
    memory.addSegment(ground[i]!.x, ground[i]!.y, ground[i + 1]!.x, ground[i + 1]!.y);
  return { world, memory };
}

describe('PlanckAdapter', () => {
  it('hits the top of a box body', () => {
    const world = new World();
    world.createBody({ position: new Vec2(0, -0.5) }).createFixture(new Box(10, 0.5));
    const physics = new PlanckAdapter(world);
    const hit = createRayHit();
    expect(physics.rayCast({ x: 1, y: 2 }, { x: 1, y: -2 }, hit)).toBe(true);
    expect(hit.point.y).toBeCloseTo(0, 9);
    expect(hit.normal.y).toBeCloseTo(1, 9);
    expect(hit.fraction).toBeCloseTo(0.5, 9);
  });

  it('agrees with the in-memory adapter and with planck’s own ray cast (property)', () => {
    const { world, memory } = scene();
    const tree = new PlanckAdapter(world);
    const pub = new PlanckAdapter(world, { publicQueries: true });
    const a = createRayHit();
    const b = createRayHit();
    const c = createRayHit();
    const coord = fc.double({ min: -10, max: 10, noNaN: true });
    fc.assert(
      fc.property(coord, coord, coord, coord, (x1, y1, x2, y2) => {
        const from = { x: x1, y: y1 };
        const to = { x: x2, y: y2 };
        if (Math.hypot(x2 - x1, y2 - y1) < 1e-6) return;
        const hm = memory.rayCast(from, to, a);
        const ht = tree.rayCast(from, to, b);
        const hp = pub.rayCast(from, to, c);
        // Grazing rays can differ by rounding; skip hits within 1e-9 of the ray's end.
        if (hm !== ht && Math.min(a.fraction, b.fraction) > 1 - 1e-9) return;
        expect(ht).toBe(hm);
        expect(hp).toBe(hm);
        if (hm) {
          expect(b.fraction).toBeCloseTo(a.fraction, 9);
          expect(c.fraction).toBeCloseTo(a.fraction, 6);
          expect(b.normal.x).toBeCloseTo(a.normal.x, 6);
          expect(b.normal.y).toBeCloseTo(a.normal.y, 6);
        }
        const p = { x: x1, y: y1 };
        expect(tree.containsPoint(p)).toBe(memory.containsPoint(p));
        expect(pub.containsPoint(p)).toBe(memory.containsPoint(p));
        expect(tree.overlapCircle(p, 0.7)).toBe(memory.overlapCircle(p, 0.7));
        expect(pub.overlapCircle(p, 0.7)).toBe(memory.overlapCircle(p, 0.7));
      }),
      { numRuns: 300 },
    );
  });

  it('tests exact shapes, not fattened boxes', () => {
    const world = new World();
    world.createBody({ position: new Vec2(0, 0), angle: Math.PI / 4 }).createFixture(new Box(1, 1));
    world.createBody().createFixture(new Edge(new Vec2(3, 0), new Vec2(6, 0)));
    const physics = new PlanckAdapter(world);
    expect(physics.containsPoint({ x: 1.2, y: 1.2 })).toBe(false);
    expect(physics.containsPoint({ x: 0, y: 1.3 })).toBe(true);
    expect(physics.overlapCircle({ x: 1.2, y: 1.2 }, 0.1)).toBe(false);
    expect(physics.containsPoint({ x: 4, y: 0 })).toBe(false);
    expect(physics.overlapCircle({ x: 4, y: 0.2 }, 0.25)).toBe(true);
    expect(physics.overlapCircle({ x: 4, y: 0.3 }, 0.25)).toBe(false);
  });

  it('ignores sensors by default and applies the filter to fixtures', () => {
    const world = new World();
    const body = world.createBody();
    body.createFixture({ shape: new Box(1, 1), isSensor: true });
    const solid = world.createBody({ position: new Vec2(5, 0) }).createFixture({ shape: new Box(1, 1) });
    solid.setUserData('ladder');
    const hit = createRayHit();
    expect(new PlanckAdapter(world).rayCast({ x: 0, y: 5 }, { x: 0, y: -5 }, hit)).toBe(false);
    expect(
      new PlanckAdapter(world, { includeSensors: true }).rayCast({ x: 0, y: 5 }, { x: 0, y: -5 }, hit),
    ).toBe(true);
    const physics = new PlanckAdapter(world);
    expect(physics.containsPoint({ x: 5, y: 0 })).toBe(true);
    expect(physics.containsPoint({ x: 5, y: 0 }, (f) => f.getUserData() !== 'ladder')).toBe(false);
  });

  it('follows moving bodies', () => {
    const world = new World();
    const body = world.createBody({ type: 'kinematic', position: new Vec2(0, 0) });
    body.createFixture(new Box(0.5, 0.5));
    body.setLinearVelocity(new Vec2(6, 0));
    for (let i = 0; i < 60; i++) world.step(1 / 60);
    const physics = new PlanckAdapter(world);
    expect(physics.containsPoint({ x: 0, y: 0 })).toBe(false);
    expect(physics.containsPoint({ x: 6, y: 0 })).toBe(true);
  });

  it('speaks pixels with a pixelsPerMeter scale', () => {
    const world = new World();
    world.createBody({ position: new Vec2(0, -0.5) }).createFixture(new Box(10, 0.5));
    const physics = new PlanckAdapter(world, { pixelsPerMeter: 32 });
    const hit = createRayHit();
    expect(physics.rayCast({ x: 32, y: 64 }, { x: 32, y: -64 }, hit)).toBe(true);
    expect(hit.point.x).toBeCloseTo(32, 9);
    expect(hit.point.y).toBeCloseTo(0, 9);
    expect(physics.containsPoint({ x: 0, y: -16 })).toBe(true);
    expect(physics.overlapCircle({ x: 0, y: 20 }, 16)).toBe(false);
    expect(physics.overlapCircle({ x: 0, y: 20 }, 24)).toBe(true);
    expect(() => new PlanckAdapter(world, { pixelsPerMeter: 0 })).toThrow(/pixelsPerMeter.*0/);
  });

  it('answers NaN queries with "nothing"', () => {
    const { world } = scene();
    const physics = new PlanckAdapter(world);
    const hit = createRayHit();
    expect(physics.rayCast({ x: Number.NaN, y: 0 }, { x: 0, y: 0 }, hit)).toBe(false);
    expect(physics.overlapCircle({ x: 0, y: Number.NaN }, 1)).toBe(false);
    expect(physics.containsPoint({ x: Number.NaN, y: 0 })).toBe(false);
  });
});
