/**
 * Remembering a target that went out of sight: where it was last seen, how long ago, how sure the agent still
 * is, and where to look for it (random points around the last sighting, spreading as the memory ages).
 */

import type { RandomFn } from '../../math/random';
import type { Vec2Like } from '../../math/Vec2';
import type { Grid } from '../Grid';

/** Options of a {@link Memory}. */
export interface MemoryDef {
  /** Seeded random source for search points (e.g. `mulberry32(seed)`). */
  random: RandomFn;
  /** Seconds until the target is forgotten; confidence falls linearly to 0 over it. [default: 10] */
  forgetAfter?: number;
  /** Search radius right after losing the target, in world units. [default: 1] */
  searchRadius?: number;
  /** How fast the search radius grows, world units per second (how far the target may have gone). [default: 1.5] */
  searchSpread?: number;
}

/**
 * @example
 * const memory = new Memory({ random: mulberry32(seed), forgetAfter: 8 });
 * if (seen) memory.observe(player.position);
 * memory.update(dt);
 * const n = memory.searchPoints(points, 4, grid); // x, y pairs around where the player vanished
 */
export class Memory {
  readonly forgetAfter: number;
  readonly searchRadius: number;
  readonly searchSpread: number;
  /** Last known x and y (meaningful while {@link known}). */
  x = 0;
  y = 0;
  /** Seconds since the last observation. */
  age = 0;
  private base = 0;
  private readonly random: RandomFn;
  private readonly cell = { x: 0, y: 0 };

  constructor(def: MemoryDef) {
    if (typeof def.random !== 'function')
      throw new TypeError('Memory: random must be a function returning [0, 1)');
    this.random = def.random;
    this.forgetAfter = check('forgetAfter', def.forgetAfter ?? 10);
    if (this.forgetAfter === 0) throw new RangeError('Memory: forgetAfter must be > 0, got 0');
    this.searchRadius = check('searchRadius', def.searchRadius ?? 1);
    this.searchSpread = check('searchSpread', def.searchSpread ?? 1.5);
  }

  /** Whether a target is remembered at all. */
  get known(): boolean {
    return this.base > 0;
  }

  /** How sure the agent is of the last known position: the observation's confidence, fading to 0 with age. */
  get confidence(): number {
    return this.base * Math.max(0, 1 - this.age / this.forgetAfter);
  }

  /** Records a sighting (or a strong guess, with `confidence` < 1). Non-finite positions are ignored. */
  observe(p: Vec2Like, confidence = 1): void {
    if (!Number.isFinite(p.x) || !Number.isFinite(p.y) || !(confidence > 0)) return;
    this.x = p.x;
    this.y = p.y;
    this.age = 0;
    this.base = Math.min(1, confidence);
  }

  /** Ages the memory by `dt` seconds; past `forgetAfter` the target is forgotten. */
  update(dt: number): void {
    if (!(dt > 0) || !Number.isFinite(dt) || this.base === 0) return;
    this.age += dt;
    if (this.age >= this.forgetAfter) this.forget();
  }

  forget(): void {
    this.base = 0;
    this.age = 0;
  }

  /** Writes the last known position into `out`; returns `false` (out untouched) when nothing is remembered. */
  lastKnown(out: Vec2Like): boolean {
    if (this.base === 0) return false;
    out.x = this.x;
    out.y = this.y;
    return true;
  }

  /**
   * Writes up to `count` search points as x, y pairs into `out`: uniform in a disc around the last known
   * position whose radius is `searchRadius + searchSpread × age`. With a grid, only centres of walkable cells
   * connected to the last known cell are kept (a few tries per point). Returns how many points were written.
   */
  searchPoints(out: Float64Array, count: number, grid?: Grid): number {
    if (this.base === 0) return 0;
    const n = Math.min(count, out.length >> 1);
    const radius = this.searchRadius + this.searchSpread * this.age;
    let home = -1;
    if (grid) {
      grid.worldToCell(this, this.cell);
      home = grid.componentOf(this.cell.x, this.cell.y);
    }
    let written = 0;
    for (let tries = 0; written < n && tries < n * 8; tries++) {
      // sqrt makes the points uniform over the disc's area, not bunched at its centre
      const r = radius * Math.sqrt(this.random());
      const a = this.random() * Math.PI * 2;
      let px = this.x + r * Math.cos(a);
      let py = this.y + r * Math.sin(a);
      if (grid) {
        this.cell.x = px;
        this.cell.y = py;
        grid.worldToCell(this.cell, this.cell);
        const c = grid.componentOf(this.cell.x, this.cell.y);
        if (c < 0 || (home >= 0 && c !== home)) continue;
        grid.cellToWorld(this.cell.x, this.cell.y, this.cell);
        px = this.cell.x;
        py = this.cell.y;
      }
      out[written * 2] = px;
      out[written * 2 + 1] = py;
      written++;
    }
    return written;
  }
}

function check(name: string, v: number): number {
  if (!(v >= 0) || !Number.isFinite(v))
    throw new RangeError(`Memory: ${name} must be a finite number ≥ 0, got ${v}`);
  return v;
}
