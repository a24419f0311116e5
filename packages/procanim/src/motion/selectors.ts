/**
 * Ready-made target selectors. Each factory runs once at set-up and returns one function; the function writes
 * `target.nextTarget` (and `target.normal`) and allocates nothing. Directions: `down` is the gravity direction
 * of your world, (0, −1) for y up (the default) or (0, 1) for a y-down screen.
 *
 * Optional numbers are kept as −1 when unset and read as `x + 0` in branches: V8 types a captured variable
 * loosely, and a branch yielding it unconverted would box the result on every call.
 */
import type { RandomFn } from '../math/random';
import type { Vec2Like } from '../math/Vec2';
import { createRayHit, type PhysicsAdapter, type QueryFilter } from '../physics/PhysicsAdapter';
import type { TargetSelector } from './Rule';

/** Options every ray-casting selector shares. */
export interface SelectorPhysics<H = unknown> {
  physics: PhysicsAdapter<H>;
  /** Which shapes count as ground or grip. [default: all] */
  filter?: QueryFilter<H>;
  /** Gravity direction, a unit vector. [default: (0, −1)] */
  down?: Vec2Like;
}

/** @internal */
const origin: Vec2Like = { x: 0, y: 0 };
/** @internal */
const end: Vec2Like = { x: 0, y: 0 };
/** @internal */
const anchor: Vec2Like = { x: 0, y: 0 };

/** Throws unless the selector was given a physics adapter and a random function (checked once, at set-up). */
function requirePhysicsAndRandom<H>(
  where: string,
  physics: PhysicsAdapter<H> | undefined,
  random: unknown,
): void {
  if (!physics || typeof physics.rayCast !== 'function')
    throw new Error(`${where}: 'physics' must be a PhysicsAdapter`);
  if (typeof random !== 'function') throw new Error(`${where}: 'random' must be a function () => [0, 1)`);
}

function unitDown(down: Vec2Like | undefined, where: string): Vec2Like {
  const d = down ?? { x: 0, y: -1 };
  const len = Math.sqrt(d.x * d.x + d.y * d.y);
  if (!(len > 0) || !Number.isFinite(len))
    throw new Error(`${where}: 'down' must be a non-zero finite vector, got (${d.x}, ${d.y})`);
  return { x: d.x / len, y: d.y / len };
}

function nonNegative(where: string, name: string, v: number | undefined, fallback: number): number {
  if (v === undefined) return fallback;
  if (typeof v !== 'number' || Number.isNaN(v) || v < 0)
    throw new Error(`${where}: '${name}' must be a number ≥ 0, got ${v}`);
  return v;
}

/** Options of {@link groundRaySelector}. */
export interface GroundRayDef<H = unknown> extends SelectorPhysics<H> {
  random: RandomFn;
  /** How far ahead of the attachment, along the direction of travel, to look while moving. [default: 0.5] */
  stride?: number;
  /** Random ± added to the stride at each selection, so steps vary. [default: 0.25] */
  spread?: number;
  /** Below this speed along the ground the limb looks straight down. [default: 0.05] */
  minSpeed?: number;
  /** The ray starts this far above the attachment (steps up onto ledges). [default: 0.5] */
  above?: number;
  /** The ray reaches this far below the attachment. [default: 1.25 × chain reach, else 2] */
  length?: number;
  /** Hits farther than this from the attachment fail the selection. [default: chain reach, else no limit] */
  maxReach?: number;
}

/**
 * The ground under a point a stride ahead of the limb's attachment in the direction of travel, found by a
 * downward ray cast (The Dark Cave's spider, the player's legs). Fails when there is no ground within reach.
 *
 * @example
 * const legSelector = groundRaySelector({ physics, random, stride: 0.35, spread: 0.1 });
 */
