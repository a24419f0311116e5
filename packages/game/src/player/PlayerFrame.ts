/**
 * What the player's body is doing, published every physics step by {@link PlayerController} and read by
 * whatever draws the player (the temporary silhouette now, the procedural rig later), the light, the camera and
 * `window.__game`. Metres, seconds, y down.
 */
import type { Vec2Like } from 'procanim';

/** See the file comment; one instance per player, updated in place. */
export interface PlayerFrame {
  /** Body centre now (after the last physics step). */
  position: Vec2Like;
  /** Body centre before the last physics step: render at `lerp(previous, position, alpha)`. */
  previous: Vec2Like;
  /** Linear velocity, m/s. */
  velocity: Vec2Like;
  /** Distance from the body centre down to the soles of the feet (half the body's height). */
  feetOffset: number;
  /** Body height, m. */
  height: number;
  /** `1` when facing right (aim on the right of the body), `-1` when facing left. */
  facing: 1 | -1;
  /** Standing on something (foot rays hit ground within a few centimetres). */
  grounded: boolean;
  /** Held by a ladder (gravity off). */
  onLadder: boolean;
  /** Where the player aims, world metres (the mouse through the camera, or the right stick). */
  aim: Vec2Like;
  /** Angle of the aim from the body centre, radians (atan2, y down: positive is clockwise on screen). */
  aimAngle: number;
  /** Seconds since the feet last touched the ground (0 while grounded). */
  airTime: number;
}

/** A frame at the origin, facing right, on nothing: the controller fills it in. */
export function createPlayerFrame(): PlayerFrame {
  return {
    position: { x: 0, y: 0 },
    previous: { x: 0, y: 0 },
    velocity: { x: 0, y: 0 },
    feetOffset: 0.75,
    height: 1.5,
    facing: 1,
    grounded: false,
    onLadder: false,
    aim: { x: 1, y: 0 },
    aimAngle: 0,
    airTime: 0,
  };
}
