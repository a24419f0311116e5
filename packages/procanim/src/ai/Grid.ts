/**
 * A rectangle of square cells, each walkable or blocked and with a movement cost, stored in typed arrays so that
 * A* and line tests read it without objects. Built from a tile array, from text rows, or from a
 * {@link PhysicsAdapter} overlap test (a circle at each cell centre, as the original grid manager did).
 */
import type { Vec2Like } from '../math/Vec2';
import type { PhysicsAdapter, QueryFilter } from '../physics/PhysicsAdapter';
import { labelComponents } from './labelComponents';

/** Where the grid sits in the world and how big its cells are. */
export interface GridPlacement {
  /** World x of the grid's left edge (cell column 0 starts here). [default: 0] */
  originX?: number;
  /** World y of the grid's top edge (cell row 0 starts here). [default: 0] */
  originY?: number;
  /** Side of a cell in world units. [default: 1] */
  cellSize?: number;
}

/** A grid as plain, structured-clone-safe data (see {@link Grid.toJSON}); posts to a worker as is. */
export interface GridData {
  width: number;
  height: number;
  originX: number;
  originY: number;
  cellSize: number;
  /** `width × height` bytes, row-major from the top-left: 1 = walkable, 0 = blocked. */
  walkable: Uint8Array;
  /** `width × height` cost multipliers (≥ 1), row-major. */
  cost: Float32Array;
}

/** Options of {@link Grid.fromPhysics}. */
export interface PhysicsGridDef<H = unknown> extends GridPlacement {
  width: number;
  height: number;
  /** Radius of the overlap circle tested at each cell centre. [default: cellSize / 2 − 0.01·cellSize] */
  radius?: number;
  /** Shapes to consider; others are ignored. [default: all] */
  filter?: QueryFilter<H>;
}

function checkSize(name: string, v: number): void {
  if (!Number.isInteger(v) || v < 1 || v > 1 << 14)
    throw new RangeError(`Grid: ${name} must be an integer in [1, 16384], got ${v}`);
}

/**
 * Cells over a rectangle. Columns grow with world x, rows with world y, starting at `(originX, originY)`.
 * Internally every array has a one-cell blocked border, so neighbour loops need no bounds checks.
 *
 * @example
 * const grid = Grid.fromRows(['....', '.##.', '....']);
 * grid.isWalkable(1, 1); // false
 * grid.cellToWorld(3, 2, out); // out = { x: 3.5, y: 2.5 }
 */
export class Grid {
  readonly width: number;
  readonly height: number;
  readonly originX: number;
  readonly originY: number;
  readonly cellSize: number;
  /** Row length of the padded arrays (`width + 2`). @internal */
  readonly stride: number;
  /** Padded walkability, 1 = walkable. Read by the search; write through {@link setWalkable}. @internal */
  readonly walk: Uint8Array;
  /** Padded cost multipliers. @internal */
  readonly cost: Float32Array;
  /** Cells whose cost is not 1; while 0, 8-way searches may use jump point search. @internal */
  costlyCells = 0;
  /** Increments on every change of walkability or cost, so caches (paths, copies) can tell they are stale. */
  version = 0;
  private labels: Int32Array | null = null;
  private labelStack: Int32Array | null = null;
  private labelsValid = false;

  constructor(width: number, height: number, placement: GridPlacement = {}) {
    checkSize('width', width);
    checkSize('height', height);
    const cellSize = placement.cellSize ?? 1;
    if (!(cellSize > 0) || !Number.isFinite(cellSize))
      throw new RangeError(`Grid: cellSize must be > 0, got ${cellSize}`);
    const originX = placement.originX ?? 0;
    const originY = placement.originY ?? 0;
    if (!Number.isFinite(originX) || !Number.isFinite(originY))
      throw new RangeError(`Grid: origin must be finite, got (${originX}, ${originY})`);
    this.width = width;
    this.height = height;
    this.cellSize = cellSize;
    this.originX = originX;
    this.originY = originY;
    this.stride = width + 2;
    const n = this.stride * (height + 2);
    this.walk = new Uint8Array(n);
    this.cost = new Float32Array(n).fill(1);
    // Every cell starts walkable; the border stays blocked.
    for (let y = 0; y < height; y++)
      this.walk.fill(1, (y + 1) * this.stride + 1, (y + 1) * this.stride + 1 + width);
  }

