/**
 * One running game: the planck world, the player, the camera, the layers, the screens and the state machine
 * (title → playing ⇄ paused → won). The page's frame callback calls {@link Game.tick}; everything else reacts
 * to it or to the window's focus events.
 */

import { type Application, Container } from 'pixi.js';
import { World } from 'planck';
import type { RandomFn, Vec2Like } from 'procanim';
import { createLevelBodies } from './level/createLevelBodies';
import { type Level, rectContains } from './level/Level';
import { mergeTileEdges } from './level/tileEdges';
import { type LightFrame, Lighting } from './light/Lighting';
import { FixedStepClock } from './loop/FixedStepClock';
import type { Input } from './loop/Input';
import { createInputState } from './loop/InputState';
import { UpdateTimer } from './loop/UpdateTimer';
import { PlayerController } from './player/PlayerController';
import type { PlayerFigure } from './player/PlayerFigure';
import { Camera } from './render/Camera';
import { TileLayer } from './render/TileLayer';
import type { GameState } from './testApi';
import type { Screens } from './ui/Screens';

/** World gravity, m/s² (y down). Stronger than Earth's: platformers feel floaty at 9.8 with 1 tile = 1 m. */
export const GRAVITY = 30;
/** Metres of level visible vertically; pixels per metre follow from the window's height. */
const VIEW_HEIGHT_M = 14;
/** How far from the hand the right stick aims, m. */
const STICK_REACH = 6;

/** What a {@link Game} is built from; time and randomness are injected. */
export interface GameDeps {
  app: Application;
  level: Level;
  input: Input;
  screens: Screens;
  random: RandomFn;
  /** Milliseconds, monotonic (`performance.now`). */
  now: () => number;
  /**
   * Builds what draws the player: the procedural rig
   * (`(c) => new RigFigure({ physics: new PlanckAdapter(c.world), ladders: c.level.ladders, … })`).
   */
  createFigure: (context: FigureContext) => PlayerFigure;
}

/** What a {@link PlayerFigure} may need: the physics world (foot ray casts), the body, the level, randomness. */
export interface FigureContext {
  world: World;
  player: PlayerController;
  level: Level;
  random: RandomFn;
}

/**
 * @example
 * const game = new Game({ app, level, input, screens, random: createRandom(params), now: () => performance.now() });
 * const frame = (t: number) => { game.tick(t); game.render(); requestAnimationFrame(frame); };
 * requestAnimationFrame(frame);
 */
export class Game {
  state: GameState = 'title';
  readonly world = new World({ gravity: { x: 0, y: GRAVITY } });
  readonly player: PlayerController;
  readonly camera: Camera;
  readonly clock = new FixedStepClock();
  readonly updateTimer = new UpdateTimer(300);
  readonly figure: PlayerFigure;
  /** Pixels (CSS) per metre. */
  pixelsPerMetre = 48;
  /** Direction of the beam from the hand, radians. */
  flashlightAngle = 0;
  readonly hand = { x: 0, y: 0 };
  /** World layer: scaled to pixels per metre and moved by the camera. */
  readonly worldLayer = new Container({ label: 'world' });
  /** The light engineer's lightmap, composited over the world. */
  readonly lighting: Lighting;
  private readonly lightFrame: LightFrame;
  private readonly input = createInputState();
  private readonly drawAt = { x: 0, y: 0 };
  private readonly pointerWorld = { x: 0, y: 0 };
  private lastTime = -1;
  /** A jump press sampled on a frame that has not yet run a physics step. */
  private jumpPending = false;
  private autoPaused = false;
  private playTime = 0;

  constructor(private readonly deps: GameDeps) {
    const { app, level } = deps;
    createLevelBodies(this.world, level);
    this.player = new PlayerController(this.world, level);
    this.camera = new Camera(level.width, level.height);
    const tiles = new TileLayer(level);
    const context: FigureContext = { world: this.world, player: this.player, level, random: deps.random };
    this.figure = deps.createFigure(context);
    this.worldLayer.addChild(tiles.view, this.figure.view);
    const exit = level.exit;
    this.lighting = new Lighting({
      renderer: app.renderer,
      // The same merged edges as the colliders: what blocks the player blocks the light.
      occluders: mergeTileEdges(level.solid, level.width, level.height),
      exits: [{ x: exit.x + exit.width / 2, y: exit.y + exit.height / 2 }],
      random: deps.random,
    });
    this.lightFrame = {
      origin: this.hand,
      angle: 0,
      player: this.drawAt,
      view: { x: 0, y: 0, width: 1, height: 1 },
      // The lightmap is rasterised in render(), outside the timed update.
      render: false,
    };
    app.stage.addChild(this.worldLayer, this.lighting.view);
    this.resize();
    this.camera.snapTo(this.player.frame.position);
    this.player.setAim(this.player.frame.position.x + 3, this.player.frame.position.y);
    deps.screens.show('title');
  }

  /** Title, pause, win or lose screen → play (a click or Space). */
  confirm(): void {
    if (this.state === 'title') this.setPlaying();
    else if (this.state === 'paused') this.resume();
    else if (this.state === 'won' || this.state === 'lost') {
      this.player.teleport(this.deps.level.spawn.x, this.deps.level.spawn.y);
      this.camera.snapTo(this.player.frame.position);
      this.setPlaying();
    }
  }

