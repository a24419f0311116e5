import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { mergeTileEdges, type Segment } from '../tileEdges';

/** Parses rows of `#` (solid) and `.` (empty) into a map. */
function parse(rows: string[]): { solid: Uint8Array; width: number; height: number } {
  const width = rows[0]!.length;
  const height = rows.length;
  const solid = new Uint8Array(width * height);
  rows.forEach((row, y) => {
    for (let x = 0; x < width; x++) solid[y * width + x] = row[x] === '#' ? 1 : 0;
  });
  return { solid, width, height };
}

const isSolid = (solid: Uint8Array, w: number, h: number, x: number, y: number): boolean =>
  x < 0 || y < 0 || x >= w || y >= h || solid[y * w + x] !== 0;

const length = (s: Segment): number => Math.abs(s.bx - s.ax) + Math.abs(s.by - s.ay);

/** Solid/empty face adjacencies inside the map, counted tile by tile. */
function countFaces(solid: Uint8Array, w: number, h: number): number {
  let n = 0;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const s = isSolid(solid, w, h, x, y);
      if (x + 1 < w && s !== isSolid(solid, w, h, x + 1, y)) n++;
      if (y + 1 < h && s !== isSolid(solid, w, h, x, y + 1)) n++;
    }
  }
  return n;
}

const mapArb = fc
  .record({ width: fc.integer({ min: 1, max: 12 }), height: fc.integer({ min: 1, max: 12 }) })
  .chain(({ width, height }) =>
    fc
      .uint8Array({ minLength: width * height, maxLength: width * height, min: 0, max: 1 })
      .map((solid) => ({ solid, width, height })),
  );

describe('mergeTileEdges', () => {
  it('winds the four edges of a lone open tile clockwise on screen, solid on the right', () => {
    const { solid, width, height } = parse(['###', '#.#', '###']);
    expect(mergeTileEdges(solid, width, height)).toEqual([
      { ax: 2, ay: 1, bx: 1, by: 1 },
      { ax: 1, ay: 2, bx: 2, by: 2 },
      { ax: 1, ay: 1, bx: 1, by: 2 },
      { ax: 2, ay: 2, bx: 2, by: 1 },
    ]);
  });

  it('merges a corridor floor and ceiling into one segment each', () => {
    const { solid, width, height } = parse(['#######', '#.....#', '#######']);
    const edges = mergeTileEdges(solid, width, height);
    expect(edges).toHaveLength(4);
    expect(edges).toContainEqual({ ax: 6, ay: 1, bx: 1, by: 1 });
    expect(edges).toContainEqual({ ax: 1, ay: 2, bx: 6, by: 2 });
  });

  it('puts no edge on the map border, where outside counts as solid', () => {
    const { solid, width, height } = parse(['...', '...']);
    expect(mergeTileEdges(solid, width, height)).toEqual([]);
    const open = parse(['..#', '...']);
    // Only the block's left and bottom faces, which lie inside the map.
    expect(mergeTileEdges(open.solid, open.width, open.height)).toEqual([
      { ax: 3, ay: 1, bx: 2, by: 1 },
      { ax: 2, ay: 1, bx: 2, by: 0 },
    ]);
  });

  it('keeps the two runs through a diagonal corner apart (opposite directions)', () => {
    const { solid, width, height } = parse(['#.', '.#']);
    const edges = mergeTileEdges(solid, width, height);
    expect(edges).toHaveLength(4);
    for (const s of edges) expect(length(s)).toBe(1);
  });

  it('rejects a map whose size does not match, naming the field and the value', () => {
    expect(() => mergeTileEdges(new Uint8Array(5), 2, 3)).toThrow(/solid\.length.*6.*got 5/);
    expect(() => mergeTileEdges(new Uint8Array(0), 0, 3)).toThrow(/width.*got 0/);
    expect(() => mergeTileEdges(new Uint8Array(3), 3, 1.5)).toThrow(/height.*got 1.5/);
  });

  it('total length equals the number of solid/empty tile-face adjacencies', () => {
    fc.assert(
      fc.property(mapArb, ({ solid, width, height }) => {
        const total = mergeTileEdges(solid, width, height).reduce((sum, s) => sum + length(s), 0);
        expect(total).toBe(countFaces(solid, width, height));
      }),
    );
  });

  it('every segment is axis-aligned, non-empty, with solid on its right and open on its left along its length', () => {
    fc.assert(
      fc.property(mapArb, ({ solid, width, height }) => {
        for (const s of mergeTileEdges(solid, width, height)) {
          const dx = Math.sign(s.bx - s.ax);
          const dy = Math.sign(s.by - s.ay);
          expect(Math.abs(dx) + Math.abs(dy)).toBe(1);
          // Right-hand normal on screen (y down) is (-dy, dx).
          const nx = -dy;
          const ny = dx;
          for (let k = 0; k < length(s); k++) {
            const mx = s.ax + dx * (k + 0.5);
            const my = s.ay + dy * (k + 0.5);
            expect(isSolid(solid, width, height, Math.floor(mx + nx * 0.5), Math.floor(my + ny * 0.5))).toBe(
              true,
            );
            expect(isSolid(solid, width, height, Math.floor(mx - nx * 0.5), Math.floor(my - ny * 0.5))).toBe(
              false,
            );
          }
        }
      }),
    );
  });

  it('no two collinear segments of the same direction touch end to end or overlap (runs are maximal)', () => {
    fc.assert(
      fc.property(mapArb, ({ solid, width, height }) => {
        const edges = mergeTileEdges(solid, width, height);
        for (let i = 0; i < edges.length; i++) {
          for (let j = 0; j < edges.length; j++) {
            if (i === j) continue;
            const p = edges[i]!;
            const q = edges[j]!;
            const sameDir =
              Math.sign(p.bx - p.ax) === Math.sign(q.bx - q.ax) &&
              Math.sign(p.by - p.ay) === Math.sign(q.by - q.ay);
            const collinear = p.ax === p.bx ? p.ax === q.ax && q.ax === q.bx : p.ay === q.ay && q.ay === q.by;
            if (!sameDir || !collinear) continue;
            expect(p.bx === q.ax && p.by === q.ay).toBe(false);
            // Same line, same direction: their extents along the line are disjoint with a gap.
            const [p0, p1] = p.ax === p.bx ? [p.ay, p.by] : [p.ax, p.bx];
            const [q0, q1] = q.ax === q.bx ? [q.ay, q.by] : [q.ax, q.bx];
            const overlap =
              Math.min(Math.max(p0, p1), Math.max(q0, q1)) - Math.max(Math.min(p0, p1), Math.min(q0, q1));
            expect(overlap).toBeLessThan(0);
          }
        }
      }),
    );
  });

  it('every vertex has as many segments leaving as arriving, so the edges close into chains', () => {
    fc.assert(
      fc.property(mapArb, ({ solid, width, height }) => {
        // Only vertices strictly inside the map: a run may end on the border, where the outside (solid) closes it.
        const balance = new Map<string, number>();
        for (const s of mergeTileEdges(solid, width, height)) {
          balance.set(`${s.ax},${s.ay}`, (balance.get(`${s.ax},${s.ay}`) ?? 0) + 1);
          balance.set(`${s.bx},${s.by}`, (balance.get(`${s.bx},${s.by}`) ?? 0) - 1);
        }
        for (const [key, b] of balance) {
          const [x, y] = key.split(',').map(Number) as [number, number];
          if (x > 0 && y > 0 && x < width && y < height) expect(b).toBe(0);
        }
      }),
    );
  });
});
