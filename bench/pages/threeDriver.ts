// The Playwright side of the three.js page (three.html / three.ts): the same load / run /
// readPixels as bench/ghostlightBench.ts, so a benchmark can hold both renderers in one loop.

import type { Page } from '@playwright/test';
import type { BenchScene } from '../scenes/benchScene';
import type { BenchLoadOptions, BenchRunOptions, BenchRunResult, BenchSize, FrameCounts, PixelFrame } from './three';

export type { BenchLoadOptions, BenchRunOptions, BenchRunResult, BenchSize, FrameCounts, PixelFrame };

/** One renderer of the comparison, driven from the test; every call runs in its page. */
export interface RendererBench {
  readonly name: string;
  /** Opens a fresh page (no programs, no caches from the last scene) and loads the scene into it. */
  load(scene: BenchScene, size: BenchSize, options?: BenchLoadOptions): Promise<void>;
  run(frames: number, options?: BenchRunOptions): Promise<BenchRunResult>;
  readPixels(): Promise<PixelFrame>;
  /** What the last frame drew: draw calls and lights evaluated (summed over the draws). */
  frameStats(): Promise<FrameCounts>;
}

export const THREE_PAGE = '/bench/pages/three.html';

export function threeBench(page: Page): RendererBench {
  return {
    name: 'three.js',
    async load(scene, size, options = {}) {
      await page.setViewportSize({ width: Math.max(size.width, 320), height: Math.max(size.height, 240) });
      await openThreePage(page);
      await page.evaluate(({ scene, size, options }) => window.threeBench!.load(scene, size, options), { scene, size, options });
    },
    run: (frames, options = {}) => page.evaluate(({ frames, options }) => window.threeBench!.run(frames, options), { frames, options }),
    readPixels: () => page.evaluate(() => window.threeBench!.readPixels()),
    frameStats: () => page.evaluate(() => window.threeBench!.frameStats()),
  };
}

const settled = new WeakSet<Page>();

/**
 * Opens three.html and waits for window.threeBench. The project's Vite config pre-bundles only the
 * game's dependencies, so the dev server may discover `three` on the first visit, optimise it and
 * reload the page: the first visit of each page waits out such a reload, so none comes under a run.
 */
async function openThreePage(page: Page): Promise<void> {
  const ready = (): Promise<unknown> =>
    page.waitForFunction(() => document.body.dataset.threeBench === 'ready', undefined, { timeout: 60_000 });
  await page.goto(THREE_PAGE);
  await ready();
  if (settled.has(page)) return;
  const reloaded = await page.waitForEvent('load', { timeout: 2_000 }).then(
    () => true,
    () => false,
  );
  if (reloaded) await ready();
  settled.add(page);
}
