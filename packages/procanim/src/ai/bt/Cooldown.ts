import { type BtNode, Decorator, type TickContext } from './BtNode';
import { Status } from './Status';

/**
 * After its child finishes (either way), FAILURE without ticking it for `seconds` of tree time: rate-limits a
 * roar, a lunge, a path request.
 */
export class Cooldown extends Decorator {
  readonly type = 'Cooldown';
  readonly seconds: number;
  private readyAt = Number.NEGATIVE_INFINITY;

  constructor(child: BtNode, seconds: number) {
    super(child, 'Cooldown');
    if (!(seconds >= 0) || !Number.isFinite(seconds))
      throw new RangeError(`Cooldown: seconds must be ≥ 0, got ${seconds}`);
    this.seconds = seconds;
  }

  protected onTick(ctx: TickContext): Status {
    if (this.child.status !== Status.Running && ctx.time < this.readyAt) return Status.Failure;
    const s = this.child.tick(ctx);
    if (s !== Status.Running) this.readyAt = ctx.time + this.seconds;
    return s;
  }
}
