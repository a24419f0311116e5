import { describe, expect, it } from 'vitest';
import { createSpider, unevenGround } from '../../../examples/spider';
import { PlanckAdapter } from '../PlanckAdapter';

describe('README example: the six-legged spider', () => {
  it('walks 6 m over uneven ground in 5 s on a tripod gait, planted feet on the ground', () => {
    const world = unevenGround();
    let footsteps = 0;
    const { body, spider, update } = createSpider(world, 0, 7, () => footsteps++);
    const physics = new PlanckAdapter(world);
    const foot = { x: 0, y: 0 };
    let offGround = 0;
    let mostInAir = 0;
    for (let frame = 0; frame < 300; frame++) {
      update(1 / 60);
      world.step(1 / 60);
      let inAir = 0;
      for (const leg of spider.targets) {
        if (leg.stepping) inAir++;
        else if (leg.holding && !physics.overlapCircle(leg.chain!.effector(foot), 0.02)) offGround++;
      }
      mostInAir = Math.max(mostInAir, inAir);
    }
    expect(body.position.x).toBeCloseTo(6, 6);
    expect(offGround).toBe(0);
    expect(mostInAir).toBeLessThanOrEqual(3);
    // 6 m in steps of about 0.4 m: some fourteen steps per leg.
    expect(footsteps).toBeGreaterThan(60);
  });
});
