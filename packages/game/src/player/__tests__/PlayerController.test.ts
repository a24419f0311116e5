import { World } from 'planck';
import { describe, expect, it } from 'vitest';
import level1Text from '../../../../../public/levels/level1.tmj?raw';
import type { Level } from '../../level/Level';
import { parseTiledMap } from '../../level/parseTiledMap';
import { createInputState, type InputState } from '../../loop/InputState';
import { PlayerController } from '../PlayerController';

const DT = 1 / 60;
const level1 = parseTiledMap('levels/level1.tmj', JSON.parse(level1Text));

/** A small closed room: floor at y = 9, a ladder from the floor up through a hole to a ledge at y = 4. */
function room(): Level {
  const width = 16;
  const height = 10;
  const solid = new Uint8Array(width * height);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++)
      if (x === 0 || y === 0 || x === width - 1 || y === height - 1) solid[y * width + x] = 1;
  for (let x = 1; x < 8; x++) if (x !== 5) solid[4 * width + x] = 1; // a ledge at y = 4 with a hole at x = 5
  return {
    file: 'room',
    width,
    height,
    solid,
    spawn: { x: 11, y: 9 },
    exit: { x: 14, y: 7, width: 1, height: 2 },
    creatureSpawn: { x: 2, y: 9 },
    ladders: [{ x: 5, y: 4, width: 1, height: 5 }],
  };
}

function setup(level: Level): {
  world: World;
  player: PlayerController;
  input: InputState;
  run: (n: number) => void;
} {
  const world = new World({ gravity: { x: 0, y: 30 } });
  const player = PlayerController.createWorld(world, level);
  const input = createInputState();
  const run = (n: number): void => {
    for (let i = 0; i < n; i++) {
      player.step(input, DT);
      world.step(DT);
      player.afterStep();
      input.jumpPressed = false;
    }
  };
  return { world, player, input, run };
}

const feet = (p: PlayerController): number => p.frame.position.y + p.frame.feetOffset;

describe('PlayerController', () => {
  it('settles on the floor with its soles at the floor surface, grounded', () => {
    const { player, run } = setup(room());
    run(60);
    expect(player.frame.grounded).toBe(true);
    expect(Math.abs(feet(player) - 9)).toBeLessThan(0.02);
    expect(Math.abs(player.frame.velocity.y)).toBeLessThan(0.01);
  });

  it('accelerates to run speed while D is held and stops when it is released', () => {
    const { player, input, run } = setup(room());
    run(30);
    const x0 = player.frame.position.x;
    input.moveX = 1;
    run(2);
    expect(player.frame.velocity.x).toBeGreaterThan(0);
    expect(player.frame.velocity.x).toBeLessThan(player.def.runSpeed); // not instant: it accelerates
    run(20);
    expect(player.frame.velocity.x).toBeCloseTo(player.def.runSpeed, 5);
    expect(player.frame.position.x).toBeGreaterThan(x0 + 1);
    input.moveX = 0;
    run(20);
    expect(player.frame.velocity.x).toBe(0);
  });

  it('jumps higher when jump is held than when it is tapped, and lands again', () => {
    const peak = (hold: number): number => {
      const { player, input, run } = setup(room());
      run(30);
      const start = feet(player);
      input.jumpPressed = true;
      input.jumpHeld = true;
      let best = 0;
      for (let i = 0; i < 90; i++) {
        if (i === hold) input.jumpHeld = false;
        run(1);
        best = Math.max(best, start - feet(player));
      }
      expect(player.frame.grounded).toBe(true);
      return best;
    };
    const full = peak(90);
    const tap = peak(3);
    expect(full).toBeGreaterThan(2.3);
    expect(full).toBeLessThan(3.2);
    expect(tap).toBeLessThan(full * 0.6);
  });

  it('still jumps just after walking off a ledge (coyote time) but not long after', () => {
    const tryJump = (framesAfterEdge: number): boolean => {
      const { player, input, run } = setup(room());
      player.teleport(2, 4); // on the ledge, left of the hole
      run(10);
      input.moveX = 1;
      while (player.frame.grounded) run(1);
      // Walked off the ledge's end into the hole region (x = 5); wait, then press jump.
      run(framesAfterEdge);
      input.jumpPressed = true;
      input.jumpHeld = true;
      run(1);
      return player.frame.velocity.y < -5;
    };
    expect(tryJump(3)).toBe(true);
    expect(tryJump(12)).toBe(false);
  });

  it('buffers a jump pressed shortly before landing', () => {
    const { player, input, run } = setup(room());
    run(30);
    input.jumpPressed = true;
    input.jumpHeld = true;
    run(1);
    while (player.frame.velocity.y < 0 || feet(player) < 8.6) run(1);
    // Falling, about to land: press again; it fires on touchdown.
    input.jumpPressed = true;
    run(1);
    let rose = false;
    for (let i = 0; i < 12; i++) {
      run(1);
      if (player.frame.velocity.y < -5) rose = true;
    }
    expect(rose).toBe(true);
  });

  it('climbs a ladder with W, gravity off, and stands on its top', () => {
    const { player, input, run } = setup(room());
    player.teleport(5.5, 9);
    run(10);
    input.moveY = -1;
    run(2);
    expect(player.frame.onLadder).toBe(true);
    const y0 = feet(player);
    run(20);
    expect(feet(player)).toBeLessThan(y0 - 0.5);
    input.moveY = 0;
    const held = feet(player);
    run(30);
    expect(Math.abs(feet(player) - held)).toBeLessThan(0.01); // held by the ladder, not falling
    input.moveY = -1;
    run(120);
    expect(player.frame.onLadder).toBe(false);
    input.moveY = 0;
    run(30);
    expect(Math.abs(feet(player) - 4)).toBeLessThan(0.05);
    expect(player.frame.grounded).toBe(true);
  });

  it('climbs down from a ladder top with S and steps off the side at the bottom', () => {
    const { player, input, run } = setup(room());
    player.teleport(5.5, 4);
    run(10);
    expect(Math.abs(feet(player) - 4)).toBeLessThan(0.05);
    input.moveY = 1;
    run(120);
    expect(Math.abs(feet(player) - 9)).toBeLessThan(0.05);
    expect(player.frame.onLadder).toBe(false);
  });

  it('leaves a ladder by jumping sideways', () => {
    const { player, input, run } = setup(room());
    player.teleport(5.5, 9);
    input.moveY = -1;
    run(30);
    expect(player.frame.onLadder).toBe(true);
    input.moveY = 0;
    input.moveX = 1;
    input.jumpPressed = true;
    input.jumpHeld = true;
    run(1);
    expect(player.frame.onLadder).toBe(false);
    expect(player.frame.velocity.y).toBeLessThan(0);
  });

  it('lands on the floor of the shipped level from its spawn and walks without catching on seams', () => {
    const { player, input, run } = setup(level1);
    run(60);
    expect(player.frame.grounded).toBe(true);
    expect(Math.abs(feet(player) - level1.spawn.y)).toBeLessThan(0.02);
    input.moveX = 1;
    let slowest = Infinity;
    run(20);
    for (let i = 0; i < 40; i++) {
      run(1);
      slowest = Math.min(slowest, player.frame.velocity.x);
    }
    expect(slowest).toBeGreaterThan(player.def.runSpeed * 0.99);
  });
});
