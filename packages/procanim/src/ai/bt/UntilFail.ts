import { type BtNode, Decorator, type TickContext } from './BtNode';
import { Status } from './Status';

/** Repeats its child (at most one run per tick) until it fails, then SUCCESS; RUNNING until then. */
export class UntilFail extends Decorator {
  readonly type = 'UntilFail';

  constructor(child: BtNode) {
    super(child, 'UntilFail');
  }

  protected onTick(ctx: TickContext): Status {
    return this.child.tick(ctx) === Status.Failure ? Status.Success : Status.Running;
  }
}
