import { expect, type Page, test } from '@playwright/test';
import { frames, game, startGame } from './play';

/** A screenshot of the 5 m × 4 m around the player (the figure is about 1.5 m tall). */
async function shootPlayer(page: Page, path: string): Promise<void> {
  const g = await game(page);
  const a = await page.evaluate(
    ([x, y]) => window.__game!.toScreen(x!, y!),
    [g.player.x - 2.5, g.player.y - 2],
  );
  const b = await page.evaluate(
    ([x, y]) => window.__game!.toScreen(x!, y!),
    [g.player.x + 2.5, g.player.y + 2],
  );
  await page.screenshot({ path, clip: { x: a.x, y: a.y, width: b.x - a.x, height: b.y - a.y } });
}

/** Aims the mouse at a point given in metres from the player's centre. */
async function aimAt(page: Page, dx: number, dy: number): Promise<void> {
  const g = await game(page);
  const p = await page.evaluate(
    ([x, y]) => window.__game!.toScreen(x!, y!),
    [g.player.x + dx, g.player.y + dy],
  );
  await page.mouse.move(p.x, p.y);
}

test.describe('the player rig, close up', () => {
  // Twice the pixels, so a screenshot clipped to the player shows the rig's shapes.
  test.use({ deviceScaleFactor: 2 });
  test.beforeEach(async ({ page }) => {
    await startGame(page);
  });

  test('standing still, both feet are on the floor: no floating, no sinking', async ({ page }) => {
    await aimAt(page, 4, -1);
    await frames(page, 40);
    const g = await game(page);
    const floor = g.player.feetY;
    expect(Math.abs(floor - Math.round(floor))).toBeLessThan(0.02);
    expect(g.feet).toHaveLength(2);
    for (const foot of g.feet) {
      expect(foot.planted).toBe(true);
      expect(Math.abs(foot.y - floor)).toBeLessThan(0.02);
      expect(Math.abs(foot.x - g.player.x)).toBeLessThan(0.3);
    }
    await shootPlayer(page, 'tests/screenshots/rig-stand.png');
    await aimAt(page, -4, 1);
    await frames(page, 40);
    for (const foot of (await game(page)).feet) expect(Math.abs(foot.y - floor)).toBeLessThan(0.02);
    await shootPlayer(page, 'tests/screenshots/rig-stand-left.png');
  });

  test('on a ladder the figure holds on with hands and feet (screenshot)', async ({ page }) => {
    const ladder = (await game(page)).ladders[0]!;
    await page.evaluate(
      ([x, y]) => window.__game!.teleport(x!, y!),
      [ladder.x + ladder.width / 2, ladder.y + ladder.height],
    );
    await page.waitForFunction(() => window.__game!.grounded);
    await aimAt(page, 3, -2);
    await page.keyboard.down('KeyW');
    await page.waitForFunction(() => window.__game!.onLadder);
    // Halfway up: stop between two floors.
    await page.waitForFunction((y) => window.__game!.player.feetY < y - 2.5, ladder.y + ladder.height);
    await page.keyboard.up('KeyW');
    await frames(page, 20);
    const g = await game(page);
    expect(g.onLadder).toBe(true);
    for (const foot of g.feet) expect(foot.planted).toBe(true);
    await shootPlayer(page, 'tests/screenshots/rig-ladder.png');
  });
});

test.describe('the player rig, walking', () => {
  test.beforeEach(async ({ page }) => {
    await startGame(page);
  });

  test('walking, the feet take turns: never both in the air, each lifting and landing again', async ({
    page,
  }) => {
    await aimAt(page, 4, 0);
    await page.keyboard.down('KeyD');
    await page.waitForFunction(() => window.__game!.player.vx > 3);
    // Sample the feet every rendered frame for 60 frames, in the page (the spawn's floor is 11 m long).
    const samples = await page.evaluate(
      () =>
        new Promise<{ near: boolean; far: boolean; grounded: boolean; vx: number }[]>((resolve) => {
          const out: { near: boolean; far: boolean; grounded: boolean; vx: number }[] = [];
          const next = (): void => {
            const g = window.__game!;
            out.push({
              near: g.feet[0]!.planted,
              far: g.feet[1]!.planted,
              grounded: g.grounded,
              vx: g.player.vx,
            });
            if (out.length < 60) requestAnimationFrame(next);
            else resolve(out);
          };
          requestAnimationFrame(next);
        }),
    );
    await shootPlayer(page, 'tests/screenshots/rig-walk.png');
    await page.keyboard.up('KeyD');
    const walking = samples.filter((s) => s.grounded && s.vx > 3);
    const trace = JSON.stringify(samples);
    // However slow the headless frames are, the 11 m run spans a dozen of them.
    expect(walking.length, trace).toBeGreaterThan(12);
    expect(
      walking.filter((s) => !s.near && !s.far),
      trace,
    ).toEqual([]);
    const lifts = (key: 'near' | 'far'): number => {
      let n = 0;
      for (let i = 1; i < walking.length; i++) if (walking[i - 1]![key] && !walking[i]![key]) n++;
      return n;
    };
    expect(lifts('near'), trace).toBeGreaterThanOrEqual(2);
    expect(lifts('far'), trace).toBeGreaterThanOrEqual(2);
  });
});
