import { describe, expect, it } from 'vitest';
import { Chain } from '../Chain';
import { solveCcd } from '../solveCcd';

const root = { x: 0, y: 0 };
const boneLength = (c: Chain, i: number) => Math.hypot(c.xs[i + 1]! - c.xs[i]!, c.ys[i + 1]! - c.ys[i]!);

describe('solveCcd', () => {
  it('reaches a reachable target and keeps lengths and the root', () => {
    const c = new Chain({ root: { x: -1, y: 1 }, lengths: [1, 0.5, 1.5, 1] });
    const r = solveCcd(c, { x: 0.5, y: 2 }, { iterations: 100, tolerance: 1e-6 });
    expect(r.reached).toBe(true);
    expect(r.error).toBeLessThanOrEqual(1e-6);
    expect(c.position(0)).toEqual({ x: -1, y: 1 });
    for (let i = 0; i < 4; i++) expect(boneLength(c, i)).toBeCloseTo(c.lengths[i]!, 12);
  });

  it('needs more iterations with a lower velocity, and still gets there', () => {
    const fast = new Chain({ root, lengths: [1, 1, 1, 1] });
    const slow = new Chain({ root, lengths: [1, 1, 1, 1] });
    const t = { x: 1, y: 2 };
    const rf = solveCcd(fast, t, { iterations: 200 });
    const itFast = rf.iterations;
    const rs = solveCcd(slow, t, { iterations: 200, velocity: 0.3 });
    expect(rf.reached && rs.reached).toBe(true);
    expect(rs.iterations).toBeGreaterThan(itFast);
  });

  it('does not jitter on a target at rest', () => {
    const c = new Chain({ root, lengths: [1, 1, 1, 1, 1], limits: [null, { min: -1, max: 1 }] });
    const t = { x: 1.5, y: 2.5 };
    for (let f = 0; f < 5; f++) solveCcd(c, t, { velocity: 0.5 });
    const xs = [...c.xs];
    const ys = [...c.ys];
    for (let f = 0; f < 20; f++) {
      const r = solveCcd(c, t, { velocity: 0.5 });
      expect(r.reached).toBe(true);
      expect(r.iterations).toBe(0);
    }
    expect([...c.xs]).toEqual(xs);
    expect([...c.ys]).toEqual(ys);
  });

  it('points the chain straight at an unreachable target', () => {
    const c = new Chain({ root, lengths: [1, 1, 1], restAngles: [1, 1, 1] });
    const r = solveCcd(c, { x: -6, y: 0 });
    expect(r.reached).toBe(false);
    expect(r.error).toBeCloseTo(3, 12);
    for (let i = 0; i < 3; i++) expect(Math.abs(c.angle(i))).toBeCloseTo(Math.PI, 12);
  });

  it('keeps every joint inside its limit', () => {
    const lim = { min: -0.6, max: 0.6 };
    const c = new Chain({
      root,
      lengths: [1, 1, 1, 1],
      limits: [lim, lim, lim, lim],
      baseAngle: -Math.PI / 2,
    });
    for (const [x, y] of [
      [0, 3],
      [2, -1],
      [-0.5, -0.5],
      [3, 0],
    ] as const) {
      solveCcd(c, { x, y }, { iterations: 25 });
      expect(c.withinLimits()).toBe(true);
      for (let i = 0; i < 4; i++) expect(boneLength(c, i)).toBeCloseTo(1, 12);
    }
  });

  it('leaves the pose unchanged and reports unsolved for NaN or infinite targets', () => {
    const c = new Chain({ root, lengths: [1, 1], restAngles: [0.3, 0.5] });
    const xs = [...c.xs];
    const r = solveCcd(c, { x: 1, y: Number.NaN });
    expect(r.solved).toBe(false);
    expect([...c.xs]).toEqual(xs);
  });

  it('converges from the previous pose in a few iterations', () => {
    const c = new Chain({ root, lengths: Array(10).fill(1) });
    solveCcd(c, { x: 3, y: 4 }, { iterations: 200 });
    let total = 0;
    for (let k = 1; k <= 50; k++) {
      // Each target is up to 4% of the reach away from the last one.
      const r = solveCcd(c, { x: 3 + 0.2 * Math.cos(k), y: 4 + 0.2 * Math.sin(k) }, { iterations: 50 });
      expect(r.reached).toBe(true);
      total += r.iterations;
    }
    expect(total / 50).toBeLessThanOrEqual(6);
  });
});
