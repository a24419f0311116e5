/**
 * Ready-made update conditions: when a limb adopts its next target. Factories run once at set-up; the
 * returned functions read a few fields of the target and allocate nothing.
 */
import type { UpdateCondition } from './Rule';

function bound(where: string, name: string, v: number): number {
  if (typeof v !== 'number' || !Number.isFinite(v) || v < 0)
    throw new Error(`${where}: '${name}' must be a finite number ≥ 0, got ${v}`);
  return v;
}

/**
 * Step when the next target is more than `bound` from the current one (Rain World, The Dark Cave).
 *
 * @example
 * updateCondition: distanceExceeds(0.6)
 */
export function distanceExceeds(maxDistance: number): UpdateCondition {
  const d = bound('distanceExceeds', 'maxDistance', maxDistance);
  const d2 = d * d;
  // Squared distances inline: no helper call returning a double (V8 boxes those when it does not inline).
  return (t) => {
    const dx = t.nextTarget.x - t.currentTarget.x;
    const dy = t.nextTarget.y - t.currentTarget.y;
    return dx * dx + dy * dy > d2;
  };
}

/**
 * Step once `seconds` have passed since the last step began, if the next target is at least `minDistance`
 * away (so a limb at rest does not tap in place).
 */
export function timeSinceStep(seconds: number, minDistance = 1e-3): UpdateCondition {
  const s = bound('timeSinceStep', 'seconds', seconds);
  const m = bound('timeSinceStep', 'minDistance', minDistance);
  const m2 = m * m;
  return (t) => {
    const dx = t.nextTarget.x - t.currentTarget.x;
    const dy = t.nextTarget.y - t.currentTarget.y;
    return t.timeSinceStep >= s && dx * dx + dy * dy >= m2;
  };
}

/** Step when the body has moved more than `maxDistance` since this limb's last step began. */
export function bodyMoved(maxDistance: number): UpdateCondition {
  const d = bound('bodyMoved', 'maxDistance', maxDistance);
  const d2 = d * d;
  return (t) => {
    const dx = t.body.position.x - t.bodyAtStep.x;
    const dy = t.body.position.y - t.bodyAtStep.y;
    return dx * dx + dy * dy > d2;
  };
}

/** True when any of the conditions is (evaluated in order, stopping at the first true). */
export function anyOf(...conditions: UpdateCondition[]): UpdateCondition {
  check('anyOf', conditions);
  return (t) => {
    for (let i = 0; i < conditions.length; i++) if (conditions[i]!(t)) return true;
    return false;
  };
}

/** True when every condition is (evaluated in order, stopping at the first false). */
export function allOf(...conditions: UpdateCondition[]): UpdateCondition {
  check('allOf', conditions);
  return (t) => {
    for (let i = 0; i < conditions.length; i++) if (!conditions[i]!(t)) return false;
    return true;
  };
}

function check(where: string, conditions: UpdateCondition[]): void {
  if (conditions.length === 0) throw new Error(`${where}: needs at least one condition`);
  conditions.forEach((c, i) => {
    if (typeof c !== 'function')
      throw new Error(`${where}: condition ${i} must be a function, got ${typeof c}`);
  });
}
