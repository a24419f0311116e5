/**
 * `window.__game`: the small, typed, read-only view of the game that end-to-end tests read. Documented in the
 * README; keep it small.
 */
export type GameState = 'title' | 'playing' | 'paused' | 'won' | 'lost';

export interface GameTestApi {
  /** True once the renderer is up and the first frame can be drawn. */
  ready: boolean;
  state: GameState;
  /** The Pixi renderer in use (`webgl` or `canvas`). */
  renderer: string;
}

declare global {
  interface Window {
    __game?: GameTestApi;
  }
}

export function publishTestApi(api: GameTestApi): void {
  window.__game = api;
}
