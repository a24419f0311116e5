/**
 * The visibility polygon of a point over segment occluders, cut to a cone and a range: what a flashlight lights.
 * Pure maths over typed arrays, no renderer, no allocation per call.
 */
import type { Segment } from '../level/tileEdges';
import { SegmentGrid } from './SegmentGrid';
import { sortFloat64 } from './sortFloat64';

/** Creation options of a {@link VisibilityPolygon}. */
export interface VisibilityOptions {
  /** Side of a broad-phase grid cell, metres. [default: 4] */
  cellSize?: number;
  /** Largest angle between two vertices along the range arc, radians. [default: π / 64] */
  arcStep?: number;
}

const TWO_PI = Math.PI * 2;
/** Distances (metres) below which the origin counts as lying on a segment's line. */
const EPS = 1e-7;
/** Tolerance on the segment parameter u, so a ray through a shared corner hits one of the two segments. */
const U_EPS = 1e-9;

/**
 * Computes visibility polygons over a fixed set of occluders. Build it once per level; call
 * {@link VisibilityPolygon.compute} every frame.
 *
 * **Method.** Every angle where what is nearest can change is a critical angle: the cone's two sides, each
 * candidate segment's endpoints, and the points where a segment crosses the range circle. Segments must not
 * cross one another (they may touch at endpoints, as merged tile edges do), so between two neighbouring critical
 * angles the nearest thing is one segment, or nothing (the range arc). One ray at the middle of each interval
 * finds it; the interval's two vertices are where its bounding rays meet that segment's line. Runs of intervals
 * on the same segment merge into one edge. Cost: O(k log k + k·m) for k critical angles and m candidates.
 *
 * **Which side blocks.** Segments are oriented as {@link mergeTileEdges} makes them (solid on the right on screen).
 * A ray entering solid is stopped at any distance ≥ 0; a ray leaving solid only beyond a hair's breadth. So a
 * light held flat against a wall lights the room but not the wall, and a light inside solid lights nothing
 * beyond the solid's faces. When the origin is found to be in the open, segments whose back faces it are culled:
 * they can never be nearest.
 *
 * @example
 * const vis = new VisibilityPolygon(mergeTileEdges(solid, width, height));
 * const out = new Float32Array(vis.maxVertices(Math.PI / 4) * 2);
 * const n = vis.compute(out, hand.x, hand.y, aim, Math.PI / 4, 12);
 * // out[0..1] is the origin; out[2..2n) the boundary, from angle - halfWidth to angle + halfWidth (clockwise on
 * // screen, y down): draw as a triangle fan around vertex 0.
 */
export class VisibilityPolygon {
  /** Largest angle between two arc vertices, radians. */
  readonly arcStep: number;
  private readonly grid: SegmentGrid;
  /** Broad-phase result: segment indices. */
  private readonly found: Int32Array;
  /** Candidates: `ax, ay, ex, ey` relative to the origin (a = start, e = b − a), and front-facing flag. */
  private readonly cand: Float64Array;
  private readonly front: Uint8Array;
  private readonly angles: Float64Array;
  private out: Float32Array | Float64Array = new Float64Array(0);
  private count = 0;
  private capacity = 0;
  /** Number of critical angles recorded so far. */
  private k = 0;

  /**
   * @param segments the occluders, e.g. from `mergeTileEdges`; copied.
   * @throws Error naming the option or segment field that is invalid.
   */
  constructor(segments: readonly Segment[], options: VisibilityOptions = {}) {
    const arcStep = options.arcStep ?? Math.PI / 64;
    if (!(arcStep > 0 && arcStep <= Math.PI)) {
      throw new Error(`VisibilityPolygon: arcStep must be in (0, π] radians, got ${arcStep}`);
    }
    this.arcStep = arcStep;
    this.grid = new SegmentGrid(segments, options.cellSize ?? 4);
    const n = segments.length;
    this.found = new Int32Array(n);
    this.cand = new Float64Array(n * 4);
    this.front = new Uint8Array(n);
    // Two cone sides, then at most four per segment (two endpoints or line directions, two circle crossings).
    this.angles = new Float64Array(2 + 4 * n);
  }

