/**
 * The game's physics per fixed step: the player controller (input, foot rays, ladders) and one planck
 * `world.step(1/60)` over level1's merged-edge chains, with the player running and jumping through the level.
 * Part of the game's own update per frame (issue 6: p95 ≤ 4 ms in headless Chromium, measured there by the
 * end-to-end suite); this is the same work in Node, free of the browser's timer coarsening.
 */
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { World } from 'planck';
import { type Report, time } from '../../procanim/bench/harness.ts';
import { createLevelBodies } from '../src/level/createLevelBodies.ts';
import { parseTiledMap } from '../src/level/parseTiledMap.ts';
import { createInputState } from '../src/loop/InputState.ts';
import { PlayerController } from '../src/player/PlayerController.ts';

const here = dirname(fileURLToPath(import.meta.url));
const file = resolve(here, '../../../public/levels/level1.tmj');

export default function (report: Report): void {
  const level = parseTiledMap('levels/level1.tmj', JSON.parse(readFileSync(file, 'utf8')));
  const world = new World({ gravity: { x: 0, y: 30 } });
  createLevelBodies(world, level);
  const player = new PlayerController(world, level);
  const input = createInputState();
  const dt = 1 / 60;
  const step = (i: number): void => {
    // Run right for 4 s, left for 4 s, jumping every second: walls, ledges, landings and the pit.
    input.moveX = i % 480 < 240 ? 1 : -1;
    input.jumpPressed = i % 60 === 0;
    input.jumpHeld = i % 60 < 20;
    player.step(input, dt);
    world.step(dt);
    player.afterStep();
  };
  const samples = time(step, { unit: 'ms', opsPerRun: 600, runs: 15 });
  report.add('game/physics step (controller + planck, level1)', 'ms/step', samples, {
    goal: '≤ 2 ms (half the 4 ms frame budget; 1–2 steps per frame)',
    met: (median) => median <= 2,
  });
}
