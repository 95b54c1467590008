// What tessellating surfaces to the screen (render/surfaceTessellation.ts) costs the first level:
// the same deterministic play timed with maxTrianglePixels 0 (faces as they are), the preset's own
// value and a finer one, interleaved in ROUNDS rounds on one page, per preset and canvas size. The
// maze's blocks are flat rectangles, so they tessellate once a tile face is longer on screen than
// the bound. Prints, per setting, the median frame time and the most objects and vertices tessellated.

import { test } from '@playwright/test';
import { QUALITY_PRESETS, type QualityName } from '../src/settings/quality';

const ROUNDS = 7;
const FRAMES = 10;

for (const [width, height] of [[480, 320], [640, 480], [1280, 720]] as const) {
  test(`first level's surfaces at ${width}×${height}`, async ({ page }) => {
    test.setTimeout(600_000);
    await page.setViewportSize({ width, height });
    await page.goto(`/?deterministic&seed=7&size=${width}x${height}&level=level1&play`);
    await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
    for (const preset of ['high', 'medium'] as QualityName[]) {
      const base = QUALITY_PRESETS[preset];
      const settings = [0, base.maxTrianglePixels, base.maxTrianglePixels / 2];
      const result = await page.evaluate(({ base, settings, rounds, frames }) => {
        const game = window.ghostlightGame!;
        const gl = game.instance.world.renderer!.gl;
        const pixel = new Uint8Array(4);
        const times: Record<number, number[]> = {};
        const most: Record<number, { objects: number; vertices: number }> = {};
        for (let round = 0; round < rounds; round++) {
          for (const maxTrianglePixels of settings) {
            game.restart();
            game.instance.setQuality({ ...base, maxTrianglePixels });
            // The player runs left along its corridor, so the camera moves every frame.
            window.dispatchEvent(new KeyboardEvent('keydown', { code: 'ArrowLeft' }));
            window.dispatchEvent(new KeyboardEvent('keyup', { code: 'ArrowLeft' }));
            game.step(5);
            const seen = (most[maxTrianglePixels] ??= { objects: 0, vertices: 0 });
            const start = performance.now();
            for (let frame = 0; frame < frames; frame++) {
              game.step(1);
              const stats = game.instance.world.renderer!.frameStats;
              seen.objects = Math.max(seen.objects, stats.tessellatedObjects);
              seen.vertices = Math.max(seen.vertices, stats.tessellatedVertices);
            }
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
            (times[maxTrianglePixels] ??= []).push((performance.now() - start) / frames);
          }
        }
        const median = (values: number[]): number => [...values].sort((a, b) => a - b)[values.length >> 1]!;
        return settings.map((setting) => ({ maxTrianglePixels: setting, ms: median(times[setting]!), ...most[setting]! }));
      }, { base, settings, rounds: ROUNDS, frames: FRAMES });
      const off = result[0]!.ms;
      for (const row of result) {
        console.log(
          `${width}×${height} ${preset}, maxTrianglePixels ${row.maxTrianglePixels}: ${row.ms.toFixed(2)} ms a frame (× ${(row.ms / off).toFixed(2)} of 0), ` +
            `at most ${row.objects} objects and ${row.vertices} vertices tessellated`,
        );
      }
    }
  });
}
