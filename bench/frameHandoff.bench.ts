// What handing each frame to the game's canvas costs (render/renderer.ts showFrame: the shared
// context's drawing buffer, transferred as an ImageBitmap). The timed frames of every benchmark
// include it on Ghostlight's side; a peer drawing into its own canvas in a loop that never yields
// is not composited at all, so pays nothing like it. On the head-to-head's 100-object scene, frames
// alternate between shown and held (renderer.holdFrame: drawn, not handed over), so both see the
// same spells of this machine. Prints figures; asserts nothing about time.
//
//   npx playwright test -c bench/playwright.config.ts frameHandoff

import { test } from '@playwright/test';
import { QUALITY_PRESETS } from '../src/settings/quality';
import { benchScene } from './scenes/benchScene';
import { ghostlightBench } from './ghostlightBench';
import { envInteger } from './interleave';

const PAIRS = envInteger('GHOSTLIGHT_BENCH_FRAMES', 100);

for (const size of [{ width: 640, height: 480 }, { width: 128, height: 128 }]) {
  test(`the frame handed to the canvas against held, ${size.width}×${size.height}, 100 objects`, async ({ page }) => {
    test.setTimeout(600_000);
    const ghostlight = ghostlightBench(page);
    await ghostlight.load(benchScene({ objects: 100, lights: 8, seed: 1 }), size, { quality: QUALITY_PRESETS.high });
    await ghostlight.run(5, { glErrorCheck: false });
    const figures = await page.evaluate((pairs) => {
      const game = window.ghostlight!;
      const renderer = game.world.renderer!;
      const gl = renderer.gl;
      const checkErrors = renderer.checkErrors;
      renderer.checkErrors = false;
      const pixel = new Uint8Array(4);
      const shown: number[] = [];
      const held: number[] = [];
      try {
        for (let i = 0; i < 2 * pairs; i++) {
          renderer.holdFrame = i % 2 === 1;
          const start = performance.now();
          game.step(1);
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
          (renderer.holdFrame ? held : shown).push(performance.now() - start);
        }
      } finally {
        renderer.holdFrame = false;
        renderer.checkErrors = checkErrors;
      }
      // Per pair, shown over held; then the median of each.
      const median = (values: number[]): number => values.slice().sort((a, b) => a - b)[values.length >> 1]!;
      return { shown: median(shown), held: median(held), ratio: median(shown.map((time, k) => time / held[k]!)), canvas: renderer.shared.canvas.constructor.name };
    }, PAIRS);
    console.log(
      `${size.width}×${size.height}: shown ${figures.shown.toFixed(1)} ms, held ${figures.held.toFixed(1)} ms, per pair shown / held ${figures.ratio.toFixed(3)} ` +
        `(${PAIRS} pairs, shared ${figures.canvas})`,
    );
  });
}
