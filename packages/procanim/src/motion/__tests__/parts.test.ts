import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Chain } from '../../ik/Chain';
import { aimAngle, aimChain } from '../aim';
import { allOf, anyOf, bodyMoved, distanceExceeds, timeSinceStep } from '../conditions';
import { findSolverTargets } from '../findSolverTargets';
import { Listeners } from '../Listeners';
import { MotionDirector } from '../MotionDirector';
import { supportCount, supportFraction } from '../support';
import { Target } from '../Target';
import { followPath, moveToward, spring, stepArc } from '../transitions';

function target() {
  return new Target({ start: { x: 0, y: 0 } }, 0, { position: { x: 0, y: 0 }, velocity: { x: 0, y: 0 } });
}

/** Begins a step from the solver target to (x, y) the way the director does. */
function beginStep(t: Target, x: number, y: number) {
  Object.assign(t.stepFrom, t.solverTarget);
  t.currentTarget.x = x;
  t.currentTarget.y = y;
  t.stepLength = Math.hypot(x - t.stepFrom.x, y - t.stepFrom.y);
  t.stepTime = 0;
  t.pathIndex = 0;
  t.stepping = true;
}

describe('conditions', () => {
  it('distanceExceeds, timeSinceStep, bodyMoved and their combinations', () => {
    const t = target();
    t.nextTarget.x = 0.5;
    expect(distanceExceeds(0.4)(t)).toBe(true);
    expect(distanceExceeds(0.6)(t)).toBe(false);
    t.timeSinceStep = 0.2;
    expect(timeSinceStep(0.3)(t)).toBe(false);
    t.timeSinceStep = 0.3;
    expect(timeSinceStep(0.3)(t)).toBe(true);
    t.nextTarget.x = 0;
    expect(timeSinceStep(0.3)(t)).toBe(false); // nowhere new to go
    t.body.position.x = 1;
    expect(bodyMoved(0.9)(t)).toBe(true);
    expect(bodyMoved(1.1)(t)).toBe(false);
    expect(anyOf(bodyMoved(5), bodyMoved(0.5))(t)).toBe(true);
    expect(allOf(bodyMoved(5), bodyMoved(0.5))(t)).toBe(false);
    expect(() => distanceExceeds(-1)).toThrow(/'maxDistance'.*-1/);
    expect(() => anyOf()).toThrow(/at least one/);
  });
});

describe('transitions', () => {
  it('stepArc goes from lift to plant along a parabola that is higher for longer steps', () => {
    const apex = (len: number) => {
      const t = target();
      beginStep(t, len, 0);
      const arc = stepArc({ duration: 0.2, height: 0.5 });
      let top = 0;
      for (let i = 0; i <= 12; i++) {
        t.stepTime = i / 60;
        arc(t, 1 / 60);
        top = Math.max(top, t.solverTarget.y);
      }
      expect(t.solverTarget).toEqual({ x: len, y: 0 });
      return top;
    };
    expect(apex(1)).toBeCloseTo(0.5, 9);
    expect(apex(2)).toBeCloseTo(1, 9);
    const t = target();
    beginStep(t, 1, 0);
    t.stepTime = 0.1;
    stepArc({ duration: 0.2, height: 0.5, maxHeight: 0.2 })(t, 0);
    expect(t.solverTarget.y).toBeCloseTo(0.2, 9);
    t.stepping = false;
    stepArc()(t, 0);
    expect(t.solverTarget).toEqual({ x: 1, y: 0 });
    // A per-step duration, set when the limb lifted, overrides the arc's own.
    beginStep(t, 2, 0);
    t.stepDuration = 0.5;
    t.stepTime = 0.25;
    stepArc({ duration: 0.1 })(t, 0);
    expect(t.solverTarget.x).toBeCloseTo(1.5, 9);
  });

  it('moveToward moves at its speed and stops on the target', () => {
    const t = target();
    t.currentTarget.x = 1;
    const move = moveToward(3);
    move(t, 0.1);
    expect(t.solverTarget.x).toBeCloseTo(0.3, 12);
    for (let i = 0; i < 10; i++) move(t, 0.1);
    expect(t.solverTarget).toEqual({ x: 1, y: 0 });
  });

  it('followPath visits the waypoints in order, then the target', () => {
    const t = target();
    t.path = [
      { x: 0, y: 1 },
      { x: 1, y: 1 },
    ];
    beginStep(t, 1, 0);
    const follow = followPath(1);
    const visited: string[] = [];
    for (let i = 0; i < 40; i++) {
      follow(t, 0.1);
      visited.push(`${t.solverTarget.x.toFixed(1)},${t.solverTarget.y.toFixed(1)}`);
    }
    expect(visited[9]).toBe('0.0,1.0');
    expect(visited[19]).toBe('1.0,1.0');
    expect(visited[29]).toBe('1.0,0.0');
    expect(t.pathIndex).toBe(2);
  });

  it('spring settles on the target; critically damped it never overshoots, at any frame time (property)', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.001, max: 0.5, noNaN: true }), (dt) => {
        const t = target();
        t.currentTarget.x = 1;
        const s = spring({ frequency: 3, damping: 1 });
        for (let i = 0; i < 4000 && t.solverTarget.x !== 1; i++) {
          s(t, dt);
          expect(t.solverTarget.x).toBeLessThanOrEqual(1 + 1e-9);
        }
        expect(t.solverTarget.x).toBe(1);
      }),
      { numRuns: 50 },
    );
  });
});

