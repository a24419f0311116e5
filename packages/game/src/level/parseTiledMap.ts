/**
 * Reads a Tiled map (`.tmj`, Tiled's JSON format) into a {@link Level}, validating every field the game uses.
 *
 * What the game reads from the map:
 * - a tile layer named `solid`: any non-zero tile is a wall;
 * - an object layer (any name) whose objects have a `type` (Tiled's "Class" field) of `spawn` (a point),
 *   `exit` (a rectangle), `creature` (a point) and `ladder` (rectangles). Tiled stores objects in pixels; they
 *   are converted to metres with the map's tile size (1 tile = 1 m).
 */
import type { Vec2Like } from 'procanim';
import type { Level, Rect } from './Level';
import { LevelError } from './LevelError';

/** Tiled keeps flip/rotation flags in the top bits of a gid. */
const GID_MASK = 0x0fffffff;

type Json = Record<string, unknown>;

function quote(value: unknown): string {
  if (typeof value === 'string') return JSON.stringify(value.length > 40 ? `${value.slice(0, 40)}…` : value);
  if (Array.isArray(value)) return `an array of ${value.length}`;
  if (value === null) return 'null';
  if (typeof value === 'object') return 'an object';
  return String(value);
}

/** Field-checking helpers bound to one file, so every error names it. */
class Reader {
  constructor(readonly file: string) {}

  fail(field: string, problem: string): never {
    throw new LevelError(this.file, field, problem);
  }

  object(value: unknown, field: string): Json {
    if (typeof value !== 'object' || value === null || Array.isArray(value))
      this.fail(field, `must be an object, got ${quote(value)}`);
    return value as Json;
  }

  array(value: unknown, field: string): unknown[] {
    if (!Array.isArray(value)) this.fail(field, `must be an array, got ${quote(value)}`);
    return value;
  }

  number(value: unknown, field: string): number {
    if (typeof value !== 'number' || !Number.isFinite(value))
      this.fail(field, `must be a finite number, got ${quote(value)}`);
    return value;
  }

  positiveInt(value: unknown, field: string): number {
    const n = this.number(value, field);
    if (!Number.isInteger(n) || n <= 0) this.fail(field, `must be a positive integer, got ${quote(value)}`);
    return n;
  }

  string(value: unknown, field: string): string {
    if (typeof value !== 'string') this.fail(field, `must be a string, got ${quote(value)}`);
    return value;
  }
}

/**
 * @param file the path it came from, used in error messages
 * @param json the parsed JSON
 * @throws LevelError naming the file, the field and the value at the first problem found
 * @example
 * const level = parseTiledMap('levels/level1.tmj', await (await fetch('levels/level1.tmj')).json());
 */
