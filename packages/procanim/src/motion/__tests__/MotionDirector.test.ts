import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Chain } from '../../ik/Chain';
import { solveTwoBone } from '../../ik/solveTwoBone';
import type { Vec2Like } from '../../math/Vec2';
import { MotionDirector } from '../MotionDirector';
import { Rule, type RuleDef } from '../Rule';
import type { Target } from '../Target';
import { moveToward, stepArc } from '../transitions';

/** A rule that always selects `p`, steps when it is more than 0.01 away, and moves there at 2 units/s. */
function goTo(p: Vec2Like, rate = 0, onSelect?: (t: Target) => void): RuleDef {
  return {
    targetSelector: (t) => {
      onSelect?.(t);
      t.nextTarget.x = p.x;
      t.nextTarget.y = p.y;
      return true;
    },
    updateCondition: (t) =>
      Math.hypot(t.nextTarget.x - t.currentTarget.x, t.nextTarget.y - t.currentTarget.y) > 0.01,
    transition: moveToward(2),
    rate,
  };
}

const failing: RuleDef = {
  targetSelector: () => false,
  updateCondition: () => true,
  transition: (t) => {
    t.solverTarget.x += 100;
  },
};

function director(n = 1) {
  return new MotionDirector({ targets: Array.from({ length: n }, () => ({ start: { x: 0, y: 0 } })) });
}

