/**
 * The result of a path search, written into storage the caller keeps: reuse one {@link GridPath} per agent and
 * searches allocate nothing once its arrays have grown to the longest path.
 */

/**
 * A path found on a {@link Grid}: cells from start to goal, its cost, and world waypoints (every cell centre,
 * or the string-pulled corners when smoothing was asked for).
 *
 * @example
 * const path = new GridPath();
 * if (findPath(grid, start, goal, {}, path).found) for (let i = 0; i < path.waypointCount; i++) steerTo(path.waypointX(i), path.waypointY(i));
 */
export class GridPath {
  /** Whether the last search reached the goal. */
  found = false;
  /** Total cost: the sum of step lengths (1 or √2 in cells) times the cost of each entered cell. 0 when not found. */
  cost = 0;
  /** Number of cells in {@link cells}. */
  length = 0;
  /** Cell indices (`y × width + x`), start first. Only the first {@link length} are meaningful. */
  cells: Int32Array;
  /** Number of waypoints in {@link waypoints}. */
  waypointCount = 0;
  /** World positions as x, y pairs, start first. Only the first 2 × {@link waypointCount} are meaningful. */
  waypoints: Float64Array;

  constructor(capacity = 64) {
    this.cells = new Int32Array(Math.max(1, capacity));
    this.waypoints = new Float64Array(Math.max(2, capacity * 2));
  }

  /** Empties the path (found = false). */
  clear(): this {
    this.found = false;
    this.cost = 0;
    this.length = 0;
    this.waypointCount = 0;
    return this;
  }

  /** World x of waypoint i. */
  waypointX(i: number): number {
    return this.waypoints[i * 2]!;
  }

  /** World y of waypoint i. */
  waypointY(i: number): number {
    return this.waypoints[i * 2 + 1]!;
  }

  /** Grows the cell storage to hold `n` cells (keeping nothing). @internal */
  reserve(n: number): void {
    if (this.cells.length < n) this.cells = new Int32Array(Math.max(n, this.cells.length * 2));
    if (this.waypoints.length < n * 2)
      this.waypoints = new Float64Array(Math.max(n * 2, this.waypoints.length * 2));
  }
}
