import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { stitchChains } from '../stitchChains';
import { mergeTileEdges } from '../tileEdges';

describe('stitchChains', () => {
  it('closes one loop around a single open room', () => {
    const solid = Uint8Array.from([1, 1, 1, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 1, 1, 1]);
    const chains = stitchChains(mergeTileEdges(solid, 4, 4));
    expect(chains).toEqual([{ closed: true, vertices: expect.any(Array) }]);
    expect(chains[0]!.vertices).toHaveLength(4);
  });

  it('leaves a wall that meets the map border open', () => {
    const chains = stitchChains(mergeTileEdges(Uint8Array.from([0, 1, 0, 0]), 2, 2));
    expect(chains).toEqual([
      {
        closed: false,
        vertices: [
          { x: 2, y: 1 },
          { x: 1, y: 1 },
          { x: 1, y: 0 },
        ],
      },
    ]);
  });

  it('uses every segment exactly once; each step is one segment, axis-aligned, turning at every vertex', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 9 }),
        fc.integer({ min: 1, max: 9 }),
        fc.array(fc.boolean(), { minLength: 81, maxLength: 81 }),
        (w, h, bits) => {
          const solid = Uint8Array.from(bits.slice(0, w * h).map((b) => (b ? 1 : 0)));
          const segments = mergeTileEdges(solid, w, h);
          const chains = stitchChains(segments);
          const steps = chains.reduce((n, c) => n + c.vertices.length - (c.closed ? 0 : 1), 0);
          expect(steps).toBe(segments.length);
          const remaining = new Set(segments.map((s) => `${s.ax},${s.ay},${s.bx},${s.by}`));
          for (const { vertices: v, closed } of chains) {
            const n = closed ? v.length : v.length - 1;
            if (closed) expect(v.length).toBeGreaterThanOrEqual(4);
            for (let i = 0; i < n; i++) {
              const a = v[i]!;
              const b = v[(i + 1) % v.length]!;
              expect(remaining.delete(`${a.x},${a.y},${b.x},${b.y}`)).toBe(true);
              if (closed || i + 2 < v.length) {
                const c = v[(i + 2) % v.length]!;
                expect((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x)).not.toBe(0);
              }
            }
          }
          expect(remaining.size).toBe(0);
        },
      ),
      { numRuns: 300 },
    );
  });
});
