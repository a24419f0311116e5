/**
 * IK solvers: ns per solve, iterations to converge and bytes allocated per solve.
 *
 * Inputs (seeded, the same every run):
 * - chains of equal 1-unit bones; "limited" chains hold bone 0 within ±π/2 of the base angle and every other
 *   joint within ±0.8 rad of its parent;
 * - cold: each solve starts from the straight rest pose (copied back with `Float64Array.set`, ~10 ns, inside
 *   the timing) toward a random target, uniform in direction, at 0.1–0.9 × reach from the root;
 * - warm: the chain keeps its pose from the previous solve while the target walks 2% of the reach per solve
 *   (a random walk held within 0.2–0.8 × reach);
 * - default options (10 iterations, tolerance 0.001 × reach, CCD velocity 1) unless the case says otherwise.
 */
import { Chain } from '../src/ik/Chain';
import { solveCcd } from '../src/ik/solveCcd';
import { solveFabrik } from '../src/ik/solveFabrik';
import { solveTwoBone } from '../src/ik/solveTwoBone';
import { mulberry32 } from '../src/math/random';
import type { Vec2Like } from '../src/math/Vec2';
import { bytesPerOp, type Report, time } from './harness.ts';

const TARGETS = 4096;
// Fixed batch sizes (about 5 ms a sample on an idle core) rather than calibrated ones, so that a busy machine
// during calibration cannot leave tiny batches dominated by the timer's own cost.
const FAST = { opsPerRun: 200_000, runs: 31 };
const WARM = { opsPerRun: 20_000, runs: 31 };
const COLD = { opsPerRun: 4_000, runs: 31 };

function makeChain(bones: number, limited: boolean): Chain {
  const lengths = new Array<number>(bones).fill(1);
  const limits = limited
    ? lengths.map((_, i) => (i === 0 ? { min: -Math.PI / 2, max: Math.PI / 2 } : { min: -0.8, max: 0.8 }))
    : undefined;
  return new Chain({ root: { x: 0, y: 0 }, lengths, limits });
}

function coldTargets(reach: number, seed: number): Vec2Like[] {
  const random = mulberry32(seed);
  const out: Vec2Like[] = [];
  for (let i = 0; i < TARGETS; i++) {
    const a = random() * 2 * Math.PI;
    const r = (0.1 + 0.8 * random()) * reach;
    out.push({ x: r * Math.cos(a), y: r * Math.sin(a) });
  }
  return out;
}

/** A walk of steps of 2% of the reach, reflected back into 0.2–0.8 × reach; read forward then backward. */
function walkTargets(reach: number, seed: number): Vec2Like[] {
  const random = mulberry32(seed);
  const out: Vec2Like[] = [{ x: 0.5 * reach, y: 0.1 * reach }];
  for (let i = 1; i < TARGETS; i++) {
    const p = out[i - 1]!;
    for (;;) {
      const a = random() * 2 * Math.PI;
      const x = p.x + 0.02 * reach * Math.cos(a);
      const y = p.y + 0.02 * reach * Math.sin(a);
      const r = Math.hypot(x, y);
      if (r >= 0.2 * reach && r <= 0.8 * reach) {
        out.push({ x, y });
        break;
      }
    }
  }
  return out;
}

/** Index into a walk that runs forward then backward, so consecutive calls are always 2% apart. */
const pingPong = (k: number) => {
  const m = k % (2 * TARGETS);
  return m < TARGETS ? m : 2 * TARGETS - 1 - m;
};

type Solve = typeof solveFabrik;

