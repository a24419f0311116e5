import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Camera } from '../Camera';

describe('Camera', () => {
  it('does not move while the target stays inside the dead zone', () => {
    const cam = new Camera(100, 50);
    cam.resize(20, 12);
    cam.snapTo({ x: 40, y: 20 });
    cam.update({ x: 41, y: 20.5 }, 0.5);
    expect(cam.centre).toEqual({ x: 40, y: 20 });
  });

  it('follows smoothly: partway after one frame, close after a second', () => {
    const cam = new Camera(100, 50);
    cam.resize(20, 12);
    cam.snapTo({ x: 40, y: 20 });
    cam.update({ x: 50, y: 20 }, 1 / 60);
    expect(cam.centre.x).toBeGreaterThan(40);
    expect(cam.centre.x).toBeLessThan(41);
    for (let i = 0; i < 60; i++) cam.update({ x: 50, y: 20 }, 1 / 60);
    expect(cam.centre.x).toBeGreaterThan(48);
    expect(cam.centre.x).toBeLessThanOrEqual(50 - 1.5 + 1e-9); // the dead zone's edge
  });

  it('never shows outside the map, whatever the target, size and time step', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1, max: 200, noNaN: true }),
        fc.double({ min: 1, max: 200, noNaN: true }),
        fc.array(
          fc.record({
            x: fc.double({ min: -1e4, max: 1e4, noNaN: true }),
            y: fc.double({ min: -1e4, max: 1e4, noNaN: true }),
            dt: fc.double({ min: 0, max: 1, noNaN: true }),
          }),
          { maxLength: 30 },
        ),
        (vw, vh, moves) => {
          const cam = new Camera(100, 50);
          cam.resize(vw, vh);
          for (const m of moves) {
            cam.update(m, m.dt);
            if (vw < 100) {
              expect(cam.left).toBeGreaterThanOrEqual(-1e-9);
              expect(cam.left + vw).toBeLessThanOrEqual(100 + 1e-9);
            } else expect(cam.centre.x).toBe(50);
            if (vh < 50) {
              expect(cam.top).toBeGreaterThanOrEqual(-1e-9);
              expect(cam.top + vh).toBeLessThanOrEqual(50 + 1e-9);
            } else expect(cam.centre.y).toBe(25);
          }
        },
      ),
    );
  });

  it('ignores NaN targets and converts screen pixels to metres', () => {
    const cam = new Camera(100, 50);
    cam.resize(20, 10);
    cam.snapTo({ x: 30, y: 20 });
    cam.update({ x: Number.NaN, y: 3 }, 0.1);
    expect(cam.centre).toEqual({ x: 30, y: 20 });
    const out = { x: 0, y: 0 };
    cam.screenToWorld({ x: 480, y: 240 }, 48, out);
    expect(out).toEqual({ x: 30, y: 20 });
  });
});
