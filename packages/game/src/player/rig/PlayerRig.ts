/**
 * The player's procedural rig: a torso and head over two two-bone legs and two two-bone arms, driven by one
 * procanim {@link MotionDirector} with the states `default` (walk: feet land a stride ahead, both hands on the
 * flashlight), `climb` (hands and feet on ladder rungs) and `fall` (legs dangle), and the fallback chain
 * climb → default → stand → fall: a foot whose landing point ahead has no ground (a wall, a ledge) stands under
 * the hip, and with no ground there either it dangles. Metres, y down; no rendering here.
 */
import {
  type Chain,
  createRayHit,
  Listeners,
  type MotionDirector,
  type PhysicsAdapter,
  type PlantedEvent,
  type QueryFilter,
  type RandomFn,
  type Target,
  type Vec2Like,
} from 'procanim';
import type { Rect } from '../../level/Level';
import { findLadder } from '../findLadder';
import type { PlayerFrame } from '../PlayerFrame';
import { aimFrom, placeGrips, pointLamp } from './flashlight';
import { stanceOffset, updateGait } from './legParts';
import { placeTorso, type TorsoPose, turnHead } from './placeTorso';
import { ANKLE_HEIGHT, HIP_HEIGHT, MAX_BOB, SHIN, THIGH } from './proportions';
import {
  ARM_FAR,
  ARM_NEAR,
  CONTACT_GROUND,
  CONTACT_NONE,
  CONTACT_RUNG,
  createRigPose,
  LEG_FAR,
  LEG_NEAR,
  type RigPose,
} from './RigPose';
import { armChain, createRigDirector, legChain } from './rigDirector';

/** The rig director's states: walk (`default`), stand (a fallback), climb, fall. */
export type RigState = 'default' | 'stand' | 'climb' | 'fall';

/** How to build a {@link PlayerRig}. */
export interface PlayerRigDef<H = unknown> {
  /** Ray casts for the feet. */
  physics: PhysicsAdapter<H>;
  /** Which shapes are ground: leave out the player's own body. [default: all] */
  ground?: QueryFilter<H>;
  /** The level's ladders (their rungs are where hands and feet grip). */
  ladders: readonly Rect[];
  /** Seeded random source for the step spread. */
  random: RandomFn;
}

/** A body that moves farther than this in one update was teleported: the limbs are placed, not stepped, m. */
const TELEPORT = 1.5;
/** Airborne for less than this keeps the walking rule (small hops, seams), s, unless rising faster than JUMP_SPEED. */
const FALL_DELAY = 0.06;
const JUMP_SPEED = 2;
/** Bob: the pelvis drops at once to keep planted feet in reach, and rises back at this rate, 1/s. */
const BOB_RISE = 25;
/** Planted feet in reach of hips lowered to this share of the leg. */
const BOB_REACH = 0.985;

/** Slack (m) above and below a ladder within which the climbing body still counts as on it. */
const LADDER_SLACK = 0.6;

/** Whether the body (centre x, soles y) is still on `ladder`: the cheap check before looking the ladder up. */
function onLadder(ladder: Rect | undefined, x: number, soleY: number): boolean {
  return (
    ladder !== undefined &&
    Math.abs(x - (ladder.x + ladder.width / 2)) <= ladder.width / 2 &&
    soleY >= ladder.y - LADDER_SLACK &&
    soleY <= ladder.y + ladder.height + LADDER_SLACK
  );
}

/** @internal */
const ray = { from: { x: 0, y: 0 }, to: { x: 0, y: 0 } };

/**
 * @example
 * const rig = new PlayerRig({ physics: new PlanckAdapter(world), ground: (f) => f.getBody() !== player.body,
 *   ladders: level.ladders, random: mulberry32(seed) });
 * rig.onFootstep.add((e) => noise(e.x, e.y, e.speed));
 * // every rendered frame:
 * rig.update(player.frame, interpolatedCentre, dt);
 * light.origin = rig.lens; light.angle = rig.beamAngle;
 */
export class PlayerRig<H = unknown> {
  readonly director: MotionDirector;
  /** Near leg, far leg (hip → knee → ankle). */
  readonly legs: readonly [Chain, Chain];
  /** Near arm, far arm (shoulder → elbow → wrist). */
  readonly arms: readonly [Chain, Chain];
  /** Torso, neck and head, written by each update. */
  readonly torso: TorsoPose;
  /** Where the soles of the near and far foot are (ankle + ankle height), m. */
  readonly soles: readonly [Vec2Like, Vec2Like] = [
    { x: 0, y: 0 },
    { x: 0, y: 0 },
  ];
  /** Front of the flashlight, where the beam starts, m. */
  readonly lens = { x: 0, y: 0 };
  /** Direction of the flashlight, radians (atan2, y down). */
  beamAngle = 0;
  /** A foot landed on the ground or a rung (footstep sounds, noise for the creature). Emitted events are reused. */
  readonly onFootstep = new Listeners<PlantedEvent>();

