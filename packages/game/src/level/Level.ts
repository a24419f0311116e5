/**
 * A loaded, validated level in world units: metres, y down, 1 tile = 1 m. Tile `(x, y)` covers
 * `[x, x + 1] × [y, y + 1]`.
 */
import type { Vec2Like } from 'procanim';

/** An axis-aligned rectangle in metres; `(x, y)` is its top-left corner. */
export interface Rect {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** A level as the game uses it (from {@link parseTiledMap}). */
export interface Level {
  /** Where it was loaded from, for messages (`levels/level1.tmj`). */
  file: string;
  /** Size in tiles (= metres). */
  width: number;
  height: number;
  /** `solid[y * width + x] !== 0` marks tile `(x, y)` solid. */
  solid: Uint8Array;
  /** Where the player appears: the point their feet stand on. */
  spawn: Vec2Like;
  /** Reaching this rectangle wins. */
  exit: Rect;
  /** Where the creature appears. */
  creatureSpawn: Vec2Like;
  /** Climbable rectangles. */
  ladders: Rect[];
}

/** Whether tile `(x, y)` is solid; outside the map counts as solid. */
export function isSolidAt(level: Level, x: number, y: number): boolean {
  const tx = Math.floor(x);
  const ty = Math.floor(y);
  if (tx < 0 || ty < 0 || tx >= level.width || ty >= level.height) return true;
  return level.solid[ty * level.width + tx] !== 0;
}

/** Whether point `(x, y)` lies inside `rect` (edges included). */
export function rectContains(rect: Rect, x: number, y: number): boolean {
  return x >= rect.x && x <= rect.x + rect.width && y >= rect.y && y <= rect.y + rect.height;
}
