/** A six-legged spider walking over uneven planck ground: the README's example, run by a test. */
import { Chain as Ground, Vec2, World } from 'planck';
import {
  Chain,
  createRayHit,
  distanceExceeds,
  groundRaySelector,
  MotionDirector,
  mulberry32,
  type PlantedEvent,
  solveTwoBone,
  stepArc,
} from 'procanim';
import { PlanckAdapter } from 'procanim/planck';

/** A planck world with a bumpy ground line from x = −5 to 55 (metres, y up). */
export function unevenGround(): World {
  const world = new World({ gravity: new Vec2(0, -10) });
  const points = Array.from(
    { length: 121 },
    (_, i) => new Vec2(i / 2 - 5, 0.3 * Math.sin(i * 0.35) + 0.1 * Math.sin(i * 1.7)),
  );
  world.createBody().createFixture(new Ground(points));
  return world;
}

/** A spider at `x` walking right at 1.2 m/s; `onFootstep` hears every planted foot. */
export function createSpider(
  world: World,
  x: number,
  seed = 1,
  onFootstep: (e: PlantedEvent) => void = () => {},
) {
  const physics = new PlanckAdapter(world);
  const body = { position: { x, y: 0.7 }, velocity: { x: 1.2, y: 0 } };
  const hips = [-0.5, -0.3, -0.1, 0.1, 0.3, 0.5];
  const spider = new MotionDirector({
    body,
    targets: hips.map((hx) => ({
      offset: { x: hx, y: 0 },
      chain: new Chain({ root: { x: x + hx, y: 0.7 }, lengths: [0.5, 0.5] }),
      solve: solveTwoBone,
      solveOptions: { flip: hx > 0 }, // front knees bend forward, back knees back
    })),
  });
  spider.addRule('default', {
    targetSelector: groundRaySelector({ physics, random: mulberry32(seed), stride: 0.35, spread: 0.1 }),
    updateCondition: distanceExceeds(0.4),
    transition: stepArc({ duration: 0.15, height: 0.5, maxHeight: 0.25 }),
    rate: 0.1,
  });
  spider.alternate([0, 2, 4], [1, 3, 5]); // a tripod gait: three legs stay down
  spider.onPlanted.add(onFootstep); // a game plays a sound at (e.x, e.y), louder with e.speed

  const below = { x: 0, y: 0 };
  const hit = createRayHit();
  function update(dt: number): void {
    // The body glides 0.6 m above the ground; the legs find their own footing.
    body.position.x += body.velocity.x * dt;
    below.x = body.position.x;
    below.y = body.position.y - 3;
    if (physics.rayCast(body.position, below, hit))
      body.position.y += (hit.point.y + 0.6 - body.position.y) * 0.2;
    spider.animate(dt);
  }
  return { body, spider, update };
}
