/**
 * The base of every behaviour-tree node: a status, a halt for aborting a RUNNING node, and the trace hook.
 */
import type { Blackboard } from './Blackboard';
import { Status } from './Status';

/** Reports the status of each node ticked (for a debug overlay). Called synchronously; keep it cheap. */
export type TraceHook = (node: BtNode, status: Status) => void;

/** What a node sees while it ticks. One object per tree, updated in place each tick. */
export interface TickContext {
  /** Seconds since the previous tick (never NaN or negative). */
  dt: number;
  /** Seconds since the tree was made: the sum of all `dt`. */
  time: number;
  readonly blackboard: Blackboard;
  /** The tree's trace hook, or null. */
  trace: TraceHook | null;
}

/** A node of a behaviour tree. Subclasses implement {@link onTick}, and {@link onHalt} when they hold state. */
export abstract class BtNode {
  /** The node type as it is written in JSON definitions (`'Sequence'`, `'Action'`, ...). */
  abstract readonly type: string;
  /** A label for traces; defaults to the type, or the action/condition name. */
  name: string;
  /** Where the node sits, e.g. `root.children[2].child`; set when the tree is built. */
  path = 'root';
  /** The status of the last tick, 0 when idle (never ticked, finished and reset, or halted). */
  status: Status | 0 = 0;

  constructor(name: string) {
    this.name = name;
  }

  /** Ticks the node once and reports it to the trace hook. */
  tick(ctx: TickContext): Status {
    const s = this.onTick(ctx);
    this.status = s;
    if (ctx.trace !== null) ctx.trace(this, s);
    return s;
  }

  /**
   * Aborts the node if it is RUNNING: its running descendants are halted first, then its own state is reset.
   * A node that is not running ignores the call.
   */
  halt(ctx: TickContext): void {
    if (this.status !== Status.Running) return;
    this.status = 0;
    this.onHalt(ctx);
  }

  /** Renames the node for traces; returns it for chaining. */
  named(name: string): this {
    this.name = name;
    return this;
  }

  /** Direct children with the path segment that leads to each (used once, when a tree is built). */
  children(): ReadonlyArray<readonly [BtNode, string]> {
    return [];
  }

  protected abstract onTick(ctx: TickContext): Status;

  /** Releases what a RUNNING node holds (halt running children, reset counters). */
  protected onHalt(_ctx: TickContext): void {}
}

/** A node with one child. */
export abstract class Decorator extends BtNode {
  readonly child: BtNode;

  constructor(child: BtNode, name: string) {
    super(name);
    this.child = child;
  }

  override children(): ReadonlyArray<readonly [BtNode, string]> {
    return [[this.child, 'child']];
  }

  protected override onHalt(ctx: TickContext): void {
    this.child.halt(ctx);
  }
}

/** A node with an ordered list of children. */
export abstract class Composite extends BtNode {
  readonly nodes: readonly BtNode[];

  constructor(children: readonly BtNode[], name: string) {
    super(name);
    if (children.length === 0) throw new RangeError(`${name}: needs at least one child`);
    this.nodes = children.slice();
  }

  override children(): ReadonlyArray<readonly [BtNode, string]> {
    return this.nodes.map((n, i) => [n, `children[${i}]`] as const);
  }

  protected override onHalt(ctx: TickContext): void {
    for (let i = 0; i < this.nodes.length; i++) this.nodes[i]!.halt(ctx);
  }
}
