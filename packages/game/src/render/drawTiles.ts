/**
 * Draws the level's stone, back wall, ladders and exit door onto a 2D canvas, in texture pixels: cold grey-blue
 * blocks with a little per-tile variation, bevels where stone meets open air, and hairline cracks. Deterministic:
 * the variation comes from a hash of the tile's coordinates, so the same level always looks the same.
 */

import type { Level } from '../level/Level';
import { RUNG_FIRST, RUNG_SPACING, RUNG_THICKNESS } from '../level/ladderRungs';

/** A 32-bit integer hash of a tile and a salt (a few rounds of xorshift-multiply), in [0, 1). */
function hash(x: number, y: number, salt: number): number {
  let h = (x * 374761393 + y * 668265263 + salt * 2147483647) | 0;
  h = Math.imul(h ^ (h >>> 13), 1274126177);
  h ^= h >>> 16;
  return (h >>> 0) / 4294967296;
}

/** The few canvas calls used, so any 2D context (DOM or offscreen) fits. */
export type Canvas2D = Pick<
  CanvasRenderingContext2D,
  | 'fillStyle'
  | 'strokeStyle'
  | 'lineWidth'
  | 'globalAlpha'
  | 'fillRect'
  | 'strokeRect'
  | 'beginPath'
  | 'moveTo'
  | 'lineTo'
  | 'stroke'
>;

function css(color: number): string {
  return `#${color.toString(16).padStart(6, '0')}`;
}

function rect(g: Canvas2D, x: number, y: number, w: number, h: number, color: number): void {
  g.fillStyle = css(color);
  g.fillRect(x, y, w, h);
}

function shade(base: number, amount: number): number {
  const r = Math.max(0, Math.min(255, ((base >> 16) & 255) + amount));
  const g = Math.max(0, Math.min(255, ((base >> 8) & 255) + amount));
  const b = Math.max(0, Math.min(255, (base & 255) + amount * 1.15));
  return (r << 16) | (g << 8) | Math.round(b);
}

const STONE = 0x4a5566;
const DEEP = 0x343c48;
const BACK = 0x161a20;

/**
 * Draws tiles `[x0, x1) × [y0, y1)` with tile `(x0, y0)` at the origin, `px` pixels per tile.
 *
 * @example
 * const canvas = document.createElement('canvas');
 * canvas.width = canvas.height = 32 * 32;
 * drawTiles(canvas.getContext('2d')!, level, 0, 0, 32, 32, 32);
 */
export function drawTiles(
  g: Canvas2D,
  level: Level,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  px: number,
): void {
  const solid = (x: number, y: number): boolean =>
    x < 0 || y < 0 || x >= level.width || y >= level.height || level.solid[y * level.width + x] !== 0;
  const b = Math.max(1, px / 16); // bevel width
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const sx = (x - x0) * px;
      const sy = (y - y0) * px;
      if (!solid(x, y)) {
        // Back wall: dark masonry courses, offset every other row, so light has something to fall on.
        rect(g, sx, sy, px, px, shade(BACK, Math.round((hash(x, y, 7) - 0.5) * 8)));
        const off = y % 2 === 0 ? 0 : px / 2;
        rect(g, sx, sy, px, 1, 0x12161c);
        rect(g, sx + ((off + px / 4) % px), sy, 1, px, 0x12161c);
        continue;
      }
      const exposed =
        !solid(x - 1, y) ||
        !solid(x + 1, y) ||
        !solid(x, y - 1) ||
        !solid(x, y + 1) ||
        !solid(x - 1, y - 1) ||
        !solid(x + 1, y - 1) ||
        !solid(x - 1, y + 1) ||
        !solid(x + 1, y + 1);
      // Deep rock (no open neighbour) is the same stone, darker: solid masses still read as solid.
      const base = shade(exposed ? STONE : DEEP, Math.round((hash(x, y, 2) - 0.5) * 22));
      rect(g, sx, sy, px, px, base);
      // Speckle: a few darker and lighter grains.
      for (let i = 0; i < 5; i++) {
        const gx = sx + hash(x, y, 10 + i) * (px - 2);
        const gy = sy + hash(x, y, 20 + i) * (px - 2);
        rect(g, gx, gy, 2, 2, shade(base, i % 2 === 0 ? -16 : 12));
      }
      // Bevels toward open air: lit top, shadowed bottom, softer sides.
      if (!solid(x, y - 1)) rect(g, sx, sy, px, b, shade(base, 28));
      if (!solid(x, y + 1)) rect(g, sx, sy + px - b, px, b, shade(base, -26));
      if (!solid(x - 1, y)) rect(g, sx, sy, b, px, shade(base, 10));
      if (!solid(x + 1, y)) rect(g, sx + px - b, sy, b, px, shade(base, -18));
      // Mortar lines between blocks.
      rect(g, sx, sy + px - 1, px, 1, shade(base, -34));
      rect(g, sx + px - 1, sy, 1, px, shade(base, -30));
      // A hairline crack on about a third of the blocks.
      if (hash(x, y, 3) < 0.35) {
        let cx = sx + (0.2 + 0.6 * hash(x, y, 4)) * px;
        let cy = sy + 1;
        g.beginPath();
        g.moveTo(cx, cy);
        for (let k = 0; k < 3; k++) {
          cx += (hash(x, y, 30 + k) - 0.5) * px * 0.5;
          cy += px * (0.15 + 0.2 * hash(x, y, 40 + k));
          g.lineTo(Math.max(sx, Math.min(sx + px, cx)), Math.min(sy + px, cy));
        }
        g.lineWidth = 1;
        g.strokeStyle = css(shade(base, -40));
        g.stroke();
      }
    }
  }
  drawLadders(g, level, x0, y0, x1, y1, px);
  drawExit(g, level, x0, y0, px);
}

function drawLadders(
  g: Canvas2D,
  level: Level,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  px: number,
): void {
  for (const l of level.ladders) {
    if (l.x + l.width < x0 || l.x > x1 || l.y + l.height < y0 || l.y > y1) continue;
    const lx = (l.x - x0) * px;
    const ly = (l.y - y0) * px;
    const w = l.width * px;
    const h = l.height * px;
    const rail = Math.max(2, px * 0.1);
    rect(g, lx + w * 0.18, ly, rail, h, 0x4a3a2a);
    rect(g, lx + w * 0.82 - rail, ly, rail, h, 0x4a3a2a);
    const rung = Math.max(1.6, RUNG_THICKNESS * px);
    for (let ry = ly + px * RUNG_FIRST; ry < ly + h; ry += px * RUNG_SPACING)
      rect(g, lx + w * 0.18, ry, w * 0.64, rung, 0x5a4632);
  }
}

function drawExit(g: Canvas2D, level: Level, x0: number, y0: number, px: number): void {
  const e = level.exit;
  const ex = (e.x - x0) * px;
  const ey = (e.y - y0) * px;
  const w = e.width * px;
  const h = e.height * px;
  rect(g, ex + w * 0.15, ey, w * 0.7, h, 0x0a140e);
  g.lineWidth = Math.max(2, px * 0.12);
  g.strokeStyle = css(0x2f6a46);
  g.strokeRect(ex + w * 0.15, ey, w * 0.7, h);
  rect(g, ex + w * 0.6, ey + h * 0.55, px * 0.12, px * 0.12, 0x6fd39a);
}
