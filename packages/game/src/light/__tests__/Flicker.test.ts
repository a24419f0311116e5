import fc from 'fast-check';
import { mulberry32 } from 'procanim';
import { describe, expect, it } from 'vitest';
import { Flicker } from '../Flicker';

/** Brightness after each of `frames` steps of `dt`. */
function run(seed: number, frames: number, dt = 1 / 60): number[] {
  const f = new Flicker(mulberry32(seed));
  return Array.from({ length: frames }, () => f.update(dt));
}

describe('Flicker', () => {
  it('repeats exactly for the same seed and frame times, and differs for another seed', () => {
    expect(run(7, 600)).toEqual(run(7, 600));
    expect(run(7, 600)).not.toEqual(run(8, 600));
  });

  it('stays in (0, 1], is mostly near full brightness, and dips now and then', () => {
    fc.assert(
      fc.property(fc.integer(), (seed) => {
        const v = run(seed, 60 * 120); // two minutes at 60 fps
        expect(Math.min(...v)).toBeGreaterThan(0);
        expect(Math.max(...v)).toBeLessThanOrEqual(1);
        const mean = v.reduce((a, b) => a + b, 0) / v.length;
        expect(mean).toBeGreaterThan(0.93);
        // At 0.2 dips/s, two minutes without a dip below 0.85 has probability e^−24.
        expect(Math.min(...v)).toBeLessThan(0.85);
        // Dips are short: under 5 % of frames are below 0.9.
        expect(v.filter((x) => x < 0.9).length / v.length).toBeLessThan(0.05);
      }),
      { numRuns: 20 },
    );
  });

  it('ignores NaN, infinite and negative dt without corrupting its state', () => {
    const f = new Flicker(mulberry32(3));
    for (const dt of [Number.NaN, Number.POSITIVE_INFINITY, -1, 1 / 60]) {
      const v = f.update(dt);
      expect(Number.isFinite(v)).toBe(true);
      expect(v).toBeGreaterThan(0);
    }
  });

  it('rejects bad definitions, naming the field and the value', () => {
    const r = mulberry32(1);
    expect(() => new Flicker(r, { hum: 1.5 })).toThrow(/hum.*1\.5/);
    expect(() => new Flicker(r, { dipRate: -1 })).toThrow(/dipRate.*-1/);
    expect(() => new Flicker(r, { dipDepth: [0.5, 0.2] })).toThrow(/dipDepth.*0\.5, 0\.2/);
    expect(() => new Flicker(r, { dipLength: [0, 1] })).toThrow(/dipLength.*0, 1/);
    expect(() => new Flicker(r, { humPeriod: 0 })).toThrow(/humPeriod.*0/);
  });
});
