/**
 * A Rule is one animation: three small functions and a rate. Definitions are validated once, here, so the
 * director's tick never has to check them.
 */
import { show, type Target } from './Target';

/** Updates `target.nextTarget`; `false` means nothing suitable was found (the director then falls back). */
export type TargetSelector = (target: Target) => boolean;
/** Whether `target.currentTarget` should adopt `target.nextTarget` now (a step begins). */
export type UpdateCondition = (target: Target) => boolean;
/** Moves `target.solverTarget` toward `target.currentTarget`; `dt` in seconds. */
export type Transition = (target: Target, dt: number) => void;

/** The parts of a {@link Rule}. */
export interface RuleDef {
  /** Finds the next target. */
  targetSelector: TargetSelector;
  /** Decides when to adopt it. */
  updateCondition: UpdateCondition;
  /** Moves the limb there. */
  transition: Transition;
  /** Seconds between target selections of one limb; 0 selects every frame. [default: 0] */
  rate?: number;
  /** A name for errors and debugging. [default: the state it is added under] */
  name?: string;
}

const parts = ['targetSelector', 'updateCondition', 'transition'] as const;

/**
 * @example
 * const walk = new Rule({
 *   targetSelector: groundRaySelector({ physics, stride: 0.4, random }),
 *   updateCondition: distanceExceeds(0.5),
 *   transition: stepArc({ duration: 0.25, height: 0.3 }),
 *   rate: 0.1,
 * });
 * director.addRule('walk', walk);
 */
export class Rule {
  readonly targetSelector: TargetSelector;
  readonly updateCondition: UpdateCondition;
  readonly transition: Transition;
  readonly rate: number;
  readonly name: string;

  /** @throws Error naming the missing part or the bad rate. */
  constructor(def: RuleDef, name = def?.name ?? 'rule') {
    if (def === null || typeof def !== 'object')
      throw new Error(`Rule '${name}' must be an object, got ${show(def)}`);
    for (const part of parts) {
      if (typeof def[part] !== 'function')
        throw new Error(
          `Rule '${name}': '${part}' must be a function, got ${def[part] === undefined ? 'nothing' : show(def[part])}`,
        );
    }
    const rate = def.rate ?? 0;
    if (typeof rate !== 'number' || !Number.isFinite(rate) || rate < 0)
      throw new Error(`Rule '${name}': 'rate' must be a finite number of seconds ≥ 0, got ${show(rate)}`);
    this.targetSelector = def.targetSelector;
    this.updateCondition = def.updateCondition;
    this.transition = def.transition;
    this.rate = rate;
    this.name = name;
  }
}
