import { type BtNode, Decorator, type TickContext } from './BtNode';
import { Status } from './Status';

/** SUCCESS ↔ FAILURE; RUNNING passes through. */
export class Inverter extends Decorator {
  readonly type = 'Inverter';

  constructor(child: BtNode) {
    super(child, 'Inverter');
  }

  protected onTick(ctx: TickContext): Status {
    const s = this.child.tick(ctx);
    return s === Status.Success ? Status.Failure : s === Status.Failure ? Status.Success : s;
  }
}
