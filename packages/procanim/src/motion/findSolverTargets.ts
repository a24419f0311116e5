/** Collects a rig's tagged nodes: the limbs a {@link MotionDirector} will drive. */

/** Any tree node with an optional label and children: a Pixi `Container` fits, so does plain data. */
export interface LabelledNode {
  label?: string | null;
  children?: readonly LabelledNode[] | null;
}

/**
 * Walks the tree under `root` depth first, children in their order, and returns every node (including `root`)
 * whose `label` equals `tag`, or for which `tag` returns true. The order is stable: the same tree gives the
 * same array. A node reached twice (a shared child) is listed once.
 *
 * @example
 * const legs = findSolverTargets(spiderContainer, 'leg'); // Pixi Containers labelled 'leg', in scene order
 * const director = new MotionDirector({ targets: legs.map((node) => ({ node, chain: chainFor(node), solve: solveTwoBone })) });
 */
export function findSolverTargets<N extends LabelledNode>(
  root: N,
  tag: string | ((node: N) => boolean),
): N[] {
  if (root === null || typeof root !== 'object')
    throw new Error(`findSolverTargets: root must be a node object, got ${String(root)}`);
  if (typeof tag !== 'string' && typeof tag !== 'function')
    throw new Error(`findSolverTargets: tag must be a string or a predicate, got ${String(tag)}`);
  const found: N[] = [];
  const seen = new Set<LabelledNode>();
  // Explicit stack (children pushed in reverse) keeps pre-order without recursion limits on deep rigs.
  const stack: N[] = [root];
  while (stack.length > 0) {
    const node = stack.pop()!;
    if (seen.has(node)) continue;
    seen.add(node);
    if (typeof tag === 'string' ? node.label === tag : tag(node)) found.push(node);
    const children = node.children;
    if (children) for (let i = children.length - 1; i >= 0; i--) stack.push(children[i] as N);
  }
  return found;
}
