import { describe, expect, it } from 'vitest';
import { Chain } from '../../ik/Chain';
import { mulberry32 } from '../../math/random';
import { MemoryAdapter } from '../../physics/MemoryAdapter';
import { groundRaySelector, nearestSurfaceSelector, scoredSearchSelector } from '../selectors';
import { type MotionBody, Target } from '../Target';

function limb(body: MotionBody, offset = { x: 0, y: 0 }, reach?: number) {
  const chain = reach ? new Chain({ root: body.position, lengths: [reach / 2, reach / 2] }) : undefined;
  return new Target(
    {
      offset,
      start: { x: body.position.x, y: body.position.y - 1 },
      ...(chain ? { chain, solve: () => chain.result } : {}),
    },
    0,
    body,
  );
}

describe('groundRaySelector', () => {
  const ground = new MemoryAdapter();
  ground.addBox(0, -0.5, 50, 0.5); // top at y = 0
  ground.addBox(3, 0.25, 0.5, 0.25); // a step 0.5 high from x = 2.5 to 3.5

  it('finds the ground a stride ahead in the direction of travel, with a bounded random spread', () => {
    const body = { position: { x: 0, y: 1 }, velocity: { x: 1, y: 0 } };
    const t = limb(body);
    const select = groundRaySelector({ physics: ground, random: mulberry32(1), stride: 0.5, spread: 0.2 });
    const xs = new Set<number>();
    for (let i = 0; i < 50; i++) {
      expect(select(t)).toBe(true);
      expect(t.nextTarget.y).toBeCloseTo(0, 12);
      expect(t.nextTarget.x).toBeGreaterThanOrEqual(0.3);
      expect(t.nextTarget.x).toBeLessThanOrEqual(0.7);
      expect(t.normal).toEqual({ x: 0, y: 1 });
      xs.add(t.nextTarget.x);
    }
    expect(xs.size).toBeGreaterThan(10);
    body.velocity.x = -1;
    select(t);
    expect(t.nextTarget.x).toBeLessThan(-0.29);
    body.velocity.x = 0;
    select(t);
    expect(t.nextTarget.x).toBe(0);
  });

  it('steps up onto a ledge and fails when the ground is out of reach', () => {
    const body = { position: { x: 2.6, y: 1 }, velocity: { x: 1, y: 0 } };
    const t = limb(body, { x: 0, y: 0 }, 1.2);
    const select = groundRaySelector({ physics: ground, random: () => 0.5, stride: 0.4, spread: 0 });
    expect(select(t)).toBe(true);
    expect(t.nextTarget).toEqual({ x: 3, y: 0.5 });
    body.position.y = 3; // 3 above the ground, the leg reaches 1.2
    expect(select(t)).toBe(false);
    expect(t.nextTarget).toEqual({ x: 3, y: 0.5 });
  });

  it('works with y down', () => {
    const screen = new MemoryAdapter();
    screen.addBox(0, 10.5, 50, 0.5); // floor top at y = 10 on a y-down screen
    const body = { position: { x: 0, y: 9 }, velocity: { x: 2, y: 0 } };
    const t = limb(body);
    const select = groundRaySelector({
      physics: screen,
      random: () => 0.5,
      down: { x: 0, y: 1 },
      stride: 0.5,
    });
    expect(select(t)).toBe(true);
    expect(t.nextTarget).toEqual({ x: 0.5, y: 10 });
  });

  it('rejects bad options', () => {
    expect(() => groundRaySelector({ physics: ground, random: () => 0, stride: -1 })).toThrow(/'stride'.*-1/);
    expect(() => groundRaySelector({ physics: ground } as never)).toThrow(/'random'/);
    expect(() => groundRaySelector({ physics: ground, random: () => 0, down: { x: 0, y: 0 } })).toThrow(
      /'down'/,
    );
  });
});

