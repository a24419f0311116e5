import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { beamIntensity } from '../beamProfile';

const unit = fc.double({ min: 0, max: 1, noNaN: true });

describe('beamIntensity', () => {
  it('is brightest on the axis at the lens and dark at the reach and at the sides', () => {
    expect(beamIntensity(0, 0)).toBeCloseTo(1, 9);
    expect(beamIntensity(1, 0)).toBe(0);
    expect(beamIntensity(0.3, 1)).toBe(0);
    expect(beamIntensity(0.99, 0)).toBeLessThan(0.01);
  });

  it('stays in [0, 1] and falls off with distance and with angle from the axis', () => {
    fc.assert(
      fc.property(unit, unit, unit, unit, (r1, r2, a1, a2) => {
        const v = beamIntensity(r1, a1);
        expect(v).toBeGreaterThanOrEqual(0);
        expect(v).toBeLessThanOrEqual(1);
        const [rn, rf] = r1 <= r2 ? [r1, r2] : [r2, r1];
        const [an, af] = a1 <= a2 ? [a1, a2] : [a2, a1];
        expect(beamIntensity(rf, a1)).toBeLessThanOrEqual(beamIntensity(rn, a1) + 1e-12);
        expect(beamIntensity(r1, af)).toBeLessThanOrEqual(beamIntensity(r1, an) + 1e-12);
      }),
    );
  });
});
