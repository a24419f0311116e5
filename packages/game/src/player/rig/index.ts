/** The player's procedural rig: logic ({@link PlayerRig}), drawing ({@link RigView}) and the game's figure. */
export { capsulePoints, circlePoints } from './capsule';
export { PlayerRig, type PlayerRigDef, type RigState } from './PlayerRig';
export { RigFigure } from './RigFigure';
export { RigView } from './RigView';
