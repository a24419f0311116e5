/**
 * Behaviour trees from JSON: the definition is checked once, completely, and any mistake is reported with the
 * path of the node that holds it (`root.children[2].child: unknown node type "Sequnce"`).
 */
import { Action, type ActionFn, type HaltFn } from './Action';
import { BehaviourTree } from './BehaviourTree';
import type { Blackboard } from './Blackboard';
import type { BtNode } from './BtNode';
import { Condition, type ConditionFn } from './Condition';
import { Cooldown } from './Cooldown';
import { Inverter } from './Inverter';
import { Parallel } from './Parallel';
import { Priority, type PriorityBranch } from './Priority';
import { Repeater } from './Repeater';
import { Selector } from './Selector';
import { Sequence } from './Sequence';
import { Succeeder } from './Succeeder';
import { Timeout } from './Timeout';
import { UntilFail } from './UntilFail';
import { Wait } from './Wait';

/** A node of a tree definition, as JSON. */
export type NodeDefinition =
  | { type: 'Action'; name: string }
  | { type: 'Condition'; name: string }
  | { type: 'Wait'; seconds: number }
  | { type: 'Sequence' | 'Selector'; children: NodeDefinition[] }
  | { type: 'Priority'; children: (NodeDefinition | { guard: NodeDefinition; child: NodeDefinition })[] }
  | { type: 'Parallel'; children: NodeDefinition[]; success?: number; failure?: number }
  | { type: 'Inverter' | 'Succeeder' | 'UntilFail'; child: NodeDefinition }
  | { type: 'Repeater'; child: NodeDefinition; times?: number }
  | { type: 'Cooldown' | 'Timeout'; child: NodeDefinition; seconds: number };

/** The code behind the names used in a definition's `Action` and `Condition` nodes. */
export interface TreeHandlers {
  actions?: Record<string, ActionFn | { tick: ActionFn; halt?: HaltFn }>;
  conditions?: Record<string, ConditionFn>;
}

/** A definition that does not describe a valid tree; the message starts with the node path. */
export class TreeDefinitionError extends Error {
  readonly path: string;

  constructor(path: string, message: string) {
    super(`${path}: ${message}`);
    this.name = 'TreeDefinitionError';
    this.path = path;
  }
}

const FIELDS: Record<string, readonly string[]> = {
  Action: ['name'],
  Condition: ['name'],
  Wait: ['seconds'],
  Sequence: ['children'],
  Selector: ['children'],
  Priority: ['children'],
  Parallel: ['children', 'success', 'failure'],
  Inverter: ['child'],
  Succeeder: ['child'],
  UntilFail: ['child'],
  Repeater: ['child', 'times'],
  Cooldown: ['child', 'seconds'],
  Timeout: ['child', 'seconds'],
};

const quote = (v: unknown) => (typeof v === 'string' ? `"${v}"` : (JSON.stringify(v) ?? String(v)));

function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

/**
 * Builds the node described by `def` (checking it as it goes).
 * @throws TreeDefinitionError naming the node path, the field and the value.
 */
