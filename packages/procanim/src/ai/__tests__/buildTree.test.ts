import { describe, expect, it } from 'vitest';
import { buildTree, TreeDefinitionError } from '../bt/buildTree';
import { Status } from '../bt/Status';

const handlers = {
  actions: { chase: () => Status.Running, wander: { tick: () => Status.Running, halt: () => {} } },
  conditions: { seesPlayer: () => false },
};

describe('buildTree', () => {
  it('builds a tree from JSON with paths on every node', () => {
    const tree = buildTree(
      {
        type: 'Priority',
        children: [
          { guard: { type: 'Condition', name: 'seesPlayer' }, child: { type: 'Action', name: 'chase' } },
          {
            type: 'Sequence',
            children: [
              { type: 'Wait', seconds: 0.5 },
              { type: 'Action', name: 'wander' },
            ],
          },
        ],
      },
      handlers,
    );
    expect(tree.nodes.map((n) => n.path)).toEqual([
      'root',
      'root.children[0].guard',
      'root.children[0].child',
      'root.children[1]',
      'root.children[1].children[0]',
      'root.children[1].children[1]',
    ]);
    expect(tree.tick(1)).toBe(Status.Running);
  });

  const bad: [string, unknown, string][] = [
    [
      'unknown type',
      {
        type: 'Sequence',
        children: [
          { type: 'Wait', seconds: 1 },
          { type: 'Wait', seconds: 1 },
          { type: 'Inverter', child: { type: 'Sequnce' } },
        ],
      },
      'root.children[2].child: unknown node type "Sequnce"',
    ],
    ['missing action', { type: 'Action', name: 'fly' }, 'root: no action handler named "fly"'],
    [
      'bad seconds',
      { type: 'Timeout', seconds: -1, child: { type: 'Wait', seconds: 0 } },
      'root: "seconds" must be a number > 0, got -1',
    ],
    ['typo field', { type: 'Selector', chidren: [] }, 'root: unknown field "chidren" on Selector'],
    [
      'empty children',
      { type: 'Selector', children: [] },
      'root: Selector needs a non-empty "children" array, got []',
    ],
    [
      'not an object',
      { type: 'Selector', children: [42] },
      'root.children[0]: expected a node object, got 42',
    ],
    [
      'parallel policy',
      { type: 'Parallel', children: [{ type: 'Wait', seconds: 1 }], success: 3 },
      'root: "success" must be an integer in [1, 1], got 3',
    ],
    [
      'guard without child',
      { type: 'Priority', children: [{ guard: { type: 'Condition', name: 'seesPlayer' } }] },
      'root.children[0]: a guarded branch needs a "child"',
    ],
    [
      'repeater times',
      { type: 'Repeater', times: 0.5, child: { type: 'Wait', seconds: 1 } },
      'root: "times" must be an integer ≥ 1, got 0.5',
    ],
  ];
  for (const [what, def, message] of bad)
    it(`names the node path in the error: ${what}`, () => {
      expect(() => buildTree(def, handlers)).toThrow(TreeDefinitionError);
      expect(() => buildTree(def, handlers)).toThrow(message);
    });
});