  /**
   * The most vertices {@link VisibilityPolygon.compute} can write for a cone of `halfWidth` (the origin
   * included), whatever the origin: a safe size for `out` is twice this. Real polygons use a small fraction.
   */
  maxVertices(halfWidth = Math.PI): number {
    const intervals = this.angles.length - 1;
    const arc = Math.ceil((2 * Math.min(Math.PI, Math.max(0, halfWidth))) / this.arcStep);
    return 1 + 3 * intervals + arc + 1;
  }

  /**
   * Writes the polygon lit from `(ox, oy)` into `out` as `x, y` pairs and returns its vertex count. Vertex 0 is
   * the origin; the rest run along the boundary from angle `angle − halfWidth` to `angle + halfWidth`, at most
   * `range` from the origin. With `halfWidth ≥ π` the boundary closes on itself.
   *
   * Never throws: non-finite input, `range ≤ 0` or `halfWidth ≤ 0` give 0 vertices; a too-short `out` cuts the
   * boundary short at `out.length / 2` vertices. Allocates nothing.
   *
   * @param angle direction of the cone's axis, radians, y down (0 = +x, π/2 = +y, as `Math.atan2(dy, dx)`).
   * @param halfWidth half the cone's opening, radians, clamped to [0, π].
   * @param range reach in metres.
   */
  compute(
    out: Float32Array | Float64Array,
    ox: number,
    oy: number,
    angle: number,
    halfWidth: number,
    range: number,
  ): number {
    if (
      !Number.isFinite(ox) ||
      !Number.isFinite(oy) ||
      !Number.isFinite(angle) ||
      !Number.isFinite(range) ||
      !(halfWidth > 0) ||
      !(range > 0) ||
      out.length < 2
    ) {
      return 0;
    }
    const span = 2 * Math.min(Math.PI, halfWidth);
    const start = angle - span / 2;
    this.out = out;
    this.capacity = out.length >> 1;
    this.count = 0;
    this.emit(ox, oy);

    const m = this.gather(ox, oy, start, span, range);
    const k = this.criticalAngles(m, start, span, range);
    sortFloat64(this.angles, k);

    const cand = this.cand;
    const angles = this.angles;
    let lastSeg = -1;
    for (let i = 0; i + 1 < k; i++) {
      const t0 = angles[i]!;
      const t1 = angles[i + 1]!;
      if (t1 - t0 < 1e-12) continue;
      const s = this.nearest(m, start + (t0 + t1) / 2, range);
      if (s < 0) {
        const steps = Math.ceil((t1 - t0) / this.arcStep);
        for (let j = 0; j <= steps; j++) {
          const a = start + t0 + ((t1 - t0) * j) / steps;
          this.emit(ox + range * Math.cos(a), oy + range * Math.sin(a));
        }
        lastSeg = -1;
        continue;
      }
      const ax = cand[s * 4]!;
      const ay = cand[s * 4 + 1]!;
      const ex = cand[s * 4 + 2]!;
      const ey = cand[s * 4 + 3]!;
      const tEnd = lineDistance(start + t1, ax, ay, ex, ey, range);
      const x1 = ox + tEnd * Math.cos(start + t1);
      const y1 = oy + tEnd * Math.sin(start + t1);
      if (s === lastSeg && this.count > 1) {
        // Same segment as the previous interval: the shared vertex is collinear; move the edge's end instead.
        this.count--;
      } else {
        const tStart = lineDistance(start + t0, ax, ay, ex, ey, range);
        this.emit(ox + tStart * Math.cos(start + t0), oy + tStart * Math.sin(start + t0));
      }
      this.emit(x1, y1);
      lastSeg = s;
    }
    return this.count;
  }

