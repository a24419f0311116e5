/**
 * A* over a {@link Grid} on typed arrays: a binary heap indexed by cell, and generation stamps so that nothing is
 * cleared or cloned between searches. One search can be spread over frames with a node budget and cancelled.
 */

import { CellHeap } from './CellHeap';
import type { Grid } from './Grid';
import type { GridPath } from './GridPath';
import { jumpDiagonal, jumpStraight } from './jumpPoint';
import { Landmarks } from './Landmarks';
import { smoothPath } from './smoothPath';

/** State of a {@link PathSearch}. */
export const SearchStatus = {
  /** Nothing started yet. */
  Idle: 0,
  /** The open set is not exhausted; call `step` again. */
  Running: 1,
  /** The goal was reached; read it with `writePath`. */
  Found: 2,
  /** The goal cannot be reached (blocked, off the grid, in another component, or the open set ran dry). */
  NoPath: 3,
  /** `cancel()` was called. */
  Cancelled: 4,
} as const;
export type SearchStatus = (typeof SearchStatus)[keyof typeof SearchStatus];

/** Distance estimates; each one never overestimates under the movement it is allowed with. */
export type Heuristic = 'octile' | 'manhattan' | 'euclidean' | 'none';

/** Options of a search. */
export interface PathOptions {
  /** 4 = straight steps only; 8 = diagonals too (never cutting a blocked corner). [default: 8] */
  connectivity?: 4 | 8;
  /**
   * Estimate of the remaining cost. `manhattan` overestimates with diagonals, so it is refused with
   * `connectivity: 8`. [default: 'octile' for 8-way, 'manhattan' for 4-way]
   */
  heuristic?: Heuristic;
  /** Replace the cell-centre waypoints with string-pulled corners (grid line of sight). [default: false] */
  smooth?: boolean;
  /**
   * Use jump point search when it applies (8-way on a grid whose costs are all 1): the same shortest lengths,
   * far fewer expanded nodes. The budget of `step` then counts expanded jump points. [default: true]
   */
  jump?: boolean;
  /**
   * Landmarks for a differential heuristic (ALT): exact distances from this many cells, computed on the first
   * search that asks for them and again after the grid changes (count + 1 Dijkstra passes over the grid, and
   * 8 × count bytes per cell). Much faster searches in mazes and winding levels; paths stay shortest. Meant for
   * grids that rarely change. 0 turns them off. [default: 0]
   */
  landmarks?: number;
}

const SQRT2 = Math.SQRT2;
/** Shared default, so a call without options allocates nothing. @internal */
export const DEFAULT_PATH_OPTIONS: Readonly<PathOptions> = Object.freeze({});
const HEURISTICS: readonly Heuristic[] = ['octile', 'manhattan', 'euclidean', 'none'];

/**
 * A reusable A* search over one grid. Its arrays are sized to the grid once; each search bumps a generation
 * stamp instead of clearing them.
 *
 * @example
 * const search = new PathSearch(grid);
 * search.start(0, 0, 40, 12);
 * // each frame:
 * if (search.step(2000) === SearchStatus.Found) search.writePath(path);
 */
export class PathSearch {
  readonly grid: Grid;
  /** Current state. */
  status: SearchStatus = SearchStatus.Idle;
  /** Nodes expanded since `start`. */
  expanded = 0;
  private readonly g: Float64Array;
  private readonly f: Float64Array;
  private readonly parent: Int32Array;
  private readonly stamp: Uint32Array;
  private readonly open: CellHeap;
  private gen = 0;
  private startCell = -1;
  private goalCell = -1;
  private gx = 0;
  private gy = 0;
  private eight = true;
  private heuristic = 0;
  private smooth = false;
  private jump = false;
  private version = -1;
  /** Landmark tables per connectivity ([4-way, 8-way]), kept across searches. */
  private readonly tables: (Landmarks | null)[] = [null, null];
  private lm: Landmarks | null = null;
  /** The goal's landmark distances, read once per search. */
  private goalLm = new Float64Array(0);

  constructor(grid: Grid) {
    this.grid = grid;
    const n = grid.walk.length;
    this.g = new Float64Array(n);
    this.f = new Float64Array(n);
    this.parent = new Int32Array(n);
    this.stamp = new Uint32Array(n);
    this.open = new CellHeap(n);
  }

