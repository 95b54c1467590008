// Frame time of deterministic frames on SwiftShader: the room at two sizes, and a plane under 0,
// 1, 4 and 8 lights (what each uploaded light costs). Each figure is the median of RUNS runs of
// FRAMES frames, timed in the page with a 1-pixel readPixels at the end so the GPU has finished.
// Deterministic mode checks gl.getError() every frame, which also waits for the GPU.

import { test } from '@playwright/test';
import type { SceneDescription } from '../src/scene/description';

const RUNS = 15;
const FRAMES = 10;

function planeUnder(lightCount: number): SceneDescription {
  return {
    camera: { position: [0, 2.2, 2.6], lookAt: [0, 0, 0] },
    entities: [
      { name: 'plane', mesh: 'plane', position: [0, 0, 0], scale: [6, 1, 6], material: { diffuse: [0.7, 0.6, 0.5], specular: [0.5, 0.5, 0.5], shininess: 24 } },
      ...Array.from({ length: lightCount }, (_, i) => ({
        name: `light-${i}`,
        position: [Math.cos(i) * 1.5, 0.6, Math.sin(i) * 1.5] as [number, number, number],
        light: { color: [0.5, 0.4, 0.3] as [number, number, number], attenuation: [0.3, 0.2, 1] as [number, number, number] },
      })),
    ],
  };
}

async function measure(page: import('@playwright/test').Page, label: string, scene?: SceneDescription): Promise<void> {
  const times = await page.evaluate(
    ({ runs, frames, description }) => {
      const game = window.ghostlight!;
      if (description) game.loadScene(description);
      const gl = game.world.renderer!.gl;
      const pixel = new Uint8Array(4);
      game.step(frames); // warm-up
      const perFrame: number[] = [];
      for (let run = 0; run < runs; run++) {
        const start = performance.now();
        game.step(frames);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        perFrame.push((performance.now() - start) / frames);
      }
      return perFrame.sort((a, b) => a - b);
    },
    { runs: RUNS, frames: FRAMES, description: scene ?? null },
  );
  const median = times[Math.floor(times.length / 2)]!;
  console.log(`${label}: median ${median.toFixed(2)} ms/frame (min ${times[0]!.toFixed(2)}, max ${times[times.length - 1]!.toFixed(2)}; ${RUNS} runs of ${FRAMES} frames)`);
}

for (const [width, height] of [[160, 120], [640, 480]] as const) {
  test(`frame time at ${width}×${height}`, async ({ page }) => {
    await page.setViewportSize({ width: Math.max(width, 320), height: Math.max(height, 240) });
    await page.goto(`/?scene=room&deterministic&seed=7&size=${width}x${height}`);
    await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
    await measure(page, `room ${width}×${height}`);
    for (const lights of [0, 1, 4, 8]) await measure(page, `plane ${width}×${height}, ${lights} lights`, planeUnder(lights));
  });
}
