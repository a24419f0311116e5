/**
 * The player rig's update (`PlayerRig.update`: state, bob, torso, grips, the motion director's cycle for four
 * limbs with their ground rays, and four two-bone solves) over a recorded walk in a planck room: walk right,
 * stop, turn, walk left, jump. Physics is recorded first and not timed. Also bytes allocated per update.
 */
import { register } from 'node:module';
import type { Report } from '../../procanim/bench/harness.ts';

export default async function (report: Report): Promise<void> {
  // The rig imports `procanim` by package name; bench runs have no build, so resolve it to the source as the
  // game's Vite config and Vitest do (the `procanim-source` export condition).
  register(
    'data:text/javascript,export async function resolve(s, c, next) { return next(s, { ...c, conditions: [...c.conditions, "procanim-source"] }); }',
  );
  const { bytesPerOp, time } = await import('../../procanim/bench/harness.ts');
  const { rigWorld, DT, FLOOR } = await import('../src/player/rig/__tests__/rigWorld.ts');
  const { createPlayerFrame } = await import('../src/player/PlayerFrame.ts');
  const w = rigWorld(undefined, 11);
  const frames: ReturnType<typeof createPlayerFrame>[] = [];
  const record = (n: number, moveX: number, jump = false): void => {
    w.input.moveX = moveX;
    w.input.jumpPressed = jump;
    w.input.jumpHeld = jump;
    for (let i = 0; i < n; i++) {
      w.player.step(w.input, DT);
      w.input.jumpPressed = false;
      w.world.step(DT);
      w.player.afterStep();
      const f = w.player.frame;
      w.player.setAim(f.position.x + (moveX < 0 ? -4 : 4), f.position.y - 1);
      const copy = createPlayerFrame();
      Object.assign(copy, {
        ...f,
        position: { ...f.position },
        previous: { ...f.previous },
        velocity: { ...f.velocity },
        aim: { ...f.aim },
      });
      frames.push(copy);
    }
  };
  w.player.teleport(3, FLOOR);
  record(30, 0);
  record(150, 1);
  record(40, 0);
  record(150, -1);
  record(60, 0, true);
  const rig = w.rig;
  const call = (i: number): void => {
    const f = frames[i % frames.length]!;
    rig.update(f, f.position, DT);
  };
  report.add(
    `rig/player update (4 limbs, walk/stop/turn/jump, ${frames.length} frames)`,
    'us/update',
    time(call, { unit: 'us', runs: 31 }),
    {
      goal: '≤ 50 µs',
      met: (m) => m <= 50,
    },
  );
  report.add('rig/player update, allocation', 'bytes/op', [bytesPerOp(call, 2000)]);
}