export function buildNode(def: unknown, handlers: TreeHandlers, path = 'root'): BtNode {
  if (!isRecord(def)) throw new TreeDefinitionError(path, `expected a node object, got ${quote(def)}`);
  const type = def.type;
  if (typeof type !== 'string' || !(type in FIELDS))
    throw new TreeDefinitionError(path, `unknown node type ${quote(type)}`);
  for (const key of Object.keys(def))
    if (key !== 'type' && !FIELDS[type]!.includes(key))
      throw new TreeDefinitionError(path, `unknown field "${key}" on ${type}`);

  const name = (): string => {
    if (typeof def.name !== 'string' || def.name === '')
      throw new TreeDefinitionError(path, `${type} needs a "name" string, got ${quote(def.name)}`);
    return def.name;
  };
  const num = (
    key: string,
    optional: boolean,
    check: (v: number) => boolean,
    rule: string,
  ): number | undefined => {
    const v = def[key];
    if (v === undefined && optional) return undefined;
    if (typeof v !== 'number' || !check(v))
      throw new TreeDefinitionError(path, `"${key}" must be ${rule}, got ${quote(v)}`);
    return v;
  };
  const list = (): unknown[] => {
    if (!Array.isArray(def.children) || def.children.length === 0)
      throw new TreeDefinitionError(
        path,
        `${type} needs a non-empty "children" array, got ${quote(def.children)}`,
      );
    return def.children;
  };
  const kids = () => list().map((c, i) => buildNode(c, handlers, `${path}.children[${i}]`));
  const child = () => {
    if (def.child === undefined) throw new TreeDefinitionError(path, `${type} needs a "child"`);
    return buildNode(def.child, handlers, `${path}.child`);
  };
  const seconds = (positive: boolean) =>
    num(
      'seconds',
      false,
      (v) => Number.isFinite(v) && (positive ? v > 0 : v >= 0),
      positive ? 'a number > 0' : 'a number ≥ 0',
    )!;

  switch (type) {
    case 'Action': {
      const n = name();
      const h = handlers.actions?.[n];
      if (h === undefined) throw new TreeDefinitionError(path, `no action handler named "${n}"`);
      return typeof h === 'function' ? new Action(n, h) : new Action(n, h.tick, h.halt);
    }
    case 'Condition': {
      const n = name();
      const h = handlers.conditions?.[n];
      if (h === undefined) throw new TreeDefinitionError(path, `no condition handler named "${n}"`);
      return new Condition(n, h);
    }
    case 'Wait':
      return new Wait(seconds(false));
    case 'Sequence':
      return new Sequence(kids());
    case 'Selector':
      return new Selector(kids());
    case 'Priority':
      return new Priority(
        list().map((c, i): PriorityBranch | BtNode => {
          const p = `${path}.children[${i}]`;
          if (!isRecord(c) || !('guard' in c)) return buildNode(c, handlers, p);
          for (const key of Object.keys(c))
            if (key !== 'guard' && key !== 'child')
              throw new TreeDefinitionError(p, `unknown field "${key}" on a guarded branch`);
          if (c.child === undefined) throw new TreeDefinitionError(p, 'a guarded branch needs a "child"');
          return {
            guard: buildNode(c.guard, handlers, `${p}.guard`),
            child: buildNode(c.child, handlers, `${p}.child`),
          };
        }),
      );
    case 'Parallel': {
      const nodes = kids();
      const rule = `an integer in [1, ${nodes.length}]`;
      const ok = (v: number) => Number.isInteger(v) && v >= 1 && v <= nodes.length;
      const success = num('success', true, ok, rule);
      const failure = num('failure', true, ok, rule);
      return new Parallel(nodes, {
        ...(success !== undefined && { success }),
        ...(failure !== undefined && { failure }),
      });
    }
    case 'Inverter':
      return new Inverter(child());
    case 'Succeeder':
      return new Succeeder(child());
    case 'UntilFail':
      return new UntilFail(child());
    case 'Repeater': {
      const times = num(
        'times',
        true,
        (v) => v >= 1 && (Number.isInteger(v) || v === Number.POSITIVE_INFINITY),
        'an integer ≥ 1',
      );
      return new Repeater(child(), times);
    }
    case 'Cooldown':
      return new Cooldown(child(), seconds(false));
    default:
      return new Timeout(child(), seconds(true));
  }
}

/**
 * Builds and validates a whole tree from a JSON definition.
 *
 * @example
 * const tree = buildTree(
 *   { type: 'Priority', children: [{ guard: { type: 'Condition', name: 'seesPlayer' }, child: { type: 'Action', name: 'chase' } }, { type: 'Action', name: 'wander' }] },
 *   { actions: { chase, wander }, conditions: { seesPlayer } },
 * );
 */
export function buildTree(def: unknown, handlers: TreeHandlers, blackboard?: Blackboard): BehaviourTree {
  return new BehaviourTree(buildNode(def, handlers), blackboard);
}
