/**
 * One limb of a {@link MotionDirector}: the IK goal, where the limb is going, the best next place found, and
 * the bookkeeping the ready-made parts read (step progress, timers, velocity). Plain fields, so a selector or
 * transition is a few lines of arithmetic on them.
 */
import type { Chain } from '../ik/Chain';
import type { IkResult } from '../ik/IkResult';
import { isFiniteVec, type Vec2Like } from '../math/Vec2';

/** The body a director's limbs belong to. The game copies its physics body here every frame. */
export interface MotionBody {
  /** World position of the body (the point limb offsets are measured from). */
  position: Vec2Like;
  /** World velocity, world units per second: its direction is the direction of travel. */
  velocity: Vec2Like;
}

/** An IK solve a target can run: `solveTwoBone`, `solveFabrik`, `solveCcd` all fit. */
export type ChainSolve<O = never> = (chain: Chain, target: Vec2Like, options?: O, out?: IkResult) => IkResult;

/** How to build a {@link Target}. */
export interface TargetDef<O = unknown> {
  /** A name for errors and debugging. [default: `limb <index>`] */
  name?: string;
  /** The rig node this limb came from (see {@link findSolverTargets}); kept for the caller. */
  node?: unknown;
  /** Where the limb attaches, relative to the body position (a hip, a shoulder). [default: (0, 0)] */
  offset?: Vec2Like;
  /**
   * A caller-owned point read every frame as the chain's root. [default: body position + offset]
   */
  anchor?: Vec2Like;
  /** The joint chain solved toward the goal after each frame's transition. */
  chain?: Chain;
  /**
   * The solver for `chain` (`solveTwoBone`, `solveFabrik`, `solveCcd`, or your own {@link ChainSolve}).
   * Required with `chain`. (Declared as a method so that limbs with different solvers share one array.)
   */
  solve?(chain: Chain, target: Vec2Like, options?: O, out?: IkResult): IkResult;
  /** Options passed to `solve` every frame; make the object once. */
  solveOptions?: O;
  /** Where the limb starts, planted (all targets and the goal). [default: the chain's effector, else the anchor, not planted] */
  start?: Vec2Like;
}

/** @internal The director-facing view of the stored solver. */
type AnySolve = (chain: Chain, target: Vec2Like, options?: unknown, out?: IkResult) => IkResult;

/**
 * A limb: the solver target and its current and next targets, with the state of the current step.
 *
 * Read by parts: `solverTarget`, `currentTarget`, `nextTarget`, `stepFrom`, `stepTime`, `stepLength`,
 * `stepping`, `timeSinceStep`, `velocity`, `normal`, `body`, `offset`, `random`-free fields only: parts get
 * their randomness at set-up.
 */
export class Target {
  readonly index: number;
  readonly name: string;
  readonly node: unknown;
  /** The body of the director this target belongs to (shared by every limb). */
  readonly body: MotionBody;
  /** Attachment relative to the body position. */
  readonly offset: Vec2Like;
  readonly anchor: Vec2Like | undefined;
  readonly chain: Chain | undefined;
  /** @internal */
  readonly solve: AnySolve | undefined;
  /** @internal */
  readonly solveOptions: unknown;

  /** Where the transition puts the limb this frame (the rule's output). */
  readonly solverTarget: Vec2Like = { x: 0, y: 0 };
  /** Where the limb is going or holds on. */
  readonly currentTarget: Vec2Like = { x: 0, y: 0 };
  /** The best next place found by the selector. */
  readonly nextTarget: Vec2Like = { x: 0, y: 0 };
  /** What the chain is solved toward: `solverTarget`, eased from the old pose while a state change blends. */
  readonly goal: Vec2Like = { x: 0, y: 0 };
  /** Surface normal at `nextTarget` when the selector knows it (ray selectors do). */
  readonly normal: Vec2Like = { x: 0, y: 1 };
  /** Where the solver target was when the current step began. */
  readonly stepFrom: Vec2Like = { x: 0, y: 0 };
  /** Body position when the current step began. */
  readonly bodyAtStep: Vec2Like = { x: 0, y: 0 };
  /** Velocity of the solver target, world units per second (the spring transition integrates it). */
  readonly velocity: Vec2Like = { x: 0, y: 0 };
  /** Waypoints for the path transition (an A* result); `null` goes straight. */
  path: readonly Vec2Like[] | null = null;
  /** Next waypoint of `path` to reach; reset to 0 when a step begins. */
  pathIndex = 0;

  /** In the air: adopted a new current target and has not yet arrived. */
  stepping = false;
  /**
   * Holding on: planted, and the last selection found somewhere to be (see {@link supportCount}). A limb made
   * with `start` begins planted there; one without begins in its rest pose, not holding, until it first plants.
   */
  holding = false;
  /** Seconds since the current step began. */
  stepTime = 0;
  /**
   * Seconds this step should take, for transitions that honour it (`stepArc`): set it when the limb lifts
   * (in `onLifted`) to time steps by speed. 0 leaves the transition's own duration. [default: 0]
   */
  stepDuration = 0;
  /** Distance from `stepFrom` to `currentTarget` at the start of the step. */
  stepLength = 0;
  /** Seconds since the last step began (or since the start). */
  timeSinceStep = 0;
  /** Search scale of the scored search selector: grows after failures, back to 1 on success. */
  searchScale = 1;
  /** Free per-limb number for custom parts (a phase, a score). */
  memory = 0;

