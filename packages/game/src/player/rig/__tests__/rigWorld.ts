/**
 * Test fixture: a real planck world with a small room (floor, a ledge with a ladder through a hole), the
 * game's player controller and a {@link PlayerRig} over a {@link PlanckAdapter}, stepped at 1/60 s.
 */
import { type Fixture, World } from 'planck';
import { mulberry32 } from 'procanim';
import { PlanckAdapter } from 'procanim/planck';
import type { Level } from '../../../level/Level';
import { createInputState, type InputState } from '../../../loop/InputState';
import { PlayerController } from '../../PlayerController';
import { PlayerRig } from '../PlayerRig';

export const DT = 1 / 60;
/** The room's floor surface, m (y down). */
export const FLOOR = 9;

/**
 * A 24 × 10 room: floor at y = 9 from x = 1 to 23, a ledge at y = 4 over x = 1..7 with a hole at x = 5, and a
 * ladder from the floor up through the hole.
 */
export function room(): Level {
  const width = 24;
  const height = 10;
  const solid = new Uint8Array(width * height);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++)
      if (x === 0 || y === 0 || x === width - 1 || y === height - 1) solid[y * width + x] = 1;
  for (let x = 1; x < 8; x++) if (x !== 5) solid[4 * width + x] = 1;
  return {
    file: 'room',
    width,
    height,
    solid,
    spawn: { x: 14, y: FLOOR },
    exit: { x: 22, y: 7, width: 1, height: 2 },
    creatureSpawn: { x: 2, y: FLOOR },
    ladders: [{ x: 5, y: 4, width: 1, height: 5 }],
  };
}

export interface RigWorld {
  world: World;
  player: PlayerController;
  rig: PlayerRig<Fixture>;
  input: InputState;
  /** Runs n physics steps, updating the rig after each (as the game does at 60 fps). */
  run(n: number, each?: () => void): void;
}

export function rigWorld(level: Level = room(), seed = 7): RigWorld {
  const world = new World({ gravity: { x: 0, y: 30 } });
  const player = PlayerController.createWorld(world, level);
  const rig = new PlayerRig<Fixture>({
    physics: new PlanckAdapter(world),
    ground: (f) => f.getBody() !== player.body,
    ladders: level.ladders,
    random: mulberry32(seed),
  });
  const input = createInputState();
  const run = (n: number, each?: () => void): void => {
    for (let i = 0; i < n; i++) {
      player.step(input, DT);
      input.jumpPressed = false;
      world.step(DT);
      player.afterStep();
      rig.update(player.frame, player.frame.position, DT);
      each?.();
    }
  };
  return { world, player, rig, input, run };
}
