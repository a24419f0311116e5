/**
 * One frame's input, merged from keyboard, mouse and gamepad. Plain data, written in place by
 * {@link Input.sample}; the game and the player controller read it.
 */
import type { Vec2Like } from 'procanim';

/** One frame of merged input; see the file comment. */
export interface InputState {
  /** Horizontal move, −1 (left) … 1 (right). */
  moveX: number;
  /** Vertical (ladders), −1 (up) … 1 (down): y grows downward like the world. */
  moveY: number;
  /** Jump (Space / gamepad A) is held. */
  jumpHeld: boolean;
  /** Jump was pressed since the previous sample. */
  jumpPressed: boolean;
  /** Pause was pressed since the previous sample. */
  pausePressed: boolean;
  /** Whether the aim comes from the mouse pointer or the right stick (the last one used wins). */
  aimSource: 'mouse' | 'stick';
  /** Mouse pointer in CSS pixels relative to the canvas. */
  pointer: Vec2Like;
  /** The pointer has moved at least once (before that, `pointer` means nothing). */
  pointerSeen: boolean;
  /** Right-stick direction (unit length when `aimSource` is `stick`). */
  stick: Vec2Like;
}

/** A neutral input state (nothing held, aim to the right), to be filled by `Input.sample`. */
export function createInputState(): InputState {
  return {
    moveX: 0,
    moveY: 0,
    jumpHeld: false,
    jumpPressed: false,
    pausePressed: false,
    aimSource: 'mouse',
    pointer: { x: 0, y: 0 },
    pointerSeen: false,
    stick: { x: 1, y: 0 },
  };
}
