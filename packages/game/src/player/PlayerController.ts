/**
 * The player's planck body and the controller that moves it: run with acceleration and deceleration, jump with
 * coyote time, jump buffering and variable height, climb ladders with gravity off. It publishes a
 * {@link PlayerFrame} every step for the figure (silhouette or rig), the light and the tests.
 */
import { type Body, Box, Circle, type Contact, type Fixture, type World } from 'planck';
import { createLevelBodies, levelFixtureData } from '../level/createLevelBodies';
import type { Level, Rect } from '../level/Level';
import type { InputState } from '../loop/InputState';
import { findLadder } from './findLadder';
import { type PlayerDef, type ResolvedPlayerDef, resolvePlayerDef } from './PlayerDef';
import { createPlayerFrame, type PlayerFrame } from './PlayerFrame';

/** After leaving a ladder by a jump, it cannot be grabbed again for this long, s. */
const REGRAB_DELAY = 0.25;
/** Foot rays start this far above the soles and reach this far below them, m. */
const RAY_UP = 0.1;
const RAY_DOWN = 0.08;
/** A surface is ground when its normal points up at least this much (y down: normal.y ≤ −this). */
const GROUND_NORMAL = 0.7;
/** How far below a ladder's top the feet may be and still stand on it, m. */
const LADDER_TOP_TOLERANCE = 0.06;

function approach(v: number, target: number, maxDelta: number): number {
  return v < target ? Math.min(v + maxDelta, target) : Math.max(v - maxDelta, target);
}

/**
 * @example
 * const player = new PlayerController(world, level);
 * // every fixed step, before world.step:
 * player.step(input, 1 / 60);
 * world.step(1 / 60);
 * player.afterStep();
 */
export class PlayerController {
  readonly body: Body;
  readonly def: ResolvedPlayerDef;
  /** Published state; read it, don't write it. */
  readonly frame: PlayerFrame = createPlayerFrame();
  private ladder: Rect | undefined;
  private coyote = 0;
  private buffer = 0;
  private rising = false;
  private regrab = 0;
  private readonly rayFrom = { x: 0, y: 0 };
  private readonly rayTo = { x: 0, y: 0 };
  private rayHit = false;
  private readonly rayCallback = (
    fixture: Fixture,
    _point: unknown,
    normal: { y: number },
    fraction: number,
  ) => {
    if (fixture.getBody() === this.body || fixture.isSensor()) return -1;
    if (!this.supports(fixture)) return -1;
    if (normal.y > -GROUND_NORMAL) return -1;
    this.rayHit = true;
    return fraction;
  };

  constructor(
    private readonly world: World,
    private readonly level: Level,
    def: PlayerDef = {},
  ) {
    this.def = resolvePlayerDef(def);
    const { width, height } = this.def;
    const r = width / 2;
    const half = height / 2;
    this.frame.feetOffset = half;
    this.frame.height = height;
    this.body = world.createBody({
      type: 'dynamic',
      fixedRotation: true,
      position: { x: level.spawn.x, y: level.spawn.y - half },
      allowSleep: false,
    });
    // Capsule-ish: a box for the torso and a circle for the feet, so ledges and seams roll under the body.
    const boxHalf = (height - r) / 2;
    this.body.createFixture({
      shape: new Box(r * 0.95, boxHalf, { x: 0, y: -half + boxHalf }),
      friction: 0,
      density: 1,
    });
    this.body.createFixture({ shape: new Circle({ x: 0, y: half - r }, r), friction: 0, density: 1 });
    world.on('pre-solve', (contact: Contact) => this.preSolve(contact));
    this.publish();
    this.frame.previous.x = this.frame.position.x;
    this.frame.previous.y = this.frame.position.y;
  }

  /** Builds the level's static bodies and the player in a fresh world (y down, gravity +y). */
  static createWorld(world: World, level: Level, def?: PlayerDef): PlayerController {
    createLevelBodies(world, level);
    return new PlayerController(world, level, def);
  }

  /** Puts the soles of the feet at `(x, y)` metres, at rest and off any ladder. Non-finite input is ignored. */
  teleport(x: number, y: number): void {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    this.body.setPosition({ x, y: y - this.frame.feetOffset });
    this.body.setLinearVelocity({ x: 0, y: 0 });
    this.body.setAwake(true);
    this.ladder = undefined;
    this.body.setGravityScale(1);
    this.publish();
    this.frame.previous.x = this.frame.position.x;
    this.frame.previous.y = this.frame.position.y;
  }

  /** Where the player aims (world metres); sets facing and the aim angle. Non-finite input is ignored. */
  setAim(x: number, y: number): void {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    const f = this.frame;
    f.aim.x = x;
    f.aim.y = y;
    const dx = x - f.position.x;
    // A small band around the body keeps the facing from flickering when the aim passes overhead.
    if (dx > 0.05) f.facing = 1;
    else if (dx < -0.05) f.facing = -1;
    f.aimAngle = Math.atan2(y - f.position.y, dx);
  }