  /** @internal Seconds until the next selection. */
  selectTimer = 0;
  /** @internal The first selection in the current state has run. */
  primed = false;
  /** @internal Index of the state whose rule drives the limb (the current state or a fallback). */
  ruleIndex = 0;
  /** @internal Every rule failed at the last selection: hold the pose. */
  stalled = false;
  /** @internal The step was wanted but the gait held it back. */
  waiting = false;
  /** @internal State blend: the goal at the switch relative to the attachment, and progress in seconds. */
  readonly blendFrom: Vec2Like = { x: 0, y: 0 };
  /** @internal */
  blendTime = 0;
  /** @internal Duration of the running blend (0 = none). */
  blendDuration = 0;
  /** @internal Previous goal, for the landing speed. */
  readonly lastGoal: Vec2Like = { x: 0, y: 0 };
  /** @internal Partner limbs that must not be in the air with this one. */
  partners: number[] = [];
  /** @internal Gait group index, −1 = none. */
  group = -1;

  /** @throws Error naming the field when `def` is invalid. */
  constructor(def: TargetDef, index: number, body: MotionBody) {
    this.index = index;
    this.name = def.name ?? `limb ${index}`;
    const where = `Target '${this.name}'`;
    this.node = def.node;
    this.body = body;
    if (def.offset !== undefined && !isFiniteVec(def.offset))
      throw new Error(`${where}: 'offset' must be a finite {x, y}, got ${show(def.offset)}`);
    this.offset = { x: def.offset?.x ?? 0, y: def.offset?.y ?? 0 };
    this.anchor = def.anchor;
    this.chain = def.chain;
    if (def.chain !== undefined && typeof def.solve !== 'function')
      throw new Error(
        `${where}: a 'chain' needs a 'solve' function (solveTwoBone, solveFabrik, …), got ${show(def.solve)}`,
      );
    this.solve = def.solve as AnySolve | undefined;
    this.solveOptions = def.solveOptions;
    const start = def.start;
    if (start !== undefined && !isFiniteVec(start))
      throw new Error(`${where}: 'start' must be a finite {x, y}, got ${show(start)}`);
    let sx: number;
    let sy: number;
    if (start) {
      sx = start.x;
      sy = start.y;
    } else if (def.chain) {
      sx = def.chain.xs[def.chain.boneCount]!;
      sy = def.chain.ys[def.chain.boneCount]!;
    } else {
      this.anchorPosition(this.solverTarget);
      sx = this.solverTarget.x;
      sy = this.solverTarget.y;
    }
    this.place(sx, sy);
    this.holding = start !== undefined;
  }

  /** Puts every target of the limb at (x, y) and ends any step: a teleport. Non-finite values are ignored. */
  place(x: number, y: number): void {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    for (const v of [
      this.solverTarget,
      this.currentTarget,
      this.nextTarget,
      this.goal,
      this.stepFrom,
      this.lastGoal,
    ]) {
      v.x = x;
      v.y = y;
    }
    this.velocity.x = 0;
    this.velocity.y = 0;
    this.stepping = false;
    this.stepTime = 0;
    this.stepLength = 0;
    this.blendDuration = 0;
  }

  /**
   * Moves the chain rigidly so its root sits on the attachment (what `chain.setRoot` does, without passing
   * doubles through a call V8 may not inline, which would box them). Non-finite attachments are ignored.
   * @internal
   */
  moveChainRoot(): void {
    const chain = this.chain;
    if (!chain) return;
    const p = this.anchor ?? this.body.position;
    const x = this.anchor ? p.x : p.x + this.offset.x;
    const y = this.anchor ? p.y : p.y + this.offset.y;
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    const xs = chain.xs;
    const ys = chain.ys;
    const dx = x - xs[0]!;
    const dy = y - ys[0]!;
    if (dx === 0 && dy === 0) return;
    for (let i = 0; i <= chain.boneCount; i++) {
      xs[i]! += dx;
      ys[i]! += dy;
    }
  }

  /** The limb's attachment in the world: the anchor, else body position + offset. Writes `out`. */
  anchorPosition(out: Vec2Like): Vec2Like {
    if (this.anchor) {
      out.x = this.anchor.x;
      out.y = this.anchor.y;
    } else {
      out.x = this.body.position.x + this.offset.x;
      out.y = this.body.position.y + this.offset.y;
    }
    return out;
  }
}

/** @internal Short printable form of a bad value for error messages. */
export function show(v: unknown): string {
  if (typeof v === 'function') return 'a function';
  if (typeof v === 'string') return `'${v}'`;
  if (typeof v === 'number') return String(v);
  try {
    // Keep NaN and Infinity readable: JSON would print them as null.
    return (
      JSON.stringify(v, (_k, x) => (typeof x === 'number' && !Number.isFinite(x) ? String(x) : x))?.replace(
        /"(NaN|-?Infinity)"/g,
        '$1',
      ) ?? String(v)
    );
  } catch {
    return String(v);
  }
}