export function groundRaySelector<H>(def: GroundRayDef<H>): TargetSelector {
  const where = 'groundRaySelector';
  const { physics, random, filter } = def;
  requirePhysicsAndRandom(where, physics, random);
  const down = unitDown(def.down, where);
  const stride = nonNegative(where, 'stride', def.stride, 0.5);
  const spread = nonNegative(where, 'spread', def.spread, 0.25);
  const minSpeed = nonNegative(where, 'minSpeed', def.minSpeed, 0.05);
  const above = nonNegative(where, 'above', def.above, 0.5);
  const length = def.length === undefined ? -1 : nonNegative(where, 'length', def.length, 0);
  const maxReach = def.maxReach === undefined ? -1 : nonNegative(where, 'maxReach', def.maxReach, 0);
  // Forward axis: down turned a quarter counter-clockwise, (1, 0) for down = (0, −1).
  const fx = -down.y;
  const fy = down.x;
  const hit = createRayHit();
  return (t) => {
    t.anchorPosition(anchor);
    const v = t.body.velocity;
    const along = v.x * fx + v.y * fy;
    const jitter = spread * (2 * random() - 1);
    const ahead = along > minSpeed ? stride + jitter : along < -minSpeed ? -stride - jitter : 0;
    origin.x = anchor.x + fx * ahead - down.x * above;
    origin.y = anchor.y + fy * ahead - down.y * above;
    const len = above + (length >= 0 ? length + 0 : t.chain ? 1.25 * t.chain.reach : 2);
    end.x = origin.x + down.x * len;
    end.y = origin.y + down.y * len;
    if (!physics.rayCast(origin, end, hit, filter)) return false;
    const limit = maxReach >= 0 ? maxReach + 0 : t.chain ? t.chain.reach : Number.POSITIVE_INFINITY;
    if (Math.sqrt((hit.point.x - anchor.x) ** 2 + (hit.point.y - anchor.y) ** 2) > limit) return false;
    t.nextTarget.x = hit.point.x;
    t.nextTarget.y = hit.point.y;
    t.normal.x = hit.normal.x;
    t.normal.y = hit.normal.y;
    return true;
  };
}

/** Options of {@link scoredSearchSelector}. */
export interface ScoredSearchDef<H = unknown> extends SelectorPhysics<H> {
  random: RandomFn;
  /** The ideal grip relative to the attachment (reach forward and a little down, say). [default: (0, 0)] */
  ideal?: Vec2Like;
  /** Seconds of body velocity added to the ideal point, so grips lead the motion. [default: 0.3] */
  lead?: number;
  /** Radius of the random search around the ideal point. [default: 1] */
  radius?: number;
  /** Random candidates per selection. [default: 4] */
  samples?: number;
  /** Score bonus of the grip the limb holds now: a new grip must beat it by this much. [default: 0.3] */
  hysteresis?: number;
  /** Score bonus of grips on walls (surfaces whose normal is across gravity). [default: 0.2] */
  wallBonus?: number;
  /** Factor the search radius grows by after a failed selection. [default: 1.5] */
  widen?: number;
  /** Largest search scale after repeated failures. [default: 4] */
  maxScale?: number;
  /** Grips farther than this from the attachment are out of reach. [default: chain reach, else 2 × radius] */
  maxReach?: number;
}

/**
 * Rain World's tentacle search: random candidate points near an ideal point, each projected onto the first
 * surface along the line from the attachment, scored by closeness to the ideal point, with a bonus on walls
 * and hysteresis for the current grip. The best of the candidates, the previous next target and the current
 * grip wins. When nothing is within reach the search widens next time (`target.searchScale`).
 *
 * @example
 * const grab = scoredSearchSelector({ physics, random, ideal: { x: 1.2, y: 0 }, radius: 0.8 });
 */
