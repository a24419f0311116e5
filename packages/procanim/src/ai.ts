/**
 * procanim/ai: grid A*, behaviour trees and senses, made to run in a web worker.
 *
 * @packageDocumentation
 */

// behaviour trees
export { Action, type ActionFn, type HaltFn } from './ai/bt/Action';
export { BehaviourTree } from './ai/bt/BehaviourTree';
export { Blackboard, type BlackboardKey, blackboardKey } from './ai/bt/Blackboard';
export { BtNode, Composite, Decorator, type TickContext, type TraceHook } from './ai/bt/BtNode';
export {
  buildNode,
  buildTree,
  type NodeDefinition,
  TreeDefinitionError,
  type TreeHandlers,
} from './ai/bt/buildTree';
export { Condition, type ConditionFn } from './ai/bt/Condition';
export { Cooldown } from './ai/bt/Cooldown';
export { Inverter } from './ai/bt/Inverter';
export { Parallel, type ParallelPolicy } from './ai/bt/Parallel';
export { Priority, type PriorityBranch } from './ai/bt/Priority';
export { Repeater } from './ai/bt/Repeater';
export { Selector } from './ai/bt/Selector';
export { Sequence } from './ai/bt/Sequence';
export { Status, statusName } from './ai/bt/Status';
export { Succeeder } from './ai/bt/Succeeder';
export { Timeout } from './ai/bt/Timeout';
export { UntilFail } from './ai/bt/UntilFail';
export { Wait } from './ai/bt/Wait';
// grid and paths
export { findPath } from './ai/findPath';
export { Grid, type GridData, type GridPlacement, type PhysicsGridDef } from './ai/Grid';
export { GridPath } from './ai/GridPath';
export { countBlockedOnLine, hasLineOfSight } from './ai/gridLine';
export { type Heuristic, type PathOptions, PathSearch, SearchStatus } from './ai/PathSearch';
// senses
export { Hearing, type HearingDef } from './ai/senses/Hearing';
export {
  gridLineTest,
  gridWallCounter,
  type LineTest,
  physicsLineTest,
  type WallCounter,
} from './ai/senses/lineTests';
export { Memory, type MemoryDef } from './ai/senses/Memory';
export { Sight, type SightDef } from './ai/senses/Sight';
export { smoothPath } from './ai/smoothPath';

// worker host
export { BrainClient } from './ai/worker/BrainClient';
export { type BrainHandler, createBrainHandler, serveBrain } from './ai/worker/BrainHost';
export {
  type Brain,
  type BrainFactory,
  type CloneSafe,
  type FromBrain,
  findUncloneable,
  type MessageListener,
  type MessagePortLike,
  type ToBrain,
} from './ai/worker/protocol';
