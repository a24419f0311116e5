import { BtNode, type TickContext } from './BtNode';
import { Status } from './Status';

/** A test of the world or the blackboard. */
export type ConditionFn = (ctx: TickContext) => boolean;

/**
 * A leaf that checks something: SUCCESS when `fn` returns true, FAILURE otherwise. Never RUNNING.
 *
 * @example
 * const seesPlayer = new Condition('seesPlayer', (ctx) => ctx.blackboard.getOr(SEES_PLAYER, false));
 */
export class Condition extends BtNode {
  readonly type = 'Condition';
  private readonly fn: ConditionFn;

  constructor(name: string, fn: ConditionFn) {
    super(name);
    if (typeof fn !== 'function') throw new TypeError(`Condition "${name}": fn must be a function`);
    this.fn = fn;
  }

  protected onTick(ctx: TickContext): Status {
    return this.fn(ctx) === true ? Status.Success : Status.Failure;
  }
}
