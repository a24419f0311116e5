import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { mulberry32 } from '../../math/random';
import { Grid } from '../Grid';
import { Hearing } from '../senses/Hearing';
import { gridLineTest, gridWallCounter, physicsLineTest } from '../senses/lineTests';
import { Memory } from '../senses/Memory';
import { Sight } from '../senses/Sight';
import { CircleWorld } from './fakeAdapter';

const room = Grid.fromRows([
  '..........', //
  '..........',
  '.....#....',
  '.....#....',
  '.....#....',
  '..........',
]);

describe('Sight', () => {
  const right = { x: 1, y: 0 };
  it('sees inside the field of view and the view distance only', () => {
    const sight = new Sight({ fov: Math.PI / 2, distance: 5 });
    const eye = { x: 0, y: 0 };
    expect(sight.canSee(eye, right, { x: 4, y: 1 })).toBe(true);
    expect(sight.canSee(eye, right, { x: 4, y: 4.1 })).toBe(false); // 45.7° off the facing: outside a 90° cone
    expect(sight.canSee(eye, right, { x: -2, y: 0 })).toBe(false); // behind
    expect(sight.canSee(eye, right, { x: 5.1, y: 0 })).toBe(false); // too far
    expect(sight.canSee(eye, { x: 0, y: 0 }, { x: 1, y: 0 })).toBe(false); // no facing, not 360°
    expect(new Sight({ fov: Math.PI * 2, distance: 5 }).canSee(eye, right, { x: -2, y: 0 })).toBe(true);
    expect(sight.canSee(eye, right, { x: Number.NaN, y: 0 })).toBe(false);
  });

  it('is blocked by walls in the grid', () => {
    const sight = new Sight({ fov: Math.PI, distance: 20, lineTest: gridLineTest(room) });
    expect(sight.canSee({ x: 2.5, y: 3.5 }, right, { x: 8.5, y: 3.5 })).toBe(false);
    expect(sight.canSee({ x: 2.5, y: 0.5 }, right, { x: 8.5, y: 0.5 })).toBe(true);
  });

  it('is blocked by shapes through a physics ray cast', () => {
    const world = new CircleWorld().add(5, 0, 1);
    const sight = new Sight({ fov: Math.PI, distance: 20, lineTest: physicsLineTest(world) });
    expect(sight.canSee({ x: 0, y: 0 }, right, { x: 10, y: 0 })).toBe(false);
    expect(sight.canSee({ x: 0, y: 3 }, right, { x: 10, y: 3 })).toBe(true);
  });

  // property runs can be slow on a loaded CI machine
  it('never sees a target whose straight line crosses a blocked cell (property)', { timeout: 30_000 }, () => {
    const sight = new Sight({ fov: Math.PI * 2, distance: 100, lineTest: gridLineTest(room) });
    const pt = fc.record({
      x: fc.double({ min: 0, max: 9.99, noNaN: true }),
      y: fc.double({ min: 0, max: 5.99, noNaN: true }),
    });
    fc.assert(
      fc.property(pt, pt, (a, b) => {
        if (!sight.canSee(a, { x: 1, y: 0 }, b)) return;
        // sample the segment densely: no sample may lie inside the wall column x ∈ [5, 6), y ∈ [2, 5)
        let inside = false;
        for (let t = 0; t <= 1; t += 0.001) {
          const x = a.x + (b.x - a.x) * t;
          const y = a.y + (b.y - a.y) * t;
          if (x >= 5 && x < 6 && y >= 2 && y < 5) inside = true;
        }
        expect(inside).toBe(false);
      }),
    );
  });
});

describe('Hearing', () => {
  it('hears within a loudness-scaled range', () => {
    const hearing = new Hearing({ rangePerLoudness: 10 });
    const ear = { x: 0, y: 0 };
    expect(hearing.perceive(ear, { x: 4, y: 0 }, 0.5)).toBeGreaterThan(0);
    expect(hearing.perceive(ear, { x: 6, y: 0 }, 0.5)).toBe(0);
    expect(hearing.perceive(ear, { x: 6, y: 0 }, 1)).toBeGreaterThan(0);
    expect(hearing.perceive(ear, { x: 1, y: 0 }, Number.NaN)).toBe(0);
  });

  it('is muffled by walls: the same noise is fainter, and out of range sooner, behind a wall', () => {
    const hearing = new Hearing({ rangePerLoudness: 10, wallFactor: 0.5, walls: gridWallCounter(room) });
    const ear = { x: 2.5, y: 3.5 };
    const open = hearing.perceive({ x: 2.5, y: 0.5 }, { x: 8.5, y: 0.5 }, 2);
    const walled = hearing.perceive(ear, { x: 8.5, y: 3.5 }, 2);
    expect(open).toBeGreaterThan(0);
    expect(walled).toBeGreaterThan(0);
    expect(walled).toBeLessThan(open / 2);
    // 6 units away: heard in the open with range 7, not through one wall (range halved to 3.5)
    expect(hearing.perceive({ x: 2.5, y: 0.5 }, { x: 8.5, y: 0.5 }, 0.7)).toBeGreaterThan(0);
    expect(hearing.perceive(ear, { x: 8.5, y: 3.5 }, 0.7)).toBe(0);
  });

  it('remembers the loudest noise and forgets noises over time', () => {
    const hearing = new Hearing({ memory: 2 });
    const ear = { x: 0, y: 0 };
    const out = { x: 0, y: 0 };
    hearing.hear(ear, { x: 3, y: 0 }, 1);
    hearing.hear(ear, { x: 0, y: 2 }, 0.8);
    expect(hearing.count).toBe(2);
    const first = hearing.loudest(out);
    expect(out).toEqual({ x: 3, y: 0 });
    hearing.update(1);
    expect(hearing.loudest(out)).toBeCloseTo(first / 2, 12);
    hearing.update(1.01);
    expect(hearing.count).toBe(0);
    expect(hearing.loudest(out)).toBe(0);
  });

  it('keeps at most `capacity` noises, replacing the faintest, and merges repeats', () => {
    const hearing = new Hearing({ capacity: 2, mergeRadius: 0.5 });
    const ear = { x: 0, y: 0 };
    hearing.hear(ear, { x: 1, y: 0 }, 1);
    hearing.hear(ear, { x: 1.2, y: 0 }, 1);
    expect(hearing.count).toBe(1);
    hearing.hear(ear, { x: 5, y: 0 }, 0.6);
    hearing.hear(ear, { x: 0, y: 2 }, 1);
    expect(hearing.count).toBe(2);
    const out = { x: 0, y: 0 };
    hearing.loudest(out);
    expect(out.x).toBeCloseTo(1.2, 12);
  });
});

