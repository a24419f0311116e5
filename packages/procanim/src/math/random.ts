/**
 * Seeded randomness. Library code never calls `Math.random()`: it takes a {@link RandomFn}, so the same seed
 * gives the same motion, frame for frame.
 */

/** Returns a number in [0, 1), like `Math.random`. */
export type RandomFn = () => number;

/**
 * mulberry32: a 32-bit generator with a full 2³² period, fast and good enough for animation and AI choices.
 *
 * @example
 * const random = mulberry32(42);
 * random(); // the same sequence for seed 42 every run
 */
export function mulberry32(seed: number): RandomFn {
  // The state lives in a typed array, not a closure variable: V8 boxes a captured number that outgrows a small
  // integer into a fresh heap number on every write, which would allocate on each draw.
  const state = new Uint32Array(1);
  state[0] = seed >>> 0;
  return () => {
    state[0] = state[0]! + 0x6d2b79f5;
    let t = state[0]!;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A uniform number in [min, max). */
export function randomRange(random: RandomFn, min: number, max: number): number {
  return min + (max - min) * random();
}