  /** Pauses; `auto` pauses (tab hidden, window blurred) resume by themselves when focus returns. */
  pause(auto: boolean): void {
    if (this.state !== 'playing') return;
    this.state = 'paused';
    this.autoPaused = auto;
    this.deps.input.clear();
    this.jumpPending = false;
    this.deps.screens.show('paused');
  }

  resume(): void {
    if (this.state !== 'paused') return;
    this.setPlaying();
  }

  /** Focus came back (window focus, tab visible): resume a pause that focus loss caused. */
  focusReturned(): void {
    if (this.state === 'paused' && this.autoPaused) this.resume();
  }

  /** Follows the window's size: view size in metres and pixels per metre. */
  resize(): void {
    const { width, height } = this.deps.app.screen;
    this.pixelsPerMetre = Math.max(16, height / VIEW_HEIGHT_M);
    this.camera.resize(width / this.pixelsPerMetre, height / this.pixelsPerMetre);
    this.lighting.resize(width, height);
  }

  /** World metres → CSS pixels on the canvas. */
  toScreen(x: number, y: number, out: Vec2Like): Vec2Like {
    out.x = (x - this.camera.left) * this.pixelsPerMetre;
    out.y = (y - this.camera.top) * this.pixelsPerMetre;
    return out;
  }

  /** Draws the frame: the lightmap (rasterised here, apart from the timed update), then the stage. */
  render(): void {
    this.lighting.render();
    this.deps.app.render();
  }

  /** One frame's update (input, physics, animation, light), not drawing. `time` is the frame's timestamp, ms. */
  tick(time: number): void {
    const dt = this.lastTime < 0 ? 0 : (time - this.lastTime) / 1000;
    this.lastTime = time;
    const input = this.deps.input.sample(this.input);
    if (input.pausePressed) {
      if (this.state === 'playing') this.pause(false);
      else if (this.state === 'paused') this.resume();
    } else if (input.jumpPressed && this.state !== 'playing') {
      input.jumpPressed = false; // the press that starts the game is not also a jump
      this.confirm();
    }

    const t0 = this.deps.now();
    const playing = this.state === 'playing';
    const frameDt = playing ? Math.min(Math.max(dt, 0), this.clock.maxFrameDelta) : 0;
    if (playing) {
      // A press waits for the next physics step: a frame may run no step at all (a display faster than 60 Hz,
      // timing jitter), and a press sampled then must not be lost.
      if (input.jumpPressed) this.jumpPending = true;
      const steps = this.clock.advance(dt);
      for (let i = 0; i < steps; i++) {
        input.jumpPressed = this.jumpPending;
        this.jumpPending = false; // consumed by the first step (the controller buffers it)
        this.player.step(input, this.clock.step);
        this.world.step(this.clock.step);
        this.player.afterStep();
      }
      this.playTime += frameDt;
    }
    const f = this.player.frame;
    const alpha = playing ? this.clock.alpha : 1;
    this.drawAt.x = f.previous.x + (f.position.x - f.previous.x) * alpha;
    this.drawAt.y = f.previous.y + (f.position.y - f.previous.y) * alpha;
    this.camera.update(this.drawAt, frameDt);
    // Until the mouse or the stick is used, the beam keeps its start: straight ahead.
    if (input.pointerSeen || input.aimSource === 'stick')
      this.aim(input.aimSource, input.pointer, input.stick);
    else {
      const ahead = input.moveX !== 0 ? Math.sign(input.moveX) : f.facing;
      this.player.setAim(this.drawAt.x + ahead * 3, this.drawAt.y - 0.2);
    }
    this.figure.update(f, this.drawAt, frameDt);
    this.figure.hand(this.hand);
    this.flashlightAngle = Math.atan2(f.aim.y - this.hand.y, f.aim.x - this.hand.x);
    const lf = this.lightFrame;
    lf.angle = this.flashlightAngle;
    lf.view.x = this.camera.left;
    lf.view.y = this.camera.top;
    lf.view.width = this.camera.viewWidth;
    lf.view.height = this.camera.viewHeight;
    this.lighting.update(frameDt, lf);
    if (playing) {
      this.updateTimer.add(this.deps.now() - t0);
      if (rectContains(this.deps.level.exit, f.position.x, f.position.y + f.feetOffset - 0.1)) this.win();
    }

    const ppm = this.pixelsPerMetre;
    this.worldLayer.scale.set(ppm);
    this.worldLayer.position.set(-this.camera.left * ppm, -this.camera.top * ppm);
  }

  private aim(source: 'mouse' | 'stick', pointer: Vec2Like, stick: Vec2Like): void {
    if (source === 'mouse') {
      this.camera.screenToWorld(pointer, this.pixelsPerMetre, this.pointerWorld);
    } else {
      this.pointerWorld.x = this.drawAt.x + stick.x * STICK_REACH;
      this.pointerWorld.y = this.drawAt.y + stick.y * STICK_REACH;
    }
    this.player.setAim(this.pointerWorld.x, this.pointerWorld.y);
  }

  private setPlaying(): void {
    if (this.state === 'title' || this.state === 'won' || this.state === 'lost') this.playTime = 0;
    this.state = 'playing';
    this.autoPaused = false;
    // Resume cleanly: no catch-up steps for the time spent paused.
    this.clock.resetAccumulator();
    this.lastTime = -1;
    this.deps.screens.hide();
  }

  private win(): void {
    this.state = 'won';
    const s = Math.round(this.playTime);
    this.deps.screens.show('won', `Time: ${Math.floor(s / 60)}:${String(s % 60).padStart(2, '0')}`);
  }
}