describe('MotionDirector', () => {
  it('starts in "default" and switches state by name', () => {
    const d = director();
    expect(d.state).toBe('default');
    d.addRule('default', goTo({ x: 1, y: 0 })).addRule('idle', goTo({ x: 0, y: 0 }));
    const seen: string[] = [];
    d.onStateChanged.add((e) => seen.push(`${e.from}→${e.to}`));
    d.setState('idle');
    expect(d.state).toBe('idle');
    expect(seen).toEqual(['default→idle']);
  });

  it('rejects bad input with errors naming it', () => {
    const d = director();
    expect(() => d.setState('run')).toThrow(/setState: unknown state 'run'/);
    d.addRule('walk', goTo({ x: 0, y: 0 }));
    expect(() => d.addFallback('walk', 'idle')).toThrow(/addFallback: unknown state 'idle'/);
    expect(() => d.addFallback('nope', 'walk')).toThrow(/unknown state 'nope'/);
    expect(() =>
      d.addRule('x', { ...goTo({ x: 0, y: 0 }), transition: undefined } as unknown as RuleDef),
    ).toThrow(/'transition' must be a function, got nothing/);
    expect(() => new Rule({ ...goTo({ x: 0, y: 0 }), rate: -0.1 })).toThrow(/'rate'.*-0.1/);
    expect(() => new MotionDirector({ targets: [] })).toThrow(/targets must be a non-empty array/);
    expect(() => new MotionDirector({ targets: [{ offset: { x: Number.NaN, y: 0 } }] })).toThrow(
      /'offset'.*NaN/,
    );
    const chain = new Chain({ root: { x: 0, y: 0 }, lengths: [1, 1] });
    expect(() => new MotionDirector({ targets: [{ chain }] })).toThrow(/'chain' needs a 'solve' function/);
    expect(() => d.alternate([0], [3])).toThrow(/no limb 3/);
    expect(() => d.limitStepping(0)).toThrow(/'maxStepping'.*0/);
  });

  it('refuses fallback cycles when they are added', () => {
    const d = director();
    for (const s of ['a', 'b', 'c']) d.addRule(s, goTo({ x: 0, y: 0 }));
    d.addFallback('a', 'b').addFallback('b', 'c');
    expect(() => d.addFallback('c', 'a')).toThrow(/fallback cycle c → a → b → c/);
    expect(() => d.addFallback('a', 'a')).toThrow(/fallback cycle a → a/);
  });

  it('selects at most once per rate, driven by dt alone (property)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.01, max: 0.5, noNaN: true }),
        fc.array(fc.double({ min: 0, max: 0.1, noNaN: true }), { minLength: 1, maxLength: 200 }),
        (rate, dts) => {
          const times: number[] = [];
          let clock = 0;
          const d = director();
          d.addRule(
            'default',
            goTo({ x: 1, y: 0 }, rate, () => times.push(clock)),
          );
          for (const dt of dts) {
            clock += dt;
            d.animate(dt);
          }
          expect(times[0]).toBe(dts[0]);
          for (let i = 1; i < times.length; i++)
            expect(times[i]! - times[i - 1]!).toBeGreaterThanOrEqual(rate - 1e-9);
        },
      ),
    );
  });

  it('selects every frame with rate 0 and spreads limbs over the rate', () => {
    const d = director(4);
    const calls = [0, 0, 0, 0];
    d.addRule(
      'default',
      goTo({ x: 1, y: 0 }, 0, (t) => calls[t.index]!++),
    );
    for (let i = 0; i < 30; i++) d.animate(1 / 60);
    expect(calls).toEqual([30, 30, 30, 30]);
    const e = director(4);
    const frames: number[][] = [[], [], [], []];
    let frame = 0;
    e.addRule(
      'default',
      goTo({ x: 1, y: 0 }, 0.1, (t) => frames[t.index]!.push(frame)),
    );
    for (frame = 0; frame < 60; frame++) e.animate(1 / 60);
    // All limbs select on the first frame; afterwards their selections fall on different frames.
    expect(frames.map((f) => f[0])).toEqual([0, 0, 0, 0]);
    expect(new Set(frames.map((f) => f[1])).size).toBeGreaterThan(1);
  });

  it('falls back down the chain and announces it once', () => {
    const d = director();
    d.addRule('default', failing)
      .addRule('mid', failing)
      .addRule('idle', goTo({ x: 0, y: 1 }));
    d.addFallback('default', 'mid').addFallback('mid', 'idle');
    const events: string[] = [];
    d.onFallback.add((e) => events.push(`${e.target.name}: ${e.from}→${e.to}`));
    for (let i = 0; i < 60; i++) d.animate(1 / 60);
    expect(events).toEqual(['limb 0: default→idle']);
    const t = d.targets[0]!;
    expect(t.goal.x).toBeCloseTo(0, 9);
    expect(t.goal.y).toBeCloseTo(1, 9);
  });

  it('keeps the pose when every rule fails', () => {
    const body = { position: { x: 0, y: 0 }, velocity: { x: 1, y: 0 } };
    const d = new MotionDirector({ body, targets: [{ start: { x: 0.5, y: -1 } }] });
    d.addRule('default', failing).addRule('idle', failing).addFallback('default', 'idle');
    for (let i = 0; i < 30; i++) {
      body.position.x += 1 / 60;
      d.animate(1 / 60);
    }
    expect(d.targets[0]!.goal).toEqual({ x: 0.5, y: -1 });
    expect(d.targets[0]!.holding).toBe(false);
  });

  it('blends a state change instead of snapping', () => {
    const d = director();
    d.addRule('default', goTo({ x: 0, y: 0 }));
    d.addRule('far', {
      ...goTo({ x: 2, y: 0 }),
      transition: (t) => Object.assign(t.solverTarget, t.currentTarget),
    });
    d.animate(1 / 60);
    d.setState('far', 0.5);
    const xs: number[] = [];
    for (let i = 0; i < 40; i++) {
      d.animate(1 / 60);
      xs.push(d.targets[0]!.goal.x);
    }
    expect(xs[0]).toBeGreaterThan(0);
    expect(xs[0]).toBeLessThan(0.05);
    for (let i = 1; i < xs.length; i++) expect(xs[i]).toBeGreaterThanOrEqual(xs[i - 1]!);
    expect(xs[14]).toBeGreaterThan(0.5);
    expect(xs[14]).toBeLessThan(1.5);
    expect(xs[29]).toBe(2);
  });

  it('carries the old pose along with a moving body while blending', () => {
    const body = { position: { x: 0, y: 0 }, velocity: { x: 0, y: 0 } };
    const d = new MotionDirector({ body, targets: [{ start: { x: 0, y: -1 } }] });
    const hold = { x: 0, y: -1 };
    d.addRule('default', {
      ...goTo(hold),
      transition: (t) => Object.assign(t.solverTarget, t.currentTarget),
    });
    d.addRule('up', {
      ...goTo({ x: 0, y: 5 }),
      transition: (t) => Object.assign(t.solverTarget, t.currentTarget),
    });
    d.animate(1 / 60);
    d.setState('up', 1);
    body.position.x = 10; // the body jumps sideways at the switch
    d.animate(1e-6);
    // Almost no blend yet: the limb sits where it was relative to the body, not where it was in the world.
    expect(d.targets[0]!.goal.x).toBeCloseTo(10, 3);
    expect(d.targets[0]!.goal.y).toBeCloseTo(-1, 3);
  });

  it('reports lift and plant with the footstep position and landing speed', () => {
    const d = director();
    d.addRule('default', { ...goTo({ x: 1, y: 0 }), transition: stepArc({ duration: 0.25, height: 0.5 }) });
    const log: string[] = [];
    let speed = 0;
    d.onLifted.add((e) => log.push(`lift ${e.target.index}`));
    d.onPlanted.add((e) => {
      log.push(`plant (${e.x.toFixed(3)}, ${e.y.toFixed(3)}) len ${e.stepLength.toFixed(2)}`);
      speed = e.speed;
    });
    for (let i = 0; i < 30; i++) d.animate(1 / 60);
    expect(log).toEqual(['lift 0', 'plant (1.000, 0.000) len 1.00']);
    expect(speed).toBeGreaterThan(0);
  });

  it('never lets more than maxStepping limbs be in the air', () => {
    const d = director(4);
    d.addRule('default', { ...goTo({ x: 1, y: 0 }), transition: stepArc({ duration: 0.2 }) }).limitStepping(
      2,
    );
    let most = 0;
    let planted = 0;
    d.onPlanted.add(() => planted++);
    for (let i = 0; i < 60; i++) {
      d.animate(1 / 60);
      most = Math.max(most, d.targets.filter((t) => t.stepping).length);
    }
    expect(most).toBe(2);
    expect(planted).toBe(4);
  });

  it('keeps the gait rules whatever the limbs want (property)', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 3 }),
        fc.array(fc.array(fc.boolean(), { minLength: 6, maxLength: 6 }), { minLength: 1, maxLength: 120 }),
        (max, wants) => {
          const d = director(6);
          let frame = 0;
          d.addRule('default', {
            ...goTo({ x: 1, y: 0 }),
            // Each frame each limb wants to step or not, at random; a new target each time.
            targetSelector: (t) => {
              t.nextTarget.x = frame + t.index * 0.1;
              return true;
            },
            updateCondition: (t) => wants[frame % wants.length]![t.index]!,
            transition: stepArc({ duration: 0.1 }),
          });
          d.limitStepping(max, [0, 1, 2, 3]).alternate(['limb 4'], ['limb 5']);
          for (frame = 0; frame < 120; frame++) {
            d.animate(1 / 60);
            const inAir = d.targets.filter((t) => t.stepping);
            expect(inAir.filter((t) => t.index < 4).length).toBeLessThanOrEqual(max);
            expect(d.targets[4]!.stepping && d.targets[5]!.stepping).toBe(false);
          }
        },
      ),
      { numRuns: 60 },
    );
  });

  it('keeps NaN from the caller out of the chains (property)', () => {
    const bad = fc.constantFrom(Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY);
    const coord = fc.oneof(fc.double({ min: -3, max: 3, noNaN: true }), bad);
    fc.assert(
      fc.property(
        fc.array(fc.tuple(coord, coord, coord, coord), { minLength: 1, maxLength: 60 }),
        (frames) => {
          const body = { position: { x: 0, y: 0 }, velocity: { x: 0, y: 0 } };
          const chain = new Chain({ root: { x: 0, y: 0 }, lengths: [1, 1] });
          const wanted = { x: 0, y: 0 };
          const d = new MotionDirector({ body, targets: [{ chain, solve: solveTwoBone }] });
          d.addRule('default', { ...goTo(wanted), transition: stepArc({ duration: 0.1 }) });
          for (const [bx, by, tx, ty] of frames) {
            body.position.x = bx;
            body.position.y = by;
            wanted.x = tx;
            wanted.y = ty;
            d.animate(1 / 60);
            for (let j = 0; j <= 2; j++) {
              expect(Number.isFinite(chain.xs[j]!) && Number.isFinite(chain.ys[j]!)).toBe(true);
            }
            const t = d.targets[0]!;
            for (const v of [t.goal, t.solverTarget, t.currentTarget, t.nextTarget]) {
              expect(Number.isFinite(v.x) && Number.isFinite(v.y)).toBe(true);
            }
          }
        },
      ),
    );
  });

  it('ignores NaN, negative and huge frame times', () => {
    const d = director();
    d.addRule('default', goTo({ x: 10, y: 0 }));
    d.animate(Number.NaN);
    d.animate(-1);
    expect(d.targets[0]!.goal.x).toBe(0);
    d.animate(5); // clamped to maxDt = 0.1 → 0.2 units at 2 units/s
    expect(d.targets[0]!.goal.x).toBeCloseTo(0.2, 9);
  });
});
