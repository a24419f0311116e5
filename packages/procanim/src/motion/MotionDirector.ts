/**
 * The motion director: the limbs of one group, a rule per state, fallbacks, gait coordination and events.
 * `animate(dt)` runs every limb's cycle (select at most once per rate, decide, move), then its IK solve.
 */
import { copy, isFiniteVec } from '../math/Vec2';
import type { FallbackEvent, LiftedEvent, PlantedEvent, StateChangedEvent } from './events';
import { Gait } from './Gait';
import { Listeners } from './Listeners';
import { Rule, type RuleDef } from './Rule';
import { type MotionBody, show, Target, type TargetDef } from './Target';

/** How to build a {@link MotionDirector}. */
export interface MotionDirectorDef {
  /** The limbs, in a stable order (see {@link findSolverTargets}). At least one. */
  targets: readonly TargetDef[];
  /** The body the limbs belong to; the caller updates it each frame. [default: a body at rest at the origin] */
  body?: MotionBody;
  /** Seconds a state change eases over (each limb blends from its old pose into the new rule's). [default: 0.2] */
  blendTime?: number;
  /** Distance at which a stepping limb counts as arrived (planted), in world units. [default: 0.001] */
  plantTolerance?: number;
  /** Largest `dt` one `animate` call advances, in seconds; longer frames are clamped. [default: 0.1] */
  maxDt?: number;
}

const DEFAULT = 'default';
// Golden-ratio offsets spread the limbs' selections over the rate so they do not all cast on one frame.
const PHI = 0.6180339887498949;

/**
 * @example
 * const director = new MotionDirector({ body, targets: legs.map((chain, i) => ({ chain, solve: solveTwoBone, offset: hips[i] })) });
 * director.addRule('default', { targetSelector, updateCondition, transition, rate: 0.1 });
 * director.addRule('idle', idleRule);
 * director.addFallback('default', 'idle');
 * director.alternate([0, 3], [1, 2]);
 * director.onPlanted.add((e) => footstep(e.x, e.y, e.speed));
 * // every frame:
 * director.animate(dt);
 */
export class MotionDirector {
  readonly targets: readonly Target[];
  readonly body: MotionBody;
  readonly blendTime: number;
  readonly plantTolerance: number;
  readonly maxDt: number;
  /** A limb planted: footsteps, for sounds and noise. */
  readonly onPlanted = new Listeners<PlantedEvent>();
  /** A limb lifted. */
  readonly onLifted = new Listeners<LiftedEvent>();
  readonly onStateChanged = new Listeners<StateChangedEvent>();
  /** A limb switched onto a fallback rule. */
  readonly onFallback = new Listeners<FallbackEvent>();

  private readonly states: string[] = [DEFAULT];
  private readonly rules: (Rule | undefined)[] = [undefined];
  private readonly fallbacks: number[] = [-1];
  private readonly stateIndex = new Map<string, number>([[DEFAULT, 0]]);
  private current = 0;
  private readonly gait = new Gait();
  private readonly planted: PlantedEvent;
  private readonly lifted: LiftedEvent;
  private readonly changed: StateChangedEvent = { from: DEFAULT, to: DEFAULT };
  private readonly fellBack: FallbackEvent;

  /** @throws Error naming the field when `def` is invalid. */
  constructor(def: MotionDirectorDef) {
    if (def === null || typeof def !== 'object')
      throw new Error(`MotionDirectorDef must be an object, got ${show(def)}`);
    if (!Array.isArray(def.targets) || def.targets.length === 0)
      throw new Error(`MotionDirectorDef.targets must be a non-empty array, got ${show(def.targets)}`);
    this.body = def.body ?? { position: { x: 0, y: 0 }, velocity: { x: 0, y: 0 } };
    if (!this.body.position || !this.body.velocity)
      throw new Error(`MotionDirectorDef.body must have 'position' and 'velocity', got ${show(def.body)}`);
    this.blendTime = positive('blendTime', def.blendTime, 0.2);
    this.plantTolerance = positive('plantTolerance', def.plantTolerance, 1e-3);
    this.maxDt = positive('maxDt', def.maxDt, 0.1);
    this.targets = def.targets.map((t, i) => new Target(t, i, this.body));
    const first = this.targets[0]!;
    this.planted = { target: first, x: 0, y: 0, speed: 0, stepLength: 0 };
    this.lifted = { target: first };
    this.fellBack = { target: first, from: DEFAULT, to: DEFAULT };
  }

