import { describe, expect, it } from 'vitest';
import { Input, type InputSources } from '../Input';
import { createInputState } from '../InputState';

type Listener = (e: unknown) => void;

/** A stand-in for `window` and the canvas: records listeners and lets the test fire events. */
function fakePage() {
  const listeners = new Map<string, Listener[]>();
  const keyTarget = {
    addEventListener: (type: string, fn: Listener) =>
      listeners.set(type, [...(listeners.get(type) ?? []), fn]),
    removeEventListener: (type: string, fn: Listener) =>
      listeners.set(
        type,
        (listeners.get(type) ?? []).filter((f) => f !== fn),
      ),
  };
  const fire = (type: string, e: object): void => {
    for (const fn of listeners.get(type) ?? []) fn({ preventDefault: () => {}, ...e });
  };
  const pointerTarget = { getBoundingClientRect: () => ({ left: 10, top: 20 }) };
  return { keyTarget, pointerTarget, fire, listeners };
}

/** The fake page typed as the DOM sources `Input` takes (it only calls what the fake has). */
const sources = (page: ReturnType<typeof fakePage>): InputSources =>
  ({ keyTarget: page.keyTarget, pointerTarget: page.pointerTarget }) as unknown as InputSources;

function pad(axes: number[], pressed: number[] = []): Gamepad {
  const buttons = Array.from({ length: 16 }, (_, i) => ({
    pressed: pressed.includes(i),
    touched: false,
    value: 0,
  }));
  return { connected: true, axes, buttons } as unknown as Gamepad;
}

describe('Input', () => {
  it('merges keys by code: move, climb, jump held and pressed once', () => {
    const page = fakePage();
    const input = new Input(sources(page));
    const s = createInputState();
    page.fire('keydown', { code: 'KeyD', repeat: false });
    page.fire('keydown', { code: 'KeyW', repeat: false });
    page.fire('keydown', { code: 'Space', repeat: false });
    input.sample(s);
    expect([s.moveX, s.moveY, s.jumpHeld, s.jumpPressed]).toEqual([1, -1, true, true]);
    input.sample(s);
    expect(s.jumpPressed).toBe(false); // reported once
    expect(s.jumpHeld).toBe(true);
    input.clear(); // blur
    input.sample(s);
    expect([s.moveX, s.moveY, s.jumpHeld]).toEqual([0, 0, false]);
    input.dispose();
    expect([...page.listeners.values()].every((l) => l.length === 0)).toBe(true);
  });

  it('reads the gamepad: left stick with a dead zone, A as jump (edge), Start as pause, right stick aims', () => {
    const page = fakePage();
    let pads: (Gamepad | null)[] = [pad([0.1, 0.05, 0, 0])];
    const input = new Input({ ...sources(page), getGamepads: () => pads });
    const s = createInputState();
    input.sample(s);
    expect([s.moveX, s.moveY]).toEqual([0, 0]); // inside the dead zone
    pads = [null, pad([-1, 0, 0, 0.9], [0])];
    input.sample(s);
    expect(s.moveX).toBe(-1);
    expect(s.jumpPressed).toBe(true);
    expect(s.aimSource).toBe('stick');
    expect(s.stick.y).toBeCloseTo(1, 9);
    input.sample(s);
    expect(s.jumpPressed).toBe(false); // still held: not a new press
    expect(s.jumpHeld).toBe(true);
    pads = [pad([0, 0, 0, 0], [9])];
    input.sample(s);
    expect(s.pausePressed).toBe(true);
  });

  it('hands the aim back to the mouse when it moves, in canvas coordinates', () => {
    const page = fakePage();
    const input = new Input({ ...sources(page), getGamepads: () => [pad([0, 0, 1, 0])] });
    const s = createInputState();
    input.sample(s);
    expect(s.aimSource).toBe('stick');
    expect(s.pointerSeen).toBe(false);
    page.fire('pointermove', { clientX: 110, clientY: 220 });
    input.sample(s);
    expect(s.aimSource).toBe('mouse');
    expect(s.pointer).toEqual({ x: 100, y: 200 });
    expect(s.pointerSeen).toBe(true);
  });
});
