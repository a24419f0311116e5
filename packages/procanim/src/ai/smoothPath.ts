/**
 * String pulling: keeps only the cells of a grid path where a straight line from the last kept corner would
 * cross a wall, so an agent walks straight across open floor instead of in 45° zig-zags.
 */
import type { Grid } from './Grid';
import type { GridPath } from './GridPath';
import { hasLineOfSight } from './gridLine';

/**
 * Replaces the waypoints of `path` with its string-pulled corners (world cell centres), start and goal kept.
 * Greedy: from each kept corner, the path is followed as long as the corner still sees the next cell. The
 * result crosses only walkable cells; it ignores cell costs, so smooth paths over costly terrain with care.
 */
export function smoothPath(grid: Grid, path: GridPath): GridPath {
  const n = path.length;
  const { width, cellSize, originX, originY } = grid;
  const half = cellSize * 0.5;
  const out = path.waypoints;
  if (n === 0) {
    path.waypointCount = 0;
    return path;
  }
  // world centre of cell c: origin + (column or row) × cellSize + half
  let anchor = path.cells[0]!;
  let ax = originX + (anchor % width) * cellSize + half;
  let ay = originY + ((anchor / width) | 0) * cellSize + half;
  let count = 0;
  out[count++] = ax;
  out[count++] = ay;
  for (let i = 2; i < n; i++) {
    const c = path.cells[i]!;
    const x = originX + (c % width) * cellSize + half;
    const y = originY + ((c / width) | 0) * cellSize + half;
    if (!hasLineOfSight(grid, ax, ay, x, y)) {
      anchor = path.cells[i - 1]!;
      ax = originX + (anchor % width) * cellSize + half;
      ay = originY + ((anchor / width) | 0) * cellSize + half;
      out[count++] = ax;
      out[count++] = ay;
    }
  }
  if (n > 1) {
    const last = path.cells[n - 1]!;
    out[count++] = originX + (last % width) * cellSize + half;
    out[count++] = originY + ((last / width) | 0) * cellSize + half;
  }
  path.waypointCount = count / 2;
  return path;
}
