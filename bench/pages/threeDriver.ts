// The Playwright side of the three.js page (three.html / three.ts), and the RendererBench interface
// every renderer of the comparison implements: the same load / run / readPixels as
// bench/ghostlightBench.ts, so a benchmark can hold all renderers in one loop.

import type { Page } from '@playwright/test';
import { peerBench, THREE } from './peerDriver';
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

/** The three.js page's RendererBench (bench/pages/peerDriver.ts drives every peer page alike). */
export function threeBench(page: Page): RendererBench {
  return peerBench(page, THREE);
}