  /**
   * Begins a search from cell (sx, sy) to cell (gx, gy). Returns `NoPath` at once, without expanding a node, when
   * either cell is blocked, off the grid, or the two lie in different connected components.
   * @throws RangeError for invalid options (a programming error, caught on the first call).
   */
  start(
    sx: number,
    sy: number,
    gx: number,
    gy: number,
    options: PathOptions = DEFAULT_PATH_OPTIONS,
  ): SearchStatus {
    const connectivity = options.connectivity ?? 8;
    if (connectivity !== 4 && connectivity !== 8)
      throw new RangeError(`PathSearch: connectivity must be 4 or 8, got ${String(connectivity)}`);
    const heuristic = options.heuristic ?? (connectivity === 8 ? 'octile' : 'manhattan');
    const code = HEURISTICS.indexOf(heuristic);
    if (code < 0) throw new RangeError(`PathSearch: unknown heuristic "${String(heuristic)}"`);
    if (heuristic === 'manhattan' && connectivity === 8)
      throw new RangeError(
        'PathSearch: heuristic "manhattan" overestimates with connectivity 8; use "octile"',
      );
    this.eight = connectivity === 8;
    this.heuristic = code;
    this.smooth = options.smooth === true;
    this.jump = options.jump !== false && this.eight && this.grid.costlyCells === 0;
    const landmarks = options.landmarks ?? 0;
    if (!Number.isInteger(landmarks) || landmarks < 0 || landmarks > 32)
      throw new RangeError(`PathSearch: landmarks must be an integer in [0, 32], got ${landmarks}`);
    this.expanded = 0;
    this.open.size = 0;
    const grid = this.grid;
    this.version = grid.version;
    const sc = grid.componentOf(sx, sy);
    if (sc < 0 || sc !== grid.componentOf(gx, gy)) {
      this.startCell = this.goalCell = -1;
      this.status = SearchStatus.NoPath;
      return this.status;
    }
    this.gx = gx + 1;
    this.gy = gy + 1;
    this.startCell = (sy + 1) * grid.stride + sx + 1;
    this.goalCell = (gy + 1) * grid.stride + gx + 1;
    this.useLandmarks(landmarks);
    this.restart();
    return this.status;
  }

  /** Stops the current search; `step` then does nothing until the next `start`. */
  cancel(): void {
    if (this.status === SearchStatus.Running) this.status = SearchStatus.Cancelled;
    this.open.size = 0;
  }

  /**
   * Expands at most `budget` nodes. Returns `Running` when the budget ran out first. If the grid changed since
   * `start`, the search starts over on the new cells (a path from stale cells could cross a new wall).
   */
  step(budget = Number.POSITIVE_INFINITY): SearchStatus {
    if (this.status !== SearchStatus.Running) return this.status;
    if (this.grid.version !== this.version) {
      const sc = this.grid.stride;
      const s = this.startCell;
      const g = this.goalCell;
      return this.start((s % sc) - 1, ((s / sc) | 0) - 1, (g % sc) - 1, ((g / sc) | 0) - 1, this.options());
    }
    if (this.jump) return this.stepJump(budget);
    const { walk, cost, stride } = this.grid;
    const { g, stamp } = this;
    const closed = this.gen + 1;
    const goal = this.goalCell;
    const eight = this.eight;
    let left = budget;
    while (this.open.size > 0) {
      if (left <= 0) return SearchStatus.Running;
      const cur = this.open.pop();
      stamp[cur] = closed;
      if (cur === goal) {
        this.status = SearchStatus.Found;
        return this.status;
      }
      left--;
      this.expanded++;
      const gc = g[cur]!;
      const w = cur - 1;
      const e = cur + 1;
      const n = cur - stride;
      const s = cur + stride;
      const ww = walk[w] === 1;
      const we = walk[e] === 1;
      const wn = walk[n] === 1;
      const ws = walk[s] === 1;
      if (ww) this.relax(w, gc + cost[w]!, cur);
      if (we) this.relax(e, gc + cost[e]!, cur);
      if (wn) this.relax(n, gc + cost[n]!, cur);
      if (ws) this.relax(s, gc + cost[s]!, cur);
      if (eight) {
        // A diagonal step needs both straight neighbours open: no corner cutting.
        if (wn && ww && walk[n - 1] === 1) this.relax(n - 1, gc + SQRT2 * cost[n - 1]!, cur);
        if (wn && we && walk[n + 1] === 1) this.relax(n + 1, gc + SQRT2 * cost[n + 1]!, cur);
        if (ws && ww && walk[s - 1] === 1) this.relax(s - 1, gc + SQRT2 * cost[s - 1]!, cur);
        if (ws && we && walk[s + 1] === 1) this.relax(s + 1, gc + SQRT2 * cost[s + 1]!, cur);
      }
    }
    this.status = SearchStatus.NoPath;
    return this.status;
  }