  /** The state the director is in. */
  get state(): string {
    return this.states[this.current]!;
  }

  /** The state whose rule drives `target` now: the current state, or the fallback it fell to. */
  activeState(target: Target): string {
    return this.states[target.ruleIndex]!;
  }

  /** The limb with this name. @throws when there is none. */
  target(name: string): Target {
    const t = this.targets.find((x) => x.name === name);
    if (!t)
      throw new Error(
        `MotionDirector: no limb named '${name}' (limbs: ${this.targets.map((x) => x.name).join(', ')})`,
      );
    return t;
  }

  /** Adds (or replaces) the rule of a state; a plain {@link RuleDef} is validated into a {@link Rule}. */
  addRule(state: string, rule: Rule | RuleDef): this {
    if (typeof state !== 'string' || state === '')
      throw new Error(`MotionDirector.addRule: state must be a non-empty string, got ${show(state)}`);
    const r = rule instanceof Rule ? rule : new Rule(rule, rule?.name ?? state);
    let i = this.stateIndex.get(state);
    if (i === undefined) {
      i = this.states.length;
      this.states.push(state);
      this.rules.push(undefined);
      this.fallbacks.push(-1);
      this.stateIndex.set(state, i);
    }
    this.rules[i] = r;
    return this;
  }

  /** When a limb's selector fails in `state`, the rule of `fallback` runs for it. Cycles are refused. */
  addFallback(state: string, fallback: string): this {
    const s = this.ruleState('addFallback', state);
    const f = this.ruleState('addFallback', fallback);
    const chain = [state];
    for (let k = f; k >= 0; k = this.fallbacks[k]!) {
      chain.push(this.states[k]!);
      if (k === s) throw new Error(`MotionDirector.addFallback: fallback cycle ${chain.join(' → ')}`);
    }
    this.fallbacks[s] = f;
    return this;
  }

  /** Switches state; limbs blend into the new rule over `blendTime` seconds and select at once. */
  setState(state: string, blendTime = this.blendTime): this {
    const s = this.ruleState('setState', state);
    if (!(blendTime >= 0 && Number.isFinite(blendTime)))
      throw new Error(
        `MotionDirector.setState: 'blendTime' must be a finite number ≥ 0, got ${show(blendTime)}`,
      );
    if (s === this.current) return this;
    const from = this.current;
    this.current = s;
    for (const t of this.targets) {
      // The old pose is kept relative to the limb's attachment (Target.anchorPosition, written out as in
      // output()), so it rides along with a moving body.
      const a = t.anchor;
      t.blendFrom.x = t.goal.x - (a ? a.x : t.body.position.x + t.offset.x);
      t.blendFrom.y = t.goal.y - (a ? a.y : t.body.position.y + t.offset.y);
      t.blendTime = 0;
      t.blendDuration = blendTime;
      t.selectTimer = 0;
      t.ruleIndex = s;
      t.stalled = false;
      t.primed = false;
    }
    this.changed.from = this.states[from]!;
    this.changed.to = state;
    this.onStateChanged.emit(this.changed);
    return this;
  }

  /** At most `maxStepping` of `limbs` (indices or names; default all) may be in the air at once. */
  limitStepping(maxStepping: number, limbs?: readonly (number | string)[]): this {
    this.gait.addGroup(
      this.targets,
      limbs ? this.indices('limitStepping', limbs) : this.targets.map((t) => t.index),
      maxStepping,
    );
    return this;
  }

