// Smoke run of the side-by-side benchmark: Ghostlight (quality high) and three.js (its Phong, set to
// the seed's model as closely as it allows: bench/scenes/benchScene.ts) on the same scenes, the
// median and worst frame over FRAMES frames, each frame synchronised with the GPU by a 1-pixel
// readPixels. Plus the flicker case: four of the eight lights are ghosts the GhostSystem switches
// every FLICKER_EVERY frames, and three.js toggles light.visible on the same frames; what differs
// is how many programs each links after load. Prints, asserts nothing about time; it does insist
// that both renderers switched the same ghosts in the same frames, since otherwise the comparison
// compares different scenes.

import { expect, test } from '@playwright/test';
import { benchScene } from './scenes/benchScene';
import { ghostlightBench } from './ghostlightBench';
import { threeBench, type BenchRunResult, type RendererBench } from './pages/threeDriver';

const FRAMES = 100;
const LIGHTS = 8;
const FLICKER_EVERY = 6;
const SIZES = [[128, 128], [640, 480]] as const;
const OBJECT_COUNTS = [100, 1_000];

function summary(result: BenchRunResult): { median: number; worst: number } {
  const sorted = [...result.times].sort((a, b) => a - b);
  return { median: sorted[Math.floor(sorted.length / 2)]!, worst: sorted[sorted.length - 1]! };
}

const ms = (value: number): string => `${value.toFixed(2)} ms`.padStart(10);

for (const [width, height] of SIZES) {
  test(`Ghostlight and three.js side by side at ${width}×${height}`, async ({ page }) => {
    test.setTimeout(900_000);
    const size = { width, height };
    const renderers: RendererBench[] = [ghostlightBench(page), threeBench(page)];
    const lines: string[] = [`${width}×${height}, ${LIGHTS} lights, ${FRAMES} frames (median / worst; links = gl.linkProgram calls at load, during the run)`];

    for (const objects of OBJECT_COUNTS) {
      const scene = benchScene({ objects, lights: LIGHTS, seed: 1 });
      for (const renderer of renderers) {
        await renderer.load(scene, size);
        const result = await renderer.run(FRAMES);
        const { median, worst } = summary(result);
        lines.push(`  ${String(objects).padStart(5)} objects  ${renderer.name.padEnd(10)} median ${ms(median)}  worst ${ms(worst)}  links ${result.programLinksAtLoad}, ${result.programLinks}`);
      }
    }

    const flickerObjects = 1_000;
    const flickerScene = benchScene({ objects: flickerObjects, lights: LIGHTS, seed: 1, flicker: true });
    const masks: number[][] = [];
    for (const renderer of renderers) {
      await renderer.load(flickerScene, size, { flickerEvery: FLICKER_EVERY });
      const result = await renderer.run(FRAMES, { flickerEvery: FLICKER_EVERY });
      masks.push(result.ghostMasks);
      const { median, worst } = summary(result);
      const switches = result.ghostMasks.filter((mask, i) => i > 0 && mask !== result.ghostMasks[i - 1]).length;
      lines.push(
        `  flicker ${String(flickerObjects).padStart(5)} objects  ${renderer.name.padEnd(10)} median ${ms(median)}  worst ${ms(worst)}  ` +
          `links ${result.programLinksAtLoad}, ${result.programLinks}  (${switches} ghost switches)`,
      );
    }
    console.log(lines.join('\n'));
    expect(masks[1], 'three.js switched the same ghost lights in the same frames as the GhostSystem').toEqual(masks[0]);
  });
}