  /**
   * Writes the found path into `out` (cells, cost and waypoints), or clears `out` when there is none.
   * Allocates only if `out` must grow.
   */
  writePath(out: GridPath): GridPath {
    out.clear();
    if (this.status !== SearchStatus.Found) return out;
    const { parent } = this;
    const grid = this.grid;
    const { stride, width } = grid;
    // Parents are neighbours for A* and whole straight or diagonal runs for jump search: walk each run cell by cell.
    let n = 1;
    for (let c = this.goalCell; c !== this.startCell; c = parent[c]!) {
      const p = parent[c]!;
      const dy = Math.abs(((c / stride) | 0) - ((p / stride) | 0));
      const dx = Math.abs((c % stride) - (p % stride));
      n += Math.max(dx, dy);
    }
    out.reserve(n);
    const cells = out.cells;
    let i = n - 1;
    // padded index → public index: (row − 1) × width + (column − 1)
    cells[i] = (((this.goalCell / stride) | 0) - 1) * width + (this.goalCell % stride) - 1;
    for (let c = this.goalCell; c !== this.startCell; ) {
      const p = parent[c]!;
      const sy = Math.sign(((p / stride) | 0) - ((c / stride) | 0));
      const sx = Math.sign((p % stride) - (c % stride));
      const step = sx + sy * stride;
      for (let k = c + step; ; k += step) {
        cells[--i] = (((k / stride) | 0) - 1) * width + (k % stride) - 1;
        if (k === p) break;
      }
      c = p;
    }
    out.found = true;
    out.length = n;
    out.cost = this.g[this.goalCell]!;
    if (this.smooth) smoothPath(grid, out);
    else {
      const half = 0.5 * grid.cellSize;
      for (let k = 0; k < n; k++) {
        const c = out.cells[k]!;
        const y = (c / width) | 0;
        out.waypoints[k * 2] = grid.originX + (c - y * width) * grid.cellSize + half;
        out.waypoints[k * 2 + 1] = grid.originY + y * grid.cellSize + half;
      }
      out.waypointCount = n;
    }
    return out;
  }

  /** The expansion loop of jump point search (8-way, unit costs). */
  private stepJump(budget: number): SearchStatus {
    const stride = this.grid.stride;
    const { stamp, parent } = this;
    const closed = this.gen + 1;
    const goal = this.goalCell;
    let left = budget;
    while (this.open.size > 0) {
      if (left <= 0) return SearchStatus.Running;
      const cur = this.open.pop();
      stamp[cur] = closed;
      if (cur === goal) {
        this.status = SearchStatus.Found;
        return this.status;
      }
      left--;
      this.expanded++;
      const p = parent[cur]!;
      if (p === cur) {
        // the start: every direction
        this.jumpFrom(cur, 1, 0);
        this.jumpFrom(cur, -1, 0);
        this.jumpFrom(cur, 0, stride);
        this.jumpFrom(cur, 0, -stride);
        this.jumpFrom(cur, 1, stride);
        this.jumpFrom(cur, -1, stride);
        this.jumpFrom(cur, 1, -stride);
        this.jumpFrom(cur, -1, -stride);
        continue;
      }
      // Direction of travel into cur; only its natural and possibly forced neighbours are scanned.
      const cy = (cur / stride) | 0;
      const py = (p / stride) | 0;
      const dx = Math.sign(cur - cy * stride - (p - py * stride));
      const dy = Math.sign(cy - py) * stride;
      if (dx !== 0 && dy !== 0) {
        this.jumpFrom(cur, dx, 0);
        this.jumpFrom(cur, 0, dy);
        this.jumpFrom(cur, dx, dy);
      } else if (dx !== 0) {
        this.jumpFrom(cur, dx, 0);
        this.jumpFrom(cur, 0, stride);
        this.jumpFrom(cur, 0, -stride);
        this.jumpFrom(cur, dx, stride);
        this.jumpFrom(cur, dx, -stride);
      } else {
        this.jumpFrom(cur, 0, dy);
        this.jumpFrom(cur, 1, 0);
        this.jumpFrom(cur, -1, 0);
        this.jumpFrom(cur, 1, dy);
        this.jumpFrom(cur, -1, dy);
      }
    }
    this.status = SearchStatus.NoPath;
    return this.status;
  }

