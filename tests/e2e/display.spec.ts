import { expect, test } from '@playwright/test';
import { frames, game, startGame } from './play';

test.describe('on a HiDPI screen', () => {
  test.use({ deviceScaleFactor: 2, viewport: { width: 960, height: 540 } });

  test('the canvas has twice the pixels of its CSS size, and follows the window when it is resized', async ({
    page,
  }) => {
    await startGame(page);
    const size = () =>
      page.evaluate(() => {
        const c = document.querySelector('canvas')!;
        return { w: c.width, h: c.height, cssW: c.clientWidth, cssH: c.clientHeight };
      });
    expect(await size()).toEqual({ w: 1920, h: 1080, cssW: 960, cssH: 540 });
    await page.setViewportSize({ width: 700, height: 800 });
    await page.waitForFunction(() => document.querySelector('canvas')!.clientWidth === 700);
    await frames(page, 5);
    expect(await size()).toEqual({ w: 1400, h: 1600, cssW: 700, cssH: 800 });
    // The player is still on screen, and the camera still shows only the map: its top-left corner is never
    // right of or below the screen's.
    const g = await game(page);
    const p = await page.evaluate(([x, y]) => window.__game!.toScreen(x!, y!), [g.player.x, g.player.y]);
    expect(p.x).toBeGreaterThan(0);
    expect(p.x).toBeLessThan(700);
    expect(p.y).toBeGreaterThan(0);
    expect(p.y).toBeLessThan(800);
    const origin = await page.evaluate(() => window.__game!.toScreen(0, 0));
    expect(origin.x).toBeLessThanOrEqual(0.01);
    expect(origin.y).toBeLessThanOrEqual(0.01);
    // The darkness covers the whole resized screen: the bottom band, below the floor and out of the beam and the
    // glow, is dark everywhere, not bare stone (a lightmap that kept its old size would leave the tiles there
    // at full brightness).
    const brightness = await page.evaluate(() => {
      const c = document.querySelector('canvas')!;
      const ctx = c.getContext('2d')!; // the canvas renderer draws into a 2D canvas
      const k = c.width / c.clientWidth;
      const out: number[] = [];
      for (const y of [700, 790])
        for (let x = 10; x < 700; x += 60) {
          const d = ctx.getImageData(Math.round(x * k) - 4, Math.round(y * k) - 4, 8, 8).data;
          let sum = 0;
          for (let i = 0; i < d.length; i += 4) sum += (d[i]! + d[i + 1]! + d[i + 2]!) / 3;
          out.push(sum / (d.length / 4));
        }
      return out;
    });
    for (const b of brightness) expect(b).toBeLessThan(30);
    await page.screenshot({ path: 'tests/screenshots/resized-hidpi.png' });
  });
});
