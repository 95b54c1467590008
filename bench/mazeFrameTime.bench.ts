// Frame time of the first bundled level as the game's deterministic tests play it: the maze, its
// pellets, four ghosts and five lights, with the player moving and the HUD updated every frame,
// under each quality preset, at the e2e tests' size (480×320 CSS px) and at 640×480. Each figure
// is the median of RUNS runs of FRAMES frames, timed in the page, with a 1-pixel readPixels at the
// end of each run so the GPU has finished. Deterministic mode also checks gl.getError() every frame.

import { test } from '@playwright/test';
import { QUALITY_NAMES, QUALITY_PRESETS } from '../src/settings/quality';

const RUNS = 15;
const FRAMES = 10;

for (const [width, height] of [[480, 320], [640, 480]] as const) {
  test(`first level at ${width}×${height}`, async ({ page }) => {
    await page.setViewportSize({ width, height });
    await page.goto(`/?deterministic&seed=7&size=${width}x${height}&level=level1&play`);
    await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
    // The presets, and high with the seed's split beside it: which variant a scene favours depends
    // on its vertices against its pixels, so the maze gets its own side-by-side figure.
    const variants = [...QUALITY_NAMES.map((name) => [name, QUALITY_PRESETS[name]] as const), ['high, split', { ...QUALITY_PRESETS.high, lighting: 'split' }] as const];
    for (const [name, quality] of variants) {
      const result = await page.evaluate(
        ({ runs, frames, quality }) => {
          const game = window.ghostlightGame!;
          game.restart();
          game.instance.setQuality(quality);
          const gl = game.instance.world.renderer!.gl;
          const pixel = new Uint8Array(4);
          // The player runs left along its corridor and back, so the light moves; ghosts come out.
          window.dispatchEvent(new KeyboardEvent('keydown', { code: 'ArrowLeft' }));
          window.dispatchEvent(new KeyboardEvent('keyup', { code: 'ArrowLeft' }));
          game.step(frames); // warm-up
          const perFrame: number[] = [];
          for (let run = 0; run < runs; run++) {
            const start = performance.now();
            game.step(frames);
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
            perFrame.push((performance.now() - start) / frames);
          }
          const { width: w, height: h } = game.instance.canvas;
          return { times: perFrame.sort((a, b) => a - b), buffer: `${w}×${h}`, lights: game.instance.world.lightSetup.count, state: game.state().phase };
        },
        { runs: RUNS, frames: FRAMES, quality },
      );
      const { times } = result;
      const median = times[Math.floor(times.length / 2)]!;
      console.log(
        `level1 ${width}×${height}, ${name} (buffer ${result.buffer}, ${result.lights} lights, ${result.state}): ` +
          `median ${median.toFixed(2)} ms/frame (min ${times[0]!.toFixed(2)}, max ${times[times.length - 1]!.toFixed(2)}; ${RUNS} runs of ${FRAMES} frames)`,
      );
    }
  });
}