  /** Scans from `cur` by offset dx + dy and relaxes the jump point found, if any. */
  private jumpFrom(cur: number, dx: number, dy: number): void {
    const { walk, stride } = this.grid;
    const goal = this.goalCell;
    let j: number;
    if (dx === 0) j = jumpStraight(walk, cur, dy, 1, goal);
    else if (dy === 0) j = jumpStraight(walk, cur, dx, stride, goal);
    else j = jumpDiagonal(walk, cur, dx, dy, stride, goal);
    if (j < 0) return;
    const steps = (j - cur) / (dx + dy);
    this.relax(j, this.g[cur]! + (dx !== 0 && dy !== 0 ? steps * SQRT2 : steps), cur);
  }

  private options(): PathOptions {
    return {
      connectivity: this.eight ? 8 : 4,
      heuristic: HEURISTICS[this.heuristic],
      smooth: this.smooth,
      jump: this.jump,
      landmarks: this.lm?.count ?? 0,
    };
  }

  private useLandmarks(count: number): void {
    this.lm = null;
    if (count === 0) return;
    const slot = this.eight ? 1 : 0;
    let table = this.tables[slot]!;
    if (table === null || table.count !== count || table.version !== this.grid.version) {
      table = new Landmarks(this.grid, count, this.eight);
      this.tables[slot] = table;
    }
    this.lm = table;
    if (this.goalLm.length !== count) this.goalLm = new Float64Array(count);
    this.goalLm.set(table.dist.subarray(this.goalCell * count, this.goalCell * count + count));
  }

  private restart(): void {
    // Two stamps per generation: gen = open (seen), gen + 1 = closed. Wrap-around clears once per 2³¹ searches.
    this.gen += 2;
    if (this.gen >= 0xfffffff0) {
      this.stamp.fill(0);
      this.gen = 2;
    }
    const s = this.startCell;
    this.stamp[s] = this.gen;
    this.g[s] = 0;
    this.f[s] = this.h(s);
    this.parent[s] = s;
    this.open.size = 0;
    this.open.push(s, this.f[s]!, 0);
    this.status = SearchStatus.Running;
  }

  private h(c: number): number {
    const stride = this.grid.stride;
    const y = (c / stride) | 0;
    const dx = Math.abs(c - y * stride - this.gx);
    const dy = Math.abs(y - this.gy);
    let h: number;
    switch (this.heuristic) {
      case 0: // octile: min(dx, dy) diagonal steps of √2, the rest straight
        h = dx + dy + (SQRT2 - 2) * Math.min(dx, dy);
        break;
      case 1:
        h = dx + dy;
        break;
      case 2:
        h = Math.sqrt(dx * dx + dy * dy);
        break;
      default:
        h = 0;
    }
    const lm = this.lm;
    if (lm !== null) {
      // max over landmarks of |d(L, goal) − d(L, c)|; NaN (both unreachable from L) never wins a comparison
      const k = lm.count;
      const dist = lm.dist;
      const goal = this.goalLm;
      for (let i = 0, j = c * k; i < k; i++, j++) {
        const d = Math.abs(goal[i]! - dist[j]!);
        if (d > h) h = d;
      }
    }
    return h;
  }

  private relax(c: number, ng: number, from: number): void {
    const st = this.stamp[c]!;
    const gen = this.gen;
    if (st === gen) {
      const old = this.g[c]!;
      if (ng >= old) return;
      const f = this.f[c]! - (old - ng);
      this.g[c] = ng;
      this.f[c] = f;
      this.parent[c] = from;
      this.open.decrease(c, f, ng);
    } else if (st !== gen + 1) {
      const f = ng + this.h(c);
      this.stamp[c] = gen;
      this.g[c] = ng;
      this.f[c] = f;
      this.parent[c] = from;
      this.open.push(c, f, ng);
    }
  }
}
