import { type BtNode, Composite, type TickContext } from './BtNode';
import { Status } from './Status';

/**
 * Runs its children in order while they succeed: FAILURE at the first failure, SUCCESS when all succeeded.
 * A RUNNING child is resumed on the next tick without re-running the ones before it.
 */
export class Sequence extends Composite {
  readonly type = 'Sequence';
  private current = 0;

  constructor(children: readonly BtNode[]) {
    super(children, 'Sequence');
  }

  protected onTick(ctx: TickContext): Status {
    const nodes = this.nodes;
    for (let i = this.current; i < nodes.length; i++) {
      const s = nodes[i]!.tick(ctx);
      if (s === Status.Running) {
        this.current = i;
        return s;
      }
      if (s === Status.Failure) {
        this.current = 0;
        return s;
      }
    }
    this.current = 0;
    return Status.Success;
  }

  protected override onHalt(ctx: TickContext): void {
    super.onHalt(ctx);
    this.current = 0;
  }
}
