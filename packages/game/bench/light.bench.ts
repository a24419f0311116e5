/**
 * The flashlight's visibility polygon over the level's merged tile edges: a 90° cone of 12 m from many seeded
 * points inside open cells, as the game computes it once per frame. Goal (issue 6): ≤ 0.3 ms per call, median.
 */
import { existsSync, readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { bytesPerOp, type Report, time } from '../../procanim/bench/harness.ts';
import { mulberry32, type RandomFn } from '../../procanim/src/math/random.ts';
import { mergeTileEdges } from '../src/level/tileEdges.ts';
import { VisibilityPolygon } from '../src/light/visibility.ts';

interface TileMap {
  name: string;
  solid: Uint8Array;
  width: number;
  height: number;
}

const here = dirname(fileURLToPath(import.meta.url));
const levelFile = resolve(here, '../../../public/levels/level1.tmj');

/** The "solid" tile layer of a Tiled map (CSV-style `data` array; any non-zero tile is solid). */
function loadLevel(path: string): TileMap {
  const json = JSON.parse(readFileSync(path, 'utf8')) as {
    width: number;
    height: number;
    layers: { name: string; type: string; data?: number[] }[];
  };
  const layer = json.layers.find((l) => l.type === 'tilelayer' && l.name === 'solid');
  if (!layer?.data) throw new Error(`${path}: no "solid" tile layer with data`);
  return {
    name: 'level1',
    solid: Uint8Array.from(layer.data, (g) => (g !== 0 ? 1 : 0)),
    width: json.width,
    height: json.height,
  };
}

/** A random-walk maze of similar size, for when the level file is missing. */
function generateMaze(width: number, height: number, random: RandomFn): TileMap {
  const solid = new Uint8Array(width * height).fill(1);
  let x = width >> 1;
  let y = height >> 1;
  for (let i = 0; i < width * height * 2; i++) {
    solid[y * width + x] = 0;
    const d = Math.floor(random() * 4);
    x = Math.min(width - 2, Math.max(1, x + (d === 0 ? 1 : d === 1 ? -1 : 0)));
    y = Math.min(height - 2, Math.max(1, y + (d === 2 ? 1 : d === 3 ? -1 : 0)));
  }
  return { name: `maze ${width}×${height}`, solid, width, height };
}

/**
 * The textbook method, as a baseline measured beside ours (Red Blob Games' "2d visibility" ray fan): for every
 * segment endpoint within range, three rays (the endpoint's angle and ±1e-4 rad) plus the cone's sides, each
 * tested against every segment within range; the hits sorted by angle. No grid, no cone culling.
 */
function rayFan(
  coords: Float64Array,
  n: number,
  cone: { x: number; y: number; angle: number; halfWidth: number; range: number },
  out: Float64Array,
  angles: Float64Array,
): number {
  const { x: ox, y: oy, range } = cone;
  let k = 0;
  angles[k++] = -cone.halfWidth;
  angles[k++] = cone.halfWidth;
  for (let i = 0; i < n; i++) {
    for (let e = 0; e < 2; e++) {
      const dx = coords[i * 4 + e * 2]! - ox;
      const dy = coords[i * 4 + e * 2 + 1]! - oy;
      if (dx * dx + dy * dy > range * range) continue;
      let rel = Math.atan2(dy, dx) - cone.angle;
      rel -= Math.round(rel / (2 * Math.PI)) * 2 * Math.PI;
      for (const d of [-1e-4, 0, 1e-4]) if (Math.abs(rel + d) < cone.halfWidth) angles[k++] = rel + d;
    }
  }
  const sorted = angles.subarray(0, k).sort();
  for (let j = 0; j < k; j++) {
    const a = cone.angle + sorted[j]!;
    const rx = Math.cos(a);
    const ry = Math.sin(a);
    let best = range;
    for (let i = 0; i < n; i++) {
      const ax = coords[i * 4]! - ox;
      const ay = coords[i * 4 + 1]! - oy;
      const ex = coords[i * 4 + 2]! - ox - ax;
      const ey = coords[i * 4 + 3]! - oy - ay;
      const den = rx * ey - ry * ex;
      if (den === 0) continue;
      const t = (ax * ey - ay * ex) / den;
      const u = (ax * ry - ay * rx) / den;
      if (t >= 0 && t < best && u >= 0 && u <= 1) best = t;
    }
    out[j * 2] = ox + rx * best;
    out[j * 2 + 1] = oy + ry * best;
  }
  return k;
}

export default function (report: Report): void {
  const random = mulberry32(6);
  const map = existsSync(levelFile) ? loadLevel(levelFile) : generateMaze(100, 50, random);
  const segments = mergeTileEdges(map.solid, map.width, map.height);
  const vis = new VisibilityPolygon(segments);
  const halfWidth = Math.PI / 4;
  const range = 12;
  const out = new Float32Array(vis.maxVertices(halfWidth) * 2);

  // 4096 seeded lights: a random open cell, a random point inside it, a random aim.
  const open: number[] = [];
  for (let i = 0; i < map.solid.length; i++) if (map.solid[i] === 0) open.push(i);
  const inputs = new Float64Array(4096 * 3);
  for (let i = 0; i < 4096; i++) {
    const cell = open[Math.floor(random() * open.length)]!;
    inputs[i * 3] = (cell % map.width) + 0.05 + 0.9 * random();
    inputs[i * 3 + 1] = Math.floor(cell / map.width) + 0.05 + 0.9 * random();
    inputs[i * 3 + 2] = random() * Math.PI * 2;
  }
  let vertices = 0;
  // One cone object updated in place, as the game does each frame.
  const cone = { x: 0, y: 0, angle: 0, halfWidth, range };
  const call = (i: number): void => {
    const k = (i & 4095) * 3;
    cone.x = inputs[k]!;
    cone.y = inputs[k + 1]!;
    cone.angle = inputs[k + 2]!;
    vertices += vis.compute(out, cone);
  };

  const coords = Float64Array.from(segments.flatMap((s) => [s.ax, s.ay, s.bx, s.by]));
  const fanOut = new Float64Array(segments.length * 12 + 8);
  const fanAngles = new Float64Array(segments.length * 6 + 4);
  const peer = (i: number): void => {
    const k = (i & 4095) * 3;
    cone.x = inputs[k]!;
    cone.y = inputs[k + 1]!;
    cone.angle = inputs[k + 2]!;
    rayFan(coords, segments.length, cone, fanOut, fanAngles);
  };

  const label = `light/visibility 90° 12 m, ${map.name} (${segments.length} segments)`;
  // Ours and the baseline in alternating short samples, so that both see the same load on a shared machine.
  time(call, { unit: 'ms', runs: 5 });
  time(peer, { unit: 'ms', runs: 5 });
  const ours: number[] = [];
  const theirs: number[] = [];
  for (let r = 0; r < 61; r++) {
    ours.push(...time(call, { unit: 'ms', runs: 1, opsPerRun: 256, warmup: 0 }));
    theirs.push(...time(peer, { unit: 'ms', runs: 1, opsPerRun: 256, warmup: 0 }));
  }
  report.add(label, 'ms/call', ours, {
    goal: '≤ 0.3 ms',
    met: (m) => m <= 0.3,
    peer: 'textbook ray fan',
    peerSamples: theirs,
  });
  vertices = 0;
  const calls = 4096;
  for (let i = 0; i < calls; i++) call(i);
  report.add(`${label}, vertices`, 'vertices/call', [vertices / calls]);
  report.add(`${label}, allocation`, 'bytes/op', [bytesPerOp(call)]);

  // The full circle (the player's own glow, were it occluded) as a worst case for the same level.
  const circle = { x: 0, y: 0, angle: 0, halfWidth: Math.PI, range };
  const full = (i: number): void => {
    const k = (i & 4095) * 3;
    circle.x = inputs[k]!;
    circle.y = inputs[k + 1]!;
    circle.angle = inputs[k + 2]!;
    vis.compute(out, circle);
  };
  report.add(`light/visibility 360° 12 m, ${map.name}`, 'ms/call', time(full, { unit: 'ms', runs: 31 }));
}
