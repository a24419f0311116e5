/**
 * One-call A*: {@link findPath} runs a whole {@link PathSearch} and writes the result into a {@link GridPath}.
 */
import type { Vec2Like } from '../math/Vec2';
import type { Grid } from './Grid';
import { GridPath } from './GridPath';
import { DEFAULT_PATH_OPTIONS, type PathOptions, PathSearch } from './PathSearch';

/** One search object per grid, made on first use, so one-call searches allocate no arrays. @internal */
const searches = new WeakMap<Grid, PathSearch>();

/**
 * The shortest path between two cells (integer cell coordinates; convert world points with
 * `grid.worldToCell`). Writes into `out` when given (then nothing is allocated once `out` is big enough),
 * otherwise returns a new {@link GridPath}. `out.found` is `false` when there is no path, which is answered
 * without a search when the goal is blocked or unreachable.
 *
 * @example
 * const path = findPath(grid, { x: 1, y: 1 }, { x: 30, y: 12 }, { smooth: true });
 * if (path.found) follow(path.waypoints, path.waypointCount);
 */
export function findPath(
  grid: Grid,
  start: Vec2Like,
  goal: Vec2Like,
  options: PathOptions = DEFAULT_PATH_OPTIONS,
  out: GridPath = new GridPath(),
): GridPath {
  let search = searches.get(grid);
  if (!search) {
    search = new PathSearch(grid);
    searches.set(grid, search);
  }
  search.start(start.x, start.y, goal.x, goal.y, options);
  search.step();
  return search.writePath(out);
}
