import { type BtNode, Decorator, type TickContext } from './BtNode';
import { Status } from './Status';

/** Halts its child and fails when it has been RUNNING for `seconds` of tick time. */
export class Timeout extends Decorator {
  readonly type = 'Timeout';
  readonly seconds: number;
  private elapsed = 0;

  constructor(child: BtNode, seconds: number) {
    super(child, 'Timeout');
    if (!(seconds > 0) || !Number.isFinite(seconds))
      throw new RangeError(`Timeout: seconds must be > 0, got ${seconds}`);
    this.seconds = seconds;
  }

  protected onTick(ctx: TickContext): Status {
    this.elapsed += ctx.dt;
    const s = this.child.tick(ctx);
    if (s !== Status.Running) {
      this.elapsed = 0;
      return s;
    }
    if (this.elapsed < this.seconds) return s;
    this.child.halt(ctx);
    this.elapsed = 0;
    return Status.Failure;
  }

  protected override onHalt(ctx: TickContext): void {
    super.onHalt(ctx);
    this.elapsed = 0;
  }
}
