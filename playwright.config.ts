// Browser tests: headless Chromium with WebGL2 on SwiftShader, against the Vite dev server.
//
// Screenshot tolerance (toHaveScreenshot): threshold 0.01, maxDiffPixels 0.
// The frames are deterministic (fixed time step, fixed seed, no multisampling), so the one expected
// source of difference is floating-point rounding in another SwiftShader or Chromium build. The
// pixel tests already allow the GPU 2/255 per channel against the float64 reference. In
// pixelmatch's YIQ metric (which Playwright uses) a change of up to 2/255 per channel measures at
// most 2.17 (at (-2, +2, +2)) against a budget of 35215 · threshold², so 0.01 (budget 3.52)
// accepts every such change and flags anything visibly larger, on any pixel pixelmatch compares.
// Playwright's pixelmatch skips pixels it classifies as anti-aliased edges (includeAA: false);
// those are covered instead by the check each golden frame passes first in screenshots.spec.ts,
// which holds every pixel of it (lit, emitter and background) to an independent expectation.

import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from './e2e/support/chromium';

// GHOSTLIGHT_TEST_PORT lets two test runs share a machine without fighting over the port.
const PORT = Number(process.env.GHOSTLIGHT_TEST_PORT ?? 5199);

export default defineConfig({
  testDir: 'e2e',
  outputDir: 'test-results',
  // Generous, so that the suite passes on a machine shared with other work (another suite beside it
  // included): a timeout is at least three times a test's time on a quiet machine.
  timeout: 300_000,
  expect: {
    timeout: 60_000,
    toHaveScreenshot: { threshold: 0.01, maxDiffPixels: 0, animations: 'disabled', caret: 'hide' },
  },
  // Two workers, each its own browser: the frames are the same as with one (every golden passes).
  fullyParallel: false,
  workers: 2,
  reporter: [['list']],
  snapshotPathTemplate: '{testDir}/{testFileDir}/__screenshots__/{testFileName}/{arg}{ext}',
  use: {
    baseURL: `http://127.0.0.1:${PORT}`,
    browserName: 'chromium',
    headless: true,
    launchOptions: { executablePath: findChromium(), args: CHROMIUM_ARGS },
    viewport: { width: 320, height: 240 },
    deviceScaleFactor: 1,
  },
  projects: [
    { name: 'e2e', testIgnore: /screenshotYourEmbed\.spec\.ts/ },
    // The screenshot recipe page authors copy (docs/embedding.md), as they would run it: Playwright's
    // default timeouts and screenshot comparison, twice in a row, on two pages (its `goto('./')` is
    // each project's page), each page with its own golden.
    ...[
      { name: 'recipe-example-page', path: '/examples/' },
      { name: 'recipe-default-element', path: '/e2e/pages/recipe/' },
    ].map(({ name, path }) => ({
      name,
      testMatch: /screenshotYourEmbed\.spec\.ts/,
      repeatEach: 2,
      timeout: 30_000,
      expect: { timeout: 5_000, toHaveScreenshot: {} },
      snapshotPathTemplate: '{testDir}/__screenshots__/{testFileName}/{projectName}/{arg}{ext}',
      use: { baseURL: `http://127.0.0.1:${PORT}${path}` },
    })),
  ],
  webServer: {
    // --bypass-lock: Vite 8 otherwise refuses to start while `npm start` serves the same project.
    command: `npx vite --port ${PORT} --strictPort --host 127.0.0.1 --bypass-lock`,
    url: `http://127.0.0.1:${PORT}`,
    reuseExistingServer: false,
    timeout: 60_000,
    stdout: 'ignore',
    stderr: 'pipe',
  },
});
