/**
 * Motion director benchmarks: `animate(dt)` for 100 two-bone legs (25 four-legged walkers) with ray-cast
 * ground selectors at rate 0.1 s over a planck world built from a 60×40 tile level, and the adapter's ray
 * cast against planck's own `World.rayCast` (closest hit) on the same world.
 */
import { Box, Vec2, World } from 'planck';
import { Chain } from '../src/ik/Chain';
import { solveTwoBone } from '../src/ik/solveTwoBone';
import { mulberry32 } from '../src/math/random';
import { distanceExceeds } from '../src/motion/conditions';
import { MotionDirector } from '../src/motion/MotionDirector';
import { groundRaySelector } from '../src/motion/selectors';
import { spring, stepArc } from '../src/motion/transitions';
import { createRayHit } from '../src/physics/PhysicsAdapter';
import { PlanckAdapter } from '../src/planck/PlanckAdapter';
import { bytesPerOp, type Report, time } from './harness.ts';

const W = 60;
const H = 40;

/** A 60×40 maze-like level: border walls, a floor every 8 rows with gaps, steps and bumps. Row 0 is the bottom. */
function buildLevel(seed: number): { solid: Uint8Array; floors: { y: number; x0: number; x1: number }[] } {
  const random = mulberry32(seed);
  const solid = new Uint8Array(W * H);
  const set = (x: number, y: number) => {
    if (x >= 0 && x < W && y >= 0 && y < H) solid[y * W + x] = 1;
  };
  for (let x = 0; x < W; x++) {
    set(x, 0);
    set(x, H - 1);
  }
  for (let y = 0; y < H; y++) {
    set(0, y);
    set(W - 1, y);
  }
  const floors: { y: number; x0: number; x1: number }[] = [];
  for (let fy = 0; fy < H - 8; fy += 8) {
    let x = 1;
    while (x < W - 1) {
      const run = 8 + Math.floor(random() * 10);
      const x1 = Math.min(W - 1, x + run);
      for (let k = x; k < x1; k++) {
        set(k, fy);
        // Bumps and steps: a tile on top of the floor here and there.
        if (random() < 0.12) set(k, fy + 1);
      }
      floors.push({ y: fy + 1, x0: x, x1 });
      x = x1 + 2 + Math.floor(random() * 2); // a gap of 2–3 tiles
    }
  }
  return { solid, floors };
}

/** Solid tiles merged into one box per horizontal run, as a level loader would (no box per tile). */
function levelWorld(solid: Uint8Array): { world: World; boxes: number } {
  const world = new World({ gravity: new Vec2(0, -10) });
  const ground = world.createBody();
  let boxes = 0;
  for (let y = 0; y < H; y++) {
    let x = 0;
    while (x < W) {
      if (!solid[y * W + x]) {
        x++;
        continue;
      }
      let x1 = x;
      while (x1 < W && solid[y * W + x1]) x1++;
      const hw = (x1 - x) / 2;
      ground.createFixture(new Box(hw, 0.5, new Vec2(x + hw, y + 0.5)));
      boxes++;
      x = x1;
    }
  }
  return { world, boxes };
}

export function setup(random = mulberry32(99)) {
  const { solid, floors } = buildLevel(7);
  const { world, boxes } = levelWorld(solid);
  const physics = new PlanckAdapter(world);

  const walkers: {
    director: MotionDirector;
    body: { position: Vec2Like; velocity: Vec2Like };
    x0: number;
    x1: number;
  }[] = [];
  let footsteps = 0;
  const onPlanted = () => {
    footsteps++;
  };
  const anchor = { x: 0, y: 0 };
  for (let i = 0; i < 25; i++) {
    const f = floors[i % floors.length]!;
    const x = f.x0 + 1.5 + ((i * 0.37) % 1) * Math.max(0, f.x1 - f.x0 - 3);
    const body = { position: { x, y: f.y + 0.9 }, velocity: { x: i % 2 ? 1.2 : -1.2, y: 0 } };
    const director = new MotionDirector({
      body,
      targets: [-0.5, -0.17, 0.17, 0.5].map((ox) => ({
        offset: { x: ox, y: 0 },
        chain: new Chain({
          root: { x: x + ox, y: f.y + 0.9 },
          lengths: [0.7, 0.7],
          restAngles: [-Math.PI / 2, 0],
        }),
        solve: solveTwoBone,
        start: { x: x + ox, y: f.y },
      })),
    });
    director.addRule('default', {
      targetSelector: groundRaySelector({ physics, random, stride: 0.3, spread: 0.1 }),
      updateCondition: distanceExceeds(0.45),
      transition: stepArc({ duration: 0.2, height: 0.4, maxHeight: 0.25 }),
      rate: 0.1,
    });
    // Over a gap: hang under the hip.
    director.addRule('dangle', {
      targetSelector: (t) => {
        t.anchorPosition(anchor);
        t.nextTarget.x = anchor.x;
        t.nextTarget.y = anchor.y - 1.1;
        return true;
      },
      updateCondition: distanceExceeds(0.05),
      transition: spring({ frequency: 3, damping: 0.8 }),
      rate: 0.1,
    });
    director.addFallback('default', 'dangle');
    director.alternate([0, 2], [1, 3]);
    director.onPlanted.add(onPlanted);
    walkers.push({ director, body, x0: f.x0 + 1, x1: f.x1 - 1 });
  }
  const dt = 1 / 60;
  /** One frame: walkers pace their floor back and forth, then every director animates. */
  const frame = () => {
    for (let i = 0; i < walkers.length; i++) {
      const w = walkers[i]!;
      const p = w.body.position;
      const v = w.body.velocity;
      p.x += v.x * dt;
      if ((p.x > w.x1 && v.x > 0) || (p.x < w.x0 && v.x < 0)) v.x = -v.x;
      w.director.animate(dt);
    }
  };
  return { world, physics, frame, boxes, footsteps: () => footsteps };
}

