/**
 * A small benchmark harness: repeated timed runs, medians, peers measured beside us in the same process, and
 * allocation per operation read from the V8 heap. Run through `npm run bench` (Node with `--expose-gc`).
 */
import { writeFileSync } from 'node:fs';

/** One row of `bench-results.json`. */
export interface BenchEntry {
  /** Suite and case, e.g. `ik/fabrik 10 bones warm`. */
  name: string;
  /** Unit of median/min/max, e.g. `ns/op`, `ms/frame`, `iterations`, `bytes/op`. */
  unit: string;
  median: number;
  min: number;
  max: number;
  /** Number of samples the figures come from. */
  runs: number;
  /** Peer library measured in the same process on the same input, when there is one. */
  peer?: string;
  peerMedian?: number;
  /** `peerMedian / median`: above 1 means we are faster (or smaller) by that factor. */
  ratio?: number;
  /** The goal from the issue, as text (for example `≤ 25 ns`), and whether this run met it. */
  goal?: string;
  met?: boolean;
}

export interface Stats {
  median: number;
  min: number;
  max: number;
  runs: number;
}

export function stats(samples: readonly number[]): Stats {
  if (samples.length === 0) throw new Error('stats: no samples');
  const s = [...samples].sort((a, b) => a - b);
  const mid = s.length >> 1;
  const median = s.length % 2 === 1 ? s[mid]! : (s[mid - 1]! + s[mid]!) / 2;
  return { median, min: s[0]!, max: s[s.length - 1]!, runs: s.length };
}

export interface TimeOptions {
  /** Timed samples to take. [default: 25] */
  runs?: number;
  /** Calls of `fn` per sample; the sample is the mean time per call. [default: chosen so a sample ≈ 5 ms] */
  opsPerRun?: number;
  /** Untimed warm-up calls, so the JIT has settled. [default: opsPerRun × 3] */
  warmup?: number;
  /** Called before each sample, outside the timing (reset state, pick the next input). */
  setup?: () => void;
  /** Unit of the returned samples. [default: 'ns'] */
  unit?: 'ns' | 'us' | 'ms';
}

const unitScale = { ns: 1, us: 1e-3, ms: 1e-6 } as const;

/** Times `fn` and returns per-call samples (ns unless `unit` says otherwise). `fn(i)` gets the call index. */
export function time(fn: (i: number) => void, options: TimeOptions = {}): number[] {
  const runs = options.runs ?? 25;
  let ops = options.opsPerRun ?? 0;
  if (ops <= 0) {
    // Calibrate: grow the batch until one batch takes about 5 ms.
    ops = 1;
    for (;;) {
      const t0 = process.hrtime.bigint();
      for (let i = 0; i < ops; i++) fn(i);
      const ns = Number(process.hrtime.bigint() - t0);
      if (ns > 5e6 || ops > 1 << 24) break;
      ops *= 2;
    }
  }
  const warm = options.warmup ?? ops * 3;
  for (let i = 0; i < warm; i++) fn(i);
  const scale = unitScale[options.unit ?? 'ns'];
  const out: number[] = [];
  let k = 0;
  for (let r = 0; r < runs; r++) {
    options.setup?.();
    const t0 = process.hrtime.bigint();
    for (let i = 0; i < ops; i++) fn(k++);
    const ns = Number(process.hrtime.bigint() - t0);
    out.push((ns / ops) * scale);
  }
  return out;
}

declare const gc: (() => void) | undefined;

/**
 * Bytes allocated per call of `fn`, read as the growth of the V8 heap over `ops` calls after a full GC. With
 * `ops` small enough that no scavenge runs in between, any allocation shows; 0 means none measurable.
 */
export function bytesPerOp(fn: (i: number) => void, ops = 10_000): number {
  for (let i = 0; i < Math.min(ops, 1000); i++) fn(i);
  const collect = typeof gc === 'function' ? gc : undefined;
  const samples: number[] = [];
  for (let r = 0; r < 5; r++) {
    collect?.();
    const before = process.memoryUsage().heapUsed;
    for (let i = 0; i < ops; i++) fn(i);
    const after = process.memoryUsage().heapUsed;
    samples.push(Math.max(0, after - before) / ops);
  }
  // The smallest sample is the one least disturbed by the harness's own bookkeeping.
  return Math.min(...samples);
}

/** Collects entries from every suite, prints them as a table and writes `bench-results.json`. */
export class Report {
  readonly entries: BenchEntry[] = [];

  /** Adds a case from raw samples, with an optional peer measured on the same input and a goal. */
  add(
    name: string,
    unit: string,
    samples: readonly number[],
    extra: {
      peer?: string;
      peerSamples?: readonly number[];
      goal?: string;
      met?: (median: number) => boolean;
    } = {},
  ): BenchEntry {
    const s = stats(samples);
    const entry: BenchEntry = { name, unit, ...s };
    if (extra.peer && extra.peerSamples) {
      const p = stats(extra.peerSamples);
      entry.peer = extra.peer;
      entry.peerMedian = p.median;
      entry.ratio = p.median / s.median;
    }
    if (extra.goal) entry.goal = extra.goal;
    if (extra.met) entry.met = extra.met(s.median);
    this.entries.push(entry);
    return entry;
  }

  print(): void {
    const fmt = (v: number | undefined) =>
      v === undefined
        ? ''
        : Math.abs(v) >= 100
          ? v.toFixed(0)
          : Math.abs(v) >= 1
            ? v.toFixed(2)
            : v.toPrecision(3);
    const rows = this.entries.map((e) => [
      e.name,
      e.unit,
      fmt(e.median),
      fmt(e.min),
      fmt(e.max),
      String(e.runs),
      e.peer ?? '',
      fmt(e.peerMedian),
      e.ratio === undefined ? '' : `${e.ratio.toFixed(2)}×`,
      e.goal ? `${e.goal} ${e.met === undefined ? '' : e.met ? 'ok' : 'MISSED'}` : '',
    ]);
    const head = ['case', 'unit', 'median', 'min', 'max', 'runs', 'peer', 'peer median', 'ratio', 'goal'];
    const widths = head.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i]!.length)));
    const line = (r: string[]) =>
      r.map((c, i) => (i >= 2 && i <= 5 ? c.padStart(widths[i]!) : c.padEnd(widths[i]!))).join('  ');
    console.log(line(head));
    console.log(widths.map((w) => '-'.repeat(w)).join('  '));
    for (const r of rows) console.log(line(r));
  }

  write(path: string): void {
    writeFileSync(
      path,
      `${JSON.stringify({ date: new Date().toISOString(), node: process.version, entries: this.entries }, null, 2)}\n`,
    );
  }
}

/** A bench suite: a module under `bench/` named `*.bench.ts` whose default export adds entries to the report. */
export type Suite = (report: Report) => void | Promise<void>;
