import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FixedStepClock } from '../FixedStepClock';

describe('FixedStepClock', () => {
  it('runs one step per 1/60 s frame and counts frames', () => {
    const clock = new FixedStepClock();
    let steps = 0;
    for (let i = 0; i < 120; i++) steps += clock.advance(1 / 60);
    expect(steps).toBe(120);
    expect(clock.frame).toBe(120);
  });

  it('clamps a stalled frame to 0.1 s (six steps), and ignores NaN, Infinity and negative deltas', () => {
    const clock = new FixedStepClock();
    expect(clock.advance(5)).toBe(6);
    expect(clock.advance(Number.NaN)).toBe(0);
    expect(clock.advance(Number.POSITIVE_INFINITY)).toBe(0);
    expect(clock.advance(-1)).toBe(0);
    expect(Number.isFinite(clock.alpha)).toBe(true);
  });

  it('carries the remainder as interpolation alpha, and dropping it resumes without a burst', () => {
    const clock = new FixedStepClock();
    expect(clock.advance(1.5 / 60)).toBe(1);
    expect(clock.alpha).toBeCloseTo(0.5, 9);
    clock.resetAccumulator();
    expect(clock.alpha).toBe(0);
    expect(clock.advance(0.9 / 60)).toBe(0);
  });

  it('never loses or invents time: steps × step + remainder = total clamped time', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ min: 0, max: 0.3, noNaN: true }), { maxLength: 200 }), (deltas) => {
        const clock = new FixedStepClock();
        let total = 0;
        for (const d of deltas) {
          clock.advance(d);
          total += Math.min(d, 0.1);
          expect(clock.alpha).toBeGreaterThanOrEqual(0);
          expect(clock.alpha).toBeLessThan(1);
        }
        expect(clock.frame * clock.step + clock.alpha * clock.step).toBeCloseTo(total, 6);
      }),
    );
  });

  it('rejects a bad definition, naming the field', () => {
    expect(() => new FixedStepClock({ step: 0 })).toThrow('step must be > 0, got 0');
    expect(() => new FixedStepClock({ maxFrameDelta: 0.001 })).toThrow(/maxFrameDelta/);
  });
});