  /** No limb of `a` lifts while one of `b` is in the air, and the other way round (a pair: `[0], [1]`). */
  alternate(a: readonly (number | string)[], b: readonly (number | string)[]): this {
    this.gait.alternate(this.targets, this.indices('alternate', a), this.indices('alternate', b));
    return this;
  }

  /** Advances every limb by `dt` seconds (clamped to [0, maxDt]; NaN counts as 0). Never throws for bad data. */
  animate(dt: number): void {
    // The usual dt is passed on untouched: V8 then hands the caller's number to every part without boxing a
    // new one per call, which a clamped copy would need.
    if (dt > 0 && dt <= this.maxDt) this.run(dt);
    else this.run(dt > this.maxDt ? this.maxDt : 0);
  }

  private run(dt: number): void {
    const targets = this.targets;
    // A NaN body would turn every selection into NaN: hold selections until it is finite again.
    const bodyOk = isFiniteVec(this.body.position) && isFiniteVec(this.body.velocity);
    for (let i = 0; i < targets.length; i++) this.animateTarget(targets[i]!, dt, bodyOk);
  }

  private animateTarget(t: Target, dt: number, bodyOk: boolean): void {
    t.timeSinceStep += dt;
    t.selectTimer -= dt;
    // The timer restarts at each selection (no carry), so selections are always ≥ rate apart; the 1e-9 s slack
    // keeps rate 0.1 at dt 1/60 on every sixth frame despite rounding.
    if (t.selectTimer <= 1e-9 && bodyOk) {
      this.select(t);
      const rule = this.rules[t.ruleIndex];
      const rate = rule ? rule.rate : 0;
      // After the first selection in a state, spread the limbs' next ones over [rate, 2·rate).
      t.selectTimer = t.primed ? rate : rate * (1 + ((t.index * PHI) % 1));
      t.primed = true;
    }
    const rule = this.rules[t.ruleIndex];
    copy(t.lastGoal, t.goal);
    if (rule && !t.stalled) {
      if (!t.stepping && bodyOk && rule.updateCondition(t)) {
        if (this.gait.canLift(this.targets, t)) this.lift(t);
        else t.waiting = true;
      }
      if (t.stepping) t.stepTime += dt;
      rule.transition(t, dt);
      if (!isFiniteVec(t.solverTarget)) copy(t.solverTarget, t.lastGoal);
    }
    this.output(t, dt);
    if (t.stepping) {
      // Arithmetic inline, not through a helper: a double returned from a call V8 does not inline is boxed.
      const dx = t.solverTarget.x - t.currentTarget.x;
      const dy = t.solverTarget.y - t.currentTarget.y;
      if (dx * dx + dy * dy <= this.plantTolerance * this.plantTolerance) this.plant(t, dt);
    }
    const chain = t.chain;
    if (chain) {
      t.moveChainRoot();
      t.solve!(chain, t.goal, t.solveOptions);
    }
  }

  /** Runs the selector of the current state, then down the fallbacks; every rule failing stalls the limb. */
  private select(t: Target): void {
    for (let s = this.current; s >= 0; s = this.fallbacks[s]!) {
      const rule = this.rules[s];
      if (!rule) continue;
      if (rule.targetSelector(t) && isFiniteVec(t.nextTarget)) {
        if (t.stalled && !t.stepping) t.holding = true;
        t.stalled = false;
        if (t.ruleIndex !== s) {
          t.ruleIndex = s;
          if (s !== this.current) {
            this.fellBack.target = t;
            this.fellBack.from = this.states[this.current]!;
            this.fellBack.to = this.states[s]!;
            this.onFallback.emit(this.fellBack);
          }
        }
        return;
      }
      // A selector that wrote NaN must not leave it behind.
      if (!isFiniteVec(t.nextTarget)) copy(t.nextTarget, t.currentTarget);
    }
    t.stalled = true;
    t.holding = false;
    copy(t.nextTarget, t.currentTarget);
    if (t.stepping) {
      // Frozen in the air: give the gait slot back so the other limbs are not held up.
      t.stepping = false;
      this.gait.landed(t);
    }
  }