export default function (report: Report): void {
  // Two-bone: analytic, so warm and cold are the same.
  {
    const chain = makeChain(2, false);
    const targets = coldTargets(chain.reach, 1);
    const solve = (i: number) => {
      solveTwoBone(chain, targets[i & (TARGETS - 1)]!);
    };
    report.add('ik/two-bone', 'ns/op', time(solve, FAST), { goal: '≤ 25 ns', met: (m) => m <= 25 });
    const limitedChain = new Chain({
      root: { x: 0, y: 0 },
      lengths: [1, 1],
      limits: [
        { min: -2, max: 2 },
        { min: 0, max: 2.6 },
      ],
    });
    report.add(
      'ik/two-bone limited',
      'ns/op',
      time((i) => {
        solveTwoBone(limitedChain, targets[i & (TARGETS - 1)]!);
      }, FAST),
    );
    report.add('ik/two-bone alloc', 'bytes/op', [bytesPerOp(solve, 100_000)], {
      goal: '0',
      met: (m) => m < 1,
    });
  }

  for (const [label, solver] of [
    ['fabrik', solveFabrik],
    ['ccd', solveCcd],
  ] as [string, Solve][]) {
    for (const bones of [5, 10]) {
      for (const limited of [false, true]) {
        const name = `ik/${label} ${bones} bones${limited ? ' limited' : ''}`;
        const chain = makeChain(bones, limited);
        const straightX = chain.xs.slice();
        const straightY = chain.ys.slice();
        const cold = coldTargets(chain.reach, 7 + bones);
        const walk = walkTargets(chain.reach, 11 + bones);
        const coldSolve = (i: number) => {
          chain.xs.set(straightX);
          chain.ys.set(straightY);
          solver(chain, cold[i & (TARGETS - 1)]!);
        };
        const warmSolve = (i: number) => {
          solver(chain, walk[pingPong(i)]!);
        };
        const goal = bones === 10 && !limited;
        const coldGoal = goal && label === 'fabrik';
        report.add(`${name} cold`, 'ns/op', time(coldSolve, COLD));
        solver(chain, walk[0]!, { iterations: 100 });
        const warmGoal = label === 'fabrik' ? 600 : 3000;
        report.add(
          `${name} warm`,
          'ns/op',
          time(warmSolve, WARM),
          goal ? { goal: `≤ ${warmGoal} ns`, met: (m) => m <= warmGoal } : {},
        );

        // Iterations to converge (cap 100, so the count is the solver's, not the default cap's), as means of
        // 25 batches of 160 solves; the share reached goes with it.
        const options = { iterations: 100 };
        const batchMeans = (warm: boolean) => {
          const means: number[] = [];
          let reached = 0;
          let k = 0;
          for (let b = 0; b < 25; b++) {
            let sum = 0;
            for (let j = 0; j < 160; j++, k++) {
              if (!warm) {
                chain.xs.set(straightX);
                chain.ys.set(straightY);
              }
              const r = solver(chain, warm ? walk[pingPong(k)]! : cold[k & (TARGETS - 1)]!, options);
              sum += r.iterations;
              if (r.reached) reached++;
            }
            means.push(sum / 160);
          }
          return { means, reached: reached / (25 * 160) };
        };
        const c = batchMeans(false);
        report.add(
          `${name} cold iterations (${(c.reached * 100).toFixed(0)}% reached)`,
          'iterations',
          c.means,
          coldGoal ? { goal: '≤ 8', met: (m) => m <= 8 } : {},
        );
        solver(chain, walk[0]!, options);
        const w = batchMeans(true);
        report.add(
          `${name} warm iterations (${(w.reached * 100).toFixed(0)}% reached)`,
          'iterations',
          w.means,
        );
        if (bones === 10) {
          report.add(`${name} warm alloc`, 'bytes/op', [bytesPerOp(warmSolve, 100_000)], {
            goal: '0',
            met: (m) => m < 1,
          });
        }
      }
    }
  }

  // Options that cost more: a weight below 1 (blend by angle) and CCD's velocity below 1 (partial turns).
  {
    const chain = makeChain(10, false);
    const walk = walkTargets(chain.reach, 21);
    const half = { weight: 0.5 };
    solveFabrik(chain, walk[0]!, { iterations: 100 });
    const blended = (i: number) => {
      solveFabrik(chain, walk[pingPong(i)]!, half);
    };
    report.add('ik/fabrik 10 bones warm weight 0.5', 'ns/op', time(blended, WARM));
    report.add('ik/fabrik 10 bones warm weight 0.5 alloc', 'bytes/op', [bytesPerOp(blended, 100_000)], {
      goal: '0',
      met: (m) => m < 1,
    });
    const slow = { velocity: 0.5 };
    solveCcd(chain, walk[0]!, { iterations: 100 });
    report.add(
      'ik/ccd 10 bones warm velocity 0.5',
      'ns/op',
      time((i) => {
        solveCcd(chain, walk[pingPong(i)]!, slow);
      }, WARM),
    );
  }
}
