/**
 * The flashlight's flicker: a faint hum plus rare short dips, driven by an injected random source and `dt`, so
 * the same seed and frame times give the same light.
 */
import type { RandomFn } from 'procanim';

/** Creation options of a {@link Flicker}. All times in seconds. */
export interface FlickerDef {
  /** Peak-to-peak amplitude of the continuous hum, as a fraction of full brightness. [default: 0.05] */
  hum?: number;
  /** Seconds between two hum targets. [default: 0.07] */
  humPeriod?: number;
  /** Mean number of dips per second (a Poisson process). [default: 0.2] */
  dipRate?: number;
  /** Depth range of a dip, as a fraction of full brightness. [default: [0.2, 0.55]] */
  dipDepth?: readonly [number, number];
  /** Length range of a dip. [default: [0.04, 0.14]] */
  dipLength?: readonly [number, number];
}

/**
 * Brightness in (0, 1]: mostly ≈ 0.97, with a dip now and then (a loose contact). Call {@link Flicker.update}
 * once per frame.
 *
 * @example
 * const flicker = new Flicker(mulberry32(seed));
 * beamAlpha = flicker.update(dt); // each frame
 */
export class Flicker {
  /** Current brightness in (0, 1]. */
  value = 1;
  private readonly random: RandomFn;
  private readonly hum: number;
  private readonly humPeriod: number;
  private readonly dipRate: number;
  private readonly dipDepth: readonly [number, number];
  private readonly dipLength: readonly [number, number];
  private humFrom = 0;
  private humTo = 0;
  private humT = 0;
  /** Seconds left in the current dip (0: none), its length and depth. */
  private dipLeft = 0;
  private dipTotal = 0;
  private depth = 0;

  /** @throws Error naming the field when a rate, period, depth or length is out of range. */
  constructor(random: RandomFn, def: FlickerDef = {}) {
    this.random = random;
    this.hum = def.hum ?? 0.05;
    this.humPeriod = def.humPeriod ?? 0.07;
    this.dipRate = def.dipRate ?? 0.2;
    this.dipDepth = def.dipDepth ?? [0.2, 0.55];
    this.dipLength = def.dipLength ?? [0.04, 0.14];
    if (!(this.hum >= 0 && this.hum < 1))
      throw new Error(`FlickerDef.hum must be in [0, 1), got ${this.hum}`);
    if (!(this.humPeriod > 0)) throw new Error(`FlickerDef.humPeriod must be > 0, got ${this.humPeriod}`);
    if (!(this.dipRate >= 0)) throw new Error(`FlickerDef.dipRate must be ≥ 0, got ${this.dipRate}`);
    const [d0, d1] = this.dipDepth;
    if (!(d0 >= 0 && d1 >= d0 && d1 < 1)) {
      throw new Error(`FlickerDef.dipDepth must satisfy 0 ≤ min ≤ max < 1, got [${d0}, ${d1}]`);
    }
    const [l0, l1] = this.dipLength;
    if (!(l0 > 0 && l1 >= l0))
      throw new Error(`FlickerDef.dipLength must satisfy 0 < min ≤ max, got [${l0}, ${l1}]`);
    this.humTo = random();
  }

  /** Advances by `dt` seconds (clamped to [0, 0.25]; non-finite counts as 0) and returns the brightness. */
  update(dt: number): number {
    const step = Number.isFinite(dt) ? Math.min(0.25, Math.max(0, dt)) : 0;
    // Hum: eased steps between random targets, a fraction of a second apart.
    this.humT += step / this.humPeriod;
    while (this.humT >= 1) {
      this.humT -= 1;
      this.humFrom = this.humTo;
      this.humTo = this.random();
    }
    const s = this.humT * this.humT * (3 - 2 * this.humT);
    const humLevel = this.humFrom + (this.humTo - this.humFrom) * s;

    // Dips: P(a dip starts within dt) = 1 − e^(−rate·dt).
    if (this.dipLeft > 0) {
      this.dipLeft = Math.max(0, this.dipLeft - step);
    } else if (step > 0 && this.random() < 1 - Math.exp(-this.dipRate * step)) {
      const [l0, l1] = this.dipLength;
      const [d0, d1] = this.dipDepth;
      this.dipTotal = l0 + (l1 - l0) * this.random();
      this.dipLeft = this.dipTotal;
      this.depth = d0 + (d1 - d0) * this.random();
    }
    // A dip's shape: sin over its length, so it falls and recovers without a hard edge.
    const dip = this.dipLeft > 0 ? this.depth * Math.sin((Math.PI * this.dipLeft) / this.dipTotal) : 0;
    this.value = (1 - this.hum * humLevel) * (1 - dip);
    return this.value;
  }
}
