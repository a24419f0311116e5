import { type BtNode, Composite, type TickContext } from './BtNode';
import { Status } from './Status';

/** Thresholds of a {@link Parallel}. */
export interface ParallelPolicy {
  /** Successes that make the Parallel succeed. [default: all children] */
  success?: number;
  /** Failures that make it fail. [default: 1] */
  failure?: number;
}

/**
 * Ticks every unfinished child on each tick. SUCCESS once `success` children succeeded, FAILURE once `failure`
 * failed (or when neither can be reached any more); the children still RUNNING are then halted.
 */
export class Parallel extends Composite {
  readonly type = 'Parallel';
  readonly successThreshold: number;
  readonly failureThreshold: number;
  private readonly done: Uint8Array;

  constructor(children: readonly BtNode[], policy: ParallelPolicy = {}) {
    super(children, 'Parallel');
    const n = children.length;
    this.successThreshold = policy.success ?? n;
    this.failureThreshold = policy.failure ?? 1;
    for (const [k, v] of [
      ['success', this.successThreshold],
      ['failure', this.failureThreshold],
    ] as const)
      if (!Number.isInteger(v) || v < 1 || v > n)
        throw new RangeError(`Parallel: ${k} must be an integer in [1, ${n}], got ${v}`);
    this.done = new Uint8Array(n);
  }

  protected onTick(ctx: TickContext): Status {
    const nodes = this.nodes;
    const done = this.done;
    let ok = 0;
    let failed = 0;
    for (let i = 0; i < nodes.length; i++) {
      let s = done[i]!;
      if (s === 0) {
        const r = nodes[i]!.tick(ctx);
        if (r !== Status.Running) s = done[i] = r;
      }
      if (s === Status.Success) ok++;
      else if (s === Status.Failure) failed++;
    }
    const n = nodes.length;
    let result: Status = Status.Running;
    if (ok >= this.successThreshold) result = Status.Success;
    else if (failed >= this.failureThreshold || n - failed < this.successThreshold) result = Status.Failure;
    if (result !== Status.Running) this.reset(ctx);
    return result;
  }

  protected override onHalt(ctx: TickContext): void {
    this.reset(ctx);
  }

  private reset(ctx: TickContext): void {
    for (let i = 0; i < this.nodes.length; i++) this.nodes[i]!.halt(ctx);
    this.done.fill(0);
  }
}
