import { expect, test } from '@playwright/test';
import { frames, game, openGame, startGame } from './play';

test('the title screen waits for a click or Space, then the game starts', async ({ page }) => {
  await openGame(page);
  await expect(page.locator('[data-screen="title"]')).toContainText('click or press Space to start');
  await page.screenshot({ path: 'tests/screenshots/title.png' });
  const f0 = (await game(page)).frame;
  await frames(page, 10);
  expect((await game(page)).frame).toBe(f0); // nothing simulates on the title screen
  await page.keyboard.press('Space');
  await page.waitForFunction(() => window.__game!.state === 'playing');
  await expect(page.locator('[data-screen]')).toBeHidden();
  await page.waitForFunction((f) => window.__game!.frame > f + 10, f0);
  expect((await game(page)).grounded).toBe(true); // the Space that started the game did not also jump
});

test('the game pauses when the window loses focus and resumes cleanly when it returns', async ({ page }) => {
  await startGame(page);
  await page.evaluate(() => window.dispatchEvent(new Event('blur')));
  await page.waitForFunction(() => window.__game!.state === 'paused');
  await expect(page.locator('[data-screen="paused"]')).toBeVisible();
  const paused = (await game(page)).frame;
  await frames(page, 30);
  expect((await game(page)).frame).toBe(paused);
  // Focus returns; count the physics steps of the next rendered frame. Without the reset on resume it would run
  // the clamped maximum (6 steps) for the time spent paused; with it, none (its delta starts from that frame).
  const steps = await page.evaluate(
    () =>
      new Promise<number>((resolve) => {
        const f0 = window.__game!.frame;
        window.dispatchEvent(new Event('focus'));
        requestAnimationFrame(() => resolve(window.__game!.frame - f0));
      }),
  );
  expect((await game(page)).state).toBe('playing');
  expect(steps).toBeLessThanOrEqual(1);
});

test('the game pauses when the tab is hidden and resumes when it is shown', async ({ page }) => {
  await startGame(page);
  const setVisibility = (state: 'hidden' | 'visible') =>
    page.evaluate((s) => {
      Object.defineProperty(document, 'visibilityState', { value: s, configurable: true });
      document.dispatchEvent(new Event('visibilitychange'));
    }, state);
  await setVisibility('hidden');
  await page.waitForFunction(() => window.__game!.state === 'paused');
  await page.screenshot({ path: 'tests/screenshots/paused.png' });
  await setVisibility('visible');
  await page.waitForFunction(() => window.__game!.state === 'playing');
});

test('Escape pauses and resumes', async ({ page }) => {
  await startGame(page);
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => window.__game!.state === 'paused');
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => window.__game!.state === 'playing');
});

test('reaching the exit shows the win screen', async ({ page }) => {
  await startGame(page);
  // The exit is in the bottom-left room of level1: x 3–6, y 45–48.
  await page.evaluate(() => window.__game!.teleport(4.5, 48));
  await page.waitForFunction(() => window.__game!.state === 'won');
  await expect(page.locator('[data-screen="won"]')).toContainText('You found the way out');
});

test('a broken level file shows the error screen naming the file, the field and the value', async ({
  page,
}) => {
  const errors: string[] = [];
  page.on('pageerror', (err) => errors.push(err.message));
  await openGame(page, '&level=broken');
  await page.waitForFunction(() => window.__game!.error !== null);
  const screen = page.locator('[data-screen="error"]');
  await expect(screen).toContainText(
    'levels/broken.tmj: layers[0].data has 4999 entries, expected width×height = 5000',
  );
  expect(await screen.textContent()).not.toMatch(/\bat \S+ \(|\.ts:\d+|Error:/); // a message, not a stack trace
  await page.screenshot({ path: 'tests/screenshots/error.png' });
  expect(errors).toEqual([]);
});

test('a missing level file shows the error screen naming the file', async ({ page }) => {
  await openGame(page, '&level=nowhere');
  await page.waitForFunction(() => window.__game!.error !== null);
  await expect(page.locator('[data-screen="error"]')).toContainText('levels/nowhere.tmj');
});