  /** Appends a vertex unless it repeats the previous one or `out` is full. */
  private emit(x: number, y: number): void {
    const n = this.count;
    if (n >= this.capacity) return;
    const out = this.out;
    if (n > 1 && Math.abs(out[n * 2 - 2]! - x) + Math.abs(out[n * 2 - 1]! - y) < 1e-9) return;
    out[n * 2] = x;
    out[n * 2 + 1] = y;
    this.count = n + 1;
  }

  /**
   * Broad phase, range and cone tests: fills `cand` with the segments that may be seen, relative to the origin,
   * culls back faces when the origin is in the open, and returns how many.
   */
  private gather(ox: number, oy: number, start: number, span: number, range: number): number {
    const coords = this.grid.coords;
    const found = this.found;
    const nFound = this.grid.query(found, ox - range, oy - range, ox + range, oy + range);
    const cand = this.cand;
    const front = this.front;
    const r2 = range * range;
    let m = 0;
    let backs = 0;
    for (let f = 0; f < nFound; f++) {
      const i = found[f]!;
      const ax = coords[i * 4]! - ox;
      const ay = coords[i * 4 + 1]! - oy;
      const ex = coords[i * 4 + 2]! - ox - ax;
      const ey = coords[i * 4 + 3]! - oy - ay;
      // Closest point of the segment to the origin (at 0,0): a + u·e with u = clamp(−a·e / e·e).
      const ee = ex * ex + ey * ey;
      if (ee === 0) continue;
      const u = Math.min(1, Math.max(0, -(ax * ex + ay * ey) / ee));
      const cx = ax + u * ex;
      const cy = ay + u * ey;
      if (cx * cx + cy * cy > r2) continue;
      // Signed distance of the origin from the line, positive on the solid (right-on-screen) side.
      const side = (ax * ey - ay * ex) / Math.sqrt(ee);
      const onLine = Math.abs(side) <= EPS;
      if (!onLine && !inCone(ax, ay, ax + ex, ay + ey, start, span)) continue;
      cand[m * 4] = ax;
      cand[m * 4 + 1] = ay;
      cand[m * 4 + 2] = ex;
      cand[m * 4 + 3] = ey;
      front[m] = side <= EPS ? 1 : 0;
      if (front[m] === 0) backs++;
      m++;
    }
    if (backs === 0 || m === 0) return m;
    // Probe along the axis: if the first face crossed is a back face, the origin is inside solid and back faces
    // stay; otherwise they can never be nearest and go, halving the narrow phase.
    const first = this.nearest(m, start + span / 2, Number.POSITIVE_INFINITY, true);
    if (first >= 0 && front[first] === 0) return m;
    let w = 0;
    for (let c = 0; c < m; c++) {
      if (front[c] === 0) continue;
      if (w !== c) {
        cand[w * 4] = cand[c * 4]!;
        cand[w * 4 + 1] = cand[c * 4 + 1]!;
        cand[w * 4 + 2] = cand[c * 4 + 2]!;
        cand[w * 4 + 3] = cand[c * 4 + 3]!;
        front[w] = 1;
      }
      w++;
    }
    return w;
  }

  /** Fills `angles` with the critical angles, relative to `start`, in [0, span]; returns how many. */
  private criticalAngles(m: number, start: number, span: number, range: number): number {
    const cand = this.cand;
    const angles = this.angles;
    const r2 = range * range;
    angles[0] = 0;
    angles[1] = span;
    this.k = 2;
    for (let c = 0; c < m; c++) {
      const ax = cand[c * 4]!;
      const ay = cand[c * 4 + 1]!;
      const ex = cand[c * 4 + 2]!;
      const ey = cand[c * 4 + 3]!;
      const ee = ex * ex + ey * ey;
      if (Math.abs(ax * ey - ay * ex) / Math.sqrt(ee) <= EPS) {
        // The origin is on the line: the segment blocks a half-plane bounded by the line's two directions.
        const dir = Math.atan2(ey, ex);
        this.push(dir, start, span);
        this.push(dir + Math.PI, start, span);
      } else {
        this.push(Math.atan2(ay, ax), start, span);
        this.push(Math.atan2(ay + ey, ax + ex), start, span);
      }
      // Crossings of the range circle: |a + u·e|² = r², roots u in (0, 1).
      const b = ax * ex + ay * ey;
      const cc = ax * ax + ay * ay - r2;
      const disc = b * b - ee * cc;
      if (disc <= 0) continue;
      const sq = Math.sqrt(disc);
      const u1 = (-b - sq) / ee;
      const u2 = (-b + sq) / ee;
      if (u1 > 0 && u1 < 1) this.push(Math.atan2(ay + u1 * ey, ax + u1 * ex), start, span);
      if (u2 > 0 && u2 < 1) this.push(Math.atan2(ay + u2 * ey, ax + u2 * ex), start, span);
    }
    return this.k;
  }

