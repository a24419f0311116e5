import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { findPath } from '../findPath';
import { Grid } from '../Grid';
import { GridPath } from '../GridPath';
import { hasLineOfSight } from '../gridLine';
import { PathSearch, SearchStatus } from '../PathSearch';
import { dijkstra, mazeGrid, randomGrid } from './gridFixtures';

/** Checks every step of a path: adjacent, walkable, no corner cut; returns the summed step cost. */
function walkPath(grid: Grid, path: GridPath, eight: boolean): number {
  let cost = 0;
  for (let i = 0; i < path.length; i++) {
    const c = path.cells[i]!;
    const x = c % grid.width;
    const y = (c / grid.width) | 0;
    expect(grid.isWalkable(x, y)).toBe(true);
    if (i === 0) continue;
    const p = path.cells[i - 1]!;
    const dx = x - (p % grid.width);
    const dy = y - ((p / grid.width) | 0);
    expect(Math.max(Math.abs(dx), Math.abs(dy))).toBe(1);
    if (dx !== 0 && dy !== 0) {
      expect(eight).toBe(true);
      // the two cells beside a diagonal step must both be open
      expect(grid.isWalkable(x - dx, y)).toBe(true);
      expect(grid.isWalkable(x, y - dy)).toBe(true);
    }
    cost += (dx !== 0 && dy !== 0 ? Math.SQRT2 : 1) * grid.getCost(x, y);
  }
  return cost;
}

const gridArb = fc.record({
  width: fc.integer({ min: 1, max: 24 }),
  height: fc.integer({ min: 1, max: 24 }),
  density: fc.double({ min: 0, max: 0.45, noNaN: true }),
  seed: fc.integer(),
  maze: fc.boolean(),
  eight: fc.boolean(),
  jump: fc.boolean(),
  landmarks: fc.constantFrom(0, 0, 1, 4),
  picks: fc.array(fc.tuple(fc.nat(), fc.nat(), fc.nat(), fc.nat()), { minLength: 1, maxLength: 6 }),
});

