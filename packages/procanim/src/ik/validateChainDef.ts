/**
 * The one place a {@link ChainDef} is checked. Every rule throws a single error that names the field and quotes
 * the value, so a bad rig fails at set-up, never inside a frame.
 */
import type { ChainDef } from './Chain';

/** @internal A limit this wide covers the circle and is treated as free. */
export const FULL_CIRCLE = 2 * Math.PI - 1e-12;

/**
 * @internal
 * Throws when `def` cannot make a chain: no root or a non-finite one, no bones, a length ≤ 0 or not finite,
 * a non-finite base angle, a limit outside [−π, π] or with min > max, rest angles of the wrong count, not
 * finite, or outside their limits.
 */
export function validateChainDef(def: ChainDef): void {
  if (def === null || typeof def !== 'object')
    throw new Error(`ChainDef must be an object, got ${show(def)}`);
  const { root, lengths } = def;
  if (!root || !Number.isFinite(root.x) || !Number.isFinite(root.y)) {
    throw new Error(`ChainDef.root must be a finite {x, y}, got ${show(root)}`);
  }
  if (!Array.isArray(lengths) || lengths.length === 0) {
    throw new Error(`ChainDef.lengths must be a non-empty array of bone lengths, got ${show(lengths)}`);
  }
  const n = lengths.length;
  for (let i = 0; i < n; i++) {
    const l = lengths[i];
    if (typeof l !== 'number' || !Number.isFinite(l) || l <= 0) {
      throw new Error(`ChainDef.lengths[${i}] must be a finite number > 0, got ${show(l)}`);
    }
  }
  const base = def.baseAngle ?? 0;
  if (typeof base !== 'number' || !Number.isFinite(base)) {
    throw new Error(`ChainDef.baseAngle must be a finite number, got ${show(base)}`);
  }
  if (def.limits !== undefined && (!Array.isArray(def.limits) || def.limits.length > n)) {
    throw new Error(`ChainDef.limits must be an array of at most ${n} entries, got ${show(def.limits)}`);
  }
  if (def.restAngles !== undefined && (!Array.isArray(def.restAngles) || def.restAngles.length !== n)) {
    throw new Error(`ChainDef.restAngles must be an array of ${n} angles, got ${show(def.restAngles)}`);
  }
  for (let i = 0; i < n; i++) {
    const lim = def.limits?.[i];
    let min = Number.NEGATIVE_INFINITY;
    let max = Number.POSITIVE_INFINITY;
    if (lim !== null && lim !== undefined) {
      if (typeof lim.min !== 'number' || !Number.isFinite(lim.min) || lim.min < -Math.PI) {
        throw new Error(`ChainDef.limits[${i}].min must be a finite angle ≥ −π, got ${show(lim.min)}`);
      }
      if (typeof lim.max !== 'number' || !Number.isFinite(lim.max) || lim.max > Math.PI) {
        throw new Error(`ChainDef.limits[${i}].max must be a finite angle ≤ π, got ${show(lim.max)}`);
      }
      if (lim.min > lim.max) throw new Error(`ChainDef.limits[${i}] has min > max: ${show(lim)}`);
      if (lim.max - lim.min < FULL_CIRCLE) {
        min = lim.min;
        max = lim.max;
      }
    }
    const a = def.restAngles?.[i];
    if (a === undefined) continue;
    if (typeof a !== 'number' || !Number.isFinite(a)) {
      throw new Error(`ChainDef.restAngles[${i}] must be a finite number, got ${show(a)}`);
    }
    if (a < min || a > max) {
      throw new Error(`ChainDef.restAngles[${i}] = ${a} is outside limits[${i}] [${min}, ${max}]`);
    }
  }
}

function show(v: unknown): string {
  if (typeof v === 'number' || v === undefined || v === null) return String(v);
  try {
    return JSON.stringify(v);
  } catch {
    return String(v);
  }
}
