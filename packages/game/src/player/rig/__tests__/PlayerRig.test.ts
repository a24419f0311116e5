import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { RUNG_FIRST, RUNG_SPACING, RUNG_THICKNESS } from '../../../level/ladderRungs';
import { createPlayerFrame } from '../../PlayerFrame';
import type { PlayerRig } from '../PlayerRig';
import { DT, FLOOR, rigWorld } from './rigWorld';

/** Every joint, the torso, the lens and the soles, flattened. */
function poseOf<H>(rig: PlayerRig<H>): number[] {
  const out: number[] = [];
  for (const c of [...rig.legs, ...rig.arms])
    for (let i = 0; i <= c.boneCount; i++) out.push(c.xs[i]!, c.ys[i]!);
  const t = rig.torso;
  for (const p of [t.pelvis, t.shoulder, t.neck, t.head, rig.lens, ...rig.soles]) out.push(p.x, p.y);
  out.push(t.angle, t.headAngle, rig.beamAngle);
  return out;
}

describe('PlayerRig standing', () => {
  it('puts both soles on the floor, planted, with the legs solved onto them', () => {
    const { rig, player, run } = rigWorld();
    player.setAim(20, 7);
    run(90);
    expect(rig.state).toBe('default');
    for (const i of [0, 1] as const) {
      expect(rig.planted(i)).toBe(true);
      expect(Math.abs(rig.soles[i].y - FLOOR)).toBeLessThan(0.005);
    }
    // The feet stand apart, either side of the pelvis.
    expect(Math.abs(rig.soles[0].x - rig.soles[1].x)).toBeGreaterThan(0.08);
    expect(rig.torso.pelvis.y).toBeLessThan(FLOOR - 0.6);
  });

  it('holds the flashlight toward the aim with the beam starting in front of the hand', () => {
    const { rig, player, run } = rigWorld();
    player.setAim(20, 4);
    run(30);
    const hand = rig.arms[0];
    const hx = hand.xs[2]!;
    const hy = hand.ys[2]!;
    const aim = Math.atan2(4 - hy, 20 - hx);
    expect(rig.beamAngle).toBeCloseTo(aim, 6);
    expect(Math.hypot(rig.lens.x - hx, rig.lens.y - hy)).toBeGreaterThan(0.05);
    // The far hand grips the lamp too: both wrists close together.
    expect(Math.hypot(rig.arms[1].xs[2]! - hx, rig.arms[1].ys[2]! - hy)).toBeLessThan(0.15);
    // Leaning toward an aim up and to the right tilts the torso right of upright, but only a little.
    expect(rig.torso.angle).toBeGreaterThan(-Math.PI / 2);
    expect(rig.torso.angle).toBeLessThan(-Math.PI / 2 + 0.3);
  });
});

describe('PlayerRig walking', () => {
  it('alternates the legs (never both in the air) and lands every step on the floor', () => {
    const { rig, player, input, run } = rigWorld();
    run(30);
    const steps: { leg: number; x: number; y: number; length: number }[] = [];
    rig.onFootstep.add((e) => steps.push({ leg: e.target.index, x: e.x, y: e.y, length: e.stepLength }));
    player.teleport(3, FLOOR);
    run(10);
    input.moveX = 1;
    let bothUp = 0;
    let frames = 0;
    run(150, () => {
      player.setAim(player.frame.position.x + 4, 7);
      if (player.frame.position.x > 21) return;
      frames++;
      if (rig.airborne(0) && rig.airborne(1)) bothUp++;
    });
    expect(frames).toBeGreaterThan(100);
    expect(bothUp).toBe(0);
    expect(steps.length).toBeGreaterThan(10);
    for (const s of steps) expect(Math.abs(s.y - (FLOOR - 0.045))).toBeLessThan(1e-6);
    // The legs take turns: the same leg twice in a row only happens while stopping at the far wall.
    let repeats = 0;
    for (let i = 1; i < steps.length; i++)
      if (steps[i]!.leg === steps[i - 1]!.leg && steps[i]!.x < 21) repeats++;
    expect(repeats).toBe(0);
    // Steps vary (the random spread): not all the same length.
    const lengths = steps.filter((s) => s.x > 6 && s.x < 20).map((s) => s.length.toFixed(3));
    expect(new Set(lengths).size).toBeGreaterThan(3);
  });

  it('bobs: the pelvis comes down while the feet are spread and rises again', () => {
    const { rig, player, input, run } = rigWorld();
    player.teleport(3, FLOOR);
    run(20);
    input.moveX = 1;
    let low = Number.NEGATIVE_INFINITY;
    let high = Number.POSITIVE_INFINITY;
    run(120, () => {
      if (player.frame.position.x < 6 || player.frame.position.x > 20) return;
      const depth = rig.torso.pelvis.y - (player.frame.position.y + player.frame.feetOffset);
      low = Math.max(low, depth);
      high = Math.min(high, depth);
    });
    expect(low - high).toBeGreaterThan(0.02);
    expect(low - high).toBeLessThan(0.15);
  });

  it('repeats the same motion for the same seed and differs for another', () => {
    const trace = (seed: number): number[] => {
      const { rig, player, input, run } = rigWorld(undefined, seed);
      player.teleport(3, FLOOR);
      input.moveX = 1;
      const xs: number[] = [];
      rig.onFootstep.add((e) => xs.push(e.x));
      run(120);
      return xs;
    };
    expect(trace(3)).toEqual(trace(3));
    expect(trace(3)).not.toEqual(trace(4));
  });
});