export function parseTiledMap(file: string, json: unknown): Level {
  const r: Reader = new Reader(file);
  const map = r.object(json, '');
  if (map['orientation'] !== undefined && map['orientation'] !== 'orthogonal')
    r.fail('orientation', `must be "orthogonal", got ${quote(map['orientation'])}`);
  if (map['infinite'] === true) r.fail('infinite', 'must be false (fixed-size maps only), got true');
  const width = r.positiveInt(map['width'], 'width');
  const height = r.positiveInt(map['height'], 'height');
  const tileW = r.positiveInt(map['tilewidth'], 'tilewidth');
  const tileH = r.positiveInt(map['tileheight'], 'tileheight');
  if (tileW !== tileH) r.fail('tileheight', `must equal tilewidth (${tileW}) for square tiles, got ${tileH}`);
  const layers = r.array(map['layers'], 'layers');

  let solid: Uint8Array | undefined;
  const objects: { value: unknown; field: string }[] = [];
  for (let i = 0; i < layers.length; i++) {
    const f = `layers[${i}]`;
    const layer = r.object(layers[i], f);
    const type = r.string(layer['type'], `${f}.type`);
    if (type === 'tilelayer' && layer['name'] === 'solid') {
      if (solid) r.fail(`${f}.name`, 'is "solid" but an earlier tile layer already is');
      solid = readSolid(r, layer, f, width, height);
    } else if (type === 'objectgroup') {
      const list = r.array(layer['objects'], `${f}.objects`);
      for (let j = 0; j < list.length; j++) objects.push({ value: list[j], field: `${f}.objects[${j}]` });
    }
  }
  if (!solid) {
    const names = layers.map((l) => (l as Json | null)?.['name']).filter((n) => typeof n === 'string');
    r.fail(
      'layers',
      `has no tile layer named "solid" (found: ${names.map((n) => `"${n}"`).join(', ') || 'none'})`,
    );
  }

  const scale = 1 / tileW;
  let spawn: Vec2Like | undefined;
  let creatureSpawn: Vec2Like | undefined;
  let exit: Rect | undefined;
  const ladders: Rect[] = [];
  for (const { value, field } of objects) {
    const o = r.object(value, field);
    const kind = typeof o['type'] === 'string' && o['type'] !== '' ? o['type'] : o['class'];
    if (kind === 'spawn' || kind === 'creature') {
      const p = {
        x: r.number(o['x'], `${field}.x`) * scale,
        y: r.number(o['y'], `${field}.y`) * scale,
      };
      if (p.x < 0 || p.x > width || p.y < 0 || p.y > height)
        r.fail(`${field}.x`, `places the ${kind} at (${p.x}, ${p.y}) m, outside the ${width}×${height} map`);
      if (kind === 'spawn') {
        if (spawn) r.fail(`${field}.type`, 'is a second "spawn"; a level has exactly one');
        if (isSolid(solid, width, height, p.x, p.y - 0.5))
          r.fail(`${field}.y`, `puts the spawn at (${p.x}, ${p.y}) m inside a solid tile`);
        spawn = p;
      } else {
        if (creatureSpawn) r.fail(`${field}.type`, 'is a second "creature"; a level has exactly one');
        creatureSpawn = p;
      }
    } else if (kind === 'exit' || kind === 'ladder') {
      const rect = readRect(r, o, field, scale, width, height);
      if (kind === 'ladder') ladders.push(rect);
      else if (exit) r.fail(`${field}.type`, 'is a second "exit"; a level has exactly one');
      else exit = rect;
    }
  }
  if (!spawn) r.fail('layers', 'has no object of type "spawn" (the player start, a point)');
  if (!exit) r.fail('layers', 'has no object of type "exit" (a rectangle)');
  if (!creatureSpawn) r.fail('layers', 'has no object of type "creature" (the creature start, a point)');
  return { file, width, height, solid, spawn, exit, creatureSpawn, ladders };
}

function readSolid(r: Reader, layer: Json, f: string, width: number, height: number): Uint8Array {
  if (layer['encoding'] !== undefined && layer['encoding'] !== 'csv')
    r.fail(
      `${f}.encoding`,
      `must be "csv" (set Tile Layer Format to CSV in Tiled), got ${quote(layer['encoding'])}`,
    );
  if (layer['width'] !== undefined && layer['width'] !== width)
    r.fail(`${f}.width`, `is ${quote(layer['width'])}, expected the map's width ${width}`);
  if (layer['height'] !== undefined && layer['height'] !== height)
    r.fail(`${f}.height`, `is ${quote(layer['height'])}, expected the map's height ${height}`);
  const data = r.array(layer['data'], `${f}.data`);
  if (data.length !== width * height)
    r.fail(`${f}.data`, `has ${data.length} entries, expected width×height = ${width * height}`);
  const solid = new Uint8Array(width * height);
  for (let i = 0; i < data.length; i++) {
    const gid = data[i];
    if (typeof gid !== 'number' || !Number.isInteger(gid) || gid < 0)
      r.fail(`${f}.data[${i}]`, `must be a tile id (a non-negative integer), got ${quote(gid)}`);
    solid[i] = (gid & GID_MASK) !== 0 ? 1 : 0;
  }
  return solid;
}

function readRect(r: Reader, o: Json, field: string, scale: number, width: number, height: number): Rect {
  const rect = {
    x: r.number(o['x'], `${field}.x`) * scale,
    y: r.number(o['y'], `${field}.y`) * scale,
    width: r.number(o['width'], `${field}.width`) * scale,
    height: r.number(o['height'], `${field}.height`) * scale,
  };
  if (!(rect.width > 0)) r.fail(`${field}.width`, `must be > 0 (a rectangle), got ${quote(o['width'])}`);
  if (!(rect.height > 0)) r.fail(`${field}.height`, `must be > 0 (a rectangle), got ${quote(o['height'])}`);
  if (rect.x < 0 || rect.y < 0 || rect.x + rect.width > width || rect.y + rect.height > height)
    r.fail(`${field}.x`, `places the rectangle outside the ${width}×${height} map`);
  return rect;
}

function isSolid(solid: Uint8Array, width: number, height: number, x: number, y: number): boolean {
  const tx = Math.floor(x);
  const ty = Math.floor(y);
  if (tx < 0 || ty < 0 || tx >= width || ty >= height) return true;
  return solid[ty * width + tx] !== 0;
}
