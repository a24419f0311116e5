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
  const cx = (c: number) => originX + (c % width) * cellSize + half;
  const cy = (c: number) => originY + ((c / width) | 0) * cellSize + half;
  const out = path.waypoints;
  let count = 0;
  if (n === 0) {
    path.waypointCount = 0;
    return path;
  }
  let anchor = path.cells[0]!;
  out[count++] = cx(anchor);
  out[count++] = cy(anchor);
  for (let i = 2; i < n; i++) {
    const c = path.cells[i]!;
    if (!hasLineOfSight(grid, cx(anchor), cy(anchor), cx(c), cy(c))) {
      anchor = path.cells[i - 1]!;
      out[count++] = cx(anchor);
      out[count++] = cy(anchor);
    }
  }
  if (n > 1) {
    const last = path.cells[n - 1]!;
    out[count++] = cx(last);
    out[count++] = cy(last);
  }
  path.waypointCount = count / 2;
  return path;
}
