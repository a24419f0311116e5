/**
 * The game's seeded random source: `?seed=N` makes every random choice (footstep spread, light flicker, the
 * creature's decisions) repeat run after run.
 */
import { mulberry32, type RandomFn } from 'procanim';

/** Seed used when the URL gives none or an unusable one. */
export const DEFAULT_SEED = 1;

/**
 * Reads `seed` from URL search parameters: an integer (decimal); anything else falls back to
 * {@link DEFAULT_SEED}. The result is an unsigned 32-bit integer.
 *
 * @example
 * parseSeed(new URLSearchParams('?seed=42')); // 42
 */
export function parseSeed(params: URLSearchParams): number {
  const raw = params.get('seed');
  if (raw === null || raw.trim() === '') return DEFAULT_SEED;
  const n = Number(raw);
  return Number.isInteger(n) ? n >>> 0 : DEFAULT_SEED;
}

/** The game's random function for the given URL parameters. */
export function createRandom(params: URLSearchParams): RandomFn {
  return mulberry32(parseSeed(params));
}
