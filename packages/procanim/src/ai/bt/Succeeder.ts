import { type BtNode, Decorator, type TickContext } from './BtNode';
import { Status } from './Status';

/** Turns FAILURE into SUCCESS (for optional steps of a sequence); RUNNING passes through. */
export class Succeeder extends Decorator {
  readonly type = 'Succeeder';

  constructor(child: BtNode) {
    super(child, 'Succeeder');
  }

  protected onTick(ctx: TickContext): Status {
    const s = this.child.tick(ctx);
    return s === Status.Failure ? Status.Success : s;
  }
}
