/**
 * Ready-made transitions: how `solverTarget` travels to `currentTarget`. Factories run once at set-up; the
 * returned functions keep their per-limb state on the target (`stepFrom`, `stepTime`, `velocity`,
 * `pathIndex`) and allocate nothing. A transition that lands exactly on `currentTarget` plants the limb.
 */
import type { Vec2Like } from '../math/Vec2';
import type { Transition } from './Rule';
import type { Target } from './Target';

function positive(
  where: string,
  name: string,
  v: number | undefined,
  fallback: number,
  allowZero = false,
): number {
  if (v === undefined) return fallback;
  if (typeof v !== 'number' || !Number.isFinite(v) || v < 0 || (!allowZero && v === 0))
    throw new Error(`${where}: '${name}' must be a finite number ${allowZero ? '≥' : '>'} 0, got ${v}`);
  return v;
}

/** Options of {@link stepArc}. */
export interface StepArcDef {
  /** Seconds from lift to plant, unless the limb's `stepDuration` is set (> 0). [default: 0.25] */
  duration?: number;
  /** Arc height as a fraction of the step length: longer steps lift higher. [default: 0.35] */
  height?: number;
  /** Lowest arc height, world units (so short steps still lift). [default: 0] */
  minHeight?: number;
  /** Highest arc height, world units. [default: Infinity] */
  maxHeight?: number;
  /** The "up" direction, a unit vector. [default: (0, 1)] */
  up?: Vec2Like;
}

/**
 * A step: the limb eases from where it lifted to its new target along a parabola whose height grows with the
 * step length, in `duration` seconds. Between steps it holds the current target.
 *
 * @example
 * transition: stepArc({ duration: 0.2, height: 0.4, maxHeight: 0.3 })
 */
export function stepArc(def: StepArcDef = {}): Transition {
  const where = 'stepArc';
  const duration = positive(where, 'duration', def.duration, 0.25);
  const height = positive(where, 'height', def.height, 0.35, true);
  const minHeight = positive(where, 'minHeight', def.minHeight, 0, true);
  const maxHeight =
    def.maxHeight === undefined
      ? Number.POSITIVE_INFINITY
      : positive(where, 'maxHeight', def.maxHeight, 0, true);
  const up = def.up ?? { x: 0, y: 1 };
  const ul = Math.sqrt(up.x * up.x + up.y * up.y);
  if (!(ul > 0) || !Number.isFinite(ul)) throw new Error(`${where}: 'up' must be a non-zero finite vector`);
  const ux = up.x / ul;
  const uy = up.y / ul;
  return (t) => {
    const to = t.currentTarget;
    const st = t.solverTarget;
    if (!t.stepping) {
      st.x = to.x;
      st.y = to.y;
      return;
    }
    const d = t.stepDuration > 0 ? t.stepDuration : duration + 0;
    const u = t.stepTime >= d ? 1 : t.stepTime / d;
    // Smoothstep along the ground; 4u(1 − u) is the unit parabola, 1 at mid-step and 0 at both ends.
    const s = u * u * (3 - 2 * u);
    // Math.min/max, not a ternary: a branch yielding the captured number would make V8 box the height.
    const h = Math.min(Math.max(t.stepLength * height, minHeight), maxHeight);
    const lift = h * 4 * u * (1 - u);
    const from = t.stepFrom;
    st.x = from.x + (to.x - from.x) * s + ux * lift;
    st.y = from.y + (to.y - from.y) * s + uy * lift;
  };
}

/** Moves (x, y) of `p` toward (tx, ty) by at most `budget`; returns the budget left. */
function moveBy(p: Vec2Like, tx: number, ty: number, budget: number): number {
  const dx = tx - p.x;
  const dy = ty - p.y;
  const d = Math.sqrt(dx * dx + dy * dy);
  if (d <= budget) {
    p.x = tx;
    p.y = ty;
    return budget - d;
  }
  p.x += (dx / d) * budget;
  p.y += (dy / d) * budget;
  return 0;
}

/** Moves the solver target straight toward the current target at `speed` world units per second. */
export function moveToward(speed: number): Transition {
  const v = positive('moveToward', 'speed', speed, 1);
  return (t, dt) => {
    moveBy(t.solverTarget, t.currentTarget.x, t.currentTarget.y, v * dt);
  };
}

/**
 * Follows `target.path` (waypoints around obstacles, an A* result in world units) at `speed`, then goes to
 * the current target. Set `target.path` when you choose the target (in the selector); `pathIndex` restarts at
 * each step. Without a path it moves straight.
 */
export function followPath(speed: number): Transition {
  const v = positive('followPath', 'speed', speed, 1);
  return (t: Target, dt: number) => {
    let budget = v * dt;
    const path = t.path;
    if (path) {
      while (budget > 0 && t.pathIndex < path.length) {
        const wp = path[t.pathIndex]!;
        if (!Number.isFinite(wp.x) || !Number.isFinite(wp.y)) {
          t.pathIndex++;
          continue;
        }
        budget = moveBy(t.solverTarget, wp.x, wp.y, budget);
        if (t.solverTarget.x === wp.x && t.solverTarget.y === wp.y) t.pathIndex++;
      }
    }
    if (budget > 0) moveBy(t.solverTarget, t.currentTarget.x, t.currentTarget.y, budget);
  };
}

/** Options of {@link spring}. */
export interface SpringDef {
  /** Natural frequency in hertz: how quickly it follows. [default: 4] */
  frequency?: number;
  /** Damping ratio: 1 is critical (no overshoot), below 1 wobbles. [default: 0.6] */
  damping?: number;
}

/**
 * A damped spring pulling the solver target to the current target, for secondary motion (a tail, antennae,
 * a dangling tentacle). Integrated implicitly, so it stays stable for any frame time.
 */
export function spring(def: SpringDef = {}): Transition {
  const f = positive('spring', 'frequency', def.frequency, 4);
  const zeta = positive('spring', 'damping', def.damping, 0.6, true);
  const omega = 2 * Math.PI * f;
  return (t, dt) => {
    if (dt <= 0) return;
    const p = t.solverTarget;
    const v = t.velocity;
    const to = t.currentTarget;
    // Implicit Euler of x'' = ω²(c − x) − 2ζω x':  v' = (v + ω²dt (c − x)) / (1 + 2ζω dt + ω² dt²)
    const k = omega * omega * dt;
    const denom = 1 + 2 * zeta * omega * dt + k * dt;
    v.x = (v.x + k * (to.x - p.x)) / denom;
    v.y = (v.y + k * (to.y - p.y)) / denom;
    p.x += v.x * dt;
    p.y += v.y * dt;
    // Settle exactly once the motion is below a micrometre, so the limb counts as planted.
    if (Math.abs(to.x - p.x) + Math.abs(to.y - p.y) < 1e-6 && Math.abs(v.x) + Math.abs(v.y) < 1e-4) {
      p.x = to.x;
      p.y = to.y;
      v.x = 0;
      v.y = 0;
    }
  };
}
