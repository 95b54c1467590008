// Runs the benchmarks (bench/*.bench.ts) in the same headless Chromium as the browser tests. They
// print figures and assert nothing about time: `npm run bench`.

import { fileURLToPath } from 'node:url';
import { defineConfig } from '@playwright/test';
import baseConfig from '../playwright.config';

export default defineConfig({
  ...baseConfig,
  testDir: '.',
  testMatch: '*.bench.ts',
  // One project: the browser tests' projects (the screenshot recipe's pages) are not the benchmarks'.
  projects: undefined,
  snapshotPathTemplate: undefined,
  timeout: 600_000,
  outputDir: '../test-results/bench',
  // The server serves the project root, not this folder.
  webServer: { ...(baseConfig.webServer as object), cwd: fileURLToPath(new URL('..', import.meta.url)) } as typeof baseConfig.webServer,
});
