import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { SegmentGrid } from '../SegmentGrid';

const coord = fc.double({ min: -50, max: 50, noNaN: true });
const segment = fc.record({ ax: coord, ay: coord, bx: coord, by: coord });

describe('SegmentGrid', () => {
  it('reports every segment whose bounding box meets the query box, each exactly once', () => {
    fc.assert(
      fc.property(
        fc.array(segment, { maxLength: 60 }),
        fc.double({ min: 0.5, max: 20, noNaN: true }),
        coord,
        coord,
        fc.double({ min: 0, max: 40, noNaN: true }),
        (segments, cellSize, x, y, r) => {
          const grid = new SegmentGrid(segments, cellSize);
          const out = new Int32Array(segments.length);
          const n = grid.query(out, Float64Array.of(x - r, y - r, x + r, y + r));
          const got = Array.from(out.subarray(0, n));
          expect(new Set(got).size).toBe(n);
          segments.forEach((s, i) => {
            const meets =
              Math.max(s.ax, s.bx) >= x - r &&
              Math.min(s.ax, s.bx) <= x + r &&
              Math.max(s.ay, s.by) >= y - r &&
              Math.min(s.ay, s.by) <= y + r;
            if (meets) expect(got).toContain(i);
          });
          // A second identical query gives the same answer (the per-segment stamps reset correctly).
          expect(grid.query(out, Float64Array.of(x - r, y - r, x + r, y + r))).toBe(n);
        },
      ),
    );
  });

  it('sees nothing from a box wholly outside the segments and rejects a bad cell size', () => {
    const grid = new SegmentGrid([{ ax: 0, ay: 0, bx: 4, by: 0 }], 2);
    const out = new Int32Array(1);
    expect(grid.query(out, Float64Array.of(100, 100, 110, 110))).toBe(0);
    expect(grid.query(out, Float64Array.of(Number.NaN, 0, 1, 1))).toBe(0);
    expect(grid.query(out, Float64Array.of(-1, -1, 1, 1))).toBe(1);
    expect(() => new SegmentGrid([], 0)).toThrow(/cellSize.*got 0/);
  });
});
