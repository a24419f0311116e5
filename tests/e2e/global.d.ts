// Brings the game's `window.__game` declaration into the end-to-end tests' type-check.
export type { GameTestApi } from '../../packages/game/src/testApi';
