// Vite serves the game (npm start), builds it, and hosts the vitest unit tests.
import { availableParallelism } from 'node:os';
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';
import { bundledLevelsPlugin } from './build/bundledLevelsPlugin.ts';

export default defineConfig({
  plugins: [bundledLevelsPlugin()],
  server: { host: '127.0.0.1', port: 5173 },
  build: {
    target: 'es2022',
    sourcemap: true,
    rolldownOptions: {
      // Every page of the site, so that the embedding example ships (and breaks the build) with the game.
      input: {
        main: fileURLToPath(new URL('./index.html', import.meta.url)),
        examples: fileURLToPath(new URL('./examples/index.html', import.meta.url)),
      },
    },
  },
  // Pre-bundled at start-up: discovered on first page load instead, Vite would re-optimise and
  // reload the page under a running test.
  optimizeDeps: { include: ['bitecs', 'gl-matrix'] },
  test: {
    include: ['tests/**/*.test.ts'],
    environment: 'node',
    // Vitest's default on two cores is one worker; the test files are independent and CPU-bound.
    maxWorkers: Math.max(2, availableParallelism() - 1),
    // At least three times the slowest test's time on a quiet machine (a few seconds), so that the
    // suite passes on a busy one; the soak and allocation tests set longer ones of their own.
    testTimeout: 60_000,
  },
});