  /** Records the absolute angle `a` as a critical angle if it falls strictly inside the cone. */
  private push(a: number, start: number, span: number): void {
    const rel = wrapPositive(a - start);
    if (rel > 0 && rel < span) this.angles[this.k++] = rel;
  }

  /**
   * Index of the candidate nearest along the ray at angle `a` that blocks it, or −1 if none does within `range`.
   * With `anySide`, the nearest crossing of either face (the inside-solid probe).
   */
  private nearest(m: number, a: number, range: number, anySide = false): number {
    const cand = this.cand;
    const dx = Math.cos(a);
    const dy = Math.sin(a);
    let best = -1;
    let bestT = range;
    for (let c = 0; c < m; c++) {
      const ax = cand[c * 4]!;
      const ay = cand[c * 4 + 1]!;
      const ex = cand[c * 4 + 2]!;
      const ey = cand[c * 4 + 3]!;
      // origin + t·d = a + u·e  ⇒  t = (a × e) / (d × e), u = (a × d) / (d × e).
      const denom = dx * ey - dy * ex;
      if (denom === 0) continue;
      const t = (ax * ey - ay * ex) / denom;
      if (t > bestT) continue;
      const u = (ax * dy - ay * dx) / denom;
      if (u < -U_EPS || u > 1 + U_EPS) continue;
      // d × e < 0: the ray enters solid (crosses the front face), blocked from t = 0 on; else it leaves solid,
      // blocked only past EPS so a light resting on a wall still shines away from it.
      if (anySide ? t <= EPS : denom < 0 ? t < -EPS : t <= EPS) continue;
      best = c;
      bestT = t;
    }
    return best;
  }
}

/** Distance along the ray at angle `a` from the origin to the line through `a + u·e`, clamped to [0, range]. */
function lineDistance(a: number, ax: number, ay: number, ex: number, ey: number, range: number): number {
  const dx = Math.cos(a);
  const dy = Math.sin(a);
  const denom = dx * ey - dy * ex;
  // Parallel only when the origin lies on the line (the blocked half-plane's edge): the hit is the origin.
  const t = Math.abs(denom) < 1e-12 ? 0 : (ax * ey - ay * ex) / denom;
  return t < 0 ? 0 : Math.min(t, range);
}

/** Angle wrapped into [0, 2π). */
function wrapPositive(a: number): number {
  const w = a % TWO_PI;
  return w < 0 ? w + TWO_PI : w;
}

/** Whether the segment a→b (relative to the origin, not through it) overlaps the cone [start, start + span]. */
function inCone(ax: number, ay: number, bx: number, by: number, start: number, span: number): boolean {
  if (span >= TWO_PI) return true;
  const ra = wrapPositive(Math.atan2(ay, ax) - start);
  let d = Math.atan2(by, bx) - Math.atan2(ay, ax);
  // The segment subtends less than π from a point off its line: take the short way round.
  d = d > Math.PI ? d - TWO_PI : d < -Math.PI ? d + TWO_PI : d;
  const lo = ra + Math.min(0, d);
  const hi = ra + Math.max(0, d);
  return (
    (lo <= span && hi >= 0) ||
    (lo + TWO_PI <= span && hi + TWO_PI >= 0) ||
    (lo - TWO_PI <= span && hi - TWO_PI >= 0)
  );
}
