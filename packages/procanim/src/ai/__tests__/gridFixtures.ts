/** Grid builders and an independent Dijkstra reference shared by the path tests. */
import { mulberry32 } from '../../math/random';
import { Grid } from '../Grid';

/** A width × height grid with each cell blocked with probability `density`. */
export function randomGrid(width: number, height: number, density: number, seed: number): Grid {
  const random = mulberry32(seed);
  const tiles = new Uint8Array(width * height);
  for (let i = 0; i < tiles.length; i++) tiles[i] = random() < density ? 1 : 0;
  return Grid.fromTiles(tiles, width, height);
}

/** A perfect maze (recursive backtracker): corridors on even cells, walls between them. */
export function mazeGrid(width: number, height: number, seed: number): Grid {
  const random = mulberry32(seed);
  const tiles = new Uint8Array(width * height).fill(1);
  const stack: number[] = [0];
  tiles[0] = 0;
  const dirs = [2, 0, -2, 0, 0, 2, 0, -2];
  while (stack.length > 0) {
    const c = stack[stack.length - 1]!;
    const x = c % width;
    const y = (c / width) | 0;
    const options: number[] = [];
    for (let d = 0; d < 4; d++) {
      const nx = x + dirs[d * 2]!;
      const ny = y + dirs[d * 2 + 1]!;
      if (nx >= 0 && ny >= 0 && nx < width && ny < height && tiles[ny * width + nx] === 1) options.push(d);
    }
    if (options.length === 0) {
      stack.pop();
      continue;
    }
    const d = options[Math.floor(random() * options.length)]!;
    const nx = x + dirs[d * 2]!;
    const ny = y + dirs[d * 2 + 1]!;
    tiles[((y + ny) / 2) * width + (x + nx) / 2] = 0;
    tiles[ny * width + nx] = 0;
    stack.push(ny * width + nx);
  }
  return Grid.fromTiles(tiles, width, height);
}

/**
 * Plain Dijkstra from (sx, sy) to every cell, written independently of PathSearch (row-major, bounds checks,
 * a sorted-insert open list). Returns distances (Infinity where unreachable).
 */
export function dijkstra(grid: Grid, sx: number, sy: number, eight: boolean): Float64Array {
  const { width, height } = grid;
  const dist = new Float64Array(width * height).fill(Number.POSITIVE_INFINITY);
  const done = new Uint8Array(width * height);
  if (!grid.isWalkable(sx, sy)) return dist;
  dist[sy * width + sx] = 0;
  const open: number[] = [sy * width + sx];
  const moves = eight ? [1, 0, -1, 0, 0, 1, 0, -1, 1, 1, 1, -1, -1, 1, -1, -1] : [1, 0, -1, 0, 0, 1, 0, -1];
  while (open.length > 0) {
    let best = 0;
    for (let i = 1; i < open.length; i++) if (dist[open[i]!]! < dist[open[best]!]!) best = i;
    const c = open[best]!;
    open[best] = open[open.length - 1]!;
    open.pop();
    if (done[c]) continue;
    done[c] = 1;
    const x = c % width;
    const y = (c / width) | 0;
    for (let m = 0; m < moves.length; m += 2) {
      const dx = moves[m]!;
      const dy = moves[m + 1]!;
      const nx = x + dx;
      const ny = y + dy;
      if (!grid.isWalkable(nx, ny)) continue;
      if (dx !== 0 && dy !== 0 && (!grid.isWalkable(x + dx, y) || !grid.isWalkable(x, y + dy))) continue;
      const nd = dist[c]! + (dx !== 0 && dy !== 0 ? Math.SQRT2 : 1) * grid.getCost(nx, ny);
      if (nd < dist[ny * width + nx]!) {
        dist[ny * width + nx] = nd;
        open.push(ny * width + nx);
      }
    }
  }
  return dist;
}