describe('PlayerRig mirroring', () => {
  it('facing left is the mirror image of facing right', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.3, max: 6, noNaN: true }),
        fc.double({ min: -4, max: 3, noNaN: true }),
        (dx, dy) => {
          const right = rigWorld(undefined, 5);
          const left = rigWorld(undefined, 5);
          const x = 12;
          right.player.teleport(x, FLOOR);
          left.player.teleport(x, FLOOR);
          right.player.setAim(x + dx, FLOOR - 1.2 + dy);
          left.player.setAim(x - dx, FLOOR - 1.2 + dy);
          right.run(40);
          left.run(40);
          expect(right.rig.facing).toBe(1);
          expect(left.rig.facing).toBe(-1);
          const a = poseOf(right.rig);
          const b = poseOf(left.rig);
          const angles = a.length - 3;
          for (let i = 0; i < angles; i += 2) {
            if (Math.abs(b[i]! - x + (a[i]! - x)) > 1e-9) console.log('DIFF', dx, dy, i, a[i], b[i]);
            expect(b[i]! - x).toBeCloseTo(-(a[i]! - x), 9);
            expect(b[i + 1]!).toBeCloseTo(a[i + 1]!, 9);
          }
          // Angles mirror as θ → π − θ (the head tilt as −θ).
          const wrap = (v: number): number => Math.atan2(Math.sin(v), Math.cos(v));
          expect(wrap(b[angles]! - (Math.PI - a[angles]!))).toBeCloseTo(0, 9);
          expect(b[angles + 1]!).toBeCloseTo(-a[angles + 1]!, 9);
          expect(wrap(b[angles + 2]! - (Math.PI - a[angles + 2]!))).toBeCloseTo(0, 9);
        },
      ),
      { numRuns: 15 },
    );
  });
});

describe('PlayerRig bad input', () => {
  it('stays finite when the aim is on the shoulder, NaN or infinite, or the frame is NaN', () => {
    const { rig, player, run } = rigWorld();
    run(30);
    const frame = createPlayerFrame();
    Object.assign(frame, { feetOffset: player.frame.feetOffset, grounded: true });
    const at = { x: player.frame.position.x, y: player.frame.position.y };
    const cases: [number, number][] = [
      [rig.torso.shoulder.x, rig.torso.shoulder.y],
      [rig.arms[0].xs[2]!, rig.arms[0].ys[2]!],
      [Number.NaN, 3],
      [Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY],
    ];
    for (const [x, y] of cases) {
      frame.aim.x = x;
      frame.aim.y = y;
      for (let i = 0; i < 10; i++) {
        rig.update(frame, at, DT);
        // Aim exactly where the shoulder and hand are now.
        if (i % 2 === 0 && Number.isFinite(x)) {
          frame.aim.x = rig.torso.shoulder.x;
          frame.aim.y = rig.torso.shoulder.y;
        }
      }
      expect(poseOf(rig).every(Number.isFinite)).toBe(true);
    }
    frame.velocity.x = Number.NaN;
    frame.aim.x = Number.NaN;
    rig.update(frame, { x: Number.NaN, y: 0 }, Number.NaN);
    rig.update(frame, at, Number.POSITIVE_INFINITY);
    rig.update(frame, at, -1);
    expect(poseOf(rig).every(Number.isFinite)).toBe(true);
    expect(Math.abs(rig.soles[0].y - FLOOR)).toBeLessThan(0.01);
  });
});

