import { describe, expect, it } from 'vitest';
import { MemoryAdapter } from '../../physics/MemoryAdapter';
import { findPath } from '../findPath';
import { Grid } from '../Grid';
import { gridLineTest, physicsLineTest } from '../senses/lineTests';
import { Sight } from '../senses/Sight';
import { dijkstra } from './gridFixtures';

describe('with the in-memory physics adapter', () => {
  // A 12 × 8 m room: a wall 1 m thick at x ∈ [5, 6] from y = 0 to y = 6, open below it.
  const physics = new MemoryAdapter();
  physics.addBox(5.5, 3, 0.5, 3);
  const grid = Grid.fromPhysics(physics, { width: 12, height: 8 });

  it('blocks exactly the cells the wall covers and paths around it', () => {
    for (let y = 0; y < 8; y++)
      for (let x = 0; x < 12; x++) expect(grid.isWalkable(x, y)).toBe(!(x === 5 && y < 6));
    const path = findPath(grid, { x: 2, y: 1 }, { x: 9, y: 1 });
    expect(path.found).toBe(true);
    // round the foot of the wall (row 6) and back up: the Dijkstra reference agrees on 7 + 5√2
    expect(path.cost).toBeCloseTo(dijkstra(grid, 2, 1, true)[1 * 12 + 9]!, 12);
    expect(path.cost).toBeCloseTo(7 + 5 * Math.SQRT2, 12);
    for (let i = 0; i < path.length; i++)
      expect(path.cells[i]! % 12 === 5 && path.cells[i]! < 6 * 12).toBe(false);
  });

  it('gives sight the same answer through the grid and through a physics ray', () => {
    const byGrid = new Sight({ fov: Math.PI * 2, distance: 20, lineTest: gridLineTest(grid) });
    const byRay = new Sight({ fov: Math.PI * 2, distance: 20, lineTest: physicsLineTest(physics) });
    const facing = { x: 1, y: 0 };
    const eye = { x: 2.5, y: 2.5 };
    for (const target of [
      { x: 9.5, y: 2.5 },
      { x: 9.5, y: 7.5 },
      { x: 3.5, y: 7.5 },
      { x: 9.5, y: 6.5 },
    ])
      expect(byGrid.canSee(eye, facing, target)).toBe(byRay.canSee(eye, facing, target));
    expect(byRay.canSee(eye, facing, { x: 9.5, y: 2.5 })).toBe(false);
  });
});
