import { BtNode, type TickContext } from './BtNode';
import { Status } from './Status';

/** RUNNING until `seconds` of tick time have passed, then SUCCESS. Halting it restarts the wait. */
export class Wait extends BtNode {
  readonly type = 'Wait';
  readonly seconds: number;
  private elapsed = 0;

  constructor(seconds: number) {
    super('Wait');
    if (!(seconds >= 0) || !Number.isFinite(seconds))
      throw new RangeError(`Wait: seconds must be ≥ 0, got ${seconds}`);
    this.seconds = seconds;
  }

  protected onTick(ctx: TickContext): Status {
    this.elapsed += ctx.dt;
    if (this.elapsed < this.seconds) return Status.Running;
    this.elapsed = 0;
    return Status.Success;
  }

  protected override onHalt(): void {
    this.elapsed = 0;
  }
}
