/**
 * `window.__game`: the small, typed view of the game that end-to-end tests read, plus a few test controls.
 * Documented in the README ("Test interface"); keep it small. Units: metres, seconds, radians; y down.
 */
import type { Rect } from './level/Level';

/** The game's screens: title, play, pause, won (reached the exit), lost (caught). */
export type GameState = 'title' | 'playing' | 'paused' | 'won' | 'lost';

/** `window.__game`; mutated in place each frame, so tests read the latest values. */
export interface GameTestApi {
  /** True once the renderer is up and the first frame can be drawn (also true on the error screen). */
  ready: boolean;
  state: GameState;
  /** The Pixi renderer in use (`webgl` or `canvas`). */
  renderer: string;
  /** The message on the error screen (file, field, value), or `null`. */
  error: string | null;
  /** The seed in use (`?seed=N`, default 1). */
  seed: number;
  /** Fixed physics steps run so far (1/60 s each). */
  frame: number;
  /** Body centre and velocity (m, m/s), and the y of the soles (m). */
  player: { x: number; y: number; vx: number; vy: number; feetY: number };
  grounded: boolean;
  onLadder: boolean;
  /** The figure's feet, near then far: the soles (m) and whether each is planted. Empty without a rig. */
  feet: { x: number; y: number; planted: boolean }[];
  /** Direction of the flashlight beam from the hand, radians (atan2, y down). */
  flashlightAngle: number;
  /** The game's own update per frame (physics + animation + light, not rendering), ms, over the last 300 frames. */
  updateMs: { avg: number; p95: number; frames: number };
  /** The level's ladders, m. */
  ladders: readonly Rect[];
  /** Title, pause or win screen → playing (as a click would). */
  start(): void;
  /** Puts the soles of the player's feet at `(x, y)` m, at rest. */
  teleport(x: number, y: number): void;
  /** World metres → CSS pixels on the canvas, with the current camera. */
  toScreen(x: number, y: number): { x: number; y: number };
}

declare global {
  interface Window {
    __game?: GameTestApi;
  }
}

/** Makes `api` the page's `window.__game`. */
export function publishTestApi(api: GameTestApi): void {
  window.__game = api;
}
