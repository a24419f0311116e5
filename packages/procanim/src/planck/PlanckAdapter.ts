/**
 * The {@link PhysicsAdapter} over a planck.js `World`.
 *
 * Queries walk planck's broad-phase tree themselves and then test each candidate fixture's exact shape (circle,
 * edge, chain, polygon) with the same geometry as {@link MemoryAdapter}, so a query allocates nothing: planck's
 * own `World.rayCast` and `queryAABB` create several objects per call and per candidate. When the tree is not
 * reachable (a planck build that renamed its internals), the adapter falls back to `world.rayCast` (clipping to
 * the closest hit by returning its fraction) and `world.queryAABB` followed by the same exact tests.
 */
import type { AABBValue, Fixture, World } from 'planck';
import type { Vec2Like } from '../math/Vec2';
import type { PhysicsAdapter, QueryFilter, RayHit } from '../physics/PhysicsAdapter';
import { overlapsFixture, PlanckQuery, rayFixture } from './fixtureTests';

/** Options of a {@link PlanckAdapter}. */
export interface PlanckAdapterDef {
  /**
   * Caller units per planck metre: with 32, callers pass and receive pixels and the adapter divides by 32
   * before asking planck. Normals and fractions are unit-free. [default: 1]
   */
  pixelsPerMeter?: number;
  /** Whether sensor fixtures take part in queries. [default: false] */
  includeSensors?: boolean;
  /** Use planck's public queries instead of walking the tree (tests compare both paths). @internal */
  publicQueries?: boolean;
}

/** The part of planck's broad-phase tree the fast path reads. @internal */
interface TreeNodeLike {
  aabb: { lowerBound: Vec2Like; upperBound: Vec2Like };
  child1: TreeNodeLike | null;
  child2: TreeNodeLike | null;
  userData: { fixture: Fixture; childIndex: number } | null;
}

function rootOf(world: World): TreeNodeLike | null | undefined {
  const bp = (world as unknown as { m_broadPhase?: { m_tree?: { m_root?: TreeNodeLike | null } } })
    .m_broadPhase;
  return bp?.m_tree ? (bp.m_tree.m_root ?? null) : undefined;
}

/**
 * @example
 * import { World, Box, Vec2 } from 'planck';
 * import { createRayHit } from 'procanim';
 * import { PlanckAdapter } from 'procanim/planck';
 * const world = new World({ gravity: new Vec2(0, -10) });
 * world.createBody().createFixture(new Box(10, 0.5));
 * const physics = new PlanckAdapter(world);
 * const hit = createRayHit();
 * physics.rayCast({ x: 0, y: 3 }, { x: 0, y: -3 }, hit); // hit.point ≈ (0, 0.5)
 */
export class PlanckAdapter implements PhysicsAdapter<Fixture> {
  readonly world: World;
  readonly pixelsPerMeter: number;
  private readonly includeSensors: boolean;
  private readonly fast: boolean;
  /** Traversal stack, grown once and reused. @internal */
  private readonly stack: TreeNodeLike[] = [];

  /** The query in progress (numbers in an object, not in arguments, so nothing is boxed). @internal */
  private readonly q = new PlanckQuery();
  // Read by the fallback query callbacks, which are made once here rather than per call.
  private qFilter: QueryFilter<Fixture> | undefined = undefined;
  private qFound = false;
  private readonly from = { x: 0, y: 0 };
  private readonly to = { x: 0, y: 0 };
  private readonly box = { lowerBound: { x: 0, y: 0 }, upperBound: { x: 0, y: 0 } } satisfies AABBValue;

  constructor(world: World, def: PlanckAdapterDef = {}) {
    const ppm = def.pixelsPerMeter ?? 1;
    if (!(Number.isFinite(ppm) && ppm > 0))
      throw new Error(`PlanckAdapter: 'pixelsPerMeter' must be a finite number > 0, got ${ppm}`);
    this.world = world;
    this.pixelsPerMeter = ppm;
    this.includeSensors = def.includeSensors ?? false;
    this.fast = !def.publicQueries && rootOf(world) !== undefined;
  }

  rayCast(from: Vec2Like, to: Vec2Like, out: RayHit, filter?: QueryFilter<Fixture>): boolean {
    const k = 1 / this.pixelsPerMeter;
    const px = from.x * k;
    const py = from.y * k;
    const dx = to.x * k - px;
    const dy = to.y * k - py;
    if (!Number.isFinite(px + py + dx + dy) || (dx === 0 && dy === 0)) return false;
    this.q.x = px;
    this.q.y = py;
    this.q.dx = dx;
    this.q.dy = dy;
    this.q.best = 1;
    this.q.hit = false;
    this.qFilter = filter;
    if (this.fast) this.rayTree();
    else {
      this.from.x = px;
      this.from.y = py;
      this.to.x = px + dx;
      this.to.y = py + dy;
      this.world.rayCast(this.from, this.to, this.onRayFixture);
    }
    this.qFilter = undefined;
    if (!this.q.hit) return false;
    const t = this.q.best;
    out.fraction = t;
    out.point.x = (px + dx * t) * this.pixelsPerMeter;
    out.point.y = (py + dy * t) * this.pixelsPerMeter;
    out.normal.x = this.q.nx;
    out.normal.y = this.q.ny;
    return true;
  }