  /**
   * Builds a grid from a row-major tile array: a tile is blocked when `isBlocked(tile)` says so
   * (by default, any non-zero tile).
   */
  static fromTiles(
    tiles: ArrayLike<number>,
    width: number,
    height: number,
    placement: GridPlacement = {},
    isBlocked: (tile: number) => boolean = (t) => t !== 0,
  ): Grid {
    const grid = new Grid(width, height, placement);
    if (tiles.length !== width * height)
      throw new RangeError(
        `Grid.fromTiles: tiles.length must be width × height = ${width * height}, got ${tiles.length}`,
      );
    for (let y = 0; y < height; y++)
      for (let x = 0; x < width; x++)
        if (isBlocked(tiles[y * width + x]!)) grid.walk[(y + 1) * grid.stride + x + 1] = 0;
    return grid;
  }

  /** Builds a grid from text rows (row 0 on top); characters in `passable` are walkable, all others blocked. */
  static fromRows(rows: readonly string[], placement: GridPlacement = {}, passable = '.'): Grid {
    const width = rows[0]?.length ?? 0;
    rows.forEach((r, i) => {
      if (r.length !== width)
        throw new RangeError(`Grid.fromRows: rows[${i}] has length ${r.length}, expected ${width}`);
    });
    const grid = new Grid(width, rows.length, placement);
    for (let y = 0; y < rows.length; y++)
      for (let x = 0; x < width; x++)
        if (!passable.includes(rows[y]![x]!)) grid.walk[(y + 1) * grid.stride + x + 1] = 0;
    return grid;
  }

  /**
   * Builds a grid by asking the physics engine whether a circle at each cell centre overlaps a shape: such cells
   * are blocked.
   *
   * @example
   * const grid = Grid.fromPhysics(adapter, { width: 64, height: 32, cellSize: 1 });
   */
  static fromPhysics<H>(adapter: PhysicsAdapter<H>, def: PhysicsGridDef<H>): Grid {
    const grid = new Grid(def.width, def.height, def);
    grid.refreshFromPhysics(adapter, 0, 0, def.width - 1, def.height - 1, def.radius, def.filter);
    return grid;
  }

  /** Rebuilds a grid from {@link GridData} (for example inside a worker). */
  static fromJSON(data: GridData): Grid {
    const grid = new Grid(data.width, data.height, data);
    const n = data.width * data.height;
    if (data.walkable.length !== n || data.cost.length !== n)
      throw new RangeError(`Grid.fromJSON: walkable and cost must hold ${n} cells`);
    for (let y = 0; y < data.height; y++)
      for (let x = 0; x < data.width; x++) {
        const i = (y + 1) * grid.stride + x + 1;
        grid.walk[i] = data.walkable[y * data.width + x] ? 1 : 0;
        grid.setCost(x, y, data.cost[y * data.width + x]!);
      }
    return grid;
  }

  /** Copies the grid into plain, structured-clone-safe data. */
  toJSON(): GridData {
    const { width, height } = this;
    const walkable = new Uint8Array(width * height);
    const cost = new Float32Array(width * height);
    for (let y = 0; y < height; y++)
      for (let x = 0; x < width; x++) {
        const i = (y + 1) * this.stride + x + 1;
        walkable[y * width + x] = this.walk[i]!;
        cost[y * width + x] = this.cost[i]!;
      }
    const { originX, originY, cellSize } = this;
    return { width, height, originX, originY, cellSize, walkable, cost };
  }

  /** Whether (x, y) is a cell of the grid (integers only). */
  inBounds(x: number, y: number): boolean {
    return (
      Number.isInteger(x) && Number.isInteger(y) && x >= 0 && y >= 0 && x < this.width && y < this.height
    );
  }

  /** Whether cell (x, y) can be entered; `false` outside the grid. */
  isWalkable(x: number, y: number): boolean {
    return this.inBounds(x, y) && this.walk[(y + 1) * this.stride + x + 1] === 1;
  }