export function scoredSearchSelector<H>(def: ScoredSearchDef<H>): TargetSelector {
  const where = 'scoredSearchSelector';
  const { physics, random, filter } = def;
  requirePhysicsAndRandom(where, physics, random);
  const down = unitDown(def.down, where);
  const ix = def.ideal?.x ?? 0;
  const iy = def.ideal?.y ?? 0;
  if (!Number.isFinite(ix) || !Number.isFinite(iy))
    throw new Error(`${where}: 'ideal' must be a finite {x, y}`);
  const lead = nonNegative(where, 'lead', def.lead, 0.3);
  const radius = nonNegative(where, 'radius', def.radius, 1);
  const samples = nonNegative(where, 'samples', def.samples, 4);
  if (!Number.isInteger(samples) || samples < 1)
    throw new Error(`${where}: 'samples' must be an integer ≥ 1, got ${samples}`);
  const hysteresis = nonNegative(where, 'hysteresis', def.hysteresis, 0.3);
  const wallBonus = nonNegative(where, 'wallBonus', def.wallBonus, 0.2);
  const widen = nonNegative(where, 'widen', def.widen, 1.5);
  const maxScale = nonNegative(where, 'maxScale', def.maxScale, 4);
  const maxReach = def.maxReach === undefined ? -1 : nonNegative(where, 'maxReach', def.maxReach, 0);
  const hit = createRayHit();
  return (t) => {
    t.anchorPosition(anchor);
    const reach = maxReach >= 0 ? maxReach + 0 : t.chain ? t.chain.reach : 2 * radius;
    const v = t.body.velocity;
    const idealX = anchor.x + ix + v.x * lead;
    const idealY = anchor.y + iy + v.y * lead;
    // Scores: higher is better.
    let bestScore = Number.NEGATIVE_INFINITY;
    let bx = 0;
    let by = 0;
    let bnx = t.normal.x;
    let bny = t.normal.y;
    let found = false;
    const cur = t.currentTarget;
    if (t.holding && Math.sqrt((cur.x - anchor.x) ** 2 + (cur.y - anchor.y) ** 2) <= reach) {
      bestScore = -Math.sqrt((cur.x - idealX) ** 2 + (cur.y - idealY) ** 2) + hysteresis;
      bx = cur.x;
      by = cur.y;
    }
    const next = t.nextTarget;
    if (
      (next.x !== cur.x || next.y !== cur.y) &&
      Math.sqrt((next.x - anchor.x) ** 2 + (next.y - anchor.y) ** 2) <= reach
    ) {
      const s = -Math.sqrt((next.x - idealX) ** 2 + (next.y - idealY) ** 2);
      if (s > bestScore) {
        bestScore = s;
        bx = next.x;
        by = next.y;
      }
    }
    const r = radius * t.searchScale;
    for (let k = 0; k < samples; k++) {
      // Uniform in the disc: radius ∝ √u.
      const a = random() * 2 * Math.PI;
      const rho = r * Math.sqrt(random());
      const px = idealX + rho * Math.cos(a) - anchor.x;
      const py = idealY + rho * Math.sin(a) - anchor.y;
      const len = Math.sqrt(px * px + py * py);
      if (len === 0) continue;
      end.x = anchor.x + (px / len) * reach;
      end.y = anchor.y + (py / len) * reach;
      if (!physics.rayCast(anchor, end, hit, filter)) continue;
      found = true;
      const wall = Math.abs(hit.normal.x * down.x + hit.normal.y * down.y) < 0.5;
      const s =
        -Math.sqrt((hit.point.x - idealX) ** 2 + (hit.point.y - idealY) ** 2) + (wall ? wallBonus : 0);
      if (s > bestScore) {
        bestScore = s;
        bx = hit.point.x;
        by = hit.point.y;
        bnx = hit.normal.x;
        bny = hit.normal.y;
      }
    }
    t.searchScale = found ? 1 : Math.min(maxScale, t.searchScale * widen);
    if (bestScore === Number.NEGATIVE_INFINITY) return false;
    next.x = bx;
    next.y = by;
    t.normal.x = bnx;
    t.normal.y = bny;
    return true;
  };
}

/** Options of {@link nearestSurfaceSelector}. */
export interface NearestSurfaceDef<H = unknown> extends SelectorPhysics<H> {
  random: RandomFn;
  /** How far from the attachment to look. [default: chain reach, else 1] */
  radius?: number;
  /** Rays cast in a fan around the attachment, turned by a random phase each time. [default: 12] */
  rays?: number;
}

/**
 * The nearest surface point around the limb's attachment, found by a fan of rays (a hand reaching for the
 * closest wall, a tentacle at rest). With `rays` rays the result is within one ray's angle of the true nearest
 * point; the random phase keeps repeated selections from aliasing on the same directions.
 */
export function nearestSurfaceSelector<H>(def: NearestSurfaceDef<H>): TargetSelector {
  const where = 'nearestSurfaceSelector';
  const { physics, random, filter } = def;
  requirePhysicsAndRandom(where, physics, random);
  const radius = def.radius === undefined ? -1 : nonNegative(where, 'radius', def.radius, 1);
  const rays = def.rays ?? 12;
  if (!Number.isInteger(rays) || rays < 1)
    throw new Error(`${where}: 'rays' must be an integer ≥ 1, got ${rays}`);
  const hit = createRayHit();
  return (t) => {
    t.anchorPosition(anchor);
    const r = radius >= 0 ? radius + 0 : t.chain ? t.chain.reach : 1;
    const phase = random() * ((2 * Math.PI) / rays);
    let best = Number.POSITIVE_INFINITY;
    for (let k = 0; k < rays; k++) {
      const a = phase + (k * 2 * Math.PI) / rays;
      end.x = anchor.x + Math.cos(a) * r;
      end.y = anchor.y + Math.sin(a) * r;
      if (physics.rayCast(anchor, end, hit, filter) && hit.fraction < best) {
        best = hit.fraction;
        t.nextTarget.x = hit.point.x;
        t.nextTarget.y = hit.point.y;
        t.normal.x = hit.normal.x;
        t.normal.y = hit.normal.y;
      }
    }
    return best !== Number.POSITIVE_INFINITY;
  };
}
