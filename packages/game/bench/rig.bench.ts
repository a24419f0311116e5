/**
 * The player rig's update (`PlayerRig.update`: state, bob, torso, grips, the motion director's cycle for four
 * limbs with their ground rays, and four two-bone solves) over a recorded walk in a planck room: walk right,
 * stop, turn, walk left, jump. Physics is recorded first and not timed. Also bytes allocated per update, after
 * the warm-up: about 3 over this replay, from the paths that run a few times a replay (the landing's ground rays,
 * the replay's wrap-around teleport), which V8 never optimises.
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
  // Frames are recorded as numbers and replayed into one PlayerFrame updated in place, as the game does.
  const F = 10;
  const tape: number[] = [];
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
      tape.push(
        f.position.x,
        f.position.y,
        f.velocity.x,
        f.velocity.y,
        f.aim.x,
        f.aim.y,
        f.facing,
        f.grounded ? 1 : 0,
        f.onLadder ? 1 : 0,
        f.airTime,
      );
    }
  };
  w.player.teleport(3, FLOOR);
  record(30, 0);
  record(150, 1);
  record(40, 0);
  record(150, -1);
  record(60, 0, true);
  const frames = tape.length / F;
  const recorded = Float64Array.from(tape);
  const live = createPlayerFrame();
  live.feetOffset = w.player.frame.feetOffset;
  const rig = w.rig;
  const call = (i: number): void => {
    const k = (i % frames) * F;
    live.position.x = recorded[k]!;
    live.position.y = recorded[k + 1]!;
    live.velocity.x = recorded[k + 2]!;
    live.velocity.y = recorded[k + 3]!;
    live.aim.x = recorded[k + 4]!;
    live.aim.y = recorded[k + 5]!;
    live.facing = recorded[k + 6]! < 0 ? -1 : 1;
    live.grounded = recorded[k + 7] === 1;
    live.onLadder = recorded[k + 8] === 1;
    live.airTime = recorded[k + 9]!;
    rig.update(live, live.position, DT);
  };
  // Warm up over 50 replays first (~20k updates): without it the figures depended on how far V8's tier-up had got
  // (medians 1.5-25 µs and 20-214 B between runs of the same code); after it they repeat to within a few percent.
  for (let i = 0; i < frames * 50; i++) call(i);
  report.add(
    `rig/player update (4 limbs, walk/stop/turn/jump, ${frames} frames)`,
    'us/update',
    time(call, { unit: 'us', runs: 31 }),
    {
      goal: '≤ 50 µs',
      met: (m) => m <= 50,
    },
  );
  report.add('rig/player update, allocation', 'bytes/op', [bytesPerOp(call, 2000)]);
}