type Vec2Like = { x: number; y: number };

export default function motionBench(report: Report): void {
  const { world, physics, frame, boxes, footsteps } = setup();
  for (let i = 0; i < 120; i++) frame(); // settle: every leg has selected and planted
  const samples = time(() => frame(), { unit: 'ms', runs: 40, opsPerRun: 60 });
  report.add(
    `motion/animate 100 legs, ray selectors @0.1 s, 60×40 level (${boxes} boxes)`,
    'ms/frame',
    samples,
    {
      goal: '≤ 0.3 ms',
      met: (m) => m <= 0.3,
    },
  );
  const bytes: number[] = [];
  for (let r = 0; r < 5; r++) bytes.push(bytesPerOp(() => frame(), 600));
  report.add('motion/animate 100 legs, steady state (mulberry32 draws)', 'bytes/frame', bytes, {
    goal: '0 bytes',
    met: (m) => m < 1,
  });
  if (footsteps() === 0) throw new Error('motion bench: no footsteps, the walkers are not walking');
  // All of these bytes are mulberry32's: its uint32 state, once above 2³¹, is boxed into a fresh heap number on
  // every draw (a draw per selection, ~17 per frame). The same scene with that state kept in a Uint32Array(1)
  // (same sequence) measures 0; it is not run here because a second generator would make the selectors' call
  // to random() polymorphic and so measure V8's boxing of the returned double instead.

  // The adapter's closest-hit ray cast against planck's own (callback returning the fraction), same rays.
  const random = mulberry32(5);
  const rays: number[] = [];
  for (let i = 0; i < 1024; i++) {
    const x = 1 + random() * (W - 2);
    const y = 1 + random() * (H - 2);
    rays.push(x, y, x + (random() - 0.5) * 6, y - 1 - random() * 3);
  }
  const hit = createRayHit();
  const from = { x: 0, y: 0 };
  const to = { x: 0, y: 0 };
  // Ray i of the 1024 through each caster; each closure is timed, then measured for allocation.
  const castOurs = (i: number) => {
    const k = (i & 1023) * 4;
    from.x = rays[k]!;
    from.y = rays[k + 1]!;
    to.x = rays[k + 2]!;
    to.y = rays[k + 3]!;
    physics.rayCast(from, to, hit);
  };
  let best = 1;
  const closest = (_f: unknown, _p: unknown, _n: unknown, fraction: number) => {
    best = fraction;
    return fraction;
  };
  const p1 = new Vec2(0, 0);
  const p2 = new Vec2(0, 0);
  const castPeer = (i: number) => {
    const k = (i & 1023) * 4;
    p1.x = rays[k]!;
    p1.y = rays[k + 1]!;
    p2.x = rays[k + 2]!;
    p2.y = rays[k + 3]!;
    best = 1;
    world.rayCast(p1, p2, closest);
  };
  const ours = time(castOurs);
  const peer = time(castPeer);
  if (best > 1) throw new Error('unreachable');
  report.add('motion/PlanckAdapter.rayCast closest hit', 'ns/op', ours, {
    peer: 'planck World.rayCast',
    peerSamples: peer,
  });
  const oursBytes = bytesPerOp(castOurs);
  const peerBytes = bytesPerOp(castPeer);
  report.add('motion/PlanckAdapter.rayCast allocation', 'bytes/op', [oursBytes], {
    goal: '0 bytes',
    met: (m) => m < 1,
  });
  report.add('motion/planck World.rayCast allocation (peer, same rays)', 'bytes/op', [peerBytes]);
}
