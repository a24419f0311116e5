/**
 * Game entry: reads the URL (`?renderer=canvas`, `?seed=N`, `?level=name`), creates the Pixi application
 * (WebGL by default), loads the level and runs the frame loop. Any failure ends on the error screen with a
 * message naming what is wrong, never a blank page.
 */

import { Application } from 'pixi.js';
import type { Fixture } from 'planck';
import { PlanckAdapter } from 'procanim/planck';
import { Game } from './Game';
import { levelPath, loadLevel } from './level/loadLevel';
import { Input } from './loop/Input';
import { createRandom, parseSeed } from './loop/seed';
import type { PlayerRig } from './player/rig/PlayerRig';
import { RigFigure } from './player/rig/RigFigure';
import { type GameTestApi, publishTestApi } from './testApi';
import { Screens } from './ui/Screens';

async function main(api: GameTestApi, screens: Screens, setGame: (g: Game) => void): Promise<void> {
  const params = new URLSearchParams(location.search);
  const preference = params.get('renderer') === 'canvas' ? 'canvas' : 'webgl';
  const host = document.getElementById('app');
  if (!host) throw new Error('index.html has no #app element');

  const app = new Application();
  await app.init({
    preference,
    background: '#000000',
    resizeTo: window,
    resolution: Math.min(window.devicePixelRatio || 1, 2),
    autoDensity: true,
    antialias: true,
    autoStart: false,
  });
  host.appendChild(app.canvas);
  api.renderer = app.renderer.name;
  const level = await loadLevel(levelPath(params.get('level')));

  const input = new Input({
    keyTarget: window,
    pointerTarget: app.canvas,
    getGamepads: () => (navigator.getGamepads ? navigator.getGamepads() : []),
  });
  let rig: PlayerRig<Fixture> | undefined;
  const game = new Game({
    app,
    level,
    input,
    screens,
    random: createRandom(params),
    now: () => performance.now(),
    // The player is drawn by the procedural rig; its feet find the ground with the controller's own rule.
    createFigure: (c) => {
      const figure = new RigFigure<Fixture>({
        physics: new PlanckAdapter(c.world),
        ground: (f) => c.player.supports(f),
        ladders: c.level.ladders,
        random: c.random,
      });
      rig = figure.rig;
      return figure;
    },
  });
  if (rig) api.feet = [0, 1].map(() => ({ x: 0, y: 0, planted: false }));
  setGame(game);
  app.renderer.on('resize', () => game.resize());
  window.addEventListener('blur', () => game.pause(true));
  window.addEventListener('focus', () => game.focusReturned());
  document.addEventListener('visibilitychange', () => {
    if (document.visibilityState === 'hidden') game.pause(true);
    else game.focusReturned();
  });
  app.canvas.addEventListener('pointerdown', () => {
    if (game.state !== 'playing') game.confirm();
  });

  const frame = (time: number): void => {
    try {
      game.tick(time);
      game.render();
    } catch (err) {
      // A bug, not a level problem: stop the loop and say what happened rather than freeze silently.
      fail(err);
      return;
    }
    const f = game.player.frame;
    api.state = game.state;
    api.frame = game.clock.frame;
    api.player.x = f.position.x;
    api.player.y = f.position.y;
    api.player.vx = f.velocity.x;
    api.player.vy = f.velocity.y;
    api.player.feetY = f.position.y + f.feetOffset;
    api.grounded = f.grounded;
    api.onLadder = f.onLadder;
    api.flashlightAngle = game.flashlightAngle;
    if (rig) {
      for (let i = 0; i < 2; i++) {
        const foot = api.feet[i]!;
        foot.x = rig.soles[i]!.x;
        foot.y = rig.soles[i]!.y;
        foot.planted = rig.planted(i as 0 | 1);
      }
    }
    requestAnimationFrame(frame);
  };
  api.ladders = level.ladders;
  requestAnimationFrame(frame);
  api.ready = true;
}

let game: Game | undefined;
const scratch = { x: 0, y: 0 };
const screens = new Screens(document.body, () => game?.confirm());
const api: GameTestApi = {
  ready: false,
  state: 'title',
  renderer: '',
  error: null,
  seed: parseSeed(new URLSearchParams(location.search)),
  frame: 0,
  player: { x: 0, y: 0, vx: 0, vy: 0, feetY: 0 },
  grounded: false,
  onLadder: false,
  feet: [],
  flashlightAngle: 0,
  get updateMs() {
    const t = game?.updateTimer;
    return { avg: t?.average() ?? 0, p95: t?.percentile(95) ?? 0, frames: t?.size ?? 0 };
  },
  ladders: [],
  start: () => game?.confirm(),
  teleport: (x, y) => {
    game?.player.teleport(x, y);
    if (game) game.camera.snapTo(game.player.frame.position);
  },
  toScreen: (x, y) => {
    if (!game) return { x: Number.NaN, y: Number.NaN };
    game.toScreen(x, y, scratch);
    return { x: scratch.x, y: scratch.y };
  },
};
publishTestApi(api);

function fail(err: unknown): void {
  const message = err instanceof Error ? err.message : String(err);
  console.error(message);
  api.error = message;
  api.ready = true;
  screens.show('error', message);
}

main(api, screens, (g) => {
  game = g;
}).catch(fail);
