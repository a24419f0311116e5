/**
 * Tile-map boundaries merged into maximal straight segments: the occluders of the flashlight and the edges of
 * the planck static bodies (so nothing catches on tile seams).
 */

/**
 * A straight segment from `a` to `b`, in metres (1 tile = 1 m), y pointing down. Tile `(x, y)` covers
 * `[x, x + 1] × [y, y + 1]`.
 */
export interface Segment {
  ax: number;
  ay: number;
  bx: number;
  by: number;
}

/**
 * Every boundary between a solid and an empty tile, merged into maximal straight runs.
 *
 * **Orientation.** Walking from `a` to `b`, the solid side is on the right as seen on screen (y down): the
 * right-hand normal `(-(by - ay), bx - ax)` points into the solid tiles, its opposite into the open. So each
 * empty region is wound clockwise on screen, and every vertex has as many segments leaving it as arriving, which
 * is what lets the segments be stitched into closed planck chains. In planck's own maths (which does not care
 * that y is down) the same winding is counter-clockwise around solid, the Box2D polygon convention: planck's
 * edge normal `(ey, -ex)` points into the open side.
 *
 * **Map border.** Cells outside the map count as solid, so an empty tile on the border has no edge there: the
 * level must be closed by its own walls or the border acts as an invisible one (the camera never shows beyond the
 * map). This keeps the segment count down and means no occluder lies on the map's outline.
 *
 * **Maximal runs.** Two unit edges merge when they lie on the same grid line, touch, and have their solid on the
 * same side. Where two solid tiles meet only at a corner (a diagonal), the two runs through that corner have
 * opposite directions and stay separate.
 *
 * Order: horizontal segments line by line from the top, then vertical ones column by column from the left.
 *
 * @param solid `solid[y * width + x] !== 0` marks tile `(x, y)` solid.
 * @throws Error when `width`/`height` are not positive integers or `solid.length !== width * height`.
 * @example
 * // A 3×3 map with one open tile in the middle: four unit edges wound clockwise on screen.
 * const edges = mergeTileEdges(Uint8Array.of(1, 1, 1, 1, 0, 1, 1, 1, 1), 3, 3);
 * // [{ax: 2, ay: 1, bx: 1, by: 1}, {ax: 1, ay: 2, bx: 2, by: 2}, {ax: 1, ay: 1, bx: 1, by: 2}, {ax: 2, ay: 2, bx: 2, by: 1}]
 */
export function mergeTileEdges(solid: Uint8Array, width: number, height: number): Segment[] {
  if (!Number.isInteger(width) || width <= 0) {
    throw new Error(`mergeTileEdges: width must be a positive integer, got ${width}`);
  }
  if (!Number.isInteger(height) || height <= 0) {
    throw new Error(`mergeTileEdges: height must be a positive integer, got ${height}`);
  }
  if (solid.length !== width * height) {
    throw new Error(
      `mergeTileEdges: solid.length must be width × height = ${width * height}, got ${solid.length}`,
    );
  }
  const at = (x: number, y: number): boolean =>
    x < 0 || y < 0 || x >= width || y >= height || solid[y * width + x] !== 0;
  const out: Segment[] = [];

  // Horizontal grid lines y = j, between row j - 1 (above) and row j (below). Lines 0 and `height` are the map
  // border, where one side is outside (solid) and an edge would only exist over open border tiles: skipped.
  for (let j = 1; j < height; j++) {
    // run: 0 none, 1 solid below (walk east), -1 solid above (walk west); start is the run's first x.
    let run = 0;
    let start = 0;
    for (let x = 0; x <= width; x++) {
      let kind = 0;
      if (x < width) {
        const above = at(x, j - 1);
        const below = at(x, j);
        if (above !== below) kind = below ? 1 : -1;
      }
      if (kind !== run) {
        if (run === 1) out.push({ ax: start, ay: j, bx: x, by: j });
        else if (run === -1) out.push({ ax: x, ay: j, bx: start, by: j });
        run = kind;
        start = x;
      }
    }
  }

  // Vertical grid lines x = i, between column i - 1 (left) and column i (right).
  for (let i = 1; i < width; i++) {
    // run: 1 solid on the left (walk down), -1 solid on the right (walk up).
    let run = 0;
    let start = 0;
    for (let y = 0; y <= height; y++) {
      let kind = 0;
      if (y < height) {
        const left = at(i - 1, y);
        const right = at(i, y);
        if (left !== right) kind = left ? 1 : -1;
      }
      if (kind !== run) {
        if (run === 1) out.push({ ax: i, ay: start, bx: i, by: y });
        else if (run === -1) out.push({ ax: i, ay: y, bx: i, by: start });
        run = kind;
        start = y;
      }
    }
  }
  return out;
}
