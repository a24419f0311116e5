/**
 * Rolling statistics of the game's own update time per frame (physics, animation, light; not rendering): the
 * average and the 95th percentile over the last {@link UpdateTimer.capacity} frames, for `window.__game`.
 */
export class UpdateTimer {
  private readonly samples: Float64Array;
  private readonly sorted: Float64Array;
  private count = 0;
  private next = 0;

  /** @param capacity frames in the rolling window [default: 300, five seconds at 60 fps] */
  constructor(readonly capacity = 300) {
    if (!Number.isInteger(capacity) || capacity < 1)
      throw new Error(`UpdateTimer: capacity must be a positive integer, got ${capacity}`);
    this.samples = new Float64Array(capacity);
    this.sorted = new Float64Array(capacity);
  }

  /** Records one frame's update time (ms). Non-finite or negative values are ignored. */
  add(ms: number): void {
    if (!Number.isFinite(ms) || ms < 0) return;
    this.samples[this.next] = ms;
    this.next = (this.next + 1) % this.capacity;
    if (this.count < this.capacity) this.count++;
  }

  /** Frames in the window so far. */
  get size(): number {
    return this.count;
  }

  /** Mean of the window, ms (0 when empty). */
  average(): number {
    let sum = 0;
    for (let i = 0; i < this.count; i++) sum += this.samples[i]!;
    return this.count === 0 ? 0 : sum / this.count;
  }

  /** Nearest-rank percentile `p` (0–100) of the window, ms (0 when empty). Sorts a copy: call it when read, not per frame. */
  percentile(p: number): number {
    if (this.count === 0) return 0;
    const view = this.sorted.subarray(0, this.count);
    view.set(this.samples.subarray(0, this.count));
    view.sort();
    const rank = Math.ceil((Math.max(0, Math.min(100, p)) / 100) * this.count);
    return view[Math.max(0, rank - 1)]!;
  }
}
