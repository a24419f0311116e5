import { describe, expect, it } from 'vitest';
import { KeyboardState } from '../bindings';
import { parseSeed } from '../seed';
import { UpdateTimer } from '../UpdateTimer';

describe('KeyboardState', () => {
  it('binds physical keys: WASD, arrows and Space', () => {
    const k = new KeyboardState();
    k.keyDown('KeyD');
    expect(k.axis('left', 'right')).toBe(1);
    k.keyDown('ArrowLeft');
    expect(k.axis('left', 'right')).toBe(0); // both held cancel
    k.keyUp('KeyD');
    expect(k.axis('left', 'right')).toBe(-1);
    k.keyDown('KeyW');
    expect(k.axis('up', 'down')).toBe(-1);
    expect(k.keyDown('KeyQ')).toBe(false);
  });

  it('reports a press once, ignores auto-repeat, and forgets everything on clear', () => {
    const k = new KeyboardState();
    k.keyDown('Space');
    expect(k.takePress('jump')).toBe(true);
    expect(k.takePress('jump')).toBe(false);
    k.keyDown('Space', true);
    expect(k.takePress('jump')).toBe(false);
    expect(k.isHeld('jump')).toBe(true);
    k.clear();
    expect(k.isHeld('jump')).toBe(false);
  });
});

describe('parseSeed', () => {
  it('reads an integer seed and falls back on anything else', () => {
    expect(parseSeed(new URLSearchParams('seed=42'))).toBe(42);
    expect(parseSeed(new URLSearchParams('seed=-1'))).toBe(0xffffffff);
    expect(parseSeed(new URLSearchParams('seed=abc'))).toBe(1);
    expect(parseSeed(new URLSearchParams(''))).toBe(1);
  });
});

describe('UpdateTimer', () => {
  it('keeps the average and the 95th percentile over a rolling window', () => {
    const t = new UpdateTimer(100);
    for (let i = 1; i <= 100; i++) t.add(i);
    expect(t.average()).toBeCloseTo(50.5, 9);
    expect(t.percentile(95)).toBe(95);
    for (let i = 0; i < 100; i++) t.add(1); // the old samples roll out
    expect(t.percentile(95)).toBe(1);
    t.add(Number.NaN);
    expect(t.size).toBe(100);
  });
});
