import { expect, test } from '@playwright/test';

test('the built game loads, creates its canvas and reports it is running, with no console errors', async ({
  page,
}) => {
  const errors: string[] = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') errors.push(msg.text());
  });
  page.on('pageerror', (err) => errors.push(err.message));

  await page.goto('/?renderer=canvas');
  await page.waitForFunction(() => window.__game?.ready === true);
  await expect(page.locator('canvas')).toHaveCount(1);
  const box = await page.locator('canvas').boundingBox();
  expect(box?.width).toBeGreaterThan(0);
  expect(box?.height).toBeGreaterThan(0);
  expect(await page.evaluate(() => window.__game?.renderer)).toBe('canvas');
  expect(errors).toEqual([]);
});
