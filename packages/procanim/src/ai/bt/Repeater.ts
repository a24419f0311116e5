import { type BtNode, Decorator, type TickContext } from './BtNode';
import { Status } from './Status';

/**
 * Runs its child again each time it succeeds, one run per tick at most (so a repeat can never spin a tick):
 * SUCCESS after `times` successes, FAILURE as soon as the child fails, RUNNING in between.
 * `times = Infinity` repeats until a failure.
 */
export class Repeater extends Decorator {
  readonly type = 'Repeater';
  readonly times: number;
  private count = 0;

  constructor(child: BtNode, times = Number.POSITIVE_INFINITY) {
    super(child, 'Repeater');
    if (!(times >= 1) || (Number.isFinite(times) && !Number.isInteger(times)))
      throw new RangeError(`Repeater: times must be an integer ≥ 1 or Infinity, got ${times}`);
    this.times = times;
  }

  protected onTick(ctx: TickContext): Status {
    const s = this.child.tick(ctx);
    if (s === Status.Running) return s;
    if (s === Status.Failure) {
      this.count = 0;
      return s;
    }
    if (++this.count >= this.times) {
      this.count = 0;
      return Status.Success;
    }
    return Status.Running;
  }

  protected override onHalt(ctx: TickContext): void {
    super.onHalt(ctx);
    this.count = 0;
  }
}
