// This build against another (a baseline commit served by a second Vite server), side by side in
// one run: the head-to-head's scenes at the default quality, and the first level per preset with
// its follow camera moving, each timed in interleaved rounds (interleave.ts) so that a slow spell
// of the machine falls on both. Prints per workload each side's median frame and the median of the
// per-round ratios (this build / baseline), and writes bench/results/before-after.json.
//
//   git worktree add /tmp/base <commit> && ln -s "$PWD/node_modules" /tmp/base/node_modules
//   (cd /tmp/base && npx vite --port 5202 --strictPort --host 127.0.0.1 --bypass-lock) &
//   GHOSTLIGHT_BASELINE_URL=http://127.0.0.1:5202 npx playwright test -c bench/playwright.config.ts bench/beforeAfter.bench.ts
//
// Not part of `npm run bench` without the variable (it skips, saying so). Asserts nothing about time.

import { mkdirSync, writeFileSync } from 'node:fs';
import { test, type Page } from '@playwright/test';
import { DEFAULT_QUALITY, QUALITY_NAMES, QUALITY_PRESETS } from '../src/settings/quality';
import { benchScene } from './scenes/benchScene';
import { ghostlightBench, SERVED_QUALITY_MODULES } from './ghostlightBench';
import { envInteger, interleave, median, ratioText, type Interleaved } from './interleave';

const BASELINE = process.env.GHOSTLIGHT_BASELINE_URL ?? '';
const ROUNDS = envInteger('GHOSTLIGHT_BENCH_ROUNDS', 15);
const FRAMES_PER_ROUND = 5;

interface Row {
  workload: string;
  thisBuild: number;
  baseline: number;
  rounds: number;
  ratio: number;
  ratioRange: [number, number];
}

const rows: Row[] = [];

function record(workload: string, result: Interleaved): void {
  const row: Row = {
    workload, thisBuild: median(result.a), baseline: median(result.b), rounds: result.rounds,
    ratio: median(result.ratios), ratioRange: [Math.min(...result.ratios), Math.max(...result.ratios)],
  };
  rows.push(row);
  console.log(`${workload}: this build ${row.thisBuild.toFixed(2)} ms, baseline ${row.baseline.toFixed(2)} ms; ratio ${ratioText(result.ratios)} over ${row.rounds} rounds of ${FRAMES_PER_ROUND} frames`);
}

test.describe('this build against a baseline build', () => {
  test.skip(BASELINE === '', 'set GHOSTLIGHT_BASELINE_URL to a server of the baseline build (see this file\'s header)');
  test.setTimeout(1_800_000);

  test('the head-to-head scenes at the default quality', async ({ browser }) => {
    for (const { width, height, objects } of [{ width: 640, height: 480, objects: 100 }, { width: 640, height: 480, objects: 1_000 }, { width: 128, height: 128, objects: 1_000 }]) {
      const scene = benchScene({ objects, lights: 8, seed: 1 });
      const pages = [await browser.newPage(), await browser.newPage()];
      const [current, baseline] = [ghostlightBench(pages[0]!), ghostlightBench(pages[1]!, BASELINE)];
      // Each build with its own preset: a baseline refuses fields it does not know.
      await current.load(scene, { width, height }, { preset: DEFAULT_QUALITY });
      await baseline.load(scene, { width, height }, { preset: DEFAULT_QUALITY });
      const result = await interleave(
        async (frames) => (await current.run(frames, { glErrorCheck: false })).times,
        async (frames) => (await baseline.run(frames, { glErrorCheck: false })).times,
        { rounds: ROUNDS, framesPerRound: FRAMES_PER_ROUND },
      );
      record(`bench scene ${width}×${height}, ${objects} objects, ${DEFAULT_QUALITY}`, result);
      for (const page of pages) await page.close();
    }
  });

  test('the first level per preset, the player moving', async ({ browser }) => {
    const [width, height] = [480, 320];
    const open = async (origin: string): Promise<Page> => {
      const page = await browser.newPage({ viewport: { width, height } });
      await page.goto(`${origin}/?deterministic&seed=7&size=${width}x${height}&level=level1&play`);
      await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
      return page;
    };
    const pages = [await open(''), await open(BASELINE)];
    for (const name of QUALITY_NAMES) {
      for (const page of pages) {
        await page.evaluate(async ({ name, qualityModules }) => {
          const game = window.ghostlightGame!;
          game.restart();
          let presets: typeof import('../src/settings/quality').QUALITY_PRESETS | undefined;
          for (const path of qualityModules) {
            presets ??= await import(/* @vite-ignore */ path).then((module: typeof import('../src/settings/quality')) => module.QUALITY_PRESETS, () => undefined);
          }
          if (!presets) throw new Error(`no quality module at ${qualityModules.join(' or ')}`);
          game.instance.setQuality(presets[name]);
          // The player runs along its corridor, so the camera and the light move; ghosts come out.
          window.dispatchEvent(new KeyboardEvent('keydown', { code: 'ArrowLeft' }));
          window.dispatchEvent(new KeyboardEvent('keyup', { code: 'ArrowLeft' }));
          game.step(10);
        }, { name, qualityModules: SERVED_QUALITY_MODULES });
      }
      const run = (page: Page) => (frames: number) =>
        page.evaluate((n) => {
          const game = window.ghostlightGame!;
          const gl = game.instance.world.renderer!.gl;
          const pixel = new Uint8Array(4);
          const times: number[] = [];
          for (let i = 0; i < n; i++) {
            const start = performance.now();
            game.step(1);
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
            times.push(performance.now() - start);
          }
          return times;
        }, frames);
      record(`level1 ${width}×${height}, ${name}`, await interleave(run(pages[0]!), run(pages[1]!), { rounds: ROUNDS, framesPerRound: FRAMES_PER_ROUND }));
    }
    for (const page of pages) await page.close();
  });

  test.afterAll(() => {
    if (rows.length === 0) return;
    mkdirSync('bench/results', { recursive: true });
    writeFileSync('bench/results/before-after.json', `${JSON.stringify({ date: new Date().toISOString(), baseline: process.env.GHOSTLIGHT_BASELINE_COMMIT ?? BASELINE, rounds: ROUNDS, framesPerRound: FRAMES_PER_ROUND, rows }, null, 2)}\n`);
  });
});
