// Opening the game in deterministic mode and talking to its instruments from a Playwright test,
// with every console error and page error collected so a test can insist there were none.

import { expect, type Page } from '@playwright/test';
import type { PixelReadback, ShadingInputsReadback, SurfaceProbeReadback } from '../../src/testing/instruments';
import type { SceneDescription } from '../../src/scene/description';

export interface OpenOptions {
  width?: number;
  height?: number;
  seed?: number;
}

export interface GhostlightPage {
  page: Page;
  /** Console errors and uncaught page errors so far. */
  problems: string[];
  step(frames: number): Promise<void>;
  loadScene(scene: SceneDescription): Promise<void>;
  readFrame(): Promise<PixelReadback>;
  readFloatFrame(): Promise<PixelReadback>;
  probeSurface(): Promise<SurfaceProbeReadback>;
  shadingInputs(): Promise<ShadingInputsReadback>;
  poisonUnusedLightSlots(nan: boolean): Promise<number>;
  glErrors(): Promise<string[]>;
  /** Asserts no GL error is queued and nothing was logged as an error. */
  expectClean(): Promise<void>;
}

export async function openGhostlight(page: Page, options: OpenOptions = {}): Promise<GhostlightPage> {
  const problems: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console.error: ${message.text()}`);
  });
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  const { width = 160, height = 120, seed = 7 } = options;
  await page.goto(`/?scene=room&deterministic&seed=${seed}&size=${width}x${height}`);
  await page.waitForFunction(() => document.body.dataset.ghostlight !== undefined);
  const state = await page.evaluate(() => document.body.dataset.ghostlight);
  if (state !== 'ready') {
    // Only now look for the panel: a locator would otherwise wait for one that never comes.
    const panel = await page.evaluate(() => document.querySelector('.ghostlight-error')?.textContent ?? 'no error panel');
    throw new Error(`Ghostlight did not start (state "${state}"): ${panel}`);
  }

  const instruments = <T>(call: string, argument?: unknown): Promise<T> =>
    page.evaluate(
      ([name, value]) => {
        const target = window.ghostlightInstruments as unknown as Record<string, (argument?: unknown) => unknown>;
        return target[name as string]!(value) as T;
      },
      [call, argument] as const,
    );

  return {
    page,
    problems,
    step: (frames) => page.evaluate((n) => window.ghostlight!.step(n), frames),
    loadScene: (scene) => page.evaluate((s) => window.ghostlight!.loadScene(s), scene),
    readFrame: () => instruments('readFrame'),
    readFloatFrame: () => instruments('readFloatFrame'),
    probeSurface: () => instruments('probeSurface'),
    shadingInputs: () => instruments('shadingInputs'),
    poisonUnusedLightSlots: (nan) => instruments('poisonUnusedLightSlots', nan),
    glErrors: () => instruments('glErrors'),
    async expectClean() {
      expect(await instruments<string[]>('glErrors'), 'gl.getError() after the run').toEqual([]);
      expect(problems, 'console and page errors during the run').toEqual([]);
    },
  };
}
