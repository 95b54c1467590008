// Vite serves the game (npm start), builds it, and hosts the vitest unit tests.
import { defineConfig } from 'vitest/config';

export default defineConfig({
  server: { host: '127.0.0.1', port: 5173 },
  build: { target: 'es2022', sourcemap: true },
  // Pre-bundled at start-up: discovered on first page load instead, Vite would re-optimise and
  // reload the page under a running test.
  optimizeDeps: { include: ['bitecs', 'gl-matrix'] },
  test: {
    include: ['tests/**/*.test.ts'],
    environment: 'node',
  },
});
