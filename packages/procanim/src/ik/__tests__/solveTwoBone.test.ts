import { describe, expect, it } from 'vitest';
import { Chain } from '../Chain';
import { createIkResult } from '../IkResult';
import { solveTwoBone } from '../solveTwoBone';

const root = { x: 0, y: 0 };
const boneLength = (c: Chain, i: number) => Math.hypot(c.xs[i + 1]! - c.xs[i]!, c.ys[i + 1]! - c.ys[i]!);

describe('solveTwoBone', () => {
  it('reaches a reachable target exactly, keeping bone lengths', () => {
    const c = new Chain({ root, lengths: [1, 1.5] });
    const r = solveTwoBone(c, { x: 1.2, y: 0.9 });
    expect(r).toBe(c.result);
    expect(r.solved).toBe(true);
    expect(r.reached).toBe(true);
    expect(r.error).toBeLessThan(1e-12);
    expect(r.iterations).toBe(1);
    expect(boneLength(c, 0)).toBeCloseTo(1, 12);
    expect(boneLength(c, 1)).toBeCloseTo(1.5, 12);
  });

  it('bends to the positive side by default and to the other side with flip', () => {
    const c = new Chain({ root, lengths: [1, 1] });
    solveTwoBone(c, { x: 1.5, y: 0 });
    expect(c.ys[1]).toBeGreaterThan(0);
    expect(c.localAngle(1)).toBeLessThan(0);
    solveTwoBone(c, { x: 1.5, y: 0 }, { flip: true });
    expect(c.ys[1]).toBeLessThan(0);
    expect(c.effector().x).toBeCloseTo(1.5, 12);
  });

  it('straightens toward an out-of-reach target and reports it unreached', () => {
    const c = new Chain({ root, lengths: [1, 1] });
    const r = solveTwoBone(c, { x: 0, y: 5 });
    expect(r.reached).toBe(false);
    expect(r.error).toBeCloseTo(3, 12);
    expect(c.xs[1]).toBeCloseTo(0, 12);
    expect(c.ys[1]).toBeCloseTo(1, 12);
    expect(c.ys[2]).toBeCloseTo(2, 12);
  });

  it('folds as far as it can toward a target inside the inner radius', () => {
    const c = new Chain({ root, lengths: [2, 1] });
    const r = solveTwoBone(c, { x: 0.2, y: 0 });
    expect(r.reached).toBe(false);
    expect(c.effector().x).toBeCloseTo(1, 12);
    expect(c.effector().y).toBeCloseTo(0, 12);
  });

  it('leaves the pose unchanged and reports unsolved for NaN or infinite targets', () => {
    const c = new Chain({ root, lengths: [1, 1], restAngles: [0.3, 0.5] });
    const xs = [...c.xs];
    const ys = [...c.ys];
    for (const t of [
      { x: Number.NaN, y: 0 },
      { x: 0, y: Number.POSITIVE_INFINITY },
    ]) {
      const r = solveTwoBone(c, t);
      expect(r.solved).toBe(false);
      expect(r.reached).toBe(false);
      expect([...c.xs]).toEqual(xs);
      expect([...c.ys]).toEqual(ys);
    }
  });

  it('hands chains of another bone count to FABRIK', () => {
    const c = new Chain({ root, lengths: [1, 1, 1] });
    const r = solveTwoBone(c, { x: 1, y: 1.5 });
    expect(r.solved).toBe(true);
    expect(r.reached).toBe(true);
  });

  it('writes into a caller-owned result', () => {
    const c = new Chain({ root, lengths: [1, 1] });
    const out = createIkResult();
    expect(solveTwoBone(c, { x: 1, y: 1 }, undefined, out)).toBe(out);
    expect(out.reached).toBe(true);
  });

  it('takes the other bend side when the middle joint limit forbids the asked one', () => {
    // The knee only bends toward positive local angles; unflipped the solve would bend it negative.
    const c = new Chain({ root, lengths: [1, 1], limits: [null, { min: 0, max: 2.8 }] });
    const r = solveTwoBone(c, { x: 1.2, y: 0.3 });
    expect(r.reached).toBe(true);
    expect(c.localAngle(1)).toBeGreaterThan(0);
    expect(c.withinLimits()).toBe(true);
  });

  it('keeps bone 0 in its limit and re-aims bone 1 at the target', () => {
    const c = new Chain({
      root,
      lengths: [1, 1],
      limits: [
        { min: -0.2, max: 0.2 },
        { min: -2.5, max: 2.5 },
      ],
    });
    solveTwoBone(c, { x: 0, y: 1.5 });
    expect(c.localAngle(0)).toBeCloseTo(0.2, 12);
    expect(c.withinLimits()).toBe(true);
    // Bone 1 points from the middle joint at the target.
    const ax = Math.atan2(1.5 - c.ys[1]!, 0 - c.xs[1]!);
    expect(c.angle(1)).toBeCloseTo(ax, 12);
  });

  it('solves a mirrored chain as the mirror image, bend side and limits included', () => {
    const def = {
      root: { x: 1, y: 0 },
      lengths: [1, 0.8],
      limits: [
        { min: -1, max: 0.4 },
        { min: 0.1, max: 2.5 },
      ],
      baseAngle: -1.2,
    };
    const right = new Chain(def);
    const left = new Chain(def);
    left.setMirrored(true);
    for (const [tx, ty] of [
      [1.8, -1],
      [0.3, -0.9],
      [1.2, -0.3],
      [3, 2],
    ] as const) {
      solveTwoBone(right, { x: tx, y: ty });
      solveTwoBone(left, { x: 2 - tx, y: ty });
      for (let i = 0; i <= 2; i++) {
        expect(left.xs[i]).toBeCloseTo(2 - right.xs[i]!, 12);
        expect(left.ys[i]).toBeCloseTo(right.ys[i]!, 12);
      }
      expect(left.result.error).toBeCloseTo(right.result.error, 12);
    }
  });

  it('with softness, eases a nearly straight leg instead of locking it', () => {
    const c = new Chain({ root, lengths: [1, 1] });
    const dists = [1.8, 1.9, 1.95, 2, 2.1];
    const knees = dists.map((d) => {
      solveTwoBone(c, { x: d, y: 0 }, { softness: 0.1 });
      return Math.abs(c.localAngle(1));
    });
    // Still bent at full reach and beyond, and straightening monotonically as the target goes away.
    for (let i = 1; i < knees.length; i++) expect(knees[i]).toBeLessThan(knees[i - 1]!);
    expect(knees[3]).toBeGreaterThan(0.05);
    // Below the soft zone the solve is exact.
    expect(solveTwoBone(c, { x: 1.7, y: 0 }, { softness: 0.1 }).error).toBeLessThan(1e-12);
  });

  it('moves only part of the way with weight, and not at all with weight 0', () => {
    const c = new Chain({ root, lengths: [1, 1], restAngles: [0, 0] });
    const r0 = solveTwoBone(c, { x: 0, y: 1.5 }, { weight: 0 });
    expect(r0.reached).toBe(false);
    expect(c.localAngle(0)).toBe(0);
    const full = new Chain({ root, lengths: [1, 1] });
    solveTwoBone(full, { x: 0, y: 1.5 });
    solveTwoBone(c, { x: 0, y: 1.5 }, { weight: 0.5 });
    expect(c.localAngle(0)).toBeCloseTo(full.localAngle(0) / 2, 12);
    expect(c.localAngle(1)).toBeCloseTo(full.localAngle(1) / 2, 12);
    expect(boneLength(c, 1)).toBeCloseTo(1, 12);
  });
});
