import { describe, expect, it } from 'vitest';
import { mulberry32 } from '../../math/random';
import { distanceExceeds } from '../../motion/conditions';
import { spring } from '../../motion/transitions';
import { makeWalker } from './walker';

const DT = 1 / 60;

describe('motion director over a real planck world', () => {
  it('a four-legged walker crosses uneven ground for 10 s with every planted foot on the ground', () => {
    const w = makeWalker({ seed: 3 });
    w.director.alternate([0, 2], [1, 3]);
    const plants = [0, 0, 0, 0];
    let plantedOff = 0;
    w.director.onPlanted.add((e) => {
      plants[e.target.index]!++;
      // The footstep is reported on the ground.
      if (!w.physics.overlapCircle({ x: e.x, y: e.y }, 0.01)) plantedOff++;
    });
    const foot = { x: 0, y: 0 };
    let checked = 0;
    let stalls = 0;
    let worstReach = 0;
    let offGround = 0;
    for (let frame = 0; frame < 600; frame++) {
      w.step(DT);
      for (const t of w.director.targets) {
        if (t.stalled) stalls++;
        if (t.stepping || !t.holding) continue;
        t.chain!.effector(foot);
        worstReach = Math.max(worstReach, Math.hypot(foot.x - t.goal.x, foot.y - t.goal.y));
        if (!w.physics.overlapCircle(foot, 0.02)) offGround++;
        checked++;
      }
    }
    expect(stalls).toBe(0);
    expect(offGround).toBe(0);
    expect(worstReach).toBeLessThan(0.01);
    expect(plantedOff).toBe(0);
    expect(w.body.position.x).toBeGreaterThan(9.9);
    expect(checked).toBeGreaterThan(1200);
    // At 1 m/s and steps of about 0.45 m every leg steps about twenty times.
    for (const n of plants) expect(n).toBeGreaterThanOrEqual(15);
  });

  it('a leg whose selector finds no ground falls back, and returns to walking past the pit', () => {
    const w = makeWalker({ seed: 5, hips: [0.3], pit: [4, 7] });
    const anchor = { x: 0, y: 0 };
    // Dangle: hang below the hip on a spring.
    w.director.addRule('dangle', {
      targetSelector: (t) => {
        t.anchorPosition(anchor);
        t.nextTarget.x = anchor.x - 0.2;
        t.nextTarget.y = anchor.y - 1;
        return true;
      },
      updateCondition: distanceExceeds(0.05),
      transition: spring({ frequency: 3, damping: 0.8 }),
      rate: 0.1,
    });
    w.director.addFallback('default', 'dangle');
    const events: { from: string; to: string; x: number }[] = [];
    w.director.onFallback.add((e) => events.push({ from: e.from, to: e.to, x: w.body.position.x }));
    const leg = w.director.targets[0]!;
    const states: string[] = [];
    for (let frame = 0; frame < 600; frame++) {
      w.step(DT);
      states.push(w.director.activeState(leg));
      if (w.body.position.x > 5 && w.body.position.x < 5.5)
        expect(w.director.activeState(leg)).toBe('dangle');
    }
    expect(events.length).toBeGreaterThanOrEqual(1);
    expect(events[0]!.from).toBe('default');
    expect(events[0]!.to).toBe('dangle');
    expect(events[0]!.x).toBeGreaterThan(3);
    expect(events[0]!.x).toBeLessThan(5);
    expect(states[0]).toBe('default');
    expect(states[599]).toBe('default');
    expect(w.director.state).toBe('default');
  });

  it('two alternating legs are never in the air together', () => {
    const w = makeWalker({ seed: 11, hips: [-0.15, 0.15], speed: 1.4 });
    w.director.alternate([0], [1]);
    const lifts = [0, 0];
    w.director.onLifted.add((e) => lifts[e.target.index]!++);
    let together = 0;
    for (let frame = 0; frame < 600; frame++) {
      w.step(DT);
      const [a, b] = w.director.targets;
      if (a!.stepping && b!.stepping) together++;
    }
    expect(together).toBe(0);
    expect(lifts[0]).toBeGreaterThanOrEqual(15);
    expect(lifts[1]).toBeGreaterThanOrEqual(15);
  });

  it('the same seed gives the same motion frame for frame', () => {
    const record = (seed: number) => {
      const w = makeWalker({ seed });
      w.director.alternate([0, 2], [1, 3]);
      const out: number[] = [];
      for (let frame = 0; frame < 300; frame++) {
        w.step(DT);
        for (const t of w.director.targets) out.push(t.goal.x, t.goal.y, t.chain!.xs[1]!, t.chain!.ys[1]!);
      }
      return out;
    };
    const a = record(42);
    const b = record(42);
    expect(b).toEqual(a);
    expect(record(43)).not.toEqual(a);
    // Randomness is only what is injected: a fresh generator with the seed matches the sequence it consumed.
    expect(mulberry32(42)()).toBe(mulberry32(42)());
  });
});
