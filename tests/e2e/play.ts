/**
 * Helpers for the end-to-end tests: open the built game on the canvas renderer with a fixed seed, start it, and
 * wait on `window.__game` rather than on the clock.
 */
import type { Page } from '@playwright/test';

/** Opens the game (title screen), waiting until it is ready. */
export async function openGame(page: Page, query = ''): Promise<void> {
  await page.goto(`/?renderer=canvas&seed=7${query}`);
  await page.waitForFunction(() => window.__game?.ready === true);
}

/** Opens and starts the game, and waits until the player stands on the floor. */
export async function startGame(page: Page): Promise<void> {
  await openGame(page);
  await page.evaluate(() => window.__game!.start());
  await page.waitForFunction(() => window.__game!.state === 'playing' && window.__game!.grounded);
}

/** Waits for `n` rendered frames (animation frames), however long they take. */
export async function frames(page: Page, n: number): Promise<void> {
  await page.evaluate(
    (count) =>
      new Promise<void>((resolve) => {
        let left = count;
        const next = (): void => {
          if (--left <= 0) resolve();
          else requestAnimationFrame(next);
        };
        requestAnimationFrame(next);
      }),
    n,
  );
}

/** The game's test interface, read in the page. */
export function game(page: Page) {
  return page.evaluate(() => {
    const g = window.__game!;
    return { ...g, player: { ...g.player }, updateMs: g.updateMs };
  });
}
