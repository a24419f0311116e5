/**
 * The physics queries procanim needs, and nothing more, so that the motion director and the AI run over any
 * engine. Implementations: {@link MemoryAdapter} (pure, in-memory; tests and workers) and `PlanckAdapter`
 * (`procanim/planck`). Units are the adapter's world units (metres for planck unless it is given a scale).
 */
import type { Vec2Like } from '../math/Vec2';

/** The closest hit of a ray, written into a caller-owned object. */
export interface RayHit {
  /** Where the ray first touches a shape. */
  point: Vec2Like;
  /** Unit surface normal at the hit, pointing out of the shape (toward the ray's start). */
  normal: Vec2Like;
  /** Position of the hit along the ray, 0 at `from`, 1 at `to`. */
  fraction: number;
}

/**
 * Decides whether a shape takes part in a query. `H` is the adapter's handle for a shape: a planck `Fixture`
 * for `PlanckAdapter`, the shape record for `MemoryAdapter`. Return `false` to ignore the shape.
 */
export type QueryFilter<H = unknown> = (handle: H) => boolean;

export interface PhysicsAdapter<H = unknown> {
  /**
   * Casts a ray from `from` to `to` and writes the closest hit into `out`.
   * @returns `true` when something was hit (then `out` is filled), `false` otherwise (then `out` is untouched).
   */
  rayCast(from: Vec2Like, to: Vec2Like, out: RayHit, filter?: QueryFilter<H>): boolean;
  /** Whether a circle overlaps any shape (exact shape test, not bounding boxes). */
  overlapCircle(center: Vec2Like, radius: number, filter?: QueryFilter<H>): boolean;
  /** Whether a point lies inside any solid shape. */
  containsPoint(point: Vec2Like, filter?: QueryFilter<H>): boolean;
}

/** Creates a {@link RayHit} to reuse across queries. Call once at set-up, not per frame. */
export function createRayHit(): RayHit {
  return { point: { x: 0, y: 0 }, normal: { x: 0, y: 0 }, fraction: 1 };
}
