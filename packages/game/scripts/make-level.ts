/**
 * Writes `public/levels/level1.tmj` (a Tiled map with an embedded one-tile tileset), its tileset image
 * `public/levels/stone.png`, and `public/levels/broken.tmj` (the same map with one tile missing, for the error
 * screen's end-to-end test), from the hand-drawn map below.
 *
 * Run: `npx tsx packages/game/scripts/make-level.ts`. The `.tmj` is the product: after this first draft, edit it
 * in Tiled (or edit the drawing here and run the script again, which overwrites the file).
 *
 * Legend: `#` solid stone, `.` open, `H` ladder (a vertical run becomes one ladder rectangle; draw it through the
 * hole in the floor above, up to that floor's surface), `P` player spawn (feet on the tile below), `C` creature
 * spawn, `X` exit (the cells' bounding box).
 */
import { writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { deflateSync } from 'node:zlib';

/** Pixels per tile in the file; the game converts with it (1 tile = 1 m). */
const TILE = 32;

// Four floors. Top: the spawn room, a tall hall with ledges, a room with a pit, a far room with a ladder down.
// Second: a pit landing, side rooms that lead nowhere, the long way west to the ladder down. Third: a trap drop
// into a dead-end pit, a hall of ledges, a wide cave. Bottom: the way back west under everything to the exit.
const MAP = `
####################################################################################################
####################################################################################################
################..................##################################################################
################..................#####################################.................###.......##
################..................####.......................##########.................###.......##
#..........#####...........#####..####.......................##########.................###.......##
#..........#####..................####..................................................###.......##
#..........#####..................####..................................#####.....................##
#..........#####....######........................................................................##
#.................................................................................................##
#...................................................###......##########.............###...........##
#...P...........###.................................###......##########.............###...........##
###############################################...######H###################################H#######
###############################################...######H###################################H#######
###############################################...######H#########.............#############H#######
########............###########################...######H#########.............#####....##..H.....##
########............####################................H..#######.............#####....##..H.....##
########............####################................H..#######.............#####....##..H.....##
#...................####################................H..#######.............#####........H.....##
#...................####################................H...................................H.....##
#.......................................................H...................................H.....##
#.......................................................H...................................H.....##
####........................##..........................H.............###...................H.....##
####........................##..........................H.............###...................H.....##
##########H#########################################################################################
##########H#########################################################################################
##########H#########################################################################################
##########H#########################........####........############################################
####......H........#################........####........#########.....................##..........##
####......H........#################............######..#########.....................##..........##
####......H........#################..................................................##..........##
##...####.H........#################....#######...................................................##
##........H.......................................................................................##
#.........H............................#..........................................................##
#.........H...........................##..................................###.....................##
#.........H..........................###................#####.............###...C.................##
#################################..#H##########################################################H####
#################################..#H##########################################################H####
#################################..#H##########################################################H####
#########################.....#.....H.##############################################...........H..##
#########################.....#.....H.##############################################...........H..##
##..............#########.....#.....H.##############################################...........H..##
##..............#########.....#.....H.##############################################...........H..##
##..............#########.....##########..........................##...........................H..##
##................................................................##...........................H..##
##.XXX.........................................................................................H..##
##.XXX....###.......##.................................####....................................H..##
##.XXX....###.......####...............................####....................................H..##
####################################################################################################
####################################################################################################
`;

interface TiledObject {
  id: number;
  name: string;
  type: string;
  x: number;
  y: number;
  width: number;
  height: number;
  rotation: 0;
  visible: true;
  point?: true;
}

function parseDrawing(drawing: string): string[] {
  const rows = drawing.split('\n').filter((r) => r.length > 0);
  const width = rows[0]?.length ?? 0;
  rows.forEach((r, i) => {
    if (r.length !== width) throw new Error(`map row ${i} has ${r.length} characters, expected ${width}`);
    const bad = /[^#.HPCX]/.exec(r);
    if (bad) throw new Error(`map row ${i} column ${bad.index}: unknown character ${JSON.stringify(bad[0])}`);
  });
  return rows;
}

function buildMap(rows: string[]): object {
  const height = rows.length;
  const width = rows[0]!.length;
  const data: number[] = [];
  const objects: TiledObject[] = [];
  let id = 1;
  const add = (o: Omit<TiledObject, 'id' | 'rotation' | 'visible'>): void => {
    objects.push({ id: id++, rotation: 0, visible: true, ...o });
  };
  let exit: { x0: number; y0: number; x1: number; y1: number } | undefined;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const c = rows[y]![x]!;
      data.push(c === '#' ? 1 : 0);
      if (c === 'P' || c === 'C') {
        const spawn = c === 'P';
        const p = { x: (x + 0.5) * TILE, y: (y + 1) * TILE, width: 0, height: 0, point: true as const };
        add({ name: spawn ? 'player' : 'creature', type: spawn ? 'spawn' : 'creature', ...p });
      }
      if (c === 'X') {
        exit ??= { x0: x, y0: y, x1: x, y1: y };
        exit = {
          x0: Math.min(exit.x0, x),
          y0: Math.min(exit.y0, y),
          x1: Math.max(exit.x1, x),
          y1: Math.max(exit.y1, y),
        };
      }
      // A ladder starts where the cell above is not a ladder; it runs down while cells are ladders.
      if (c === 'H' && rows[y - 1]?.[x] !== 'H') {
        let y1 = y;
        while (rows[y1 + 1]?.[x] === 'H') y1++;
        add({
          name: `ladder ${x},${y}`,
          type: 'ladder',
          x: x * TILE,
          y: y * TILE,
          width: TILE,
          height: (y1 - y + 1) * TILE,
        });
      }
    }
  }
  if (!exit) throw new Error('the map has no exit (X)');
  add({
    name: 'exit',
    type: 'exit',
    x: exit.x0 * TILE,
    y: exit.y0 * TILE,
    width: (exit.x1 - exit.x0 + 1) * TILE,
    height: (exit.y1 - exit.y0 + 1) * TILE,
  });
  return {
    type: 'map',
    version: '1.10',
    tiledversion: '1.10.2',
    orientation: 'orthogonal',
    renderorder: 'right-down',
    width,
    height,
    tilewidth: TILE,
    tileheight: TILE,
    infinite: false,
    nextlayerid: 3,
    nextobjectid: id,
    compressionlevel: -1,
    tilesets: [
      {
        firstgid: 1,
        name: 'stone',
        tilewidth: TILE,
        tileheight: TILE,
        tilecount: 1,
        columns: 1,
        margin: 0,
        spacing: 0,
        image: 'stone.png',
        imagewidth: TILE,
        imageheight: TILE,
      },
    ],
    layers: [
      { id: 1, name: 'solid', type: 'tilelayer', x: 0, y: 0, width, height, opacity: 1, visible: true, data },
      {
        id: 2,
        name: 'objects',
        type: 'objectgroup',
        x: 0,
        y: 0,
        opacity: 1,
        visible: true,
        draworder: 'topdown',
        objects,
      },
    ],
  };
}