  /** Applies one fixed step of input. Call before `world.step(dt)`. */
  step(input: Readonly<InputState>, dt: number): void {
    const d = this.def;
    const f = this.frame;
    const v = this.body.getLinearVelocity();
    let vx = v.x;
    let vy = v.y;
    if (input.jumpPressed) this.buffer = d.jumpBuffer;
    this.regrab = Math.max(0, this.regrab - dt);
    const feetY = f.position.y + f.feetOffset;
    // Ground as probed after the last world step (publish), so each step casts its foot rays once.
    const grounded = f.grounded;

    if (!this.ladder && this.regrab === 0) {
      const l = findLadder(this.level.ladders, f.position.x, feetY);
      const wantsUp = input.moveY < -0.5 && l !== undefined && feetY > l.y + LADDER_TOP_TOLERANCE;
      const wantsDown = input.moveY > 0.5 && l !== undefined && feetY < l.y + l.height - LADDER_TOP_TOLERANCE;
      if (wantsUp || wantsDown) {
        this.ladder = l;
        this.body.setGravityScale(0);
        this.rising = false;
      }
    }

    if (this.ladder) {
      const l = this.ladder;
      const up = input.moveY < -0.5 || (input.jumpHeld && input.moveX === 0);
      const climb = up ? -1 : input.moveY > 0.5 ? 1 : 0;
      vy = climb * d.climbSpeed;
      const centre = l.x + l.width / 2;
      vx = input.moveX !== 0 ? input.moveX * d.ladderSideSpeed : (centre - f.position.x) * 10;
      if (this.buffer > 0 && input.moveX !== 0) {
        // Jump off sideways.
        this.leaveLadder();
        this.buffer = 0;
        vx = input.moveX * d.runSpeed;
        vy = -d.jumpSpeed * 0.8;
        this.rising = true;
        this.regrab = REGRAB_DELAY;
      } else if (climb < 0 && feetY + vy * dt <= l.y) {
        // Over the top: stand on the ladder's top platform.
        this.body.setPosition({ x: f.position.x, y: l.y - f.feetOffset - 0.01 });
        vy = 0;
        this.leaveLadder();
      } else if (climb > 0 && (feetY >= l.y + l.height - 0.02 || this.probeGround())) {
        // Reached the floor at the foot of the ladder.
        vy = 0;
        this.leaveLadder();
      } else if (Math.abs(f.position.x - centre) > l.width / 2 + 0.15) {
        this.leaveLadder(); // stepped off the side
      }
    } else {
      if (grounded) this.coyote = d.coyoteTime;
      else this.coyote = Math.max(0, this.coyote - dt);
      const target = input.moveX * d.runSpeed;
      let accel: number;
      if (!grounded) accel = d.airAccel;
      else if (target !== 0 && Math.sign(target) === Math.sign(vx || target)) accel = d.groundAccel;
      else accel = d.groundDecel;
      vx = approach(vx, target, accel * dt);
      if (this.buffer > 0 && this.coyote > 0) {
        vy = -d.jumpSpeed;
        this.buffer = 0;
        this.coyote = 0;
        this.rising = true;
      }
      if (this.rising && !input.jumpHeld && vy < 0) {
        vy *= d.jumpCut;
        this.rising = false;
      }
      if (vy >= 0) this.rising = false;
      if (vy > d.maxFallSpeed) vy = d.maxFallSpeed;
    }
    this.buffer = Math.max(0, this.buffer - dt);
    this.body.setLinearVelocity({ x: vx, y: vy });
    f.airTime = grounded ? 0 : f.airTime + dt;
  }

  /** Copies the body's new state into {@link frame}. Call after `world.step(dt)`. */
  afterStep(): void {
    this.frame.previous.x = this.frame.position.x;
    this.frame.previous.y = this.frame.position.y;
    this.publish();
  }

  private publish(): void {
    const f = this.frame;
    const p = this.body.getPosition();
    const v = this.body.getLinearVelocity();
    f.position.x = p.x;
    f.position.y = p.y;
    f.velocity.x = v.x;
    f.velocity.y = v.y;
    f.onLadder = this.ladder !== undefined;
    f.grounded = !f.onLadder && this.probeGround();
  }

  private leaveLadder(): void {
    this.ladder = undefined;
    this.body.setGravityScale(1);
  }

  /**
   * Whether a fixture can hold the player up right now: the level's walls and floors always, a ladder's top only
   * from above and not while climbing, never the player's own body. The rig's foot rays use the same rule.
   */
  supports(fixture: Fixture): boolean {
    if (fixture.getBody() === this.body) return false;
    const data = levelFixtureData(fixture);
    if (data?.kind !== 'ladderTop') return true;
    if (this.ladder) return false;
    const feetY = this.body.getPosition().y + this.frame.feetOffset;
    return feetY <= data.ladder.y + LADDER_TOP_TOLERANCE;
  }

  private preSolve(contact: Contact): void {
    const a = contact.getFixtureA();
    const b = contact.getFixtureB();
    const other = a.getBody() === this.body ? b : b.getBody() === this.body ? a : undefined;
    if (other && !this.supports(other)) contact.setEnabled(false);
  }

  /** Three short rays down from the soles (left, middle, right); any ground hit counts. */
  private probeGround(): boolean {
    const p = this.body.getPosition();
    const feetY = p.y + this.frame.feetOffset;
    const spread = this.def.width * 0.4;
    this.rayHit = false;
    for (let i = -1; i <= 1 && !this.rayHit; i++) {
      this.rayFrom.x = p.x + i * spread;
      this.rayFrom.y = feetY - RAY_UP;
      this.rayTo.x = this.rayFrom.x;
      this.rayTo.y = feetY + RAY_DOWN;
      this.world.rayCast(this.rayFrom, this.rayTo, this.rayCallback);
    }
    return this.rayHit;
  }
}
