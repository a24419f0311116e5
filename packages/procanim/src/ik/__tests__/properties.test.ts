import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Vec2Like } from '../../math/Vec2';
import { Chain, type ChainDef, type JointLimit } from '../Chain';
import type { IkResult } from '../IkResult';
import { solveCcd } from '../solveCcd';
import { solveFabrik } from '../solveFabrik';
import { solveTwoBone } from '../solveTwoBone';

type Solve = (chain: Chain, target: Vec2Like, options: Record<string, unknown>) => IkResult;
const solvers: Record<string, Solve> = {
  twoBone: (c, t, o) => solveTwoBone(c, t, o),
  fabrik: (c, t, o) => solveFabrik(c, t, o),
  ccd: (c, t, o) => solveCcd(c, t, o),
};

const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const limit: fc.Arbitrary<JointLimit | null> = fc.option(
  fc.tuple(angle, angle).map(([a, b]) => ({ min: Math.min(a, b), max: Math.max(a, b) })),
  { nil: null, freq: 2 },
);

/** A chain definition with 1..8 bones, random limits, a legal random start pose, base angle and facing. */
const problem = (opts: { bones?: [number, number]; limits?: boolean }) =>
  fc.integer({ min: opts.bones?.[0] ?? 1, max: opts.bones?.[1] ?? 8 }).chain((n) =>
    fc.record({
      lengths: fc.array(fc.double({ min: 0.1, max: 3, noNaN: true }), { minLength: n, maxLength: n }),
      limits: opts.limits === false ? fc.constant([]) : fc.array(limit, { minLength: n, maxLength: n }),
      pose: fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: n, maxLength: n }),
      root: fc.record({
        x: fc.double({ min: -10, max: 10, noNaN: true }),
        y: fc.double({ min: -10, max: 10, noNaN: true }),
      }),
      baseAngle: angle,
      mirrored: fc.boolean(),
      // The target, in polar form around the root, as a fraction of the reach.
      targetAngle: angle,
      targetDistance: fc.double({ min: 0, max: 2, noNaN: true }),
      weight: fc.oneof(fc.constant(1), fc.double({ min: 0, max: 1, noNaN: true })),
      flip: fc.boolean(),
      softness: fc.oneof(fc.constant(0), fc.double({ min: 0, max: 0.3, noNaN: true })),
      solver: fc.constantFrom('twoBone', 'fabrik', 'ccd'),
    }),
  );

type Problem = typeof problem extends (o: never) => fc.Arbitrary<infer P> ? P : never;

/** Local angles of a legal pose: pose[i] ∈ [0, 1] spread across each limit (or the whole circle). */
function legalAngles(p: Problem): number[] {
  return p.pose.map((u, i) => {
    const l = p.limits[i];
    return l ? l.min + (l.max - l.min) * u : -Math.PI + 2 * Math.PI * u;
  });
}

/** Another pose of the same chain, every joint kept 0.1 rad away from folding back (±π) onto its parent. */
function probePose(p: Problem): Problem {
  return { ...p, pose: p.pose.map((u) => 0.016 + 0.968 * ((u * 7.31) % 1)), limits: p.limits };
}

function build(p: Problem, mirrored = p.mirrored): Chain {
  const def: ChainDef = {
    root: p.root,
    lengths: p.lengths,
    limits: p.limits,
    baseAngle: p.baseAngle,
    mirrored,
  };
  const c = new Chain(def);
  c.setLocalAngles(legalAngles(p));
  return c;
}

function targetOf(c: Chain, p: Problem): Vec2Like {
  const r = p.targetDistance * c.reach;
  return { x: c.xs[0]! + r * Math.cos(p.targetAngle), y: c.ys[0]! + r * Math.sin(p.targetAngle) };
}

const options = (p: Problem) => ({ weight: p.weight, flip: p.flip, softness: p.softness, iterations: 20 });

function expectLengths(c: Chain): void {
  for (let i = 0; i < c.boneCount; i++) {
    const l = Math.hypot(c.xs[i + 1]! - c.xs[i]!, c.ys[i + 1]! - c.ys[i]!);
    expect(Math.abs(l - c.lengths[i]!)).toBeLessThanOrEqual(1e-9);
  }
}

