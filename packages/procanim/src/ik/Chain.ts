/**
 * A 2D joint chain: the data every IK solver works on. Joint positions live in two `Float64Array`s; bone
 * lengths, joint limits and the rest pose are fixed at construction and validated once.
 */
import type { Vec2Like } from '../math/Vec2';
import { createIkResult, type IkResult } from './IkResult';
import { LIMIT_STRIDE, packLimits } from './limits';
import { FULL_CIRCLE, validateChainDef } from './validateChainDef';

/** A joint's allowed range, in radians, relative to the parent bone (bone 0: relative to `baseAngle`). */
export interface JointLimit {
  min: number;
  max: number;
}

/** How to build a {@link Chain}. Validated once by the constructor. */
export interface ChainDef {
  /** World position of joint 0 (the root). */
  root: Vec2Like;
  /** Bone lengths, root first; each finite and > 0. */
  lengths: readonly number[];
  /**
   * Per-bone limits (`min ≤ max`, both within [−π, π]); `null`/`undefined` or a missing entry = free.
   * A range of 2π or more is treated as free. [default: all free]
   */
  limits?: readonly (JointLimit | null | undefined)[];
  /** Per-bone angles relative to the parent bone: the initial pose and {@link Chain.reset}'s. [default: all 0, clamped into the limits] */
  restAngles?: readonly number[];
  /** World angle that bone 0's limit and rest angle are measured from. [default: 0] */
  baseAngle?: number;
  /**
   * Start as the mirror image of this definition (see {@link Chain.setMirrored}): `baseAngle`, limits and rest
   * angles are written facing right, as for the unmirrored chain. [default: false]
   */
  mirrored?: boolean;
}

/**
 * A chain of `boneCount` bones and `boneCount + 1` joints. Angles follow `Math.atan2(dy, dx)`; nothing here
 * assumes y up or y down.
 *
 * @example
 * const leg = new Chain({ root: { x: 0, y: 0 }, lengths: [1, 1], limits: [null, { min: 0, max: 2.6 }] });
 * solveTwoBone(leg, { x: 0.5, y: 1.2 });
 * leg.effector(); // ≈ { x: 0.5, y: 1.2 }
 */
export class Chain {
  readonly boneCount: number;
  /** Sum of the bone lengths: the farthest the effector can be from the root. */
  readonly reach: number;
  readonly lengths: Float64Array;
  /** Joint x positions; index 0 is the root, `boneCount` the effector. */
  readonly xs: Float64Array;
  /** Joint y positions. */
  readonly ys: Float64Array;
  /** Relative rest angles (facing right), one per bone. */
  readonly restAngles: Float64Array;
  /** Lower limit per bone (radians, relative); `-Infinity` when free. */
  readonly limitMin: Float64Array;
  /** Upper limit per bone; `Infinity` when free. */
  readonly limitMax: Float64Array;
  /** The object solvers write into when no `out` is given. */
  readonly result: IkResult = createIkResult();

  /** @internal 1 where bone i has a limit. */
  readonly limited: Uint8Array;
  /** @internal 7 numbers per bone: cos/sin of min, of max, of the middle, and 1 when wider than π. */
  readonly limitData: Float64Array;
  /** @internal Any bone limited. */
  readonly hasLimits: boolean;
  /** @internal cos/sin of baseAngle, kept in step with it (initialised as doubles: they hold doubles). */
  baseCos = 0.5;
  /** @internal */
  baseSin = 0.5;
  /** @internal +1 facing right, −1 mirrored: the sign local angles are read with. */
  side = 1;
  /** @internal Scratch pose (weight blending). */
  readonly prevXs: Float64Array;
  /** @internal */
  readonly prevYs: Float64Array;

  /** @internal CCD solves since lengths were last re-placed exactly (0..15). */
  ccdSolves = 0;
  /** @internal 1 / (2·l₀·l₁), (l₀ − l₁)², reach² and (10⁻⁴·reach)², for the two-bone solve. */
  readonly invTwoAb: number;
  /** @internal */
  readonly innerSq: number;
  /** @internal */
  readonly reachSq: number;
  /** @internal */
  readonly smallSq: number;
  /** @internal The base angle itself (read by solvers without the getter). */
  base = 0;

