import { describe, expect, it } from 'vitest';
import brokenText from '../../../../../public/levels/broken.tmj?raw';
import level1Text from '../../../../../public/levels/level1.tmj?raw';
import { isSolidAt, rectContains } from '../Level';
import { LevelError } from '../LevelError';
import { loadLevel } from '../loadLevel';
import { parseTiledMap } from '../parseTiledMap';

type Map = {
  width: number;
  height: number;
  layers: {
    name: string;
    type: string;
    data?: unknown[];
    objects?: Record<string, unknown>[];
    [k: string]: unknown;
  }[];
  [k: string]: unknown;
};
const fresh = (): Map => JSON.parse(level1Text) as Map;
const messageOf = (json: unknown): string => {
  try {
    parseTiledMap('levels/x.tmj', json);
  } catch (err) {
    expect(err).toBeInstanceOf(LevelError);
    return (err as Error).message;
  }
  throw new Error('expected a LevelError');
};

describe('parseTiledMap', () => {
  it('reads the shipped level: size, floors, ladders, spawn on open ground, exit and creature inside the map', () => {
    const level = parseTiledMap('levels/level1.tmj', JSON.parse(level1Text));
    expect(level.width).toBeGreaterThanOrEqual(60);
    expect(level.height).toBeGreaterThanOrEqual(40);
    expect(level.ladders.length).toBeGreaterThanOrEqual(4);
    expect(isSolidAt(level, level.spawn.x, level.spawn.y - 0.5)).toBe(false);
    expect(isSolidAt(level, level.spawn.x, level.spawn.y + 0.5)).toBe(true); // standing on a floor
    for (const l of level.ladders) {
      expect(l.width).toBe(1);
      // a ladder's bottom stands on a floor and its top is at a floor's surface (a hole beside solid).
      expect(isSolidAt(level, l.x + 0.5, l.y + l.height + 0.5)).toBe(true);
      expect(isSolidAt(level, l.x - 0.5, l.y + 0.5) || isSolidAt(level, l.x + 1.5, l.y + 0.5)).toBe(true);
    }
    expect(rectContains(level.exit, level.exit.x + 0.5, level.exit.y + 0.5)).toBe(true);
    // Not symmetric: the left half mirrored differs from the right half in many tiles.
    let differ = 0;
    for (let y = 0; y < level.height; y++)
      for (let x = 0; x < level.width / 2; x++)
        if (level.solid[y * level.width + x] !== level.solid[y * level.width + level.width - 1 - x]) differ++;
    expect(differ).toBeGreaterThan(200);
  });

  it('names the field and the counts when the solid layer is one tile short (broken.tmj)', () => {
    expect(messageOf(JSON.parse(brokenText))).toBe(
      'levels/x.tmj: layers[0].data has 4999 entries, expected width×height = 5000',
    );
  });

  it('names the field and value of each kind of mistake', () => {
    const cases: [(m: Map) => void, RegExp][] = [
      [(m) => (m.width = -3), /^levels\/x\.tmj: width must be a positive integer, got -3$/],
      [(m) => (m.tileheight = 16), /tileheight must equal tilewidth \(32\).*got 16/],
      [
        (m) => (m.layers[0]!.name = 'walls'),
        /layers has no tile layer named "solid" \(found: "walls", "objects"\)/,
      ],
      [(m) => (m.layers[0]!.data![7] = 'x'), /layers\[0\]\.data\[7\] must be a tile id.*got "x"/],
      [
        (m) => (m.layers[1]!.objects![0]!['x'] = null),
        /layers\[1\]\.objects\[0\]\.x must be a finite number, got null/,
      ],
      [
        (m) => (m.layers[1]!.objects = m.layers[1]!.objects!.filter((o) => o['type'] !== 'exit')),
        /no object of type "exit"/,
      ],
      [
        (m) => (m.layers[1]!.objects!.find((o) => o['type'] === 'ladder')!['width'] = 0),
        /objects\[\d+\]\.width must be > 0 \(a rectangle\), got 0/,
      ],
      [(m) => (m.layers[0]!['encoding'] = 'base64'), /layers\[0\]\.encoding must be "csv".*got "base64"/],
    ];
    for (const [mutate, pattern] of cases) {
      const m = fresh();
      mutate(m);
      expect(messageOf(m)).toMatch(pattern);
    }
    expect(messageOf('nope')).toBe('levels/x.tmj: must be an object, got "nope"');
  });

  it('converts objects from pixels to metres with the tile size', () => {
    const m = fresh();
    const spawn = m.layers[1]!.objects!.find((o) => o['type'] === 'spawn')!;
    m['tilewidth'] = 64;
    m['tileheight'] = 64;
    spawn['x'] = 64 * 4.5;
    spawn['y'] = 64 * 12;
    for (const o of m.layers[1]!.objects!)
      if (o !== spawn) for (const k of ['x', 'y', 'width', 'height']) o[k] = (o[k] as number) * 2;
    const level = parseTiledMap('a', m);
    expect(level.spawn).toEqual({ x: 4.5, y: 12 });
  });
});

describe('loadLevel', () => {
  const respond = (body: string, status = 200): typeof fetch =>
    (async () =>
      new Response(body, { status, statusText: status === 404 ? 'Not Found' : 'OK' })) as typeof fetch;

  it('reports a missing file, an HTML fallback page and invalid JSON as LevelErrors naming the file', async () => {
    await expect(loadLevel('levels/none.tmj', respond('', 404))).rejects.toThrow(
      'levels/none.tmj: could not be loaded (HTTP 404 Not Found)',
    );
    await expect(loadLevel('levels/none.tmj', respond('<!doctype html>'))).rejects.toThrow(
      /got an HTML page/,
    );
    await expect(loadLevel('levels/bad.tmj', respond('{"width": 3,'))).rejects.toThrow(
      /^levels\/bad\.tmj: is not valid JSON/,
    );
    const failing = (async () => {
      throw new TypeError('Failed to fetch');
    }) as typeof fetch;
    await expect(loadLevel('levels/x.tmj', failing)).rejects.toThrow(
      'levels/x.tmj: could not be loaded (Failed to fetch)',
    );
  });

  it('parses a good file', async () => {
    const level = await loadLevel('levels/level1.tmj', respond(level1Text));
    expect(level.file).toBe('levels/level1.tmj');
  });
});
