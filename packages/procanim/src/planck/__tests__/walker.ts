/**
 * A test walker over a real planck world: uneven ground made of a planck Chain, a body carried along at a
 * walking speed and a hip height above the ground, and two-bone legs driven by a MotionDirector.
 */
import { Chain as GroundChain, Vec2, World } from 'planck';
import { Chain } from '../../ik/Chain';
import { solveTwoBone } from '../../ik/solveTwoBone';
import { mulberry32 } from '../../math/random';
import { distanceExceeds } from '../../motion/conditions';
import { MotionDirector } from '../../motion/MotionDirector';
import { groundRaySelector } from '../../motion/selectors';
import { stepArc } from '../../motion/transitions';
import { createRayHit } from '../../physics/PhysicsAdapter';
import { PlanckAdapter } from '../PlanckAdapter';

export interface WalkerOptions {
  seed?: number;
  /** Leg attachment x offsets from the body centre. */
  hips?: number[];
  /** Ground from x = −5 to 80; `pit` removes the ground between two x values. */
  pit?: [number, number];
  speed?: number;
}

export function makeWalker(options: WalkerOptions = {}) {
  const seed = options.seed ?? 1;
  const hips = options.hips ?? [-0.6, -0.2, 0.2, 0.6];
  const speed = options.speed ?? 1;
  const world = new World({ gravity: new Vec2(0, -10) });
  // Uneven ground: vertices every 0.5 m with a seeded height (a world-building random, separate from motion).
  const terrain = mulberry32(seed * 7919 + 1);
  let points: Vec2[] = [];
  const flush = () => {
    if (points.length >= 2) world.createBody().createFixture(new GroundChain(points, false));
    points = [];
  };
  for (let x = -5; x <= 80; x += 0.5) {
    if (options.pit && x > options.pit[0] && x < options.pit[1]) {
      flush();
      continue;
    }
    points.push(new Vec2(x, 0.25 * Math.sin(x * 0.9) + 0.15 * (terrain() - 0.5)));
  }
  flush();
  const physics = new PlanckAdapter(world);
  const hit = createRayHit();
  const body = { position: { x: 0, y: 1 }, velocity: { x: speed, y: 0 } };
  const random = mulberry32(seed);
  const hipHeight = 0.85;
  const director = new MotionDirector({
    body,
    targets: hips.map((x, i) => ({
      name: `leg ${i}`,
      offset: { x, y: 0 },
      chain: new Chain({ root: { x, y: 1 }, lengths: [0.7, 0.7], restAngles: [-Math.PI / 2, 0] }),
      solve: solveTwoBone,
      start: { x, y: groundY(x) },
    })),
  });
  director.addRule('default', {
    targetSelector: groundRaySelector({ physics, random, stride: 0.3, spread: 0.1 }),
    updateCondition: distanceExceeds(0.45),
    transition: stepArc({ duration: 0.2, height: 0.4, maxHeight: 0.25 }),
    rate: 0.1,
  });
  function groundY(x: number): number {
    return physics.rayCast({ x, y: 5 }, { x, y: -5 }, hit) ? hit.point.y : Number.NaN;
  }
  /** One frame: carry the body along at hip height above the ground (it glides over pits), then animate. */
  function step(dt: number) {
    body.position.x += speed * dt;
    const g = groundY(body.position.x);
    if (Number.isFinite(g)) body.position.y += (g + hipHeight - body.position.y) * Math.min(1, 10 * dt);
    director.animate(dt);
  }
  return { world, physics, body, director, step };
}