  /** Marks one cell walkable or blocked, without a rebuild. Returns `false` (and changes nothing) off the grid. */
  setWalkable(x: number, y: number, walkable: boolean): boolean {
    if (!this.inBounds(x, y)) return false;
    const i = (y + 1) * this.stride + x + 1;
    const v = walkable ? 1 : 0;
    if (this.walk[i] !== v) {
      this.walk[i] = v;
      this.labelsValid = false;
      this.version++;
    }
    return true;
  }

  /** Cost multiplier of entering cell (x, y) (1 = normal); `NaN` off the grid. */
  getCost(x: number, y: number): number {
    return this.inBounds(x, y) ? this.cost[(y + 1) * this.stride + x + 1]! : Number.NaN;
  }

  /**
   * Sets the cost multiplier of entering cell (x, y). It must be ≥ 1 so that the distance heuristics stay
   * admissible (paths stay shortest). Returns `false` and changes nothing for an invalid cost or cell.
   */
  setCost(x: number, y: number, cost: number): boolean {
    if (!this.inBounds(x, y) || !(cost >= 1) || !Number.isFinite(cost)) return false;
    const i = (y + 1) * this.stride + x + 1;
    const old = this.cost[i]!;
    this.cost[i] = cost;
    // Float32 storage: compare what was stored, not what was asked for.
    this.costlyCells += (this.cost[i] !== 1 ? 1 : 0) - (old !== 1 ? 1 : 0);
    this.version++;
    return true;
  }

  /**
   * Re-tests the cells of the inclusive rectangle [x0, x1] × [y0, y1] against the physics engine: for a door that
   * opened or a crate that moved. Cells outside the grid are skipped.
   */
  refreshFromPhysics<H>(
    adapter: PhysicsAdapter<H>,
    x0: number,
    y0: number,
    x1: number,
    y1: number,
    radius = this.cellSize * 0.49,
    filter?: QueryFilter<H>,
  ): void {
    const centre = { x: 0, y: 0 };
    const xa = Math.max(0, Math.floor(Math.min(x0, x1)));
    const xb = Math.min(this.width - 1, Math.floor(Math.max(x0, x1)));
    const ya = Math.max(0, Math.floor(Math.min(y0, y1)));
    const yb = Math.min(this.height - 1, Math.floor(Math.max(y0, y1)));
    for (let y = ya; y <= yb; y++)
      for (let x = xa; x <= xb; x++) {
        this.cellToWorld(x, y, centre);
        this.setWalkable(x, y, !adapter.overlapCircle(centre, radius, filter));
      }
  }

  /** Writes the cell containing world point `p` into `out` (may lie off the grid; check {@link inBounds}). */
  worldToCell(p: Vec2Like, out: Vec2Like): Vec2Like {
    out.x = Math.floor((p.x - this.originX) / this.cellSize);
    out.y = Math.floor((p.y - this.originY) / this.cellSize);
    return out;
  }

  /** Writes the world position of the centre of cell (x, y) into `out`. */
  cellToWorld(x: number, y: number, out: Vec2Like): Vec2Like {
    out.x = this.originX + (x + 0.5) * this.cellSize;
    out.y = this.originY + (y + 0.5) * this.cellSize;
    return out;
  }

  /**
   * Connected-component label of cell (x, y): two walkable cells share a label exactly when a path joins them
   * (4-way and 8-way alike, because a diagonal step that cuts no corner can be replaced by two straight ones).
   * Returns -1 for blocked or off-grid cells. Labels are computed on first use after a change, in O(cells).
   */
  componentOf(x: number, y: number): number {
    if (!this.isWalkable(x, y)) return -1;
    if (!this.labelsValid) {
      this.labels ??= new Int32Array(this.walk.length);
      this.labelStack ??= new Int32Array(this.walk.length);
      labelComponents(this.walk, this.stride, this.labels, this.labelStack);
      this.labelsValid = true;
    }
    return this.labels![(y + 1) * this.stride + x + 1]!;
  }
}
