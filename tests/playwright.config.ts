import { defineConfig } from '@playwright/test';
import { findChromium } from './browser';

const executablePath = findChromium();
// E2E_PORT lets two checkouts (or two people) run the suite side by side.
const port = Number(process.env.E2E_PORT ?? 4173);

// The end-to-end tests play the built game (`vite preview`) in Chromium with Pixi's canvas renderer, which
// holds 60 fps headless where software WebGL does not.
export default defineConfig({
  testDir: './e2e',
  outputDir: '../test-results',
  fullyParallel: false,
  workers: 1,
  retries: 0,
  forbidOnly: true,
  timeout: 60_000,
  reporter: process.env.CI ? [['list']] : [['list']],
  use: {
    baseURL: `http://localhost:${port}`,
    viewport: { width: 1280, height: 720 },
    launchOptions: executablePath ? { executablePath } : {},
  },
  projects: [{ name: 'chromium', use: { browserName: 'chromium' } }],
  webServer: {
    // --bypass-lock: Vite 8 refuses to start a preview while another (a second checkout, or one still shutting
    // down) holds its lock; each run here has its own port, so the lock only gets in the way.
    command: `npx vite preview --port ${port} --strictPort --bypass-lock`,
    cwd: '..',
    url: `http://localhost:${port}`,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
});
