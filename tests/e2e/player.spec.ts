import { expect, test } from '@playwright/test';
import { frames, game, startGame } from './play';

test.describe('the player', () => {
  test.beforeEach(async ({ page }) => {
    await startGame(page);
  });

  test('holding D moves the player right; releasing it stops them', async ({ page }) => {
    const x0 = (await game(page)).player.x;
    await page.keyboard.down('KeyD');
    await page.waitForFunction((x) => window.__game!.player.x > x + 2, x0);
    expect((await game(page)).player.vx).toBeGreaterThan(3);
    await page.keyboard.up('KeyD');
    await page.waitForFunction(() => window.__game!.player.vx === 0);
    await page.screenshot({ path: 'tests/screenshots/walk.png' });
  });

  test('the right arrow moves right and the left arrow moves left', async ({ page }) => {
    const x0 = (await game(page)).player.x;
    await page.keyboard.down('ArrowRight');
    await page.waitForFunction((x) => window.__game!.player.x > x + 1, x0);
    await page.keyboard.up('ArrowRight');
    const x1 = (await game(page)).player.x;
    await page.keyboard.down('ArrowLeft');
    await page.waitForFunction((x) => window.__game!.player.x < x - 1, x1);
    await page.keyboard.up('ArrowLeft');
  });

  test('Space makes the player leave the ground, rise, and land on the floor again', async ({ page }) => {
    const start = await game(page);
    await page.keyboard.down('Space');
    await page.waitForFunction(() => !window.__game!.grounded);
    await page.waitForFunction((y) => window.__game!.player.feetY < y - 1.5, start.player.feetY);
    await page.keyboard.up('Space');
    // The foot rays report ground a few centimetres before contact; landed means grounded and at rest.
    await page.waitForFunction(() => window.__game!.grounded && Math.abs(window.__game!.player.vy) < 1e-3);
    const end = await game(page);
    // Landed on the same floor, feet at its surface (no floating, no sinking).
    expect(Math.abs(end.player.feetY - start.player.feetY)).toBeLessThan(0.02);
    expect(Math.abs(end.player.feetY - Math.round(end.player.feetY))).toBeLessThan(0.02);
  });

  test('on a ladder, W moves the player up with gravity off; at rest they hang there', async ({ page }) => {
    const ladder = (await game(page)).ladders[0]!;
    const bottom = ladder.y + ladder.height;
    await page.evaluate(([x, y]) => window.__game!.teleport(x!, y!), [ladder.x + ladder.width / 2, bottom]);
    await page.waitForFunction(() => window.__game!.grounded);
    await page.keyboard.down('KeyW');
    await page.waitForFunction(() => window.__game!.onLadder);
    await page.waitForFunction((y) => window.__game!.player.feetY < y - 3, bottom);
    await page.keyboard.up('KeyW');
    const held = (await game(page)).player.feetY;
    await frames(page, 20);
    const after = await game(page);
    expect(after.onLadder).toBe(true);
    expect(Math.abs(after.player.feetY - held)).toBeLessThan(0.05);
    await page.screenshot({ path: 'tests/screenshots/ladder.png' });
    // Climb to the top: the player steps off onto the floor above.
    await page.keyboard.down('KeyW');
    await page.waitForFunction(() => !window.__game!.onLadder && window.__game!.grounded);
    await page.keyboard.up('KeyW');
    expect(Math.abs((await game(page)).player.feetY - ladder.y)).toBeLessThan(0.05);
  });

  test('moving the mouse turns the flashlight toward it', async ({ page }) => {
    const toScreen = (x: number, y: number) =>
      page.evaluate(([a, b]) => window.__game!.toScreen(a!, b!), [x, y]);
    const g = await game(page);
    const right = await toScreen(g.player.x + 4, g.player.y);
    await page.mouse.move(right.x, right.y);
    await page.waitForFunction(() => Math.abs(window.__game!.flashlightAngle) < 0.3);
    const up = await toScreen(g.player.x - 3, g.player.y - 4);
    await page.mouse.move(up.x, up.y);
    // Up and to the left: y down, so the angle is between −π and −π/2.
    await page.waitForFunction(() => {
      const a = window.__game!.flashlightAngle;
      return a < -Math.PI / 2 && a > -Math.PI;
    });
    await page.screenshot({ path: 'tests/screenshots/aim.png' });
  });

  test("reports the game's own update time per frame (physics, animation, light)", async ({ page }) => {
    await page.keyboard.down('KeyD');
    await frames(page, 240);
    await page.keyboard.up('KeyD');
    const { updateMs } = await game(page);
    expect(updateMs.frames).toBeGreaterThan(100);
    expect(Number.isFinite(updateMs.p95)).toBe(true);
    expect(updateMs.p95).toBeGreaterThanOrEqual(updateMs.avg * 0.5);
    console.log(
      `update time per frame over ${updateMs.frames} frames: avg ${updateMs.avg.toFixed(3)} ms, p95 ${updateMs.p95.toFixed(3)} ms`,
    );
  });
});
