/**
 * Jump point search (Harabor & Grastien, "Online Graph Pruning for Pathfinding on Grid Maps", AAAI 2011), in
 * the variant that forbids corner cutting. On a grid where every step costs its length, many shortest paths
 * are symmetric; JPS keeps one of them by scanning straight and diagonal runs and stopping only at "jump points"
 * (cells with a forced neighbour, or the goal), so A* expands those instead of every cell. Lengths stay
 * shortest. Works on the padded walkability array of a {@link Grid} (its blocked border ends every scan).
 *
 * @internal
 */

/**
 * Scans from `c` along the straight offset `d` (±1 or ±stride); `side` is the perpendicular offset (stride or 1).
 * Stops at the goal or at a cell with a forced neighbour: a side cell that is open while the cell behind it
 * (against the direction of travel) is blocked, so no diagonal step of an earlier cell could have reached it.
 * Returns the cell, or -1 when a wall ends the run.
 */
export function jumpStraight(walk: Uint8Array, c: number, d: number, side: number, goal: number): number {
  for (;;) {
    c += d;
    if (walk[c] !== 1) return -1;
    if (c === goal) return c;
    if (
      (walk[c - side] === 1 && walk[c - side - d] !== 1) ||
      (walk[c + side] === 1 && walk[c + side - d] !== 1)
    )
      return c;
  }
}

/**
 * Scans diagonally from `c` by `dx + dy` (dx = ±1, dy = ±stride), each step needing both straight neighbours
 * open. Without corner cutting a diagonal move has no forced neighbours of its own: it stops where one of its two
 * straight scans would find a jump point, or at the goal. Returns the cell, or -1.
 */
export function jumpDiagonal(
  walk: Uint8Array,
  c: number,
  dx: number,
  dy: number,
  stride: number,
  goal: number,
): number {
  for (;;) {
    if (walk[c + dx] !== 1 || walk[c + dy] !== 1 || walk[c + dx + dy] !== 1) return -1;
    c += dx + dy;
    if (c === goal) return c;
    if (jumpStraight(walk, c, dx, stride, goal) !== -1 || jumpStraight(walk, c, dy, 1, goal) !== -1) return c;
  }
}
