/**
 * procanim/ai against peers in the same process: A* (PathFinding.js with the grid clone it needs per search,
 * easystarjs, l1-path-finder) on random and maze grids, and a ~20-node behaviour tree against mistreevous.
 */
import { createRequire } from 'node:module';
import { BehaviourTree as MistreevousTree, State as MState } from 'mistreevous';
import { buildTree } from '../src/ai/bt/buildTree';
import { Status } from '../src/ai/bt/Status';
import { findPath } from '../src/ai/findPath';
import { Grid } from '../src/ai/Grid';
import { GridPath } from '../src/ai/GridPath';
import { mulberry32 } from '../src/math/random';
import { bytesPerOp, type Report, time } from './harness.ts';

const require = createRequire(import.meta.url);

interface PfGrid {
  clone(): PfGrid;
}
interface PfModule {
  Grid: new (w: number, h: number, matrix: number[][]) => PfGrid;
  AStarFinder: new (
    opt: object,
  ) => { findPath(sx: number, sy: number, gx: number, gy: number, g: PfGrid): number[][] };
  DiagonalMovement: { OnlyWhenNoObstacles: number };
}
interface EasyStar {
  setGrid(g: number[][]): void;
  setAcceptableTiles(t: number[]): void;
  enableSync(): void;
  enableDiagonals(): void;
  disableCornerCutting(): void;
  findPath(
    sx: number,
    sy: number,
    gx: number,
    gy: number,
    cb: (p: { x: number; y: number }[] | null) => void,
  ): number;
  calculate(): void;
}
type L1Planner = { search(tx: number, ty: number, sx: number, sy: number, out?: number[]): number };

const PF = require('pathfinding') as PfModule;
const EasyStarJs = (require('easystarjs') as { js: new () => EasyStar }).js;
const createPlanner = require('l1-path-finder') as (grid: unknown) => L1Planner;
const ndarray = require('ndarray') as (data: Uint8Array, shape: number[]) => unknown;

interface Case {
  name: string;
  width: number;
  height: number;
  tiles: Uint8Array;
}

function randomTiles(w: number, h: number, seed: number): Uint8Array {
  const random = mulberry32(seed);
  const t = new Uint8Array(w * h);
  for (let i = 0; i < t.length; i++) t[i] = random() < 0.25 ? 1 : 0;
  return t;
}

/** Recursive-backtracker maze with corridors on even cells (1 = wall), built iteratively. */
function mazeTiles(w: number, h: number, seed: number): Uint8Array {
  const random = mulberry32(seed);
  const t = new Uint8Array(w * h).fill(1);
  const stack = new Int32Array(w * h);
  let top = 0;
  stack[top++] = 0;
  t[0] = 0;
  const d = [2, 0, -2, 0, 0, 2, 0, -2];
  const opts = [0, 0, 0, 0];
  while (top > 0) {
    const c = stack[top - 1]!;
    const x = c % w;
    const y = (c / w) | 0;
    let n = 0;
    for (let k = 0; k < 4; k++) {
      const nx = x + d[k * 2]!;
      const ny = y + d[k * 2 + 1]!;
      if (nx >= 0 && ny >= 0 && nx < w && ny < h && t[ny * w + nx] === 1) opts[n++] = k;
    }
    if (n === 0) {
      top--;
      continue;
    }
    const k = opts[Math.floor(random() * n)]!;
    const nx = x + d[k * 2]!;
    const ny = y + d[k * 2 + 1]!;
    t[((y + ny) / 2) * w + (x + nx) / 2] = 0;
    t[ny * w + nx] = 0;
    stack[top++] = ny * w + nx;
  }
  // Knock out 5% of the remaining walls so there are loops (a perfect maze has one path, trivial for A*).
  for (let i = 0; i < t.length; i++) if (t[i] === 1 && random() < 0.05) t[i] = 0;
  return t;
}

/** `count` seeded start/goal pairs in the same connected component (so every search has a path). */
function pairs(grid: Grid, count: number, seed: number): Int32Array {
  const random = mulberry32(seed);
  const out = new Int32Array(count * 4);
  for (let i = 0; i < count; ) {
    const sx = Math.floor(random() * grid.width);
    const sy = Math.floor(random() * grid.height);
    const gx = Math.floor(random() * grid.width);
    const gy = Math.floor(random() * grid.height);
    const c = grid.componentOf(sx, sy);
    if (c < 0 || c !== grid.componentOf(gx, gy)) continue;
    out.set([sx, sy, gx, gy], i * 4);
    i++;
  }
  return out;
}

function matrix(c: Case): number[][] {
  const m: number[][] = [];
  for (let y = 0; y < c.height; y++) m.push(Array.from(c.tiles.subarray(y * c.width, (y + 1) * c.width)));
  return m;
}

/** Landmarks (differential heuristic) for our searches: precomputed once per grid, like l1's planner. */
const LANDMARKS = 8;