describe('Memory', () => {
  it('loses confidence with age and forgets the target', () => {
    const memory = new Memory({ random: mulberry32(1), forgetAfter: 4 });
    expect(memory.known).toBe(false);
    memory.observe({ x: 3, y: 4 });
    memory.update(1);
    expect(memory.confidence).toBeCloseTo(0.75, 12);
    expect(memory.age).toBe(1);
    const out = { x: 0, y: 0 };
    expect(memory.lastKnown(out)).toBe(true);
    expect(out).toEqual({ x: 3, y: 4 });
    memory.update(Number.NaN);
    memory.update(3);
    expect(memory.known).toBe(false);
    expect(memory.confidence).toBe(0);
    expect(memory.lastKnown(out)).toBe(false);
  });

  it('spreads search points wider as the memory ages, the same for the same seed', () => {
    const spread = (age: number, seed: number) => {
      const memory = new Memory({
        random: mulberry32(seed),
        searchRadius: 1,
        searchSpread: 2,
        forgetAfter: 100,
      });
      memory.observe({ x: 10, y: 10 });
      memory.update(age);
      const pts = new Float64Array(64);
      expect(memory.searchPoints(pts, 32)).toBe(32);
      let max = 0;
      for (let i = 0; i < 32; i++) max = Math.max(max, Math.hypot(pts[i * 2]! - 10, pts[i * 2 + 1]! - 10));
      return { max, pts };
    };
    expect(spread(0, 5).max).toBeLessThanOrEqual(1);
    expect(spread(3, 5).max).toBeLessThanOrEqual(7);
    expect(spread(3, 5).max).toBeGreaterThan(1);
    expect(spread(3, 5).pts).toEqual(spread(3, 5).pts);
  });

  it('keeps search points on walkable cells connected to the last sighting', () => {
    const grid = Grid.fromRows(['....#....', '....#....', '....#....']);
    const memory = new Memory({ random: mulberry32(3), searchRadius: 6, forgetAfter: 10 });
    memory.observe({ x: 2.5, y: 1.5 });
    const pts = new Float64Array(40);
    const n = memory.searchPoints(pts, 20, grid);
    expect(n).toBeGreaterThan(5);
    for (let i = 0; i < n; i++) expect(pts[i * 2]!).toBeLessThan(4);
  });
});

describe('Grid from physics', () => {
  it('blocks the cells whose centre circle overlaps a shape, and updates a few cells without a rebuild', () => {
    const world = new CircleWorld().add(2.5, 1.5, 0.3);
    const grid = Grid.fromPhysics(world, { width: 5, height: 3 });
    expect(grid.isWalkable(2, 1)).toBe(false);
    expect(grid.isWalkable(0, 0)).toBe(true);
    let blocked = 0;
    for (let y = 0; y < 3; y++) for (let x = 0; x < 5; x++) if (!grid.isWalkable(x, y)) blocked++;
    expect(blocked).toBe(1);
    world.circles.length = 0;
    world.add(0.5, 0.5, 0.2);
    const v = grid.version;
    grid.refreshFromPhysics(world, 0, 0, 2, 1);
    expect(grid.isWalkable(2, 1)).toBe(true);
    expect(grid.isWalkable(0, 0)).toBe(false);
    expect(grid.version).toBeGreaterThan(v);
  });

  it('converts between world points and cells, and round-trips through plain data', () => {
    const grid = new Grid(4, 3, { originX: -2, originY: 10, cellSize: 0.5 });
    grid.setWalkable(1, 2, false);
    grid.setCost(3, 0, 4);
    const cell = grid.worldToCell({ x: -1.3, y: 11.2 }, { x: 0, y: 0 });
    expect(cell).toEqual({ x: 1, y: 2 });
    expect(grid.cellToWorld(1, 2, { x: 0, y: 0 })).toEqual({ x: -1.25, y: 11.25 });
    const copy = Grid.fromJSON(structuredClone(grid.toJSON()));
    expect(copy.isWalkable(1, 2)).toBe(false);
    expect(copy.getCost(3, 0)).toBe(4);
    expect(copy.originX).toBe(-2);
    expect(grid.setCost(0, 0, Number.NaN)).toBe(false);
    expect(grid.setCost(0, 0, 0.5)).toBe(false);
    expect(grid.getCost(0, 0)).toBe(1);
  });
});