/** Minimal PNG encoder (RGBA, 8 bits): the tileset image Tiled shows for the stone tile. */
function encodePng(w: number, h: number, rgba: Uint8Array): Buffer {
  const crcTable = new Uint32Array(256).map((_, n) => {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    return c >>> 0;
  });
  const crc = (buf: Buffer): number => {
    let c = 0xffffffff;
    for (const b of buf) c = crcTable[(c ^ b) & 0xff]! ^ (c >>> 8);
    return (c ^ 0xffffffff) >>> 0;
  };
  const chunk = (type: string, body: Buffer): Buffer => {
    const len = Buffer.alloc(4);
    len.writeUInt32BE(body.length);
    const tb = Buffer.concat([Buffer.from(type, 'ascii'), body]);
    const c = Buffer.alloc(4);
    c.writeUInt32BE(crc(tb));
    return Buffer.concat([len, tb, c]);
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(w, 0);
  ihdr.writeUInt32BE(h, 4);
  ihdr[8] = 8;
  ihdr[9] = 6;
  const raw = Buffer.alloc((w * 4 + 1) * h);
  for (let y = 0; y < h; y++) Buffer.from(rgba.buffer, y * w * 4, w * 4).copy(raw, y * (w * 4 + 1) + 1);
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', ihdr),
    chunk('IDAT', deflateSync(raw)),
    chunk('IEND', Buffer.alloc(0)),
  ]);
}

function stoneTile(): Uint8Array {
  const px = new Uint8Array(TILE * TILE * 4);
  for (let y = 0; y < TILE; y++) {
    for (let x = 0; x < TILE; x++) {
      const edge = x === 0 || y === 0 || x === TILE - 1 || y === TILE - 1;
      const n = ((x * 7 + y * 13) % 5) * 3;
      const i = (y * TILE + x) * 4;
      px[i] = edge ? 40 : 62 + n;
      px[i + 1] = edge ? 46 : 70 + n;
      px[i + 2] = edge ? 58 : 86 + n;
      px[i + 3] = 255;
    }
  }
  return px;
}

const out = resolve(dirname(fileURLToPath(import.meta.url)), '../../../public/levels');
const map = buildMap(parseDrawing(MAP)) as { layers: { data?: number[] }[] };
writeFileSync(resolve(out, 'level1.tmj'), `${JSON.stringify(map)}\n`);
writeFileSync(resolve(out, 'stone.png'), encodePng(TILE, TILE, stoneTile()));
// broken.tmj: one tile short, which the loader must report by field and count.
const broken = structuredClone(map);
broken.layers[0]!.data!.pop();
writeFileSync(resolve(out, 'broken.tmj'), `${JSON.stringify(broken)}\n`);
console.log(`wrote level1.tmj, broken.tmj and stone.png to ${out}`);
