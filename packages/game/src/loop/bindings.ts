/**
 * Key bindings by `KeyboardEvent.code` (the physical key), so WASD sits under the same fingers on AZERTY,
 * QWERTZ or Dvorak layouts.
 */

/** What a key does in the game. */
export type Action = 'left' | 'right' | 'up' | 'down' | 'jump' | 'pause';

/** The default bindings: `KeyboardEvent.code` → action. */
export const KEY_BINDINGS: Readonly<Record<string, Action>> = {
  KeyA: 'left',
  ArrowLeft: 'left',
  KeyD: 'right',
  ArrowRight: 'right',
  KeyW: 'up',
  ArrowUp: 'up',
  KeyS: 'down',
  ArrowDown: 'down',
  Space: 'jump',
  Escape: 'pause',
  KeyP: 'pause',
};

/**
 * Which actions are held, and which were pressed since the last {@link KeyboardState.takePresses}. Pure (no DOM),
 * so it is unit-tested; {@link Input} feeds it from key events.
 */
export class KeyboardState {
  private readonly held = new Set<string>();
  private readonly pressed = new Set<Action>();

  constructor(private readonly bindings: Readonly<Record<string, Action>> = KEY_BINDINGS) {}

  /** A key went down. Auto-repeat events do not count as new presses. Returns whether the key is bound. */
  keyDown(code: string, repeat = false): boolean {
    const action = this.bindings[code];
    if (action === undefined) return false;
    if (!repeat && !this.held.has(code)) this.pressed.add(action);
    this.held.add(code);
    return true;
  }

  keyUp(code: string): boolean {
    this.held.delete(code);
    return this.bindings[code] !== undefined;
  }

  /** Forgets every held key (on blur: the key-up events would go to another window). */
  clear(): void {
    this.held.clear();
    this.pressed.clear();
  }

  /** Whether any key bound to `action` is held. */
  isHeld(action: Action): boolean {
    for (const code of this.held) if (this.bindings[code] === action) return true;
    return false;
  }

  /** Whether `action` was pressed since the last call; clears that press. */
  takePress(action: Action): boolean {
    return this.pressed.delete(action);
  }

  /** −1, 0 or 1 from two opposing actions (both held cancel out). */
  axis(negative: Action, positive: Action): number {
    return (this.isHeld(positive) ? 1 : 0) - (this.isHeld(negative) ? 1 : 0);
  }
}
