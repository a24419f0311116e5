/**
 * Landmark (differential) heuristics, the "ALT" of Goldberg & Harrelson (2005): exact distances from a few
 * landmark cells, computed once, give every search the lower bound |d(L, goal) − d(L, n)| ≤ d(n, goal) by the
 * triangle inequality. In mazes and other winding levels, where straight-line estimates say little, this bound
 * steers A* almost straight down the corridors. It is consistent, so paths stay shortest.
 *
 * @internal
 */
import { CellHeap } from './CellHeap';
import type { Grid } from './Grid';

export class Landmarks {
  readonly count: number;
  readonly eight: boolean;
  /** Grid version the distances belong to. */
  readonly version: number;
  /** Distances, `count` per padded cell, interleaved so one node's bounds share a cache line. */
  readonly dist: Float64Array;

  /**
   * Picks `count` landmarks by farthest-point selection in the largest component (each new landmark is the
   * cell farthest from those chosen) and stores exact distances from each: count + 1 Dijkstra passes.
   */
  constructor(grid: Grid, count: number, eight: boolean) {
    this.count = count;
    this.eight = eight;
    this.version = grid.version;
    const n = grid.walk.length;
    this.dist = new Float64Array(n * count).fill(Number.POSITIVE_INFINITY);
    const one = new Float64Array(n);
    const nearest = new Float64Array(n).fill(Number.POSITIVE_INFINITY);
    const heap = new CellHeap(n);
    let source = largestComponentCell(grid);
    if (source < 0) return;
    dijkstra(grid, source, eight, one, heap);
    for (let k = 0; k < count; k++) {
      // the farthest reachable cell from everything chosen so far (the first: from an arbitrary cell)
      let best = -1;
      let bestD = -1;
      const from = k === 0 ? one : nearest;
      for (let c = 0; c < n; c++) {
        const d = from[c]!;
        if (d < Number.POSITIVE_INFINITY && d > bestD) {
          bestD = d;
          best = c;
        }
      }
      source = best;
      dijkstra(grid, source, eight, one, heap);
      const dist = this.dist;
      for (let c = 0; c < n; c++) {
        const d = one[c]!;
        dist[c * count + k] = d;
        if (d < nearest[c]!) nearest[c] = d;
      }
    }
  }
}

/** A walkable cell (padded index) of the largest connected component, or -1 when none is walkable. */
function largestComponentCell(grid: Grid): number {
  const sizes = new Int32Array(grid.width * grid.height + 1);
  let best = -1;
  let bestSize = 0;
  for (let y = 0; y < grid.height; y++)
    for (let x = 0; x < grid.width; x++) {
      const label = grid.componentOf(x, y);
      if (label < 0) continue;
      if (++sizes[label]! > bestSize) {
        bestSize = sizes[label]!;
        best = (y + 1) * grid.stride + x + 1;
      }
    }
  return best;
}

/** Distances from `source` to every cell (Infinity where unreachable), with the search's own step rules. */
function dijkstra(grid: Grid, source: number, eight: boolean, out: Float64Array, heap: CellHeap): void {
  const { walk, cost, stride } = grid;
  out.fill(Number.POSITIVE_INFINITY);
  out[source] = 0;
  heap.size = 0;
  heap.push(source, 0, 0);
  // A popped cell is final: its distance can no longer drop, so `d < out[nb]` alone skips settled cells.
  const visit = (nb: number, d: number) => {
    const old = out[nb]!;
    if (d >= old) return;
    out[nb] = d;
    if (old < Number.POSITIVE_INFINITY) heap.decrease(nb, d, 0);
    else heap.push(nb, d, 0);
  };
  while (heap.size > 0) {
    const c = heap.pop();
    const dc = out[c]!;
    const w = walk[c - 1] === 1;
    const e = walk[c + 1] === 1;
    const n = walk[c - stride] === 1;
    const s = walk[c + stride] === 1;
    if (w) visit(c - 1, dc + cost[c - 1]!);
    if (e) visit(c + 1, dc + cost[c + 1]!);
    if (n) visit(c - stride, dc + cost[c - stride]!);
    if (s) visit(c + stride, dc + cost[c + stride]!);
    if (!eight) continue;
    const SQ = Math.SQRT2;
    if (n && w && walk[c - stride - 1] === 1) visit(c - stride - 1, dc + SQ * cost[c - stride - 1]!);
    if (n && e && walk[c - stride + 1] === 1) visit(c - stride + 1, dc + SQ * cost[c - stride + 1]!);
    if (s && w && walk[c + stride - 1] === 1) visit(c + stride - 1, dc + SQ * cost[c + stride - 1]!);
    if (s && e && walk[c + stride + 1] === 1) visit(c + stride + 1, dc + SQ * cost[c + stride + 1]!);
  }
}