  // Solver registers. A double passed to, or returned from, a function the optimiser did not inline is boxed
  // into a fresh heap number, and an imported module binding may cost a getter call per read; a double field
  // of the chain is neither. Solver steps therefore pass their numbers here. All @internal.
  /** @internal Target of the solve in progress. */
  tx = 0.5;
  /** @internal */
  ty = 0.5;
  /** @internal Blend weight, reached distance and its square, CCD velocity. */
  weight = 0.5;
  /** @internal */
  tolerance = 0.5;
  /** @internal */
  tolSq = 0.5;
  /** @internal */
  velocity = 0.5;
  /** @internal Root saved across FABRIK's forward pass. */
  rootX = 0.5;
  /** @internal */
  rootY = 0.5;
  /** @internal Limit clamp: unit reference direction in, direction to clamp in, result out. */
  refX = 0.5;
  /** @internal */
  refY = 0.5;
  /** @internal */
  dirX = 0.5;
  /** @internal */
  dirY = 0.5;
  /** @internal */
  outX = 0.5;
  /** @internal */
  outY = 0.5;

  /** @throws Error naming the field and the value when `def` is invalid. */
  constructor(def: ChainDef) {
    validateChainDef(def);
    const n = def.lengths.length;
    this.boneCount = n;
    this.lengths = Float64Array.from(def.lengths);
    let reach = 0;
    for (let i = 0; i < n; i++) reach += this.lengths[i]!;
    this.reach = reach;
    this.invTwoAb = n >= 2 ? 1 / (2 * this.lengths[0]! * this.lengths[1]!) : 0;
    const diff = n >= 2 ? this.lengths[0]! - this.lengths[1]! : 0;
    this.innerSq = diff * diff;
    this.reachSq = reach * reach;
    // Below 10⁻⁴ of the reach the two-bone fast path hands over to the general one (see solveTwoBone).
    this.smallSq = reach * reach * 1e-8;
    this.limitMin = new Float64Array(n).fill(Number.NEGATIVE_INFINITY);
    this.limitMax = new Float64Array(n).fill(Number.POSITIVE_INFINITY);
    this.limited = new Uint8Array(n);
    this.limitData = new Float64Array(n * LIMIT_STRIDE);
    this.restAngles = new Float64Array(n);
    let any = false;
    for (let i = 0; i < n; i++) {
      const lim = def.limits?.[i];
      if (lim && lim.max - lim.min < FULL_CIRCLE) {
        this.limitMin[i] = lim.min;
        this.limitMax[i] = lim.max;
        this.limited[i] = 1;
        packLimits(this.limitData, i, lim.min, lim.max);
        any = true;
      }
      // Rest angles default to 0, or to the nearer bound when 0 is outside the limit.
      this.restAngles[i] = def.restAngles?.[i] ?? Math.min(Math.max(0, this.limitMin[i]!), this.limitMax[i]!);
    }
    this.hasLimits = any;
    this.xs = new Float64Array(n + 1);
    this.ys = new Float64Array(n + 1);
    this.prevXs = new Float64Array(n + 1);
    this.prevYs = new Float64Array(n + 1);
    this.xs[0] = def.root.x;
    this.ys[0] = def.root.y;
    this.baseAngle = def.baseAngle ?? 0;
    this.reset();
    if (def.mirrored === true) this.setMirrored(true);
  }

  /**
   * World angle bone 0's limit and local angle are measured from. Set it as the body part the chain hangs
   * from turns; the pose itself is not rotated (the next solve applies the limits). Non-finite values are
   * ignored.
   */
  get baseAngle(): number {
    return this.base;
  }

  set baseAngle(a: number) {
    if (!Number.isFinite(a)) return;
    this.base = a;
    this.baseCos = Math.cos(a);
    this.baseSin = Math.sin(a);
  }

  /** Whether the chain is the mirror image of its definition (a character facing left). */
  get mirrored(): boolean {
    return this.side < 0;
  }

