import { Blackboard } from './Blackboard';
import type { BtNode, TickContext, TraceHook } from './BtNode';
import type { Status } from './Status';

/**
 * A tree of nodes with its blackboard and clock. Ticking allocates nothing: the context object is made once
 * and updated in place.
 *
 * @example
 * const tree = new BehaviourTree(new Priority([{ guard: seesPlayer, child: chase }, wander]));
 * tree.trace = (node, status) => overlay.mark(node.path, status); // optional
 * tree.tick(dt);
 */
export class BehaviourTree {
  readonly root: BtNode;
  readonly blackboard: Blackboard;
  /** Every node, depth first from the root (for overlays and inspection). */
  readonly nodes: readonly BtNode[];
  private readonly ctx: TickContext;

  constructor(root: BtNode, blackboard: Blackboard = new Blackboard()) {
    this.root = root;
    this.blackboard = blackboard;
    const nodes: BtNode[] = [];
    const seen = new Set<BtNode>();
    const visit = (node: BtNode, path: string) => {
      if (seen.has(node))
        throw new Error(`BehaviourTree: ${path}: node "${node.name}" already used at ${node.path}`);
      seen.add(node);
      node.path = path;
      nodes.push(node);
      for (const [child, segment] of node.children()) visit(child, `${path}.${segment}`);
    };
    visit(root, 'root');
    this.nodes = nodes;
    this.ctx = { dt: 0, time: 0, blackboard, trace: null };
  }

  /** Called with each node's status as it is ticked; null (the default) costs nothing. */
  get trace(): TraceHook | null {
    return this.ctx.trace;
  }

  set trace(hook: TraceHook | null) {
    this.ctx.trace = hook;
  }

  /** Seconds of tree time: the sum of every `dt` ticked. */
  get time(): number {
    return this.ctx.time;
  }

  /** Ticks the tree once. A non-finite or negative `dt` counts as 0. */
  tick(dt: number): Status {
    const ctx = this.ctx;
    ctx.dt = dt >= 0 && dt < Number.POSITIVE_INFINITY ? dt : 0;
    ctx.time += ctx.dt;
    return this.root.tick(ctx);
  }

  /** Aborts whatever is RUNNING (halt calls reach the running actions). */
  halt(): void {
    this.root.halt(this.ctx);
  }
}
