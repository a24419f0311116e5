/**
 * Occlusion tests for the senses: "is the straight line between two points clear?", answered by the grid or by
 * the physics engine, behind one function type so a sense works with either.
 */
import type { Vec2Like } from '../../math/Vec2';
import { createRayHit, type PhysicsAdapter, type QueryFilter } from '../../physics/PhysicsAdapter';
import type { Grid } from '../Grid';
import { countBlockedOnLine, hasLineOfSight } from '../gridLine';

/** `true` when nothing blocks the segment from `from` to `to`. */
export type LineTest = (from: Vec2Like, to: Vec2Like) => boolean;
/** How many walls (blocked cells) lie between two points. */
export type WallCounter = (from: Vec2Like, to: Vec2Like) => number;

/** Line of sight through the grid's cells (no squeezing between diagonal walls). */
export function gridLineTest(grid: Grid): LineTest {
  return (from, to) => hasLineOfSight(grid, from.x, from.y, to.x, to.y);
}

/** Line of sight by a physics ray cast: clear when the ray hits nothing. Its hit record is made once, here. */
export function physicsLineTest<H>(adapter: PhysicsAdapter<H>, filter?: QueryFilter<H>): LineTest {
  const hit = createRayHit();
  return (from, to) => !adapter.rayCast(from, to, hit, filter);
}

/** Blocked grid cells crossed by the segment (each one muffles a sound once). */
export function gridWallCounter(grid: Grid): WallCounter {
  return (from, to) => countBlockedOnLine(grid, from.x, from.y, to.x, to.y);
}