  private readonly pose: RigPose = createRigPose();
  private readonly physics: PhysicsAdapter<H>;
  private readonly ground: QueryFilter<H> | undefined;
  private readonly ladders: readonly Rect[];
  private readonly hit = createRayHit();
  private readonly last = { x: Number.NaN, y: Number.NaN };
  private bob = 0;
  /** Pelvis height of this frame before the bob, m. */
  private rest = 0;
  private started = false;

  /** @throws Error naming the field when `def` is invalid. */
  constructor(def: PlayerRigDef<H>) {
    if (!def || typeof def.physics?.rayCast !== 'function')
      throw new Error(`PlayerRigDef.physics must be a PhysicsAdapter, got ${String(def?.physics)}`);
    if (typeof def.random !== 'function')
      throw new Error(`PlayerRigDef.random must be a function () => [0, 1), got ${String(def.random)}`);
    if (!Array.isArray(def.ladders))
      throw new Error(`PlayerRigDef.ladders must be an array of rectangles, got ${String(def.ladders)}`);
    this.physics = def.physics;
    this.ground = def.ground;
    this.ladders = def.ladders;
    const pose = this.pose;
    this.legs = [legChain(), legChain()];
    this.arms = [armChain(), armChain()];
    this.torso = {
      pelvis: pose.pelvis,
      shoulder: { x: 0, y: 0 },
      neck: { x: 0, y: 0 },
      head: { x: 0, y: 0 },
      angle: -Math.PI / 2,
      headAngle: 0,
    };
    this.director = createRigDirector(pose, this.legs, this.arms, def);
    this.director.onPlanted.add((e) => {
      const t = e.target;
      if (t.index <= LEG_FAR && (t.memory === CONTACT_GROUND || t.memory === CONTACT_RUNG))
        this.onFootstep.emit(e);
    });
  }

  /** `1` facing right, `-1` facing left (the chains are mirrored). */
  get facing(): 1 | -1 {
    return this.pose.facing;
  }

  /** The director's state: `default` (ground), `climb` or `fall`. */
  get state(): RigState {
    return this.director.state as RigState;
  }

  /** Whether leg `i` (0 near, 1 far) is planted on something (not in the air, not dangling). */
  planted(i: 0 | 1): boolean {
    const t = this.director.targets[i]!;
    return !t.stepping && t.memory !== CONTACT_NONE;
  }

  /** Whether leg `i` is in the air (mid-step or dangling). */
  airborne(i: 0 | 1): boolean {
    return !this.planted(i);
  }

  /**
   * Poses the rig for this frame. Never throws; non-finite input keeps the previous pose.
   * @param frame the body's published state (velocity, facing, grounded, onLadder, aim)
   * @param at the body centre to draw at (interpolated between physics steps), m
   * @param dt seconds since the last update
   */
  update(frame: Readonly<PlayerFrame>, at: Vec2Like, dt: number): void {
    if (!Number.isFinite(at.x) || !Number.isFinite(at.y)) return;
    if (!(dt > 0) || !Number.isFinite(dt)) dt = 0;
    const pose = this.pose;
    const v = frame.velocity;
    pose.velocity.x = Number.isFinite(v.x) ? v.x : 0;
    pose.velocity.y = Number.isFinite(v.y) ? v.y : 0;
    const facing = frame.facing < 0 ? -1 : 1;
    pose.facing = facing;
    // Every frame (a no-op unless the facing changed), so that V8 optimises setMirrored: called only on a turn it
    // stays in the interpreter, which boxes every double it computes (~170 bytes a turn).
    for (const c of this.legs) c.setMirrored(facing < 0);
    for (const c of this.arms) c.setMirrored(facing < 0);
    const soleY = at.y + frame.feetOffset;
    if (!frame.onLadder) pose.ladder = undefined;
    else if (!onLadder(pose.ladder, at.x, soleY))
      pose.ladder = findLadder(this.ladders, at.x, soleY, LADDER_SLACK);

    const state: RigState = frame.onLadder
      ? 'climb'
      : frame.grounded || (frame.airTime < FALL_DELAY && !(pose.velocity.y < -JUMP_SPEED))
        ? 'default'
        : 'fall';
    const jumped = !(Math.abs(at.x - this.last.x) <= TELEPORT && Math.abs(at.y - this.last.y) <= TELEPORT);
    this.last.x = at.x;
    this.last.y = at.y;

    // Pelvis: over the body at standing height, lowered (bob) so that planted feet stay in reach.
    const rest = soleY - HIP_HEIGHT;
    pose.pelvis.x = at.x;
    this.rest = rest;
    this.settleBob(state !== 'fall' && !jumped, dt);
    pose.pelvis.y = rest + this.bob;
    pose.bob = this.bob;
    updateGait(pose);

    placeTorso(this.torso, pose, frame.aim, state === 'climb', dt, !this.started);
    aimFrom(pose, this.torso.shoulder, frame.aim);
    turnHead(this.torso, pose, state === 'climb', dt, !this.started);
    placeGrips(pose);

    this.enter(state);
    if (jumped || !this.started) this.placeLimbs();
    this.started = true;
    this.director.body.position.x = at.x;
    this.director.body.position.y = at.y;
    this.director.body.velocity.x = pose.velocity.x;
    this.director.body.velocity.y = pose.velocity.y;
    this.director.animate(dt);
    this.finish(frame.aim);
  }

