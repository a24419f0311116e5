/**
 * Fetches a level file and parses it. Every failure (network, HTTP status, JSON syntax, a bad field) becomes a
 * {@link LevelError} that names the file, so the error screen never shows a stack trace.
 */
import type { Level } from './Level';
import { LevelError } from './LevelError';
import { parseTiledMap } from './parseTiledMap';

/** Level names allowed in `?level=`: letters, digits, `-` and `_` (no paths). */
const LEVEL_NAME = /^[A-Za-z0-9_-]{1,40}$/;

/** The level file for a `?level=` value (`level1` when absent or not a plain name). */
export function levelPath(name: string | null): string {
  return `levels/${name && LEVEL_NAME.test(name) ? name : 'level1'}.tmj`;
}

/**
 * @param file path relative to the page (`levels/level1.tmj`)
 * @param fetchFn injectable for tests [default: the page's `fetch`]
 * @example
 * const level = await loadLevel(levelPath(params.get('level')));
 */
export async function loadLevel(file: string, fetchFn: typeof fetch = fetch): Promise<Level> {
  let text: string;
  try {
    const res = await fetchFn(file);
    if (!res.ok)
      throw new LevelError(file, '', `could not be loaded (HTTP ${res.status} ${res.statusText})`.trim());
    text = await res.text();
  } catch (err) {
    if (err instanceof LevelError) throw err;
    throw new LevelError(
      file,
      '',
      `could not be loaded (${err instanceof Error ? err.message : String(err)})`,
    );
  }
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (err) {
    const start = text.trimStart().slice(0, 1);
    const hint = start === '<' ? ' (got an HTML page: is the file missing?)' : '';
    throw new LevelError(
      file,
      '',
      `is not valid JSON${hint}: ${err instanceof Error ? err.message : String(err)}`,
    );
  }
  return parseTiledMap(file, json);
}