describe('aim', () => {
  it('aimChain turns the chain about its root by the weight, keeping bone lengths', () => {
    const chain = new Chain({ root: { x: 0, y: 0 }, lengths: [1, 1] });
    const full = aimChain(chain, { x: 0, y: 5 }, 1);
    expect(full).toBeCloseTo(Math.PI / 2, 12);
    expect(chain.xs[2]).toBeCloseTo(0, 12);
    expect(chain.ys[2]).toBeCloseTo(2, 12);
    aimChain(chain, { x: 5, y: 0 }, 0.5);
    expect(chain.angle(0)).toBeCloseTo(Math.PI / 4, 12);
    expect(Math.hypot(chain.xs[1]! - chain.xs[0]!, chain.ys[1]! - chain.ys[0]!)).toBeCloseTo(1, 12);
    expect(aimChain(chain, { x: Number.NaN, y: 0 }, 1)).toBe(0);
  });

  it('aimAngle turns by the weight along the shorter way', () => {
    expect(aimAngle(0, { x: 0, y: 0 }, { x: 0, y: 1 }, 1)).toBeCloseTo(Math.PI / 2, 12);
    expect(aimAngle(0, { x: 0, y: 0 }, { x: 0, y: 1 }, 0.2)).toBeCloseTo(Math.PI / 10, 12);
    // From 3 rad to the direction (−1, −0.1) at −3.04 rad, the short way crosses ±π: +0.24 rad, not −6.04.
    const a = aimAngle(3, { x: 0, y: 0 }, { x: -1, y: -0.1 }, 1);
    expect(a).toBeCloseTo(2 * Math.PI + Math.atan2(-0.1, -1), 9);
    expect(Math.cos(a)).toBeCloseTo(-1 / Math.hypot(1, 0.1), 9);
    expect(aimAngle(1, { x: 0, y: 0 }, { x: Number.NaN, y: 1 }, 1)).toBe(1);
  });
});

describe('support', () => {
  it('counts the limbs that hold on', () => {
    const planted = { start: { x: 0, y: 0 } };
    // Limbs made with a start position begin planted; one without begins in the air.
    const d = new MotionDirector({ targets: [planted, planted, planted, planted, {}] });
    expect(supportCount(d)).toBe(4);
    d.targets[0]!.stepping = true;
    d.targets[1]!.holding = false;
    expect(supportCount(d)).toBe(2);
    expect(supportFraction(d)).toBe(2 / 5);
  });
});

describe('findSolverTargets', () => {
  it('returns tagged nodes depth first in child order, each once', () => {
    const shared = { label: 'leg', id: 'shared' };
    const tree = {
      label: 'body',
      id: 'root',
      children: [
        { label: 'leg', id: 'a', children: [{ label: 'leg', id: 'a.foot' }] },
        { label: 'arm', id: 'b', children: [shared] },
        shared,
        { label: 'leg', id: 'c', children: null },
      ],
    };
    type N = { label: string; id: string; children?: N[] | null };
    expect(findSolverTargets<N>(tree, 'leg').map((n) => n.id)).toEqual(['a', 'a.foot', 'shared', 'c']);
    expect(findSolverTargets<N>(tree, (n) => n.id.length === 1).map((n) => n.id)).toEqual(['a', 'b', 'c']);
    expect(findSolverTargets<N>(tree, 'tail')).toEqual([]);
  });
});

describe('Listeners', () => {
  it('calls listeners in order, once each, and survives removal during an emission', () => {
    const l = new Listeners<number>();
    const log: string[] = [];
    const a = l.add((e) => {
      log.push(`a${e}`);
      l.remove(b);
    });
    const b = l.add((e) => log.push(`b${e}`));
    l.add(a);
    l.emit(1);
    l.emit(2);
    expect(log).toEqual(['a1', 'a2']);
    expect(l.size).toBe(1);
  });
});