  private lift(t: Target): void {
    t.waiting = false;
    copy(t.stepFrom, t.solverTarget);
    copy(t.currentTarget, t.nextTarget);
    copy(t.bodyAtStep, this.body.position);
    const dx = t.currentTarget.x - t.stepFrom.x;
    const dy = t.currentTarget.y - t.stepFrom.y;
    t.stepLength = Math.sqrt(dx * dx + dy * dy);
    t.stepTime = 0;
    t.timeSinceStep = 0;
    t.pathIndex = 0;
    t.stepping = true;
    t.holding = false;
    this.gait.lifted(t);
    this.lifted.target = t;
    this.onLifted.emit(this.lifted);
  }

  private plant(t: Target, dt: number): void {
    t.stepping = false;
    t.holding = true;
    this.gait.landed(t);
    const e = this.planted;
    e.target = t;
    e.x = t.goal.x;
    e.y = t.goal.y;
    const dx = t.goal.x - t.lastGoal.x;
    const dy = t.goal.y - t.lastGoal.y;
    e.speed = dt > 0 ? Math.sqrt(dx * dx + dy * dy) / dt : 0;
    e.stepLength = t.stepLength;
    this.onPlanted.emit(e);
  }

  /**
   * goal = solverTarget, eased (smoothstep) while a blend runs from the pose the limb had at the state change,
   * carried along with the limb's attachment.
   */
  private output(t: Target, dt: number): void {
    const goal = t.goal;
    if (t.blendDuration > 0) {
      t.blendTime += dt;
      const u = t.blendTime >= t.blendDuration ? 1 : t.blendTime / t.blendDuration;
      const w = u * u * (3 - 2 * u);
      // goal = lerp(attachment + old offset, solverTarget, w); the attachment as Target.anchorPosition gives it,
      // written out: run only while blending, that call stays unoptimised, and V8 then boxes each double it reads.
      const a = t.anchor;
      const fx = (a ? a.x : t.body.position.x + t.offset.x) + t.blendFrom.x;
      const fy = (a ? a.y : t.body.position.y + t.offset.y) + t.blendFrom.y;
      goal.x = fx + (t.solverTarget.x - fx) * w;
      goal.y = fy + (t.solverTarget.y - fy) * w;
      if (u >= 1) t.blendDuration = 0;
    } else copy(goal, t.solverTarget);
  }

  private ruleState(method: string, state: string): number {
    const i = this.stateIndex.get(state);
    if (i === undefined || !this.rules[i])
      throw new Error(
        `MotionDirector.${method}: unknown state ${show(state)} (states with rules: ${this.states.filter((_, k) => this.rules[k]).join(', ') || 'none'})`,
      );
    return i;
  }

  private indices(method: string, limbs: readonly (number | string)[]): number[] {
    if (!Array.isArray(limbs))
      throw new Error(`MotionDirector.${method}: expected an array of limbs, got ${show(limbs)}`);
    return limbs.map((l) => {
      if (typeof l === 'string') return this.target(l).index;
      if (!Number.isInteger(l) || l < 0 || l >= this.targets.length)
        throw new Error(`MotionDirector.${method}: no limb ${show(l)} (there are ${this.targets.length})`);
      return l;
    });
  }
}

function positive(name: string, v: number | undefined, fallback: number): number {
  if (v === undefined) return fallback;
  if (typeof v !== 'number' || !Number.isFinite(v) || v < 0)
    throw new Error(`MotionDirectorDef.${name} must be a finite number ≥ 0, got ${show(v)}`);
  return v;
}
