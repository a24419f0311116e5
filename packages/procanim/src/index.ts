/**
 * procanim: 2D procedural animation for web games.
 *
 * The core entry point: math, IK solvers, the motion director and the physics adapter interface. It imports no
 * renderer, no physics engine and no DOM, so it runs in a page, a web worker and Node alike. Physics engines
 * plug in through `procanim/planck` (or an adapter of your own); game AI lives in `procanim/ai`.
 *
 * @packageDocumentation
 */

// ik
export { Chain, type ChainDef, type JointLimit } from './ik/Chain';
export type { IkOptions, IterativeIkOptions } from './ik/IkOptions';
export { createIkResult, type IkResult } from './ik/IkResult';
export { applyLimits } from './ik/limits';
export { type CcdOptions, solveCcd } from './ik/solveCcd';
export { type FabrikOptions, solveFabrik } from './ik/solveFabrik';
export { solveTwoBone, type TwoBoneOptions } from './ik/solveTwoBone';
// math
export { angleDelta, clamp, lerpAngle, wrapAngle } from './math/angle';
export { mulberry32, type RandomFn, randomRange } from './math/random';
export {
  add,
  addScaled,
  copy,
  cross,
  distance,
  distanceSq,
  dot,
  isFiniteVec,
  length,
  lerp,
  normalize,
  rotate,
  scale,
  set,
  sub,
  type Vec2Like,
  vec2,
} from './math/Vec2';

// motion
export { aimAngle, aimChain } from './motion/aim';
export { allOf, anyOf, bodyMoved, distanceExceeds, timeSinceStep } from './motion/conditions';
export type { FallbackEvent, LiftedEvent, PlantedEvent, StateChangedEvent } from './motion/events';
export { findSolverTargets, type LabelledNode } from './motion/findSolverTargets';
export { type Listener, Listeners } from './motion/Listeners';
export { MotionDirector, type MotionDirectorDef } from './motion/MotionDirector';
export {
  Rule,
  type RuleDef,
  type TargetSelector,
  type Transition,
  type UpdateCondition,
} from './motion/Rule';
export {
  type GroundRayDef,
  groundRaySelector,
  type NearestSurfaceDef,
  nearestSurfaceSelector,
  type ScoredSearchDef,
  type SelectorPhysics,
  scoredSearchSelector,
} from './motion/selectors';
export { supportCount, supportFraction } from './motion/support';
export { type ChainSolve, type MotionBody, Target, type TargetDef } from './motion/Target';
export {
  followPath,
  moveToward,
  type SpringDef,
  type StepArcDef,
  spring,
  stepArc,
} from './motion/transitions';

// physics
export { MemoryAdapter, MemoryShape, type MemoryShapeOptions } from './physics/MemoryAdapter';
export { createRayHit, type PhysicsAdapter, type QueryFilter, type RayHit } from './physics/PhysicsAdapter';
