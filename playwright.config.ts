// Browser tests: headless Chromium with WebGL2 on SwiftShader, against the Vite dev server.
//
// Screenshot tolerance (toHaveScreenshot): threshold 0.01 with maxDiffPixels 0.
// The frames are deterministic (fixed time step, fixed seed, no multisampling), so the one source
// of difference is floating-point rounding in another SwiftShader or Chromium build. The pixel test
// already allows the GPU 2/255 per channel against the float64 reference; in pixelmatch's YIQ
// metric (which Playwright uses) a change of 2/255 in every channel at once measures 2.02 against
// a budget of 35215 · threshold², so 0.01 (budget 3.52) accepts every such change and nothing
// visibly larger. No pixel may exceed it.

import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from './e2e/support/chromium';

const PORT = 5199;

export default defineConfig({
  testDir: 'e2e',
  outputDir: 'test-results',
  timeout: 120_000,
  expect: {
    timeout: 15_000,
    toHaveScreenshot: { threshold: 0.01, maxDiffPixels: 0, animations: 'disabled', caret: 'hide' },
  },
  fullyParallel: false,
  workers: 1,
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
