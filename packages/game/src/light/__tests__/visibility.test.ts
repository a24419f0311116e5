import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { mergeTileEdges } from '../../level/tileEdges';
import { VisibilityPolygon } from '../visibility';

const cone = (x: number, y: number, angle: number, halfWidth: number, range: number) => ({
  x,
  y,
  angle,
  halfWidth,
  range,
});

interface TileMap {
  solid: Uint8Array;
  width: number;
  height: number;
}

function parse(rows: string[]): TileMap {
  const width = rows[0]!.length;
  const solid = new Uint8Array(width * rows.length);
  rows.forEach((row, y) => {
    for (let x = 0; x < width; x++) solid[y * width + x] = row[x] === '#' ? 1 : 0;
  });
  return { solid, width, height: rows.length };
}

const solidAt = (m: TileMap, x: number, y: number): boolean =>
  x < 0 || y < 0 || x >= m.width || y >= m.height || m.solid[y * m.width + x] !== 0;

const build = (m: TileMap) => new VisibilityPolygon(mergeTileEdges(m.solid, m.width, m.height));

/** Distance from (ox, oy) along angle a to the first solid tile, by walking the grid (Amanatides–Woo). */
function tileRay(m: TileMap, ox: number, oy: number, a: number, range: number): number {
  const dx = Math.cos(a);
  const dy = Math.sin(a);
  let x = Math.floor(ox);
  let y = Math.floor(oy);
  const stepX = dx > 0 ? 1 : -1;
  const stepY = dy > 0 ? 1 : -1;
  const tdx = dx === 0 ? Number.POSITIVE_INFINITY : Math.abs(1 / dx);
  const tdy = dy === 0 ? Number.POSITIVE_INFINITY : Math.abs(1 / dy);
  let tx = dx === 0 ? Number.POSITIVE_INFINITY : (dx > 0 ? x + 1 - ox : ox - x) * tdx;
  let ty = dy === 0 ? Number.POSITIVE_INFINITY : (dy > 0 ? y + 1 - oy : oy - y) * tdy;
  for (;;) {
    let t: number;
    if (tx < ty) {
      t = tx;
      tx += tdx;
      x += stepX;
    } else {
      t = ty;
      ty += tdy;
      y += stepY;
    }
    if (t >= range) return range;
    if (solidAt(m, x, y)) return t;
  }
}

/** Distance from the origin (vertex 0) to the polygon's boundary along angle a, or NaN if no edge is crossed. */
function polygonRadius(poly: Float64Array, n: number, a: number): number {
  const ox = poly[0]!;
  const oy = poly[1]!;
  const dx = Math.cos(a);
  const dy = Math.sin(a);
  let best = Number.NaN;
  for (let i = 1; i + 1 < n; i++) {
    const ax = poly[i * 2]! - ox;
    const ay = poly[i * 2 + 1]! - oy;
    const ex = poly[i * 2 + 2]! - ox - ax;
    const ey = poly[i * 2 + 3]! - oy - ay;
    const denom = dx * ey - dy * ex;
    if (Math.abs(denom) < 1e-12) continue;
    const t = (ax * ey - ay * ex) / denom;
    const u = (ax * dy - ay * dx) / denom;
    if (u < -1e-9 || u > 1 + 1e-9 || t < -1e-9) continue;
    if (!(t <= best)) best = t;
  }
  return best;
}

/** Random closed maps: a solid frame around random interior tiles, with a chosen empty cell for the origin. */
const scene = fc
  .record({
    width: fc.integer({ min: 3, max: 14 }),
    height: fc.integer({ min: 3, max: 14 }),
    density: fc.double({ min: 0, max: 0.5, noNaN: true }),
    seed: fc.array(fc.double({ min: 0, max: 1, noNaN: true, maxExcluded: true }), {
      minLength: 196,
      maxLength: 196,
    }),
    fx: fc.double({ min: 0.05, max: 0.95, noNaN: true }),
    fy: fc.double({ min: 0.05, max: 0.95, noNaN: true }),
    angle: fc.double({ min: -10, max: 10, noNaN: true }),
    halfWidth: fc.double({ min: 0.05, max: Math.PI, noNaN: true }),
    range: fc.double({ min: 0.5, max: 20, noNaN: true }),
    pick: fc.nat(),
  })
  .map((r) => {
    const solid = new Uint8Array(r.width * r.height);
    const open: number[] = [];
    for (let y = 0; y < r.height; y++) {
      for (let x = 0; x < r.width; x++) {
        const border = x === 0 || y === 0 || x === r.width - 1 || y === r.height - 1;
        const s = border || r.seed[y * 14 + x]! < r.density;
        solid[y * r.width + x] = s ? 1 : 0;
        if (!s) open.push(y * r.width + x);
      }
    }
    if (open.length === 0) {
      const c = r.width + 1;
      solid[c] = 0;
      open.push(c);
    }
    const cell = open[r.pick % open.length]!;
    const map: TileMap = { solid, width: r.width, height: r.height };
    return { map, ox: (cell % r.width) + r.fx, oy: Math.floor(cell / r.width) + r.fy, ...r };
  });

