/**
 * The visibility polygon of a point over segment occluders, cut to a cone and a range: what a flashlight lights.
 * Pure maths over preallocated typed arrays, no renderer; a call creates no arrays or objects.
 */
import type { Segment } from '../level/tileEdges';
import {
  criticalAngles,
  DX,
  DY,
  EPS,
  inCone,
  nearest,
  OX,
  OY,
  RANGE,
  REACH,
  SPAN,
  START,
  TWO_PI,
  VX,
  VY,
} from './candidateGeometry';
import { SegmentGrid } from './SegmentGrid';
import { sortFloat64 } from './sortFloat64';

/**
 * The light whose polygon {@link VisibilityPolygon.compute} finds: metres and radians, y down. A plain object
 * the caller keeps and updates each frame.
 */
export interface VisibilityCone {
  /** Origin, metres. */
  x: number;
  y: number;
  /** Direction of the cone's axis, radians, y down (0 = +x, π/2 = +y, as `Math.atan2(dy, dx)`). */
  angle: number;
  /** Half the cone's opening, radians, clamped to [0, π]; π gives the full circle. */
  halfWidth: number;
  /** Reach, metres. */
  range: number;
}

/** Creation options of a {@link VisibilityPolygon}. */
export interface VisibilityOptions {
  /** Side of a broad-phase grid cell, metres. [default: 4] */
  cellSize?: number;
  /** Largest angle between two vertices along the range arc, radians. [default: π / 64] */
  arcStep?: number;
}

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
 * const cone = { x: 0, y: 0, angle: 0, halfWidth: Math.PI / 4, range: 12 }; // kept, updated each frame
 * cone.x = hand.x;
 * cone.y = hand.y;
 * cone.angle = aim;
 * const n = vis.compute(out, cone);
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
  /**
   * Per-call doubles shared by the private steps (indices OX…REACH). Passed through a typed array rather than as
   * arguments because V8 boxes a double argument of a call it does not inline: 16 bytes of garbage each.
   */
  private readonly p = new Float64Array(10);
  /** Broad-phase query box. */
  private readonly box = new Float64Array(4);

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
   * Writes the polygon lit from `(cone.x, cone.y)` into `out` as `x, y` pairs and returns its vertex count. Vertex 0 is
   * the origin; the rest run along the boundary from angle `angle − halfWidth` to `angle + halfWidth`, at most
   * `range` from the origin. With `halfWidth ≥ π` the boundary closes on itself.
   *
   * Never throws: non-finite input, `range ≤ 0` or `halfWidth ≤ 0` give 0 vertices; a too-short `out` cuts the
   * boundary short at `out.length / 2` vertices. Allocates nothing (the bench measures under 1 byte a call).
   *
   * @param out receives `x, y` pairs (metres).
   * @param cone the light: origin, axis, half-width, range.
   */
  compute(out: Float32Array | Float64Array, cone: Readonly<VisibilityCone>): number {
    // Read from a plain object, not taken as arguments: a caller passing fresh doubles to a call V8 does not
    // inline boxes each one (16 bytes); fields of an object it reuses are not boxed.
    const ox = cone.x;
    const oy = cone.y;
    const angle = cone.angle;
    const halfWidth = cone.halfWidth;
    const range = cone.range;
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
    // The cone's start, wrapped into [0, 2π) once so that an atan2 angle minus it needs at most two turns added.
    let start = (angle - span / 2) % TWO_PI;
    if (start < 0) start += TWO_PI;
    const p = this.p;
    p[OX] = ox;
    p[OY] = oy;
    p[START] = start;
    p[SPAN] = span;
    p[RANGE] = range;
    this.out = out;
    this.capacity = out.length >> 1;
    this.count = 0;
    p[VX] = ox;
    p[VY] = oy;
    this.emit();

    const m = this.gather();
    const k = criticalAngles(this.cand, m, this.p, this.angles);
    sortFloat64(this.angles, k);

    const angles = this.angles;
    let lastSeg = -1;
    for (let i = 0; i + 1 < k; i++) {
      const t0 = angles[i]!;
      const t1 = angles[i + 1]!;
      if (t1 - t0 < 1e-12) continue;
      const mid = start + (t0 + t1) / 2;
      p[DX] = Math.cos(mid);
      p[DY] = Math.sin(mid);
      p[REACH] = range;
      const s = nearest(this.cand, m, this.p, 0);
      if (s < 0) {
        const steps = Math.ceil((t1 - t0) / this.arcStep);
        for (let j = 0; j <= steps; j++) {
          const a = start + t0 + ((t1 - t0) * j) / steps;
          p[VX] = ox + range * Math.cos(a);
          p[VY] = oy + range * Math.sin(a);
          this.emit();
        }
        lastSeg = -1;
        continue;
      }
      if (s === lastSeg && this.count > 1) {
        // Same segment as the previous interval: the shared vertex is collinear; move the edge's end instead.
        this.count--;
      } else {
        p[DX] = Math.cos(start + t0);
        p[DY] = Math.sin(start + t0);
        this.emitOnLine(s);
      }
      p[DX] = Math.cos(start + t1);
      p[DY] = Math.sin(start + t1);
      this.emitOnLine(s);
      lastSeg = s;
    }
    return this.count;
  }

  /**
   * Appends the vertex where the ray `p[DX], p[DY]` meets the line of candidate `s`, at most the range away.
   * Parallel only when the origin lies on the line (the blocked half-plane's edge): the hit is then the origin.
   */
  private emitOnLine(s: number): void {
    const p = this.p;
    const cand = this.cand;
    const ax = cand[s * 4]!;
    const ay = cand[s * 4 + 1]!;
    const ex = cand[s * 4 + 2]!;
    const ey = cand[s * 4 + 3]!;
    const dx = p[DX]!;
    const dy = p[DY]!;
    const denom = dx * ey - dy * ex;
    let t = Math.abs(denom) < 1e-12 ? 0 : (ax * ey - ay * ex) / denom;
    t = t < 0 ? 0 : Math.min(t, p[RANGE]!);
    p[VX] = p[OX]! + t * dx;
    p[VY] = p[OY]! + t * dy;
    this.emit();
  }

  /** Appends the vertex `p[VX], p[VY]` unless it repeats the previous one or `out` is full. */
  private emit(): void {
    const x = this.p[VX]!;
    const y = this.p[VY]!;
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
  private gather(): number {
    const p = this.p;
    const ox = p[OX]!;
    const oy = p[OY]!;
    const start = p[START]!;
    const span = p[SPAN]!;
    const range = p[RANGE]!;
    const coords = this.grid.coords;
    const found = this.found;
    const box = this.box;
    box[0] = ox - range;
    box[1] = oy - range;
    box[2] = ox + range;
    box[3] = oy + range;
    const nFound = this.grid.query(found, box);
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
      cand[m * 4] = ax;
      cand[m * 4 + 1] = ay;
      cand[m * 4 + 2] = ex;
      cand[m * 4 + 3] = ey;
      if (!onLine && !inCone(this.cand, m, this.p)) continue;
      front[m] = side <= EPS ? 1 : 0;
      if (front[m] === 0) backs++;
      m++;
    }
    if (backs === 0 || m === 0) return m;
    // Probe along the axis: if the first face crossed is a back face, the origin is inside solid and back faces
    // stay; otherwise they can never be nearest and go, halving the narrow phase.
    p[DX] = Math.cos(start + span / 2);
    p[DY] = Math.sin(start + span / 2);
    p[REACH] = Number.POSITIVE_INFINITY;
    const first = nearest(this.cand, m, this.p, 1);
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
}