function pathCase(report: Report, c: Case): void {
  const n = 100;
  const grid = Grid.fromTiles(c.tiles, c.width, c.height);
  const p = pairs(grid, n, 7);
  const path = new GridPath(c.width * 4);
  const start = { x: 0, y: 0 };
  const goal = { x: 0, y: 0 };
  const ours = (i: number, connectivity: 4 | 8, landmarks = LANDMARKS) => {
    const k = (i % n) * 4;
    start.x = p[k]!;
    start.y = p[k + 1]!;
    goal.x = p[k + 2]!;
    goal.y = p[k + 3]!;
    findPath(grid, start, goal, { connectivity, landmarks }, path);
    if (!path.found) throw new Error('bench: pair without path');
  };
  const big = c.width * c.height > 300_000;
  const opts = { runs: n, opsPerRun: 1, warmup: 10, unit: 'ms' as const };
  // Landmark tables are built on the first search that asks (one per metric); timed apart, like l1's planner.
  const t0 = process.hrtime.bigint();
  ours(0, 8);
  ours(0, 4);
  const precompute = Number(process.hrtime.bigint() - t0) / 1e6;
  const ours8 = time((i) => ours(i, 8), opts);
  const ours4 = time((i) => ours(i, 4), opts);
  const plain8 = time((i) => ours(i, 8, 0), opts);

  // PathFinding.js mutates its grid during a search, so every search needs a fresh clone (timed: it is the cost).
  const pfRuns = big ? 8 : n;
  const pfGrid = new PF.Grid(c.width, c.height, matrix(c));
  const pf = new PF.AStarFinder({ diagonalMovement: PF.DiagonalMovement.OnlyWhenNoObstacles });
  const pfSamples = time(
    (i) => {
      const k = (i % n) * 4;
      pf.findPath(p[k]!, p[k + 1]!, p[k + 2]!, p[k + 3]!, pfGrid.clone());
    },
    { runs: pfRuns, opsPerRun: 1, warmup: 1, unit: 'ms' },
  );

  const es = new EasyStarJs();
  es.setGrid(matrix(c));
  es.setAcceptableTiles([0]);
  es.enableDiagonals();
  es.disableCornerCutting();
  es.enableSync();
  const esSamples = time(
    (i) => {
      const k = (i % n) * 4;
      es.findPath(p[k]!, p[k + 1]!, p[k + 2]!, p[k + 3]!, () => {});
      es.calculate();
    },
    { runs: pfRuns, opsPerRun: 1, warmup: 1, unit: 'ms' },
  );

  // l1-path-finder indexes (row, column) on an ndarray of shape [height, width]; its planner is built once.
  const t1 = process.hrtime.bigint();
  const planner = createPlanner(ndarray(c.tiles, [c.height, c.width]));
  const plannerMs = Number(process.hrtime.bigint() - t1) / 1e6;
  const l1Samples = time((i) => {
    const k = (i % n) * 4;
    planner.search(p[k + 3]!, p[k + 2]!, p[k + 1]!, p[k]!);
  }, opts);

  const name = `ai/A* ${c.name}`;
  const pfNote = pfRuns < n ? ` (${pfRuns} pairs)` : '';
  // Slow peers run the first pfRuns pairs only; compare against our times on the same pairs.
  const same8 = ours8.slice(0, pfRuns);
  report.add(`${name} 8-way${pfNote}`, 'ms/search', same8, {
    peer: 'PathFinding.js AStarFinder + clone',
    peerSamples: pfSamples,
    goal: '≥ 4× faster',
    met: (m) => stats(pfSamples) / m >= 4,
  });
  report.add(`${name} 8-way${pfNote}`, 'ms/search', same8, {
    peer: 'easystarjs 8-way',
    peerSamples: esSamples,
  });
  report.add(`${name} 8-way`, 'ms/search', ours8, {
    peer: 'l1-path-finder (4-way)',
    peerSamples: l1Samples,
    goal: 'within 2× of l1',
    met: (m) => stats(l1Samples) / m >= 0.5,
  });
  report.add(`${name} 4-way`, 'ms/search', ours4, { peer: 'l1-path-finder (4-way)', peerSamples: l1Samples });
  report.add(`${name} 8-way without landmarks`, 'ms/search', plain8, {
    peer: 'l1-path-finder (4-way)',
    peerSamples: l1Samples,
  });
  report.add(`${name} precompute (${LANDMARKS} landmarks × 2 metrics)`, 'ms', [precompute], {
    peer: 'l1-path-finder createPlanner',
    peerSamples: [plannerMs],
  });

  // Correctness beside speed: our 4-way lengths equal l1's; easystarjs's 8-way paths are longer than ours.
  let worst = 0;
  for (let i = 0; i < n; i++) {
    const k = i * 4;
    ours(i, 4);
    const l1 = planner.search(p[k + 3]!, p[k + 2]!, p[k + 1]!, p[k]!);
    if (Math.abs(l1 - path.cost) > 1e-9)
      throw new Error(`bench: 4-way length ${path.cost} differs from l1 ${l1}`);
    if (i >= 20) continue;
    ours(i, 8);
    let len = 0;
    es.findPath(p[k]!, p[k + 1]!, p[k + 2]!, p[k + 3]!, (pts) => {
      for (let j = 1; pts && j < pts.length; j++)
        len += Math.hypot(pts[j]!.x - pts[j - 1]!.x, pts[j]!.y - pts[j - 1]!.y);
    });
    es.calculate();
    worst = Math.max(worst, len / path.cost - 1);
  }
  report.add(`${name} easystarjs 8-way excess length (worst of 20)`, '%', [worst * 100]);
}

