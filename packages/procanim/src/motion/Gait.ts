/**
 * Gait coordination: which limbs may lift now. Limbs in a group share a budget of how many may be in the air
 * at once, and partner limbs never fly together (a leg does not lift while its partner is in the air). The
 * checks are two array reads per partner, done when a limb wants to step.
 * @internal
 */
import type { Target } from './Target';

/** @internal */
export class Gait {
  /** Most limbs of group g in the air at once. */
  readonly max: number[] = [];
  /** Limbs of group g in the air now. */
  readonly airborne: number[] = [];

  addGroup(targets: readonly Target[], limbs: readonly number[], maxStepping: number): void {
    if (!Number.isInteger(maxStepping) || maxStepping < 1)
      throw new Error(
        `MotionDirector.limitStepping: 'maxStepping' must be an integer ≥ 1, got ${maxStepping}`,
      );
    const g = this.max.length;
    for (const i of limbs) {
      const t = targets[i]!;
      if (t.group >= 0)
        throw new Error(`MotionDirector.limitStepping: limb '${t.name}' is already in a group`);
    }
    let inAir = 0;
    for (const i of limbs) {
      const t = targets[i]!;
      t.group = g;
      if (t.stepping) inAir++;
    }
    this.max.push(maxStepping);
    this.airborne.push(inAir);
  }

  /** No limb of `a` lifts while one of `b` is in the air, and the other way round. */
  alternate(targets: readonly Target[], a: readonly number[], b: readonly number[]): void {
    for (const i of a) {
      for (const j of b) {
        if (i === j) throw new Error(`MotionDirector.alternate: limb '${targets[i]!.name}' is on both sides`);
        const ti = targets[i]!;
        const tj = targets[j]!;
        if (!ti.partners.includes(j)) ti.partners.push(j);
        if (!tj.partners.includes(i)) tj.partners.push(i);
      }
    }
  }

  canLift(targets: readonly Target[], t: Target): boolean {
    if (t.group >= 0 && this.airborne[t.group]! >= this.max[t.group]!) return false;
    const partners = t.partners;
    for (let k = 0; k < partners.length; k++) if (targets[partners[k]!]!.stepping) return false;
    return true;
  }

  lifted(t: Target): void {
    if (t.group >= 0) this.airborne[t.group]!++;
  }

  landed(t: Target): void {
    if (t.group >= 0) this.airborne[t.group]!--;
  }
}
