import { BtNode, type TickContext } from './BtNode';
import { isStatus, Status } from './Status';

/** The work of an action: called every tick while it runs; return RUNNING to be called again next tick. */
export type ActionFn = (ctx: TickContext) => Status;
/** Called when a RUNNING action is aborted (a higher-priority branch took over, a timeout fired). */
export type HaltFn = (ctx: TickContext) => void;

/**
 * A leaf that does something: moves, searches, plays a sound. Gets `dt` and the blackboard through `ctx`.
 * A function that returns anything but a {@link Status} counts as FAILURE (a tick never throws for it).
 *
 * @example
 * const follow = new Action('followPath', (ctx) => (mover.step(ctx.dt) ? Status.Success : Status.Running), () => mover.stop());
 */
export class Action extends BtNode {
  readonly type = 'Action';
  private readonly fn: ActionFn;
  private readonly onAbort: HaltFn | undefined;

  constructor(name: string, fn: ActionFn, halt?: HaltFn) {
    super(name);
    if (typeof fn !== 'function') throw new TypeError(`Action "${name}": fn must be a function`);
    this.fn = fn;
    this.onAbort = halt;
  }

  protected onTick(ctx: TickContext): Status {
    const s = this.fn(ctx);
    return isStatus(s) ? s : Status.Failure;
  }

  protected override onHalt(ctx: TickContext): void {
    this.onAbort?.(ctx);
  }
}
