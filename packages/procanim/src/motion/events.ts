/**
 * The events a {@link MotionDirector} emits. Each is one object per director, refilled for every emission: read
 * it inside the listener and copy what you keep.
 */
import type { Target } from './Target';

/** A limb planted (a footstep): `x`, `y` where, `speed` of the limb just before it landed (units/s). */
export interface PlantedEvent {
  target: Target;
  x: number;
  y: number;
  speed: number;
  /** Length of the step that ended. */
  stepLength: number;
}
/** A limb lifted (a step began). */
export interface LiftedEvent {
  target: Target;
}
/** The director switched state (`setState`). */
export interface StateChangedEvent {
  from: string;
  to: string;
}
/** A limb's selector failed under `from` and the limb is now driven by the rule of state `to`. */
export interface FallbackEvent {
  target: Target;
  from: string;
  to: string;
}
