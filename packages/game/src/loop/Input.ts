/**
 * Reads the devices: keyboard events (by `KeyboardEvent.code`), the mouse pointer, and gamepads (polled each
 * frame through the Gamepad API, standard mapping). {@link Input.sample} merges them into an {@link InputState}.
 */
import { KeyboardState } from './bindings';
import type { InputState } from './InputState';

/** Stick deflection below this is noise. */
const STICK_DEAD_ZONE = 0.2;
/** Right-stick deflection that takes the aim away from the mouse. */
const AIM_STICK_THRESHOLD = 0.35;
/** Standard-mapping gamepad button indices. */
const PAD_A = 0;
const PAD_START = 9;
const PAD_UP = 12;
const PAD_DOWN = 13;
const PAD_LEFT = 14;
const PAD_RIGHT = 15;

/** Where input comes from: the page (`window`) and the canvas, injectable for tests. */
export interface InputSources {
  keyTarget: Pick<Window, 'addEventListener' | 'removeEventListener'>;
  pointerTarget: HTMLElement;
  getGamepads?: () => ArrayLike<Gamepad | null>;
}

function deadZone(v: number): number {
  if (!Number.isFinite(v) || Math.abs(v) < STICK_DEAD_ZONE) return 0;
  return (v - Math.sign(v) * STICK_DEAD_ZONE) / (1 - STICK_DEAD_ZONE);
}

/**
 * @example
 * const input = new Input({ keyTarget: window, pointerTarget: app.canvas, getGamepads: () => navigator.getGamepads() });
 * const state = createInputState();
 * // each frame:
 * input.sample(state);
 */
export class Input {
  readonly keys = new KeyboardState();
  private pointerX = 0;
  private pointerY = 0;
  private mouseMoved = false;
  private pointerSeen = false;
  private padJumpWas = false;
  private padStartWas = false;
  private padJumpPressed = false;
  private readonly onKeyDown = (e: KeyboardEvent): void => {
    if (this.keys.keyDown(e.code, e.repeat)) e.preventDefault();
  };
  private readonly onKeyUp = (e: KeyboardEvent): void => {
    if (this.keys.keyUp(e.code)) e.preventDefault();
  };
  private readonly onPointerMove = (e: PointerEvent): void => {
    const rect = this.sources.pointerTarget.getBoundingClientRect();
    this.pointerX = e.clientX - rect.left;
    this.pointerY = e.clientY - rect.top;
    this.mouseMoved = true;
    this.pointerSeen = true;
  };

  constructor(private readonly sources: InputSources) {
    sources.keyTarget.addEventListener('keydown', this.onKeyDown as EventListener);
    sources.keyTarget.addEventListener('keyup', this.onKeyUp as EventListener);
    sources.keyTarget.addEventListener('pointermove', this.onPointerMove as EventListener);
  }

  /** Forgets held keys and buttons (the window lost focus; their release would not reach us). */
  clear(): void {
    this.keys.clear();
    this.padJumpPressed = false;
  }

  /** Fills `out` with this frame's input. Presses are consumed: each is reported once. */
  sample(out: InputState): InputState {
    const k = this.keys;
    let moveX = k.axis('left', 'right');
    let moveY = k.axis('up', 'down');
    let jumpHeld = k.isHeld('jump');
    let jumpPressed = k.takePress('jump');
    let pausePressed = k.takePress('pause');
    // Up/down presses are not needed as events: ladders read the held axis.
    k.takePress('up');
    k.takePress('down');
    k.takePress('left');
    k.takePress('right');

    const pads = this.sources.getGamepads?.() ?? [];
    let padJump = false;
    let padStart = false;
    for (let i = 0; i < pads.length; i++) {
      const pad = pads[i];
      if (!pad?.connected) continue;
      const b = pad.buttons;
      const lx = deadZone(pad.axes[0] ?? 0);
      const ly = deadZone(pad.axes[1] ?? 0);
      const dx = (b[PAD_RIGHT]?.pressed ? 1 : 0) - (b[PAD_LEFT]?.pressed ? 1 : 0);
      const dy = (b[PAD_DOWN]?.pressed ? 1 : 0) - (b[PAD_UP]?.pressed ? 1 : 0);
      if (moveX === 0) moveX = lx !== 0 ? lx : dx;
      if (moveY === 0) moveY = ly !== 0 ? ly : dy;
      padJump ||= b[PAD_A]?.pressed === true;
      padStart ||= b[PAD_START]?.pressed === true;
      const rx = deadZone(pad.axes[2] ?? 0);
      const ry = deadZone(pad.axes[3] ?? 0);
      const len = Math.hypot(rx, ry);
      if (len > AIM_STICK_THRESHOLD) {
        out.aimSource = 'stick';
        out.stick.x = rx / len;
        out.stick.y = ry / len;
      }
    }
    if (padJump && !this.padJumpWas) this.padJumpPressed = true;
    if (padStart && !this.padStartWas) pausePressed = true;
    this.padJumpWas = padJump;
    this.padStartWas = padStart;
    jumpHeld ||= padJump;
    jumpPressed ||= this.padJumpPressed;
    this.padJumpPressed = false;

    if (this.mouseMoved) {
      out.aimSource = 'mouse';
      this.mouseMoved = false;
    }
    out.pointer.x = this.pointerX;
    out.pointer.y = this.pointerY;
    out.pointerSeen = this.pointerSeen;
    out.moveX = Math.max(-1, Math.min(1, moveX));
    out.moveY = Math.max(-1, Math.min(1, moveY));
    out.jumpHeld = jumpHeld;
    out.jumpPressed = jumpPressed;
    out.pausePressed = pausePressed;
    return out;
  }

  dispose(): void {
    this.sources.keyTarget.removeEventListener('keydown', this.onKeyDown as EventListener);
    this.sources.keyTarget.removeEventListener('keyup', this.onKeyUp as EventListener);
    this.sources.keyTarget.removeEventListener('pointermove', this.onPointerMove as EventListener);
  }
}
