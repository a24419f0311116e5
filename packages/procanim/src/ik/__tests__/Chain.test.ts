import { describe, expect, it } from 'vitest';
import { Chain } from '../Chain';
import { applyLimits } from '../limits';

describe('Chain', () => {
  it('lays the rest pose out from the root along the base angle', () => {
    const c = new Chain({
      root: { x: 1, y: 2 },
      lengths: [2, 3],
      restAngles: [0, Math.PI / 2],
      baseAngle: 0,
    });
    expect(c.boneCount).toBe(2);
    expect(c.reach).toBe(5);
    expect(c.position(1)).toEqual({ x: 3, y: 2 });
    const e = c.effector();
    expect(e.x).toBeCloseTo(3, 12);
    expect(e.y).toBeCloseTo(5, 12);
    expect(c.angle(1)).toBeCloseTo(Math.PI / 2, 12);
    expect(c.localAngle(1)).toBeCloseTo(Math.PI / 2, 12);
  });

  it('measures bone 0 from the base angle', () => {
    const c = new Chain({ root: { x: 0, y: 0 }, lengths: [1], baseAngle: Math.PI / 2, restAngles: [0.25] });
    expect(c.angle(0)).toBeCloseTo(Math.PI / 2 + 0.25, 12);
    expect(c.localAngle(0)).toBeCloseTo(0.25, 12);
    c.baseAngle = 0;
    expect(c.localAngle(0)).toBeCloseTo(Math.PI / 2 + 0.25, 12);
  });

  it('moves rigidly with setRoot and ignores non-finite roots and base angles', () => {
    const c = new Chain({ root: { x: 0, y: 0 }, lengths: [1, 1], restAngles: [0.3, -0.4] });
    const before = c.effector();
    c.setRoot(5, -2);
    const after = c.effector();
    expect(after.x).toBeCloseTo(before.x + 5, 12);
    expect(after.y).toBeCloseTo(before.y - 2, 12);
    c.setRoot(Number.NaN, 0);
    c.setRoot(0, Number.POSITIVE_INFINITY);
    c.baseAngle = Number.NaN;
    expect(c.position(0)).toEqual({ x: 5, y: -2 });
    expect(c.baseAngle).toBe(0);
  });

  it('writes into the out argument instead of allocating', () => {
    const c = new Chain({ root: { x: 0, y: 0 }, lengths: [1] });
    const out = { x: 9, y: 9 };
    expect(c.effector(out)).toBe(out);
    expect(out).toEqual({ x: 1, y: 0 });
  });

  it('rejects bad definitions with one error naming the field and the value', () => {
    const root = { x: 0, y: 0 };
    expect(() => new Chain({ root, lengths: [] })).toThrow(/ChainDef\.lengths.*non-empty/);
    expect(() => new Chain({ root, lengths: [1, -2] })).toThrow(
      'ChainDef.lengths[1] must be a finite number > 0, got -2',
    );
    expect(() => new Chain({ root, lengths: [1, Number.NaN] })).toThrow('ChainDef.lengths[1]');
    expect(() => new Chain({ root, lengths: [Number.POSITIVE_INFINITY] })).toThrow('got Infinity');
    expect(() => new Chain({ root: { x: Number.NaN, y: 0 }, lengths: [1] })).toThrow('ChainDef.root');
    expect(() => new Chain({ root, lengths: [1, 1], limits: [null, { min: 1, max: 0 }] })).toThrow(
      'ChainDef.limits[1] has min > max: {"min":1,"max":0}',
    );
    expect(() => new Chain({ root, lengths: [1], limits: [{ min: -4, max: 0 }] })).toThrow('limits[0].min');
    expect(() => new Chain({ root, lengths: [1], restAngles: [1, 2] })).toThrow('ChainDef.restAngles');
    expect(() => new Chain({ root, lengths: [1], limits: [{ min: 0, max: 1 }], restAngles: [2] })).toThrow(
      'ChainDef.restAngles[0] = 2 is outside limits[0] [0, 1]',
    );
    expect(() => new Chain({ root, lengths: [1], baseAngle: Number.NaN })).toThrow('ChainDef.baseAngle');
  });

  it('starts inside its limits when no rest angle is given', () => {
    const c = new Chain({ root: { x: 0, y: 0 }, lengths: [1, 1], limits: [null, { min: 0.5, max: 2 }] });
    expect(c.localAngle(1)).toBeCloseTo(0.5, 12);
    expect(c.withinLimits()).toBe(true);
  });

  it('treats a full-circle limit as free', () => {
    const c = new Chain({ root: { x: 0, y: 0 }, lengths: [1], limits: [{ min: -Math.PI, max: Math.PI }] });
    expect(c.hasLimits).toBe(false);
  });

  it('mirrors the pose about the root and reads local angles as the facing-right rig', () => {
    const c = new Chain({ root: { x: 2, y: 0 }, lengths: [1, 1], restAngles: [0.4, 0.9], baseAngle: -0.2 });
    const right = [c.localAngle(0), c.localAngle(1)];
    const e = c.effector();
    c.setMirrored(true);
    expect(c.mirrored).toBe(true);
    const m = c.effector();
    expect(m.x).toBeCloseTo(4 - e.x, 12);
    expect(m.y).toBeCloseTo(e.y, 12);
    expect(c.baseAngle).toBeCloseTo(Math.PI + 0.2, 12);
    expect(c.localAngle(0)).toBeCloseTo(right[0]!, 12);
    expect(c.localAngle(1)).toBeCloseTo(right[1]!, 12);
    c.setMirrored(false);
    expect(c.effector().x).toBeCloseTo(e.x, 12);
  });

  it('built mirrored is the same as built facing right and then mirrored', () => {
    const def = { root: { x: 1, y: 0 }, lengths: [1, 2], restAngles: [0.3, -0.7], baseAngle: 0.4 };
    const a = new Chain({ ...def, mirrored: true });
    const b = new Chain(def);
    b.setMirrored(true);
    expect(a.mirrored).toBe(true);
    expect(a.baseAngle).toBeCloseTo(b.baseAngle, 12);
    for (let i = 0; i <= 2; i++) {
      expect(a.xs[i]).toBeCloseTo(b.xs[i]!, 12);
      expect(a.ys[i]).toBeCloseTo(b.ys[i]!, 12);
    }
  });

  it('applyLimits turns out-of-range bones to the nearer bound and keeps lengths', () => {
    const c = new Chain({
      root: { x: 0, y: 0 },
      lengths: [1, 2],
      limits: [
        { min: -0.5, max: 0.5 },
        { min: 0, max: 1 },
      ],
    });
    c.setLocalAngles([1.2, -0.3]);
    expect(c.withinLimits()).toBe(false);
    expect(applyLimits(c)).toBe(true);
    expect(c.localAngle(0)).toBeCloseTo(0.5, 12);
    expect(c.localAngle(1)).toBeCloseTo(0, 12);
    expect(Math.hypot(c.xs[2]! - c.xs[1]!, c.ys[2]! - c.ys[1]!)).toBeCloseTo(2, 12);
    expect(applyLimits(c)).toBe(false);
  });
});