  /** Hand (front of the flashlight) for the light: the beam starts here. */
  hand(out: Vec2Like): Vec2Like {
    out.x = this.lens.x;
    out.y = this.lens.y;
    return out;
  }

  /**
   * The bob: how far the pelvis must come down (≥ 0, at most MAX_BOB) so every planted foot (on the ground or a
   * rung) is within reach of the hip — the inverted pendulum of walking, lowest with the feet spread. Drops at
   * once, rises eased.
   */
  private settleBob(standing: boolean, dt: number): void {
    const x = this.pose.pelvis.x;
    const rest = this.rest;
    const reach = BOB_REACH * (THIGH + SHIN);
    let drop = 0;
    for (let i = LEG_NEAR; standing && i <= LEG_FAR; i++) {
      const t = this.director.targets[i]!;
      if (t.stepping || t.memory === CONTACT_NONE) continue;
      const dx = Math.min(Math.abs(t.goal.x - x), reach);
      const need = t.goal.y - Math.sqrt(reach * reach - dx * dx) - rest;
      if (need > drop) drop = need;
    }
    // Math.min, not `if (drop > MAX_BOB) drop = MAX_BOB`: a branch yielding the imported number makes V8 box drop.
    drop = Math.min(drop, MAX_BOB);
    this.bob = drop >= this.bob ? drop : this.bob + (drop - this.bob) * (1 - Math.exp(-BOB_RISE * dt));
  }

  /**
   * Switches the director to `state` if it is in another. Called every frame, and so is `setState` (a no-op for
   * the current state), so that V8 optimises them: run only on a state change, they would stay in the
   * interpreter, which boxes every double it touches (a few hundred bytes a change).
   */
  private enter(state: RigState): void {
    const targets = this.director.targets;
    const from = this.director.state;
    // Leaving the ground ends any step where the foot is (it lands there at once, outside the footstep events).
    if (state !== from && state !== 'default')
      for (let i = LEG_NEAR; i <= LEG_FAR; i++) {
        const t = targets[i]!;
        if (t.stepping) {
          t.memory = CONTACT_NONE;
          t.currentTarget.x = t.solverTarget.x;
          t.currentTarget.y = t.solverTarget.y;
        }
      }
    const landing = state === 'default' && from === 'fall';
    this.director.setState(state, landing ? 0.08 : state === 'fall' ? 0.05 : 0.15);
    // Landing: both feet go straight to the ground under them (the blend eases them in) rather than stepping.
    if (landing) for (let i = LEG_NEAR; i <= LEG_FAR; i++) this.groundUnder(targets[i]!, false);
  }

  /** Teleport or first frame: every limb where it belongs, at once. */
  private placeLimbs(): void {
    const targets = this.director.targets;
    for (let i = LEG_NEAR; i <= LEG_FAR; i++) this.groundUnder(targets[i]!, true);
    for (let i = ARM_NEAR; i <= ARM_FAR; i++) {
      const g = this.pose.grips[i - ARM_NEAR]!;
      targets[i]!.place(g.x, g.y);
    }
  }

  /** Puts a foot on the ground under its stance point (dangling when there is none). */
  private groundUnder(t: Target, place: boolean): void {
    const pose = this.pose;
    const x = pose.pelvis.x + stanceOffset(t.index, pose.facing);
    ray.from.x = x;
    ray.from.y = pose.pelvis.y - 0.3;
    ray.to.x = x;
    ray.to.y = pose.pelvis.y + (THIGH + SHIN) * 1.3;
    let y: number;
    if (this.physics.rayCast(ray.from, ray.to, this.hit, this.ground) && this.hit.normal.y < -0.6) {
      y = this.hit.point.y - ANKLE_HEIGHT;
      t.memory = CONTACT_GROUND;
    } else {
      y = pose.pelvis.y + 0.56;
      t.memory = CONTACT_NONE;
    }
    if (place) t.place(x, y);
    else {
      if (t.stepping) return;
      t.currentTarget.x = t.nextTarget.x = t.solverTarget.x = x;
      t.currentTarget.y = t.nextTarget.y = t.solverTarget.y = y;
    }
  }

  /** Soles, hand and beam from the solved chains. */
  private finish(aim: Vec2Like): void {
    for (let i = 0; i < 2; i++) {
      const c = this.legs[i]!;
      const s = this.soles[i]!;
      s.x = c.xs[2]!;
      s.y = c.ys[2]! + ANKLE_HEIGHT;
    }
    pointLamp(this, this.arms[0], aim);
  }
}
