import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { sortFloat64 } from '../sortFloat64';

describe('sortFloat64', () => {
  it('sorts the first n values ascending, as Array sort does, and leaves the rest alone', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ noNaN: true, noDefaultInfinity: true }), { maxLength: 300 }),
        fc.nat(),
        (values, cut) => {
          const n = values.length === 0 ? 0 : cut % (values.length + 1);
          const a = Float64Array.from(values);
          sortFloat64(a, n);
          const expected = values.slice(0, n).sort((x, y) => x - y);
          expect(Array.from(a.subarray(0, n))).toEqual(expected);
          expect(Array.from(a.subarray(n))).toEqual(values.slice(n));
        },
      ),
    );
  });

  it('handles sorted, reversed and all-equal input of a few thousand values', () => {
    for (const make of [(i: number) => i, (i: number) => -i, () => 7]) {
      const a = Float64Array.from({ length: 5000 }, (_, i) => make(i));
      sortFloat64(a, a.length);
      for (let i = 1; i < a.length; i++) expect(a[i]!).toBeGreaterThanOrEqual(a[i - 1]!);
    }
  });
});
