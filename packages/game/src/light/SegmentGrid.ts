/**
 * A uniform grid over a fixed set of segments, built once, answering "which segments may lie within this box"
 * without allocating: the broad phase of the visibility polygon.
 */
import type { Segment } from '../level/tileEdges';

/**
 * Segments bucketed by the grid cells their bounding box overlaps, in compressed rows (`cellStart` / `items`),
 * plus a per-segment stamp so a query reports a segment spanning several cells once.
 *
 * @example
 * const grid = new SegmentGrid(mergeTileEdges(solid, width, height));
 * const found = new Int32Array(grid.count);
 * const n = grid.query(found, Float64Array.of(x - 12, y - 12, x + 12, y + 12)); // found[0..n): segment indices
 */
export class SegmentGrid {
  /** Number of segments. */
  readonly count: number;
  /** Segment coordinates `ax, ay, bx, by` per segment, in input order. */
  readonly coords: Float64Array;
  /** Side of a cell, metres. */
  readonly cellSize: number;
  private readonly minX: number;
  private readonly minY: number;
  private readonly cols: number;
  private readonly rows: number;
  private readonly cellStart: Int32Array;
  private readonly items: Int32Array;
  private readonly stamps: Uint32Array;
  private stamp = 0;

  /**
   * @param segments the occluders; copied, so later changes to the array do not reach the grid.
   * @param cellSize side of a grid cell in metres. [default: 4]
   * @throws Error naming the segment and field when a coordinate is not finite, or when `cellSize` is not positive.
   */
  constructor(segments: readonly Segment[], cellSize = 4) {
    if (!(cellSize > 0) || !Number.isFinite(cellSize)) {
      throw new Error(`SegmentGrid: cellSize must be a positive number, got ${cellSize}`);
    }
    const n = segments.length;
    this.count = n;
    this.cellSize = cellSize;
    this.coords = new Float64Array(n * 4);
    let minX = Number.POSITIVE_INFINITY;
    let minY = Number.POSITIVE_INFINITY;
    let maxX = Number.NEGATIVE_INFINITY;
    let maxY = Number.NEGATIVE_INFINITY;
    for (let i = 0; i < n; i++) {
      const s = segments[i]!;
      for (const key of ['ax', 'ay', 'bx', 'by'] as const) {
        if (!Number.isFinite(s[key]))
          throw new Error(`SegmentGrid: segments[${i}].${key} must be finite, got ${s[key]}`);
      }
      this.coords.set([s.ax, s.ay, s.bx, s.by], i * 4);
      minX = Math.min(minX, s.ax, s.bx);
      minY = Math.min(minY, s.ay, s.by);
      maxX = Math.max(maxX, s.ax, s.bx);
      maxY = Math.max(maxY, s.ay, s.by);
    }
    if (n === 0) minX = minY = maxX = maxY = 0;
    this.minX = minX;
    this.minY = minY;
    this.cols = Math.max(1, Math.floor((maxX - minX) / cellSize) + 1);
    this.rows = Math.max(1, Math.floor((maxY - minY) / cellSize) + 1);
    this.cellStart = new Int32Array(this.cols * this.rows + 1);
    this.stamps = new Uint32Array(n);

    // Two passes: count the entries of each cell, then fill them (compressed sparse rows).
    const counts = new Int32Array(this.cols * this.rows);
    this.forCells((cell) => {
      counts[cell]!++;
    });
    for (let c = 0; c < counts.length; c++) this.cellStart[c + 1] = this.cellStart[c]! + counts[c]!;
    this.items = new Int32Array(this.cellStart[counts.length]!);
    counts.fill(0);
    this.forCells((cell, i) => {
      this.items[this.cellStart[cell]! + counts[cell]!++] = i;
    });
  }

  /** Calls `fn(cell, segment)` for every cell the segment's bounding box overlaps (construction only). */
  private forCells(fn: (cell: number, segment: number) => void): void {
    const c = this.coords;
    for (let i = 0; i < this.count; i++) {
      const x0 = this.col(Math.min(c[i * 4]!, c[i * 4 + 2]!));
      const x1 = this.col(Math.max(c[i * 4]!, c[i * 4 + 2]!));
      const y0 = this.row(Math.min(c[i * 4 + 1]!, c[i * 4 + 3]!));
      const y1 = this.row(Math.max(c[i * 4 + 1]!, c[i * 4 + 3]!));
      for (let y = y0; y <= y1; y++) for (let x = x0; x <= x1; x++) fn(y * this.cols + x, i);
    }
  }

  private col(x: number): number {
    return Math.min(this.cols - 1, Math.max(0, Math.floor((x - this.minX) / this.cellSize)));
  }

  private row(y: number): number {
    return Math.min(this.rows - 1, Math.max(0, Math.floor((y - this.minY) / this.cellSize)));
  }

  /**
   * Writes into `out` the index of every segment whose cell overlaps the box `[x0, x1] × [y0, y1]`, each once,
   * and returns how many. A superset: callers test the segments exactly. Allocates nothing.
   *
   * @param out at least `count` long, or the answer is cut short at `out.length`.
   * @param box `[x0, y0, x1, y1]`, metres: a typed array the caller reuses, since V8 boxes doubles passed as
   *   arguments to a call it does not inline.
   */
  query(out: Int32Array, box: Float64Array): number {
    const x0 = box[0]!;
    const y0 = box[1]!;
    const x1 = box[2]!;
    const y1 = box[3]!;
    if (this.count === 0 || !(x0 <= x1) || !(y0 <= y1)) return 0;
    // Boxes wholly outside the grid see nothing; clamping alone would report the border cells.
    const maxX = this.minX + this.cols * this.cellSize;
    const maxY = this.minY + this.rows * this.cellSize;
    if (x1 < this.minX || y1 < this.minY || x0 > maxX || y0 > maxY) return 0;
    this.stamp = (this.stamp + 1) >>> 0;
    if (this.stamp === 0) {
      // Wrapped after 2³² queries: clear so an old stamp cannot match.
      this.stamps.fill(0);
      this.stamp = 1;
    }
    const stamp = this.stamp;
    // The cells are worked out here rather than through col()/row(): when V8's inlining budget runs out before
    // those calls (it did in the visibility polygon's broad phase), each double argument is boxed, 16 bytes.
    const cols = this.cols;
    const rows = this.rows;
    const size = this.cellSize;
    const cx0 = Math.min(cols - 1, Math.max(0, Math.floor((x0 - this.minX) / size)));
    const cx1 = Math.min(cols - 1, Math.max(0, Math.floor((x1 - this.minX) / size)));
    const cy0 = Math.min(rows - 1, Math.max(0, Math.floor((y0 - this.minY) / size)));
    const cy1 = Math.min(rows - 1, Math.max(0, Math.floor((y1 - this.minY) / size)));
    let n = 0;
    for (let y = cy0; y <= cy1; y++) {
      for (let x = cx0; x <= cx1; x++) {
        const cell = y * cols + x;
        for (let k = this.cellStart[cell]!, end = this.cellStart[cell + 1]!; k < end; k++) {
          const i = this.items[k]!;
          if (this.stamps[i] === stamp) continue;
          this.stamps[i] = stamp;
          if (n >= out.length) return n;
          out[n++] = i;
        }
      }
    }
    return n;
  }
}