function stats(samples: readonly number[]): number {
  const s = [...samples].sort((a, b) => a - b);
  return s[s.length >> 1]!;
}

export default function (report: Report): void {
  const cases: Case[] = [
    { name: '256×256 random 25%', width: 256, height: 256, tiles: randomTiles(256, 256, 1) },
    { name: '256×256 maze', width: 255, height: 255, tiles: mazeTiles(255, 255, 2) },
    { name: '1024×1024 random 25%', width: 1024, height: 1024, tiles: randomTiles(1024, 1024, 3) },
    { name: '1024×1024 maze', width: 1023, height: 1023, tiles: mazeTiles(1023, 1023, 4) },
  ];
  if (!process.env.BT_ONLY) for (const c of cases) pathCase(report, c);
  treeCase(report);
}

/**
 * The same 21-node tree in both libraries: alive? then a selector over chase / investigate / patrol / roam
 * branches. The world's answers cycle with the tick so every branch runs, some actions stay RUNNING a while.
 */
function treeCase(report: Report): void {
  let tick = 0;
  const world = {
    alive: () => true,
    seesPlayer: () => tick % 5 === 0,
    heardNoise: () => tick % 5 === 1,
    atNoise: () => tick % 10 === 1,
    hasPath: () => tick % 5 === 2,
    running: () => tick % 3 !== 0,
  };
  const mdsl = `root {
    sequence {
      condition [alive]
      selector {
        sequence { condition [seesPlayer] action [chase] }
        sequence { condition [heardNoise] flip { condition [atNoise] } action [moveToNoise] }
        sequence { condition [hasPath] action [followPath] succeed { action [look] } action [pickNext] }
        sequence { action [pickRandom] action [findPath] }
      }
    }
  }`;
  const ok = () => MState.SUCCEEDED;
  const agent = {
    ...world,
    chase: ok,
    moveToNoise: ok,
    followPath: () => (world.running() ? MState.RUNNING : MState.SUCCEEDED),
    look: () => MState.FAILED,
    pickNext: ok,
    pickRandom: ok,
    findPath: ok,
  };
  const theirs = new MistreevousTree(mdsl, agent);

  const cond = (name: string) => ({ type: 'Condition' as const, name });
  const act = (name: string) => ({ type: 'Action' as const, name });
  const done = () => Status.Success;
  const ours = buildTree(
    {
      type: 'Sequence',
      children: [
        cond('alive'),
        {
          type: 'Selector',
          children: [
            { type: 'Sequence', children: [cond('seesPlayer'), act('chase')] },
            {
              type: 'Sequence',
              children: [
                cond('heardNoise'),
                { type: 'Inverter', child: cond('atNoise') },
                act('moveToNoise'),
              ],
            },
            {
              type: 'Sequence',
              children: [
                cond('hasPath'),
                act('followPath'),
                { type: 'Succeeder', child: act('look') },
                act('pickNext'),
              ],
            },
            { type: 'Sequence', children: [act('pickRandom'), act('findPath')] },
          ],
        },
      ],
    },
    {
      conditions: world,
      actions: {
        chase: done,
        moveToNoise: done,
        followPath: () => (world.running() ? Status.Running : Status.Success),
        look: () => Status.Failure,
        pickNext: done,
        pickRandom: done,
        findPath: done,
      },
    },
  );
  if (ours.nodes.length !== 20) throw new Error(`bench: tree has ${ours.nodes.length} nodes`);
  const oursTick = () => {
    tick++;
    ours.tick(1 / 60);
  };
  const theirTick = () => {
    tick++;
    theirs.step();
  };
  const a = time(oursTick);
  const b = time(theirTick);
  report.add('ai/behaviour tree 20 nodes tick', 'ns/tick', a, {
    peer: 'mistreevous',
    peerSamples: b,
    goal: '≥ 3× faster',
    met: (m) => stats(b) / m >= 3,
  });
  // Settle the JIT first (its own compilation shows up as heap growth), then count over 100k ticks: a single
  // 16-byte object per tick would read as ≥ 16; what remains is the harness's noise floor.
  for (let i = 0; i < 200_000; i++) oursTick();
  let sink = 0;
  const floor = bytesPerOp(() => {
    sink++;
  }, 100_000);
  report.add('ai/behaviour tree 20 nodes tick', 'bytes/tick', [bytesPerOp(oursTick, 100_000)], {
    peer: 'mistreevous',
    peerSamples: [bytesPerOp(theirTick, 100_000)],
    goal: '0 (< 0.1 = noise)',
    met: (m) => m < 0.1,
  });
  report.add('ai/bench noise floor (empty function)', 'bytes/op', [floor + sink * 0]);
}