describe('IK solver invariants (fast-check)', () => {
  it('keep bone lengths, the root and every limit, and never produce NaN', () => {
    fc.assert(
      fc.property(problem({}), (p) => {
        const c = build(p);
        const x0 = c.xs[0];
        const y0 = c.ys[0];
        const r = solvers[p.solver]!(c, targetOf(c, p), options(p));
        expect(r.solved).toBe(true);
        expect(Number.isFinite(r.error)).toBe(true);
        for (let i = 0; i <= c.boneCount; i++) {
          expect(Number.isFinite(c.xs[i]!) && Number.isFinite(c.ys[i]!)).toBe(true);
        }
        expect(c.xs[0]).toBe(x0);
        expect(c.ys[0]).toBe(y0);
        expectLengths(c);
        expect(c.withinLimits(1e-9)).toBe(true);
      }),
      { numRuns: 400 },
    );
  });

  it('keep lengths and limits over many frames of a moving target (warm starts)', () => {
    fc.assert(
      fc.property(problem({}), fc.double({ min: 0.01, max: 0.2, noNaN: true }), (p, step) => {
        const c = build(p);
        for (let f = 0; f < 30; f++) {
          const r = c.reach * p.targetDistance;
          const a = p.targetAngle + f * step;
          solvers[p.solver]!(c, { x: c.xs[0]! + r * Math.cos(a), y: c.ys[0]! + r * Math.sin(a) }, options(p));
        }
        expectLengths(c);
        expect(c.withinLimits(1e-9)).toBe(true);
      }),
      { numRuns: 100 },
    );
  });

  it('leave the pose untouched for NaN or infinite targets', () => {
    const bad = fc.constantFrom(Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY);
    fc.assert(
      fc.property(problem({}), bad, fc.boolean(), (p, v, onX) => {
        const c = build(p);
        const xs = [...c.xs];
        const ys = [...c.ys];
        const t = targetOf(c, p);
        const r = solvers[p.solver]!(c, onX ? { x: v, y: t.y } : { x: t.x, y: v }, options(p));
        expect(r.solved).toBe(false);
        expect([...c.xs]).toEqual(xs);
        expect([...c.ys]).toEqual(ys);
      }),
      { numRuns: 100 },
    );
  });

  it('solve the mirrored chain as the exact mirror image of the solution', () => {
    fc.assert(
      fc.property(problem({}), (p) => {
        // Mirror about x = 0, where reflecting is negating x: the mirrored inputs are then exact, and so must
        // the mirrored answer be (up to rounding that is the same on both sides).
        const q = { ...p, root: { x: 0, y: p.root.y } };
        const right = build(q, false);
        const left = build(q, false);
        left.setMirrored(true);
        const t = targetOf(right, q);
        const mx = 0;
        const a = solvers[q.solver]!(right, t, options(q));
        const b = solvers[q.solver]!(left, { x: mx - t.x, y: t.y }, options(q));
        expect(b.iterations).toBe(a.iterations);
        expect(Math.abs(b.error - a.error)).toBeLessThanOrEqual(1e-9);
        for (let i = 0; i <= right.boneCount; i++) {
          expect(Math.abs(left.xs[i]! - (mx - right.xs[i]!))).toBeLessThanOrEqual(1e-9);
          expect(Math.abs(left.ys[i]! - right.ys[i]!)).toBeLessThanOrEqual(1e-9);
        }
        for (let i = 0; i < right.boneCount; i++) {
          // Local angles agree on the circle (a fold of exactly π may read as −π on one side).
          const d = Math.abs(left.localAngle(i) - right.localAngle(i));
          expect(Math.min(d, 2 * Math.PI - d)).toBeLessThanOrEqual(1e-9);
        }
      }),
      { numRuns: 300 },
    );
  });

  // CCD is left out: on a zigzag of short bones or near the inner edge of the workspace it can need thousands
  // of iterations. What CCD guarantees, that no step moves the effector away, is the property below.
  it('reach every reachable target with an unlimited chain (FABRIK)', () => {
    fc.assert(
      fc.property(problem({ limits: false }), (p) => {
        // A reachable target: the effector of another random pose of the same chain.
        const probe = build(probePose(p));
        const target = probe.effector();
        const c = build(p);
        // Keep 2% of the reach away from the workspace's inner and outer edges, where both solvers slow to a
        // crawl (the chain must fold or stretch completely); the edges themselves are covered by unit tests.
        const longest = Math.max(...p.lengths);
        const inner = Math.max(0, 2 * longest - c.reach);
        const dist = Math.hypot(target.x - c.xs[0]!, target.y - c.ys[0]!);
        fc.pre(dist >= inner + 0.02 * c.reach && dist <= 0.98 * c.reach);
        const tolerance = c.reach * 1e-3;
        const r = solveFabrik(c, target, { tolerance, iterations: 1000 });
        expect(r.reached).toBe(true);
        expect(r.error).toBeLessThanOrEqual(tolerance);
      }),
      { numRuns: 200 },
    );
  });

  it('CCD never moves the effector away from the target, limits included', () => {
    fc.assert(
      fc.property(problem({}), fc.integer({ min: 1, max: 5 }), (p, iterations) => {
        const c = build(p);
        const t = targetOf(c, p);
        const before = Math.hypot(c.xs[c.boneCount]! - t.x, c.ys[c.boneCount]! - t.y);
        // The pose the solve starts from is the legal one (a hand-set pose is clamped first).
        const r = solveCcd(c, t, { iterations, velocity: p.weight === 1 ? 1 : 0.5 });
        expect(r.error).toBeLessThanOrEqual(before + 1e-9);
      }),
      { numRuns: 300 },
    );
  });

  it('reach every target that a legal two-bone pose reaches, limits included', () => {
    fc.assert(
      fc.property(problem({ bones: [2, 2] }), fc.boolean(), (p, flip) => {
        const probe = build(probePose(p));
        const c = build(p);
        const r = solveTwoBone(c, probe.effector(), { flip, tolerance: 1e-9 });
        expect(r.reached).toBe(true);
        expect(c.withinLimits(1e-9)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });
});
