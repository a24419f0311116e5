/**
 * Hearing noises: each noise has a position and a loudness; it carries `loudness × rangePerLoudness` world
 * units, every wall in between multiplies its loudness by `wallFactor`, and a heard noise fades from memory
 * over `memory` seconds. Storage is a fixed set of typed arrays: hearing allocates nothing.
 */
import type { Vec2Like } from '../../math/Vec2';
import type { WallCounter } from './lineTests';

/** Options of a {@link Hearing}. */
export interface HearingDef {
  /** World units a noise of loudness 1 carries in the open. [default: 10] */
  rangePerLoudness?: number;
  /** Loudness kept per wall crossed, in [0, 1]. [default: 0.5] */
  wallFactor?: number;
  /** Seconds until a heard noise is forgotten. [default: 3] */
  memory?: number;
  /** Noises remembered at once; the faintest is dropped for a new one. [default: 8] */
  capacity?: number;
  /** Noises closer than this to a remembered one refresh it instead of taking a new slot. [default: 1] */
  mergeRadius?: number;
  /** Counts walls between the noise and the listener; without one there are none. */
  walls?: WallCounter;
}

/**
 * What an agent has heard recently.
 *
 * @example
 * const hearing = new Hearing({ walls: gridWallCounter(grid) });
 * hearing.hear(creature.position, footstep, 0.6); // for each noise event
 * hearing.update(dt);
 * if (hearing.loudest(out) > 0) investigate(out);
 */
export class Hearing {
  readonly rangePerLoudness: number;
  readonly wallFactor: number;
  readonly memory: number;
  readonly capacity: number;
  readonly mergeRadius: number;
  /** Noises remembered now. */
  count = 0;
  private readonly walls: WallCounter | undefined;
  private readonly xs: Float64Array;
  private readonly ys: Float64Array;
  private readonly strength: Float64Array;
  private readonly ages: Float64Array;

  constructor(def: HearingDef = {}) {
    this.rangePerLoudness = positive('rangePerLoudness', def.rangePerLoudness ?? 10);
    this.wallFactor = def.wallFactor ?? 0.5;
    if (!(this.wallFactor >= 0 && this.wallFactor <= 1))
      throw new RangeError(`Hearing: wallFactor must be in [0, 1], got ${this.wallFactor}`);
    this.memory = positive('memory', def.memory ?? 3);
    this.capacity = def.capacity ?? 8;
    if (!Number.isInteger(this.capacity) || this.capacity < 1)
      throw new RangeError(`Hearing: capacity must be an integer ≥ 1, got ${this.capacity}`);
    this.mergeRadius = def.mergeRadius ?? 1;
    if (!(this.mergeRadius >= 0))
      throw new RangeError(`Hearing: mergeRadius must be ≥ 0, got ${this.mergeRadius}`);
    this.walls = def.walls;
    this.xs = new Float64Array(this.capacity);
    this.ys = new Float64Array(this.capacity);
    this.strength = new Float64Array(this.capacity);
    this.ages = new Float64Array(this.capacity);
  }

  /**
   * How loud a noise at `noise` of `loudness` reaches a listener at `listener`, in [0, loudness]: the loudness
   * left after the walls, times how far inside its range the listener is. 0 = not heard.
   */
  perceive(listener: Vec2Like, noise: Vec2Like, loudness: number): number {
    if (!(loudness > 0) || !Number.isFinite(loudness)) return 0;
    const d = Math.hypot(noise.x - listener.x, noise.y - listener.y);
    if (!Number.isFinite(d)) return 0;
    // Walls only matter when the noise could be heard in the open at all.
    if (d >= loudness * this.rangePerLoudness) return 0;
    const walls = this.walls === undefined ? 0 : this.walls(noise, listener);
    const left = loudness * this.wallFactor ** walls;
    const range = left * this.rangePerLoudness;
    return d < range ? left * (1 - d / range) : 0;
  }

  /** Offers a noise event to the listener; remembers it when heard. Returns the perceived intensity (0 = not heard). */
  hear(listener: Vec2Like, noise: Vec2Like, loudness: number): number {
    const intensity = this.perceive(listener, noise, loudness);
    if (intensity <= 0) return 0;
    let slot = -1;
    const r2 = this.mergeRadius * this.mergeRadius;
    for (let i = 0; i < this.count; i++) {
      const dx = this.xs[i]! - noise.x;
      const dy = this.ys[i]! - noise.y;
      if (dx * dx + dy * dy <= r2) {
        slot = i;
        break;
      }
    }
    if (slot < 0) {
      if (this.count < this.capacity) slot = this.count++;
      else {
        slot = 0;
        for (let i = 1; i < this.count; i++) if (this.current(i) < this.current(slot)) slot = i;
      }
      this.strength[slot] = intensity;
    } else {
      // A repeat of a remembered noise: follow it to the newest position, keep the louder of the two.
      this.strength[slot] = Math.max(intensity, this.current(slot));
    }
    this.xs[slot] = noise.x;
    this.ys[slot] = noise.y;
    this.ages[slot] = 0;
    return intensity;
  }

  /** Ages every remembered noise by `dt` seconds and forgets those older than `memory`. */
  update(dt: number): void {
    if (!(dt > 0) || !Number.isFinite(dt)) return;
    for (let i = 0; i < this.count; ) {
      this.ages[i]! += dt;
      if (this.ages[i]! < this.memory) {
        i++;
        continue;
      }
      // swap-remove
      const last = --this.count;
      this.xs[i] = this.xs[last]!;
      this.ys[i] = this.ys[last]!;
      this.strength[i] = this.strength[last]!;
      this.ages[i] = this.ages[last]!;
    }
  }

  /** Writes the position of the loudest remembered noise into `out`; returns its faded intensity, 0 if none. */
  loudest(out: Vec2Like): number {
    let best = -1;
    for (let i = 0; i < this.count; i++) if (best < 0 || this.current(i) > this.current(best)) best = i;
    if (best < 0) return 0;
    out.x = this.xs[best]!;
    out.y = this.ys[best]!;
    return this.current(best);
  }

  /** Intensity of remembered noise `i`, fading linearly to 0 over `memory` seconds. */
  current(i: number): number {
    return this.strength[i]! * (1 - this.ages[i]! / this.memory);
  }

  /** Age in seconds of remembered noise `i`. */
  age(i: number): number {
    return this.ages[i]!;
  }

  /** Forgets everything. */
  clear(): void {
    this.count = 0;
  }
}

function positive(name: string, v: number): number {
  if (!(v > 0) || !Number.isFinite(v))
    throw new RangeError(`Hearing: ${name} must be a finite number > 0, got ${v}`);
  return v;
}