describe('VisibilityPolygon', () => {
  it('gives the full cone sector in open space, from angle − halfWidth to angle + halfWidth at the range', () => {
    const vis = new VisibilityPolygon([], { arcStep: Math.PI / 32 });
    const out = new Float64Array(vis.maxVertices() * 2);
    const n = vis.compute(out, cone(5, 5, 0, Math.PI / 4, 10));
    // Origin + a quarter circle cut every π/32: 16 steps, 17 arc vertices.
    expect(n).toBe(18);
    expect([out[0], out[1]]).toEqual([5, 5]);
    for (let i = 1; i < n; i++) {
      const a = -Math.PI / 4 + ((i - 1) * Math.PI) / 32;
      expect(out[i * 2]!).toBeCloseTo(5 + 10 * Math.cos(a), 9);
      expect(out[i * 2 + 1]!).toBeCloseTo(5 + 10 * Math.sin(a), 9);
    }
  });

  it('stops the light at a wall: a point behind it is outside the polygon, one before it inside', () => {
    const m = parse(['##########', '#........#', '#....#...#', '#....#...#', '#........#', '##########']);
    const vis = build(m);
    const out = new Float64Array(vis.maxVertices() * 2);
    // From (2.5, 2.5) looking east: the pillar at x ∈ [5, 6], y ∈ [2, 4] shadows (7, 3).
    const n = vis.compute(out, cone(2.5, 2.5, 0, Math.PI / 4, 12));
    expect(polygonRadius(out, n, 0)).toBeCloseTo(2.5, 9); // hits the pillar's face at x = 5
    expect(polygonRadius(out, n, Math.atan2(0.5, 4.5))).toBeCloseTo(Math.hypot(2.5, 2.5 * (0.5 / 4.5)), 9);
    // (7, 3) is 4.53 m away, behind the pillar; (4, 1.5) is in front of it, in the cone.
    const behind = Math.atan2(0.5, 4.5);
    expect(polygonRadius(out, n, behind)).toBeLessThan(Math.hypot(4.5, 0.5));
    expect(polygonRadius(out, n, Math.atan2(-1, 1.5))).toBeGreaterThan(Math.hypot(1.5, 1));
    // Past the pillar's top corner the light reaches the far wall at x = 9.
    expect(polygonRadius(out, n, Math.atan2(-0.6, 1))).toBeCloseTo(1.5 / Math.sin(Math.atan2(0.6, 1)), 9);
  });

  it('matches a tile-by-tile ray march in every direction of the cone, and never yields NaN or passes the range', () => {
    fc.assert(
      fc.property(
        scene,
        fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 8, maxLength: 8 }),
        (s, dirs) => {
          const vis = build(s.map);
          const out = new Float64Array(vis.maxVertices(s.halfWidth) * 2);
          const n = vis.compute(out, cone(s.ox, s.oy, s.angle, s.halfWidth, s.range));
          expect(n).toBeGreaterThanOrEqual(3);
          for (let i = 0; i < n * 2; i++) expect(Number.isFinite(out[i]!)).toBe(true);
          for (let i = 1; i < n; i++) {
            expect(Math.hypot(out[i * 2]! - s.ox, out[i * 2 + 1]! - s.oy)).toBeLessThanOrEqual(
              s.range * (1 + 1e-12),
            );
          }
          const hw = Math.min(Math.PI, s.halfWidth);
          for (const f of dirs) {
            // Inside the cone, away from its two sides where the fan's first and last edges are radial.
            const a = s.angle - hw + 2 * hw * (0.001 + 0.998 * f);
            const expected = tileRay(s.map, s.ox, s.oy, a, s.range);
            const got = polygonRadius(out, n, a);
            if (expected === s.range) {
              // Open to the range: the boundary is the arc's chords, which sag inside it by at most r·(1 − cos(step/2)).
              expect(got).toBeLessThanOrEqual(s.range + 1e-9);
              expect(got).toBeGreaterThanOrEqual(s.range * Math.cos(vis.arcStep / 2) - 1e-9);
              continue;
            }
            // Rays grazing a corner may see either side of it: allow only the two-tile-corner ambiguity to differ.
            if (Math.abs(got - expected) > 1e-6) {
              const near = tileRay(s.map, s.ox, s.oy, a - 1e-7, s.range);
              const far = tileRay(s.map, s.ox, s.oy, a + 1e-7, s.range);
              expect(Math.min(Math.abs(got - near), Math.abs(got - far))).toBeLessThan(1e-4);
            }
          }
        },
      ),
      { numRuns: 300 },
    );
  });

  it('a light resting on a wall lights the room but not the wall', () => {
    const m = parse(['#######', '#.....#', '#.....#', '#######']);
    const vis = build(m);
    const out = new Float64Array(vis.maxVertices() * 2);
    // On the left wall's face (x = 1), aimed into the room: a proper cone, every vertex in the open.
    let n = vis.compute(out, cone(1, 2, 0, Math.PI / 3, 10));
    expect(n).toBeGreaterThan(3);
    expect(polygonRadius(out, n, 0)).toBeCloseTo(5, 9);
    for (let i = 1; i < n; i++) expect(out[i * 2]!).toBeGreaterThanOrEqual(1 - 1e-9);
    // Aimed into the wall: nothing is lit (every vertex at the origin).
    n = vis.compute(out, cone(1, 2, Math.PI, Math.PI / 3, 10));
    for (let i = 0; i < n; i++) expect(Math.hypot(out[i * 2]! - 1, out[i * 2 + 1]! - 2)).toBeLessThan(1e-9);
    // At the floor's inner corner (1, 3), aimed along the floor: light stays above the floor and right of the wall.
    n = vis.compute(out, cone(1, 3, -Math.PI / 4, Math.PI / 2, 10));
    expect(polygonRadius(out, n, -Math.PI / 4)).toBeCloseTo(2 * Math.SQRT2, 9);
    for (let i = 1; i < n; i++) {
      expect(out[i * 2]!).toBeGreaterThanOrEqual(1 - 1e-9);
      expect(out[i * 2 + 1]!).toBeLessThanOrEqual(3 + 1e-9);
    }
  });

  it('from any point on an open tile face, the light never enters the solid tile', () => {
    const m = parse(['#####', '#...#', '#.#.#', '#...#', '#####']);
    const vis = build(m);
    const out = new Float64Array(vis.maxVertices() * 2);
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 3 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: -4, max: 4, noNaN: true }),
        (face, f, angle) => {
          // The central block covers [2, 3]²; put the origin on one of its faces.
          const ox = [2 + f, 3, 2 + f, 2][face]!;
          const oy = [2, 2 + f, 3, 2 + f][face]!;
          const n = vis.compute(out, cone(ox, oy, angle, Math.PI, 10));
          for (let i = 1; i < n; i++) {
            const x = out[i * 2]!;
            const y = out[i * 2 + 1]!;
            // Strictly inside the block is never lit.
            expect(x > 2 + 1e-6 && x < 3 - 1e-6 && y > 2 + 1e-6 && y < 3 - 1e-6).toBe(false);
            expect(Number.isFinite(x) && Number.isFinite(y)).toBe(true);
          }
        },
      ),
    );
  });

  it('a light inside solid lights only its own tile', () => {
    const m = parse(['#####', '#...#', '#.#.#', '#...#', '#####']);
    const vis = build(m);
    const out = new Float64Array(vis.maxVertices() * 2);
    const n = vis.compute(out, cone(2.3, 2.6, 1, Math.PI, 10));
    expect(n).toBeGreaterThan(3);
    for (let i = 1; i < n; i++) {
      expect(out[i * 2]!).toBeGreaterThanOrEqual(2 - 1e-9);
      expect(out[i * 2]!).toBeLessThanOrEqual(3 + 1e-9);
      expect(out[i * 2 + 1]!).toBeGreaterThanOrEqual(2 - 1e-9);
      expect(out[i * 2 + 1]!).toBeLessThanOrEqual(3 + 1e-9);
    }
  });

  it('closes the boundary for a full circle and merges collinear intervals into one edge', () => {
    const m = parse(['#####', '#...#', '#...#', '#...#', '#####']);
    const vis = build(m);
    const out = new Float64Array(vis.maxVertices() * 2);
    const n = vis.compute(out, cone(2.5, 2.5, 0, Math.PI, 10));
    // Origin, the start on the west wall (angle − π), the room's 4 corners, and the end back at the start.
    expect(n).toBe(7);
    expect([out[2], out[3]]).toEqual([1, 2.5]);
    expect(out[2]).toBeCloseTo(out[(n - 1) * 2]!, 9);
    expect(out[3]).toBeCloseTo(out[(n - 1) * 2 + 1]!, 9);
  });

  it('returns 0 for non-finite input or an empty cone, and cuts the boundary short when out is too small', () => {
    const vis = new VisibilityPolygon([{ ax: 0, ay: 3, bx: 10, by: 3 }]);
    const out = new Float64Array(200);
    expect(vis.compute(out, cone(Number.NaN, 0, 0, 1, 5))).toBe(0);
    expect(vis.compute(out, cone(0, 0, Number.POSITIVE_INFINITY, 1, 5))).toBe(0);
    expect(vis.compute(out, cone(0, 0, 0, 0, 5))).toBe(0);
    expect(vis.compute(out, cone(0, 0, 0, 1, Number.NaN))).toBe(0);
    expect(vis.compute(out, cone(0, 0, 0, 1, -1))).toBe(0);
    const small = new Float32Array(8);
    expect(vis.compute(small, cone(1, 1, 1, 1, 5))).toBe(4);
    for (const v of small) expect(Number.isFinite(v)).toBe(true);
  });

  it('rejects bad options and segments, naming the field and the value', () => {
    expect(() => new VisibilityPolygon([], { arcStep: 0 })).toThrow(/arcStep.*got 0/);
    expect(() => new VisibilityPolygon([], { cellSize: -1 })).toThrow(/cellSize.*got -1/);
    expect(() => new VisibilityPolygon([{ ax: 0, ay: Number.NaN, bx: 1, by: 1 }])).toThrow(
      /segments\[0\]\.ay.*NaN/,
    );
  });
});
