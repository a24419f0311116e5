import { describe, expect, it } from 'vitest';
import { Chain, type ChainDef } from '../Chain';
import { solveFabrik } from '../solveFabrik';

const root = { x: 0, y: 0 };
const boneLength = (c: Chain, i: number) => Math.hypot(c.xs[i + 1]! - c.xs[i]!, c.ys[i + 1]! - c.ys[i]!);

describe('solveFabrik', () => {
  it('reaches a reachable target within tolerance and keeps lengths and the root', () => {
    const c = new Chain({ root: { x: 1, y: 2 }, lengths: [1, 0.5, 1.5, 1] });
    const r = solveFabrik(c, { x: 2.5, y: 3 }, { tolerance: 1e-6, iterations: 50 });
    expect(r.solved).toBe(true);
    expect(r.reached).toBe(true);
    expect(r.error).toBeLessThanOrEqual(1e-6);
    expect(r.iterations).toBeGreaterThan(0);
    expect(c.position(0)).toEqual({ x: 1, y: 2 });
    for (let i = 0; i < 4; i++) expect(boneLength(c, i)).toBeCloseTo(c.lengths[i]!, 12);
  });

  it('stops at the iteration cap and reports the remaining error', () => {
    const c = new Chain({ root, lengths: [1, 1, 1, 1, 1, 1] });
    const r = solveFabrik(c, { x: 0.3, y: 0.1 }, { iterations: 1, tolerance: 1e-12 });
    expect(r.iterations).toBe(1);
    expect(r.reached).toBe(false);
    expect(r.error).toBeCloseTo(Math.hypot(c.xs[6]! - 0.3, c.ys[6]! - 0.1), 12);
  });

  it('points the chain straight at an unreachable target', () => {
    const c = new Chain({ root, lengths: [1, 2, 1], restAngles: [0.5, -1, 1] });
    const r = solveFabrik(c, { x: 3, y: 4 });
    expect(r.reached).toBe(false);
    expect(r.error).toBeCloseTo(1, 12);
    for (let i = 0; i < 3; i++) expect(c.angle(i)).toBeCloseTo(Math.atan2(4, 3), 12);
  });

  it('aims as straight as the limits allow at an unreachable target', () => {
    const c = new Chain({ root, lengths: [1, 1, 1], limits: [{ min: -0.3, max: 0.3 }, null, null] });
    const r = solveFabrik(c, { x: 0, y: 10 });
    expect(c.localAngle(0)).toBeCloseTo(0.3, 9);
    expect(c.withinLimits()).toBe(true);
    // At least as close as the free bones pointing from the held one's end straight at the target.
    const greedy = Math.hypot(0 - Math.cos(0.3), 10 - Math.sin(0.3)) - 2;
    expect(r.error).toBeLessThanOrEqual(greedy + 1e-9);
    expect(r.reached).toBe(false);
  });

  it('converges in a few iterations from the previous pose (warm start)', () => {
    const c = new Chain({ root, lengths: Array(10).fill(1) });
    solveFabrik(c, { x: 4, y: 5 }, { iterations: 100 });
    let worst = 0;
    for (let k = 1; k <= 50; k++) {
      const a = k * 0.7;
      const r = solveFabrik(c, { x: 4 + 0.2 * Math.cos(a), y: 5 + 0.2 * Math.sin(a) });
      expect(r.reached).toBe(true);
      worst = Math.max(worst, r.iterations);
    }
    expect(worst).toBeLessThanOrEqual(3);
  });

  it('escapes the straight-chain trap: a target on the line of a straight chain', () => {
    for (const side of [false, true]) {
      const c = new Chain({ root, lengths: [1, 1, 1, 1], mirrored: side });
      // Straight along the base (mirrored: along −x), target half way along that line.
      const r = solveFabrik(c, { x: side ? -2 : 2, y: 0 }, { iterations: 50 });
      expect(r.reached).toBe(true);
    }
    const folded = new Chain({ root, lengths: [1, 1, 1], restAngles: [0, Math.PI, Math.PI] });
    expect(solveFabrik(folded, { x: 0.5, y: 0 }, { iterations: 50 }).reached).toBe(true);
  });

  it('does not move a chain whose effector is already on the target', () => {
    const c = new Chain({ root, lengths: [1, 1, 1], restAngles: [0.2, 0.4, -0.3] });
    const target = c.effector();
    const xs = [...c.xs];
    const r = solveFabrik(c, target);
    expect(r.iterations).toBe(0);
    expect([...c.xs]).toEqual(xs);
  });

  it('keeps every joint inside its limit during hard solves', () => {
    const def: ChainDef = {
      root,
      lengths: [1, 1, 1, 1, 1],
      limits: [
        { min: -0.5, max: 0.5 },
        { min: 0, max: 1 },
        { min: 0, max: 1 },
        { min: -0.2, max: 0.2 },
        null,
      ],
      baseAngle: 1,
    };
    const c = new Chain(def);
    for (const [x, y] of [
      [-3, 0],
      [0, -3],
      [1, 1],
      [0.2, 0.1],
      [-1, 4],
    ] as const) {
      solveFabrik(c, { x, y }, { iterations: 30 });
      expect(c.withinLimits(1e-9)).toBe(true);
      for (let i = 0; i < 5; i++) expect(boneLength(c, i)).toBeCloseTo(1, 12);
    }
  });

  it('reaches a target that the limits allow', () => {
    const limit = { min: 0, max: 0.8 };
    const c = new Chain({ root, lengths: [1, 1, 1, 1], limits: [limit, limit, limit, limit] });
    // The pose with every joint at 0.5 is legal; its effector is a reachable target.
    const probe = new Chain({ root, lengths: [1, 1, 1, 1], restAngles: [0.5, 0.5, 0.5, 0.5] });
    const r = solveFabrik(c, probe.effector(), { iterations: 100, tolerance: 1e-4 });
    expect(r.reached).toBe(true);
    expect(c.withinLimits()).toBe(true);
  });

  it('leaves the pose unchanged and reports unsolved for NaN or infinite targets', () => {
    const c = new Chain({ root, lengths: [1, 1, 1], restAngles: [0.3, 0.5, 0.1] });
    const xs = [...c.xs];
    for (const t of [
      { x: Number.NaN, y: 0 },
      { x: Number.NEGATIVE_INFINITY, y: 1 },
    ]) {
      const r = solveFabrik(c, t);
      expect(r).toEqual({ solved: false, reached: false, error: Number.POSITIVE_INFINITY, iterations: 0 });
      expect([...c.xs]).toEqual(xs);
    }
  });

  it('ignores NaN options and falls back to the defaults', () => {
    const c = new Chain({ root, lengths: [1, 1, 1] });
    const r = solveFabrik(
      c,
      { x: 1, y: 1 },
      { weight: Number.NaN, iterations: Number.NaN, tolerance: Number.NaN },
    );
    expect(r.reached).toBe(true);
    expect(r.error).toBeLessThanOrEqual(3e-3);
  });

  it('blends by weight: half a solve turns each joint half way', () => {
    const full = new Chain({ root, lengths: [1, 1, 1] });
    const half = new Chain({ root, lengths: [1, 1, 1] });
    solveFabrik(full, { x: 1, y: 2 });
    solveFabrik(half, { x: 1, y: 2 }, { weight: 0.5 });
    for (let i = 0; i < 3; i++) expect(half.localAngle(i)).toBeCloseTo(full.localAngle(i) / 2, 12);
    const untouched = new Chain({ root, lengths: [1, 1, 1] });
    solveFabrik(untouched, { x: 1, y: 2 }, { weight: 0 });
    expect(untouched.effector()).toEqual({ x: 3, y: 0 });
  });
});