describe('scoredSearchSelector', () => {
  // A floor at y = 0 and a wall at x = 2.
  const room = new MemoryAdapter();
  room.addBox(0, -0.5, 10, 0.5);
  room.addBox(2.5, 5, 0.5, 5);

  it('picks grips near the ideal point and keeps the current grip unless one is clearly better', () => {
    const body = { position: { x: 0, y: 1 }, velocity: { x: 0, y: 0 } };
    const t = limb(body);
    const select = scoredSearchSelector({
      physics: room,
      random: mulberry32(7),
      ideal: { x: 0.5, y: -1 },
      radius: 0.5,
      samples: 6,
      maxReach: 3,
      hysteresis: 10,
    });
    t.place(-1, 0); // holding the floor at (−1, 0), 1.1 from the ideal
    for (let i = 0; i < 10; i++) expect(select(t)).toBe(true);
    expect(t.nextTarget).toEqual({ x: -1, y: 0 });
    const eager = scoredSearchSelector({
      physics: room,
      random: mulberry32(7),
      ideal: { x: 0.5, y: -1 },
      radius: 0.5,
      samples: 6,
      maxReach: 3,
      hysteresis: 0,
    });
    for (let i = 0; i < 10; i++) eager(t);
    expect(Math.abs(t.nextTarget.x - 0.5)).toBeLessThan(0.3);
    expect(t.nextTarget.y).toBeCloseTo(0, 9);
  });

  it('prefers walls by the wall bonus', () => {
    const body = { position: { x: 1, y: 1 }, velocity: { x: 0, y: 0 } };
    const options = {
      physics: room,
      ideal: { x: 0.5, y: -0.5 },
      radius: 1.5,
      samples: 16,
      maxReach: 3,
      hysteresis: 0,
    };
    const plain = limb(body);
    const walled = limb(body);
    plain.holding = walled.holding = false;
    scoredSearchSelector({ ...options, random: mulberry32(3), wallBonus: 0 })(plain);
    scoredSearchSelector({ ...options, random: mulberry32(3), wallBonus: 5 })(walled);
    expect(plain.nextTarget.y).toBeCloseTo(0, 9);
    expect(walled.nextTarget.x).toBeCloseTo(2, 9);
    expect(walled.normal.x).toBeCloseTo(-1, 9);
  });

  it('widens the search after failures and narrows again on success', () => {
    const empty = new MemoryAdapter();
    const body = { position: { x: 0, y: 0 }, velocity: { x: 0, y: 0 } };
    const t = limb(body);
    t.holding = false;
    const select = scoredSearchSelector({
      physics: empty,
      random: mulberry32(1),
      widen: 2,
      maxScale: 4,
      maxReach: 1,
    });
    expect(select(t)).toBe(false);
    expect(t.searchScale).toBe(2);
    select(t);
    select(t);
    expect(t.searchScale).toBe(4);
    empty.addCircle(0, 0, 5);
    empty.clear();
    empty.addBox(0, -0.6, 5, 0.5);
    for (let i = 0; i < 20 && t.searchScale !== 1; i++) select(t);
    expect(t.searchScale).toBe(1);
  });
});

describe('nearestSurfaceSelector', () => {
  it('finds the nearest surface around the attachment', () => {
    const room = new MemoryAdapter();
    room.addBox(0, -2.5, 10, 0.5); // floor top at −2
    room.addBox(1.5, 0, 0.5, 5); // wall face at x = 1
    const body = { position: { x: 0, y: 0 }, velocity: { x: 0, y: 0 } };
    const t = limb(body);
    const select = nearestSurfaceSelector({ physics: room, random: mulberry32(5), radius: 3, rays: 64 });
    expect(select(t)).toBe(true);
    expect(t.nextTarget.x).toBeCloseTo(1, 9);
    expect(Math.abs(t.nextTarget.y)).toBeLessThan(0.1);
    const none = nearestSurfaceSelector({ physics: room, random: mulberry32(5), radius: 0.5 });
    expect(none(t)).toBe(false);
  });
});