describe('PlayerRig climbing and falling', () => {
  const onRung = (ladderY: number, y: number): number => {
    const k = Math.round((y - ladderY - RUNG_FIRST) / RUNG_SPACING);
    return Math.abs(y - (ladderY + RUNG_FIRST + k * RUNG_SPACING));
  };

  it('grips the ladder rungs with hands and feet, each hand moving with the opposite foot', () => {
    const { rig, player, input, run } = rigWorld();
    const ladder = { x: 5, y: 4, width: 1, height: 5 };
    player.teleport(5.5, FLOOR);
    run(20);
    input.moveY = -1;
    let together = 0;
    run(30, () => {
      const t = rig.director.targets;
      // Pairs: near leg with far arm, far leg with near arm.
      if ((t[0]!.stepping || t[3]!.stepping) && (t[1]!.stepping || t[2]!.stepping)) together++;
    });
    expect(player.frame.onLadder).toBe(true);
    input.moveY = 0;
    run(30);
    expect(rig.state).toBe('climb');
    expect(together).toBe(0);
    for (const arm of rig.arms) {
      const y = arm.ys[2]!;
      expect(onRung(ladder.y, y - RUNG_THICKNESS / 2)).toBeLessThan(0.02);
      expect(Math.abs(arm.xs[2]! - 5.5)).toBeLessThan(0.3);
    }
    for (const i of [0, 1] as const) {
      expect(onRung(ladder.y, rig.soles[i].y)).toBeLessThan(0.02);
      expect(rig.planted(i)).toBe(true);
    }
  });

  it('dangles the legs in a jump and lands both feet on the floor', () => {
    const { rig, player, input, run } = rigWorld();
    player.teleport(12, FLOOR);
    run(20);
    input.jumpPressed = true;
    input.jumpHeld = true;
    let fell = false;
    run(20, () => {
      if (rig.state === 'fall') fell = true;
    });
    expect(fell).toBe(true);
    expect(rig.airborne(0) && rig.airborne(1)).toBe(true);
    const heard: number[] = [];
    rig.onFootstep.add((e) => heard.push(e.y));
    input.jumpHeld = false;
    run(90);
    expect(player.frame.grounded).toBe(true);
    expect(rig.state).toBe('default');
    for (const i of [0, 1] as const) expect(Math.abs(rig.soles[i].y - FLOOR)).toBeLessThan(0.005);
    for (const y of heard) expect(y).toBeCloseTo(FLOOR - 0.045, 6);
  });

  it('places the feet under the body after a teleport instead of stepping across the level', () => {
    const { rig, player, run } = rigWorld();
    run(30);
    let steps = 0;
    rig.onFootstep.add(() => steps++);
    player.teleport(20, FLOOR);
    run(1);
    for (const i of [0, 1] as const) {
      expect(Math.abs(rig.soles[i].x - 20)).toBeLessThan(0.1);
      expect(Math.abs(rig.soles[i].y - FLOOR)).toBeLessThan(0.005);
    }
    run(30);
    expect(steps).toBe(0);
  });

  it('at a ledge a foot with no ground ahead falls back (stand, then dangle), and the body lands on the floor below', () => {
    const { rig, player, input, run } = rigWorld();
    player.teleport(6.5, 4); // on the ledge (y = 4, solid to x = 8), past the ladder's hole
    run(20);
    expect(Math.abs(rig.soles[0].y - 4)).toBeLessThan(0.005);
    const fallbacks: string[] = [];
    rig.director.onFallback.add((e) => {
      if (e.target.index <= 1) fallbacks.push(`${e.from}→${e.to}`);
    });
    input.moveX = 1;
    let fell = false;
    run(90, () => {
      if (rig.state === 'fall') fell = true;
      if (player.frame.position.x > 10) input.moveX = 0;
    });
    expect(fallbacks).toContain('default→stand');
    expect(fell).toBe(true);
    expect(player.frame.grounded).toBe(true);
    for (const i of [0, 1] as const) expect(Math.abs(rig.soles[i].y - FLOOR)).toBeLessThan(0.005);
  });
});
