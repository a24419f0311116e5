import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect, type Page, test } from '@playwright/test';
import { frames, startGame } from './play';

/**
 * The flashlight in the built game (canvas renderer, seed 1): the beam lights what it points at, not what is
 * behind a wall nor what lies outside the cone, follows the mouse, and the exit glows green.
 */

interface Spot {
  /** Where the soles stand, m. */
  stand: { x: number; y: number };
  /** Sample points, m: lit air before the wall, behind the wall on the beam's axis, and behind the player. */
  inside: { x: number; y: number };
  behind: { x: number; y: number };
  outside: { x: number; y: number };
}

const here = dirname(fileURLToPath(import.meta.url));
const tmj = JSON.parse(readFileSync(resolve(here, '../../public/levels/level1.tmj'), 'utf8')) as {
  width: number;
  height: number;
  tilewidth: number;
  layers: {
    name: string;
    type: string;
    data?: number[];
    objects?: { type?: string; x: number; y: number; width?: number; height?: number }[];
  }[];
};

/**
 * Finds, in the level itself, a floor with clear air to a wall 3–6 m to the right at hand height, open space
 * behind that wall, and open space 4–7 m behind the player: so the test follows edits to the level.
 */
function findSpot(): Spot {
  const { width: w, height: h } = tmj;
  const data = tmj.layers.find((l) => l.name === 'solid')!.data!;
  const solid = (x: number, y: number) => x < 0 || y < 0 || x >= w || y >= h || data[y * w + x] !== 0;
  const open = (x: number, y0: number, y1: number) => {
    for (let y = y0; y <= y1; y++) if (solid(x, y)) return false;
    return true;
  };
  const exits = tmj.layers
    .flatMap((l) => l.objects ?? [])
    .filter((o) => o.type === 'exit')
    .map((o) => ({ x: o.x / tmj.tilewidth, y: o.y / tmj.tilewidth }));
  const farFromExit = (x: number, y: number) => exits.every((e) => Math.hypot(e.x - x, e.y - y) > 8);
  for (let fy = 4; fy < h; fy++) {
    for (let cx = 8; cx < w - 12; cx++) {
      if (!solid(cx, fy) || !open(cx, fy - 3, fy - 1)) continue;
      for (let d = 3; d <= 6; d++) {
        const wx = cx + d;
        if (!solid(wx, fy - 2) || !solid(wx, fy - 1)) continue;
        let clear = true;
        for (let x = cx + 1; x < wx; x++) clear &&= open(x, fy - 3, fy - 1) && solid(x, fy);
        if (!clear) break;
        let bx = wx + 1;
        while (bx < cx + 9 && !open(bx, fy - 2, fy - 1)) bx++;
        const back = [4, 5, 6, 7].find((k) => open(cx - k, fy - 2, fy - 1));
        if (bx >= cx + 9 || back === undefined || !farFromExit(cx, fy)) break;
        return {
          stand: { x: cx + 0.5, y: fy },
          inside: { x: cx + 2.5, y: fy - 1.5 },
          behind: { x: bx + 0.5, y: fy - 1.5 },
          outside: { x: cx - back + 0.5, y: fy - 1.5 },
        };
      }
    }
  }
  throw new Error(
    'level1.tmj has no floor with a wall 3–6 m ahead, open space behind it and behind the player',
  );
}

/** Mean red, green and blue (0–255) of the `size`×`size` canvas pixels around each world point. */
function meanRgb(page: Page, points: { x: number; y: number }[], size: number): Promise<number[][]> {
  return page.evaluate(
    ({ pts, n }) => {
      const canvas = document.querySelector('canvas')!;
      const copy = document.createElement('canvas');
      copy.width = canvas.width;
      copy.height = canvas.height;
      const ctx = copy.getContext('2d')!;
      ctx.drawImage(canvas, 0, 0);
      const k = canvas.width / canvas.getBoundingClientRect().width; // device pixels per CSS pixel
      const half = Math.floor(n / 2);
      return pts.map((p) => {
        const s = window.__game!.toScreen(p.x, p.y);
        const d = ctx.getImageData(Math.round(s.x * k) - half, Math.round(s.y * k) - half, n, n).data;
        const sum = [0, 0, 0];
        for (let i = 0; i < d.length; i += 4) for (let c = 0; c < 3; c++) sum[c]! += d[i + c]!;
        return sum.map((v) => v / (n * n));
      });
    },
    { pts: points, n: size },
  );
}

