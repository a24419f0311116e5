/**
 * Can the shipped level be finished? A breadth-first search over standing places with a conservative model of
 * what the controller can do (walk, fall, jump up to 2 tiles and across gaps of 3, climb ladders), from the
 * spawn to the exit. It catches a wall too high to jump, a ladder that ends in rock, an exit sealed in.
 */
import { describe, expect, it } from 'vitest';
import level1Text from '../../../../../public/levels/level1.tmj?raw';
import { resolvePlayerDef } from '../../player/PlayerDef';
import { isSolidAt, type Level } from '../Level';
import { parseTiledMap } from '../parseTiledMap';

const GRAVITY = 30;
const level = parseTiledMap('levels/level1.tmj', JSON.parse(level1Text));

function model(l: Level) {
  const def = resolvePlayerDef();
  // Whole tiles the controller can rise: h = v² / 2g, less a margin for the body's rounded feet.
  const rise = Math.floor((def.jumpSpeed * def.jumpSpeed) / (2 * GRAVITY) - 0.3);
  const open = (x: number, y: number): boolean => !isSolidAt(l, x + 0.5, y + 0.5);
  const ladderAt = (x: number, y: number): boolean =>
    l.ladders.some((r) => x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height);
  const ladderTop = (x: number, y: number): boolean => l.ladders.some((r) => x === r.x && y === r.y);
  // A place is a tile the feet stand in (the body fills it and the one above).
  const fits = (x: number, y: number): boolean => open(x, y) && open(x, y - 1);
  const stand = (x: number, y: number): boolean => fits(x, y) && (!open(x, y + 1) || ladderTop(x, y + 1));
  /** Where a body released in (x, y) comes to rest: falls until it stands or meets a ladder. */
  const fall = (x: number, y: number): [number, number] | undefined => {
    for (let yy = y; yy < l.height; yy++) {
      if (!fits(x, yy)) return undefined;
      if (stand(x, yy) || ladderAt(x, yy)) return [x, yy];
    }
    return undefined;
  };
  const next = (x: number, y: number): [number, number][] => {
    const out: [number, number][] = [];
    const push = (p: [number, number] | undefined): void => {
      if (p) out.push(p);
    };
    for (const dx of [-1, 1]) if (fits(x + dx, y)) push(fall(x + dx, y));
    if (ladderAt(x, y) || ladderAt(x, y + 1)) {
      if (ladderAt(x, y - 1) || ladderAt(x, y)) if (fits(x, y - 1)) push([x, y - 1]);
      if (ladderAt(x, y + 1) && open(x, y + 1)) push([x, y + 1]);
    }
    if (stand(x, y)) {
      // L-shaped jumps: straight up `dy`, then across at that height, then fall.
      for (let dy = 0; dy <= rise; dy++) {
        if (!fits(x, y - dy)) break;
        for (const dir of [-1, 1]) {
          for (let dx = 1; dx <= 3; dx++) {
            if (!fits(x + dir * dx, y - dy)) break;
            push(fall(x + dir * dx, y - dy));
          }
        }
      }
    }
    return out;
  };
  return { stand, next };
}

describe('level1', () => {
  it('can be crossed from the spawn to the exit, a long way over several floors and down ladders', () => {
    const { next } = model(level);
    const start: [number, number] = [Math.floor(level.spawn.x), Math.round(level.spawn.y) - 1];
    const key = (p: [number, number]): number => p[1] * level.width + p[0];
    const from = new Map<number, number>([[key(start), -1]]);
    const queue: [number, number][] = [start];
    let goal: [number, number] | undefined;
    const e = level.exit;
    while (queue.length > 0 && !goal) {
      const p = queue.shift()!;
      for (const q of next(p[0], p[1])) {
        if (from.has(key(q))) continue;
        from.set(key(q), key(p));
        if (q[0] >= e.x && q[0] < e.x + e.width && q[1] >= e.y && q[1] < e.y + e.height) goal = q;
        queue.push(q);
      }
    }
    if (!goal) {
      const rows: string[] = [];
      for (let y = 0; y < level.height; y++) {
        let r = '';
        for (let x = 0; x < level.width; x++)
          r += from.has(y * level.width + x) ? 'o' : isSolidAt(level, x + 0.5, y + 0.5) ? '#' : '.';
        rows.push(r);
      }
      console.log(rows.join('\n'));
    }
    expect(goal, 'the exit is reachable from the spawn').toBeDefined();
    // Walk the path back: it visits at least three floors (distinct standing heights far apart) and a ladder.
    const path: number[] = [];
    for (let k = key(goal!); k !== -1; k = from.get(k)!) path.push(k);
    const rows = new Set(path.map((k) => Math.floor(k / level.width)));
    expect(Math.max(...rows) - Math.min(...rows)).toBeGreaterThan(25);
    let metres = 0;
    let climbed = 0;
    for (let i = 1; i < path.length; i++) {
      const [ax, ay] = [path[i - 1]! % level.width, Math.floor(path[i - 1]! / level.width)];
      const [bx, by] = [path[i]! % level.width, Math.floor(path[i]! / level.width)];
      metres += Math.abs(bx - ax) + Math.abs(by - ay);
      if (ax === bx && Math.abs(by - ay) === 1 && level.ladders.some((r) => r.x === ax)) climbed++;
    }
    // The shortest way is about 300 m (50 s of flat-out running); the dead ends and the dark make it minutes.
    expect(metres).toBeGreaterThan(250);
    expect(climbed).toBeGreaterThan(5);
  });
});
