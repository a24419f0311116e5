/**
 * Finds a Chromium for Playwright without downloading one: `PLAYWRIGHT_CHROMIUM_PATH` (or `CHROMIUM_PATH`) if
 * set, else Playwright's own browser if installed, else Debian's `/usr/bin/chromium`.
 */
import { existsSync } from 'node:fs';
import { chromium } from '@playwright/test';

export function findChromium(): string | undefined {
  const fromEnv = process.env.PLAYWRIGHT_CHROMIUM_PATH ?? process.env.CHROMIUM_PATH;
  if (fromEnv) {
    if (!existsSync(fromEnv))
      throw new Error(`PLAYWRIGHT_CHROMIUM_PATH points at ${fromEnv}, which does not exist`);
    return fromEnv;
  }
  let own: string | undefined;
  try {
    own = chromium.executablePath();
  } catch {
    own = undefined;
  }
  if (own && existsSync(own)) return undefined; // Playwright uses its own browser by default.
  for (const path of ['/usr/bin/chromium', '/usr/bin/chromium-browser']) if (existsSync(path)) return path;
  throw new Error(
    "No Chromium found for the end-to-end tests. Install one with `npx playwright install chromium`, or Debian's " +
      '`chromium` package (`apt-get install chromium`), or set PLAYWRIGHT_CHROMIUM_PATH to a Chromium executable.',
  );
}
