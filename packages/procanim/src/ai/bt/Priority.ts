import { BtNode, type TickContext } from './BtNode';
import { Status } from './Status';

/** A branch of a {@link Priority}: a guard (usually a {@link Condition}) and the subtree it admits. */
export interface PriorityBranch {
  guard: BtNode;
  child: BtNode;
}

/**
 * Runs the first branch whose guard succeeds, re-checking every guard from the top on every tick. When a
 * higher branch's guard passes while a lower branch is RUNNING (or the running branch's own guard fails), the
 * running branch is halted in that same tick, before the new branch runs. The chosen branch's status is the
 * Priority's; FAILURE when no guard passes. A plain node as a branch has a guard that always passes (a default
 * at the bottom).
 *
 * @example
 * new Priority([{ guard: seesPlayer, child: chase }, { guard: heardNoise, child: investigate }, wander]);
 */
export class Priority extends BtNode {
  readonly type = 'Priority';
  readonly guards: readonly (BtNode | null)[];
  readonly branches: readonly BtNode[];
  /** Index of the RUNNING branch, -1 when none. */
  private active = -1;

  constructor(branches: readonly (PriorityBranch | BtNode)[]) {
    super('Priority');
    if (branches.length === 0) throw new RangeError('Priority: needs at least one branch');
    this.guards = branches.map((b) => (b instanceof BtNode ? null : b.guard));
    this.branches = branches.map((b) => (b instanceof BtNode ? b : b.child));
  }

  override children(): ReadonlyArray<readonly [BtNode, string]> {
    const out: (readonly [BtNode, string])[] = [];
    this.branches.forEach((b, i) => {
      const guard = this.guards[i];
      if (guard) {
        out.push([guard, `children[${i}].guard`]);
        out.push([b, `children[${i}].child`]);
      } else out.push([b, `children[${i}]`]);
    });
    return out;
  }

  protected onTick(ctx: TickContext): Status {
    const guards = this.guards;
    for (let i = 0; i < guards.length; i++) {
      const guard = guards[i]!;
      if (guard !== null && guard.tick(ctx) !== Status.Success) continue;
      if (this.active !== -1 && this.active !== i) this.branches[this.active]!.halt(ctx);
      const s = this.branches[i]!.tick(ctx);
      this.active = s === Status.Running ? i : -1;
      return s;
    }
    if (this.active !== -1) this.branches[this.active]!.halt(ctx);
    this.active = -1;
    return Status.Failure;
  }

  protected override onHalt(ctx: TickContext): void {
    if (this.active !== -1) this.branches[this.active]!.halt(ctx);
    this.active = -1;
  }
}