describe('findPath', () => {
  // property runs can be slow on a loaded CI machine
  it('finds paths as short as a Dijkstra reference on random and maze grids, never cutting corners', {
    timeout: 30_000,
  }, () => {
    fc.assert(
      fc.property(gridArb, ({ width, height, density, seed, maze, eight, jump, landmarks, picks }) => {
        const grid = maze ? mazeGrid(width, height, seed) : randomGrid(width, height, density, seed);
        const path = new GridPath(1);
        for (const [a, b, c, d] of picks) {
          const sx = a % width;
          const sy = b % height;
          const gx = c % width;
          const gy = d % height;
          const ref = dijkstra(grid, sx, sy, eight)[gy * width + gx]!;
          findPath(
            grid,
            { x: sx, y: sy },
            { x: gx, y: gy },
            { connectivity: eight ? 8 : 4, jump, landmarks },
            path,
          );
          if (!Number.isFinite(ref)) {
            expect(path.found).toBe(false);
            continue;
          }
          expect(path.found).toBe(true);
          expect(path.cost).toBeCloseTo(ref, 9);
          expect(walkPath(grid, path, eight)).toBeCloseTo(ref, 9);
          expect(path.cells[0]).toBe(sy * width + sx);
          expect(path.cells[path.length - 1]).toBe(gy * width + gx);
        }
      }),
      { numRuns: 300 },
    );
  });

  // property runs can be slow on a loaded CI machine
  it('stays shortest with per-cell costs', { timeout: 30_000 }, () => {
    fc.assert(
      fc.property(
        fc.integer(),
        fc.integer({ min: 2, max: 20 }),
        fc.integer({ min: 2, max: 20 }),
        (seed, w, h) => {
          const grid = randomGrid(w, h, 0.2, seed);
          for (let i = 0; i < w * h; i += 3) grid.setCost(i % w, (i / w) | 0, 1 + ((i * 7919 + seed) % 5));
          const ref = dijkstra(grid, 0, 0, true)[w * h - 1]!;
          const path = findPath(grid, { x: 0, y: 0 }, { x: w - 1, y: h - 1 });
          expect(path.found).toBe(Number.isFinite(ref));
          if (path.found) expect(walkPath(grid, path, true)).toBeCloseTo(ref, 9);
        },
      ),
      { numRuns: 150 },
    );
  });

  // property runs can be slow on a loaded CI machine
  it('reproduces all 160 MovingAI arena scenarios to 1e-4', { timeout: 30_000 }, () => {
    const map = readFileSync(new URL('./fixtures/arena.map', import.meta.url), 'utf8')
      .trim()
      .split('\n');
    const rows = map.slice(map.indexOf('map') + 1).map((r) => r.trim());
    const grid = Grid.fromRows(rows, {}, '.G');
    expect(grid.width).toBe(49);
    expect(grid.height).toBe(49);
    const lines = readFileSync(new URL('./fixtures/arena.map.scen', import.meta.url), 'utf8')
      .trim()
      .split('\n');
    const scenarios = lines.slice(1).map((l) => l.split('\t'));
    expect(scenarios).toHaveLength(160);
    const path = new GridPath();
    for (const [jump, landmarks] of [
      [true, 0],
      [false, 0],
      [true, 4],
    ] as const)
      for (const s of scenarios) {
        const [sx, sy, gx, gy, optimal] = [4, 5, 6, 7, 8].map((i) => Number(s[i]));
        findPath(grid, { x: sx!, y: sy! }, { x: gx!, y: gy! }, { jump, landmarks }, path);
        expect(path.found).toBe(true);
        expect(Math.abs(path.cost - optimal!)).toBeLessThan(1e-4);
        expect(Math.abs(walkPath(grid, path, true) - optimal!)).toBeLessThan(1e-4);
      }
  });

  it('answers a blocked or walled-off goal without expanding a node', () => {
    const grid = Grid.fromRows(['.....#...', '.....#.#.', '.....#...']);
    const search = new PathSearch(grid);
    expect(search.start(0, 0, 7, 1)).toBe(SearchStatus.NoPath);
    expect(search.expanded).toBe(0);
    expect(search.start(0, 0, 8, 1)).toBe(SearchStatus.NoPath);
    expect(search.start(0, 0, 99, 1)).toBe(SearchStatus.NoPath);
    expect(search.start(Number.NaN, 0, 1, 1)).toBe(SearchStatus.NoPath);
    expect(findPath(grid, { x: 0, y: 0 }, { x: 8, y: 2 }).found).toBe(false);
    // opening the wall joins the components again
    grid.setWalkable(5, 1, true);
    expect(findPath(grid, { x: 0, y: 0 }, { x: 8, y: 2 }).found).toBe(true);
  });

  it('does not squeeze diagonally between two blocked corners', () => {
    const grid = Grid.fromRows(['.#', '#.']);
    expect(findPath(grid, { x: 0, y: 0 }, { x: 1, y: 1 }).found).toBe(false);
    expect(hasLineOfSight(grid, 0.5, 0.5, 1.5, 1.5)).toBe(false);
  });

  for (const jump of [false, true])
    it(`spreads a search over several budgeted steps with the same result, and can cancel (jump: ${jump})`, () => {
      const grid = randomGrid(60, 40, 0.3, 3);
      const whole = findPath(grid, { x: 0, y: 0 }, { x: 59, y: 39 }, { jump });
      expect(whole.found).toBe(true);
      const search = new PathSearch(grid);
      search.start(0, 0, 59, 39, { jump });
      let calls = 0;
      while (search.step(3) === SearchStatus.Running) calls++;
      expect(calls).toBeGreaterThan(3);
      expect(search.status).toBe(SearchStatus.Found);
      expect(search.writePath(new GridPath()).cost).toBeCloseTo(whole.cost, 12);
      search.start(0, 0, 59, 39, { jump });
      search.step(2);
      search.cancel();
      expect(search.step(1e9)).toBe(SearchStatus.Cancelled);
      expect(search.writePath(new GridPath()).found).toBe(false);
    });

  it('expands fewer nodes with jump point search than with plain A*, for the same length', () => {
    const grid = mazeGrid(81, 61, 5);
    const a = new PathSearch(grid);
    const b = new PathSearch(grid);
    a.start(0, 0, 80, 60, { jump: false });
    b.start(0, 0, 80, 60);
    a.step();
    b.step();
    expect(b.expanded * 3).toBeLessThan(a.expanded);
    expect(b.writePath(new GridPath()).cost).toBeCloseTo(a.writePath(new GridPath()).cost, 9);
  });

  it('restarts a running search on the new cells when the grid changes mid-search', () => {
    const grid = Grid.fromRows(['.....', '.....', '.....']);
    const search = new PathSearch(grid);
    search.start(0, 1, 4, 1);
    search.step(1);
    for (let y = 0; y < 3; y++) grid.setWalkable(2, y, false);
    expect(search.step()).toBe(SearchStatus.NoPath);
  });

  it('string-pulls waypoints into straight segments that keep line of sight', () => {
    const grid = Grid.fromRows(['..........', '..........', '....##....', '....##....', '..........'], {
      cellSize: 2,
      originX: 10,
    });
    const path = findPath(grid, { x: 0, y: 0 }, { x: 9, y: 4 }, { smooth: true });
    expect(path.found).toBe(true);
    expect(path.waypointCount).toBeLessThan(path.length);
    expect(path.waypointX(0)).toBe(11);
    expect(path.waypointY(path.waypointCount - 1)).toBe(9);
    for (let i = 1; i < path.waypointCount; i++)
      expect(
        hasLineOfSight(
          grid,
          path.waypointX(i - 1),
          path.waypointY(i - 1),
          path.waypointX(i),
          path.waypointY(i),
        ),
      ).toBe(true);
  });

  it('expands far fewer nodes with landmarks in a maze, and rebuilds them when the grid changes', () => {
    const grid = mazeGrid(81, 61, 8);
    const plain = new PathSearch(grid);
    const alt = new PathSearch(grid);
    plain.start(80, 0, 0, 60, { connectivity: 4 });
    alt.start(80, 0, 0, 60, { connectivity: 4, landmarks: 4 });
    plain.step();
    alt.step();
    expect(alt.expanded * 2).toBeLessThan(plain.expanded);
    expect(alt.writePath(new GridPath()).cost).toBe(plain.writePath(new GridPath()).cost);
    // open a shortcut: stale landmark distances could now overestimate, so they must be rebuilt
    for (let x = 0; x < 81; x++) grid.setWalkable(x, 30, true);
    for (let y = 0; y < 61; y++) grid.setWalkable(40, y, true);
    const ref = dijkstra(grid, 80, 0, false)[60 * 81]!;
    alt.start(80, 0, 0, 60, { connectivity: 4, landmarks: 4 });
    alt.step();
    expect(alt.writePath(new GridPath()).cost).toBeCloseTo(ref, 9);
  });

  it('refuses a heuristic that would overestimate', () => {
    const grid = new Grid(3, 3);
    expect(() => findPath(grid, { x: 0, y: 0 }, { x: 2, y: 2 }, { heuristic: 'manhattan' })).toThrow(
      /overestimates/,
    );
  });

  it('reuses the caller path object without growing it once large enough', () => {
    const grid = randomGrid(30, 20, 0.2, 9);
    const path = new GridPath(200);
    const cells = path.cells;
    findPath(grid, { x: 0, y: 0 }, { x: 29, y: 19 }, {}, path);
    findPath(grid, { x: 29, y: 0 }, { x: 0, y: 19 }, {}, path);
    expect(path.cells).toBe(cells);
  });
});