  overlapCircle(center: Vec2Like, radius: number, filter?: QueryFilter<Fixture>): boolean {
    const k = 1 / this.pixelsPerMeter;
    this.q.x = center.x * k;
    this.q.y = center.y * k;
    this.q.r = radius * k;
    return this.overlapQuery(filter);
  }

  containsPoint(point: Vec2Like, filter?: QueryFilter<Fixture>): boolean {
    const k = 1 / this.pixelsPerMeter;
    this.q.x = point.x * k;
    this.q.y = point.y * k;
    this.q.r = 0;
    return this.overlapQuery(filter);
  }

  private accepts(fixture: Fixture): boolean {
    if (fixture.isSensor() && !this.includeSensors) return false;
    return this.qFilter === undefined || this.qFilter(fixture);
  }

  private overlapQuery(filter: QueryFilter<Fixture> | undefined): boolean {
    const x = this.q.x;
    const y = this.q.y;
    const r = this.q.r;
    if (!Number.isFinite(x + y + r) || r < 0) return false;
    this.qFilter = filter;
    this.qFound = false;
    if (this.fast) this.overlapTree();
    else {
      this.box.lowerBound.x = x - r;
      this.box.lowerBound.y = y - r;
      this.box.upperBound.x = x + r;
      this.box.upperBound.y = y + r;
      this.world.queryAABB(this.box, this.onQueryFixture);
    }
    this.qFilter = undefined;
    return this.qFound;
  }

  private rayTree(): void {
    const px = this.q.x;
    const py = this.q.y;
    const dx = this.q.dx;
    const dy = this.q.dy;
    const root = rootOf(this.world);
    if (!root) return;
    const stack = this.stack;
    // Separating axis of the segment (Gino van den Bergen, p. 80): |v·(p − c)| > |v|·h with v ⊥ d.
    const len = Math.sqrt(dx * dx + dy * dy);
    const vx = -dy / len;
    const vy = dx / len;
    const avx = Math.abs(vx);
    const avy = Math.abs(vy);
    let sp = 0;
    stack[sp++] = root;
    while (sp > 0) {
      const node = stack[--sp]!;
      const lo = node.aabb.lowerBound;
      const hi = node.aabb.upperBound;
      const ex = px + dx * this.q.best;
      const ey = py + dy * this.q.best;
      if (Math.max(px, ex) < lo.x || Math.min(px, ex) > hi.x) continue;
      if (Math.max(py, ey) < lo.y || Math.min(py, ey) > hi.y) continue;
      const cx = (lo.x + hi.x) * 0.5;
      const cy = (lo.y + hi.y) * 0.5;
      if (Math.abs(vx * (px - cx) + vy * (py - cy)) - (avx * (hi.x - cx) + avy * (hi.y - cy)) > 0) continue;
      if (node.child1 === null || node.child1 === undefined) {
        const proxy = node.userData;
        if (proxy && this.accepts(proxy.fixture)) rayFixture(this.q, proxy.fixture, proxy.childIndex);
      } else {
        stack[sp++] = node.child1;
        if (node.child2) stack[sp++] = node.child2;
      }
    }
  }

  private overlapTree(): void {
    const x = this.q.x;
    const y = this.q.y;
    const r = this.q.r;
    const root = rootOf(this.world);
    if (!root) return;
    const stack = this.stack;
    let sp = 0;
    stack[sp++] = root;
    while (sp > 0) {
      const node = stack[--sp]!;
      const lo = node.aabb.lowerBound;
      const hi = node.aabb.upperBound;
      if (x + r < lo.x || x - r > hi.x || y + r < lo.y || y - r > hi.y) continue;
      if (node.child1 === null || node.child1 === undefined) {
        const proxy = node.userData;
        if (
          proxy &&
          this.accepts(proxy.fixture) &&
          overlapsFixture(this.q, proxy.fixture, proxy.childIndex)
        ) {
          this.qFound = true;
          return;
        }
      } else {
        stack[sp++] = node.child1;
        if (node.child2) stack[sp++] = node.child2;
      }
    }
  }

  /** Fallback ray callback: keep the closest accepted hit and clip the ray to it (planck's closest-hit idiom). */
  private readonly onRayFixture = (
    fixture: Fixture,
    _point: Vec2Like,
    normal: Vec2Like,
    fraction: number,
  ): number => {
    if (!this.accepts(fixture)) return -1;
    if (!this.q.hit || fraction < this.q.best) {
      this.q.hit = true;
      this.q.best = fraction;
      this.q.nx = normal.x;
      this.q.ny = normal.y;
    }
    return fraction;
  };

  private readonly onQueryFixture = (fixture: Fixture): boolean => {
    if (!this.accepts(fixture)) return true;
    const count = fixture.getShape().getChildCount();
    for (let i = 0; i < count; i++) {
      if (overlapsFixture(this.q, fixture, i)) {
        this.qFound = true;
        return false;
      }
    }
    return true;
  };
}
