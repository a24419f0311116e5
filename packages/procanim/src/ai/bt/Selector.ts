import { type BtNode, Composite, type TickContext } from './BtNode';
import { Status } from './Status';

/**
 * Tries its children in order until one does not fail: SUCCESS at the first success, FAILURE when all failed.
 * A RUNNING child is resumed on the next tick (use {@link Priority} to re-check earlier options every tick).
 */
export class Selector extends Composite {
  readonly type = 'Selector';
  private current = 0;

  constructor(children: readonly BtNode[]) {
    super(children, 'Selector');
  }

  protected onTick(ctx: TickContext): Status {
    const nodes = this.nodes;
    for (let i = this.current; i < nodes.length; i++) {
      const s = nodes[i]!.tick(ctx);
      if (s === Status.Running) {
        this.current = i;
        return s;
      }
      if (s === Status.Success) {
        this.current = 0;
        return s;
      }
    }
    this.current = 0;
    return Status.Failure;
  }

  protected override onHalt(ctx: TickContext): void {
    super.onHalt(ctx);
    this.current = 0;
  }
}
