/**
 * The game's clock: a fixed-step accumulator. Real frame time goes in; physics comes out in constant steps of
 * {@link FixedStepClock.step} seconds, so the simulation is the same at 30, 60 or 144 Hz and after a hiccup.
 */

/** Options of a {@link FixedStepClock}. */
export interface FixedStepClockDef {
  /** Length of one physics step, seconds. [default: 1/60] */
  step?: number;
  /** A frame delta above this is clamped to it, so a stalled tab cannot launch the player through a wall. [default: 0.1] */
  maxFrameDelta?: number;
}

/**
 * @example
 * const clock = new FixedStepClock();
 * const steps = clock.advance(frameDelta);
 * for (let i = 0; i < steps; i++) world.step(clock.step);
 * render(clock.alpha); // interpolate between the last two physics states
 */
export class FixedStepClock {
  readonly step: number;
  readonly maxFrameDelta: number;
  /** Fixed steps run since creation (an integer; the game's frame counter). */
  frame = 0;
  /**
   * How far real time has run past the last fixed step, in [0, 1): the render interpolation weight between the
   * previous and the current physics state.
   */
  alpha = 0;
  private accumulator = 0;

  constructor(def: FixedStepClockDef = {}) {
    const step = def.step ?? 1 / 60;
    const maxFrameDelta = def.maxFrameDelta ?? 0.1;
    if (!(step > 0) || !Number.isFinite(step))
      throw new Error(`FixedStepClock: step must be > 0, got ${step}`);
    if (!(maxFrameDelta >= step) || !Number.isFinite(maxFrameDelta))
      throw new Error(
        `FixedStepClock: maxFrameDelta must be a finite number ≥ step (${step}), got ${maxFrameDelta}`,
      );
    this.step = step;
    this.maxFrameDelta = maxFrameDelta;
  }

  /**
   * Adds one real frame's delta (seconds) and returns how many fixed steps are now due; the caller runs them.
   * A negative, NaN or infinite delta counts as 0 (a clock that jumped backwards, a bad timestamp).
   */
  advance(frameDelta: number): number {
    const dt = Number.isFinite(frameDelta) && frameDelta > 0 ? Math.min(frameDelta, this.maxFrameDelta) : 0;
    this.accumulator += dt;
    let steps = 0;
    // The small epsilon keeps 1/60 + 1/60 + 1/60 (floating point) from leaving 2.9999 steps.
    while (this.accumulator >= this.step - 1e-9) {
      this.accumulator -= this.step;
      steps++;
    }
    if (this.accumulator < 0) this.accumulator = 0;
    this.frame += steps;
    this.alpha = this.accumulator / this.step;
    return steps;
  }

  /** Drops the time not yet simulated (after a pause, so the game resumes without a burst of steps). */
  resetAccumulator(): void {
    this.accumulator = 0;
    this.alpha = 0;
  }
}