  /**
   * Mirrors the chain about the vertical line through its root: the pose is reflected, `baseAngle` becomes
   * `π − baseAngle`, local angles and limits are read clockwise instead of counter-clockwise, and the
   * two-bone bend side swaps. Limits stay those of the definition, so a rig defined facing right faces left
   * with `setMirrored(true)` and every solve is the exact mirror of the facing-right one.
   */
  setMirrored(mirrored: boolean): void {
    if (mirrored === this.side < 0) return;
    this.side = -this.side;
    const x0 = this.xs[0]!;
    for (let i = 1; i <= this.boneCount; i++) this.xs[i] = 2 * x0 - this.xs[i]!;
    // cos(π − a) = −cos a, sin(π − a) = sin a, set exactly: every solver step is odd or even in x, so an
    // exactly mirrored input gives an exactly mirrored answer, and rounding here would break that.
    this.base = Math.PI - this.base;
    this.baseCos = -this.baseCos;
  }

  /** Moves the whole chain rigidly so the root is at (x, y). Non-finite values are ignored. */
  setRoot(x: number, y: number): void {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    const dx = x - this.xs[0]!;
    const dy = y - this.ys[0]!;
    for (let i = 0; i <= this.boneCount; i++) {
      this.xs[i]! += dx;
      this.ys[i]! += dy;
    }
  }

  /** Puts the chain back in its rest pose (from the root and the current base angle). */
  reset(): void {
    this.setLocalAngles(this.restAngles);
  }

  /**
   * Poses the chain from relative angles (read as {@link localAngle} returns them), keeping the root. Entries
   * that are missing or not finite keep the bone's current local angle; limits are not applied.
   */
  setLocalAngles(angles: ArrayLike<number>): void {
    const xs = this.xs;
    const ys = this.ys;
    let world = this.base;
    for (let i = 0; i < this.boneCount; i++) {
      const a = angles[i];
      world += this.side * (a !== undefined && Number.isFinite(a) ? a : this.localAngle(i));
      const l = this.lengths[i]!;
      xs[i + 1] = xs[i]! + l * Math.cos(world);
      ys[i + 1] = ys[i]! + l * Math.sin(world);
    }
  }

  /** Position of joint i (0 = root, `boneCount` = effector), written into `out` (a new object when omitted). */
  position(i: number, out: Vec2Like = { x: 0, y: 0 }): Vec2Like {
    out.x = this.xs[i]!;
    out.y = this.ys[i]!;
    return out;
  }

  /** Position of the end of the last bone. */
  effector(out: Vec2Like = { x: 0, y: 0 }): Vec2Like {
    return this.position(this.boneCount, out);
  }

  /** World angle of bone i, `atan2(dy, dx)` of the bone. */
  angle(i: number): number {
    return Math.atan2(this.ys[i + 1]! - this.ys[i]!, this.xs[i + 1]! - this.xs[i]!);
  }

  /**
   * Angle of bone i relative to its parent bone (bone 0: to `baseAngle`), in (−π, π]; the value its limit is
   * checked against. Mirrored chains read it clockwise, so it equals the facing-right value.
   */
  localAngle(i: number): number {
    let ux: number;
    let uy: number;
    if (i === 0) {
      ux = this.baseCos;
      uy = this.baseSin;
    } else {
      ux = this.xs[i]! - this.xs[i - 1]!;
      uy = this.ys[i]! - this.ys[i - 1]!;
    }
    const dx = this.xs[i + 1]! - this.xs[i]!;
    const dy = this.ys[i + 1]! - this.ys[i]!;
    // atan2(cross, dot) is exact near 0 and π, unlike a difference of two atan2s. An exact fold reads π on
    // both facings (atan2(+0, −1) = π would read −π when mirrored).
    const a = this.side * Math.atan2(ux * dy - uy * dx, ux * dx + uy * dy);
    return a === -Math.PI ? Math.PI : a;
  }

  /** True when every limited bone's local angle is within its limit, give or take `epsilon` radians. */
  withinLimits(epsilon = 1e-9): boolean {
    for (let i = 0; i < this.boneCount; i++) {
      if (this.limited[i] === 0) continue;
      const min = this.limitMin[i]!;
      const max = this.limitMax[i]!;
      let a = this.localAngle(i);
      // A limit touching ±π may read its own bound from the other side of the cut.
      if (a > max + epsilon) a -= 2 * Math.PI;
      else if (a < min - epsilon) a += 2 * Math.PI;
      if (a < min - epsilon || a > max + epsilon) return false;
    }
    return true;
  }
}