/** Mean luminance (0–255, Rec. 709 weights) of the 5×5 canvas pixels around each world point. */
async function luminance(page: Page, points: { x: number; y: number }[]): Promise<number[]> {
  const rgb = await meanRgb(page, points, 5);
  return rgb.map(([r, g, b]) => 0.2126 * r! + 0.7152 * g! + 0.0722 * b!);
}

/** Moves the mouse onto world point `p` and waits until the beam has turned toward it. */
async function aimAt(page: Page, p: { x: number; y: number }): Promise<void> {
  const s = await page.evaluate((q) => window.__game!.toScreen(q.x, q.y), p);
  await page.mouse.move(s.x, s.y);
  await frames(page, 10);
}

test.describe('the flashlight', () => {
  const spot = findSpot();

  test.beforeEach(async ({ page }) => {
    await startGame(page);
    await page.evaluate((s) => window.__game!.teleport(s.x, s.y), spot.stand);
    await page.waitForFunction(() => window.__game!.grounded);
    // Let the camera settle on the new place.
    await frames(page, 90);
  });

  test('lights the air in the cone, but not what is behind a wall or outside the cone', async ({ page }) => {
    await aimAt(page, spot.behind);
    const angle = await page.evaluate(() => window.__game!.flashlightAngle);
    expect(Math.abs(angle)).toBeLessThan(0.5); // aimed right, along the floor
    const [inside, behind, outside] = await luminance(page, [spot.inside, spot.behind, spot.outside]);
    await page.screenshot({ path: 'tests/screenshots/light-cone.png' });
    const dark = Math.max(behind!, outside!);
    expect(inside!, `inside ${inside}, behind ${behind}, outside ${outside}`).toBeGreaterThan(4 * dark);
    expect(inside! - dark).toBeGreaterThan(25);
  });

  test('turns with the mouse: aimed back, the beam lights behind the player and leaves the front dark', async ({
    page,
  }) => {
    await aimAt(page, spot.behind);
    const [front0] = await luminance(page, [spot.inside]);
    await aimAt(page, spot.outside);
    const angle = await page.evaluate(() => window.__game!.flashlightAngle);
    expect(Math.abs(angle)).toBeGreaterThan(Math.PI - 0.5); // aimed left
    const [front1, back1] = await luminance(page, [spot.inside, spot.outside]);
    await page.screenshot({ path: 'tests/screenshots/light-back.png' });
    expect(back1!, `back ${back1}, front ${front1}`).toBeGreaterThan(2 * front1!);
    expect(front0! - front1!).toBeGreaterThan(20);
  });

  test('the exit gives off a faint green light', async ({ page }) => {
    const exit = tmj.layers.flatMap((l) => l.objects ?? []).find((o) => o.type === 'exit')!;
    // Exits are rectangles standing on a floor; stand 6 m to the right of the exit, beam aimed away from it.
    const ex = exit.x / tmj.tilewidth;
    const ey = exit.y / tmj.tilewidth;
    const floor = ey + (exit.height ?? 0) / tmj.tilewidth;
    await page.evaluate((p) => window.__game!.teleport(p.x, p.y), { x: ex + 6, y: floor });
    await page.waitForFunction(() => window.__game!.grounded);
    await frames(page, 90);
    await aimAt(page, { x: ex + 14, y: ey });
    const [rgb] = await meanRgb(page, [{ x: ex + 0.4, y: ey + 1.2 }], 16);
    await page.screenshot({ path: 'tests/screenshots/light-exit.png' });
    const [r, g, b] = rgb as [number, number, number];
    expect(g, `exit rgb ${rgb!.map((v) => v.toFixed(1)).join(', ')}`).toBeGreaterThan(1.3 * Math.max(r, b));
  });
});

test.describe('the flashlight after a window resize, on a HiDPI screen', () => {
  test.use({ deviceScaleFactor: 2 });
  const spot = findSpot();

  test('still lines up with the world: the cone lit, behind the wall and outside the cone dark', async ({
    page,
  }) => {
    await startGame(page);
    await page.evaluate((s) => window.__game!.teleport(s.x, s.y), spot.stand);
    await page.waitForFunction(() => window.__game!.grounded);
    await frames(page, 30);
    await page.setViewportSize({ width: 900, height: 560 });
    await frames(page, 90);
    await aimAt(page, spot.behind);
    const [inside, behind, outside] = await luminance(page, [spot.inside, spot.behind, spot.outside]);
    await page.screenshot({ path: 'tests/screenshots/light-resized.png' });
    const dark = Math.max(behind!, outside!);
    expect(inside!, `inside ${inside}, behind ${behind}, outside ${outside}`).toBeGreaterThan(4 * dark);
    expect(inside! - dark).toBeGreaterThan(25);
  });
});
