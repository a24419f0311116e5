/**
 * Lines through a {@link Grid}: which cells a segment crosses (Amanatides–Woo traversal), for line of sight,
 * path smoothing and how many walls a sound passes through.
 */
import type { Grid } from './Grid';

/** Two crossing times closer than this (in segment fractions) count as passing through a cell corner. */
const CORNER_EPS = 1e-9;

/**
 * Counts the blocked cells crossed by the segment from world point (ax, ay) to (bx, by), stopping once the count
 * reaches `limit`. A segment that passes exactly through a cell corner counts a blocked cell on either side of
 * it, so a line can never squeeze between two diagonal walls (the same no-corner-cutting rule as the A*). Cells
 * off the grid count as blocked. Non-finite input counts as `limit` (fully blocked).
 */
export function countBlockedOnLine(
  grid: Grid,
  ax: number,
  ay: number,
  bx: number,
  by: number,
  limit = 1e9,
): number {
  const inv = 1 / grid.cellSize;
  const u0 = (ax - grid.originX) * inv;
  const v0 = (ay - grid.originY) * inv;
  const u1 = (bx - grid.originX) * inv;
  const v1 = (by - grid.originY) * inv;
  if (!Number.isFinite(u0 + v0 + u1 + v1)) return limit;
  let x = Math.floor(u0);
  let y = Math.floor(v0);
  const ex = Math.floor(u1);
  const ey = Math.floor(v1);
  const du = u1 - u0;
  const dv = v1 - v0;
  const sx = du > 0 ? 1 : du < 0 ? -1 : 0;
  const sy = dv > 0 ? 1 : dv < 0 ? -1 : 0;
  // t (0 → 1 along the segment) at which the line crosses one cell width, and its next crossing of a cell edge.
  const tdx = sx !== 0 ? 1 / Math.abs(du) : Number.POSITIVE_INFINITY;
  const tdy = sy !== 0 ? 1 / Math.abs(dv) : Number.POSITIVE_INFINITY;
  let tx = sx > 0 ? (x + 1 - u0) * tdx : sx < 0 ? (u0 - x) * tdx : Number.POSITIVE_INFINITY;
  let ty = sy > 0 ? (y + 1 - v0) * tdy : sy < 0 ? (v0 - y) * tdy : Number.POSITIVE_INFINITY;
  let count = grid.isWalkable(x, y) ? 0 : 1;
  let steps = Math.abs(ex - x) + Math.abs(ey - y);
  while (count < limit && steps > 0 && (x !== ex || y !== ey)) {
    if (Math.abs(tx - ty) <= CORNER_EPS) {
      // Through a corner: both side cells must be open, else the line leaks between diagonal walls.
      if (!grid.isWalkable(x + sx, y) || !grid.isWalkable(x, y + sy)) count++;
      x += sx;
      y += sy;
      tx += tdx;
      ty += tdy;
      steps -= 2;
    } else if (tx < ty) {
      x += sx;
      tx += tdx;
      steps--;
    } else {
      y += sy;
      ty += tdy;
      steps--;
    }
    if (!grid.isWalkable(x, y)) count++;
  }
  return Math.min(count, limit);
}

/**
 * Whether the straight segment between two world points crosses only walkable cells (and squeezes through no
 * blocked corner).
 *
 * @example
 * if (hasLineOfSight(grid, eye.x, eye.y, player.x, player.y)) chase();
 */
export function hasLineOfSight(grid: Grid, ax: number, ay: number, bx: number, by: number): boolean {
  return countBlockedOnLine(grid, ax, ay, bx, by, 1) === 0;
}
