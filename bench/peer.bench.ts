// Smoke run of the side-by-side benchmark: Ghostlight (quality high) and every peer configuration
// (three.js, Babylon.js, Babylon.js frozen, PlayCanvas, PlayCanvas clustered; each set to the seed's
// model as closely as it allows: bench/scenes/) on the same scenes, the median and worst frame over
// FRAMES frames, each frame synchronised with the GPU by a 1-pixel readPixels. Plus the flicker
// case: four of the eight lights are ghosts the GhostSystem switches every FLICKER_EVERY frames,
// and each peer switches its lights on the same frames; what differs is how many programs each
// links after load, and the worst frame over the median. Prints, asserts nothing about time; it
// does insist that every renderer drew the scene (bench/litPixels.ts) and that every peer switched
// the same ghosts in the same frames, since otherwise the comparison compares different scenes.
//
//   npx playwright test -c bench/playwright.config.ts peer.bench
//   GHOSTLIGHT_BENCH_PEERS=Babylon.js,PlayCanvas  (by name) keeps only those peers.

import { expect, test } from '@playwright/test';
import { benchScene, type BenchScene } from './scenes/benchScene';
import { ghostlightBench } from './ghostlightBench';
import { litShare, requireLit } from './litPixels';
import { peerBench, primePeerPages, selectedPeers } from './pages/peerDriver';
import type { BenchRunResult, BenchSize, RendererBench } from './pages/threeDriver';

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
const NAME_WIDTH = 22;

/** Loads and checks the frame: Ghostlight's share is the yardstick of the peers' (undefined for Ghostlight itself). */
async function loadChecked(renderer: RendererBench, scene: BenchScene, size: BenchSize, ghostlightShare: number | undefined, options = {}): Promise<number> {
  await renderer.load(scene, size, options);
  const frame = await renderer.readPixels();
  return ghostlightShare === undefined ? requireLit(renderer.name, frame, scene.clearColor) : requireLit(renderer.name, frame, scene.clearColor, ghostlightShare);
}

for (const [width, height] of SIZES) {
  test(`Ghostlight and every peer side by side at ${width}×${height}`, async ({ browser, page }) => {
    test.setTimeout(1_800_000);
    const size = { width, height };
    const peers = selectedPeers();
    await primePeerPages(browser, peers);
    const ghostlight = ghostlightBench(page);
    const renderers: RendererBench[] = [ghostlight, ...peers.map((peer) => peerBench(page, peer))];
    const lines: string[] = [
      `${width}×${height}, ${LIGHTS} lights, ${FRAMES} frames (median / worst; links = gl.linkProgram calls at load, during the run; lit = share of pixels > 8/255 above the clear colour; draws = the last frame's draw calls)`,
    ];

    for (const objects of OBJECT_COUNTS) {
      const scene = benchScene({ objects, lights: LIGHTS, seed: 1 });
      let ghostlightShare: number | undefined;
      for (const renderer of renderers) {
        const share = await loadChecked(renderer, scene, size, ghostlightShare);
        if (renderer === ghostlight) ghostlightShare = share;
        const result = await renderer.run(FRAMES);
        const { median, worst } = summary(result);
        const { drawCalls } = await renderer.frameStats();
        lines.push(
          `  ${String(objects).padStart(5)} objects  ${renderer.name.padEnd(NAME_WIDTH)} median ${ms(median)}  worst ${ms(worst)}  ` +
            `links ${result.programLinksAtLoad}, ${result.programLinks}  lit ${(share * 100).toFixed(1)} %  draws ${drawCalls}`,
        );
      }
    }

    const flickerObjects = 1_000;
    const flickerScene = benchScene({ objects: flickerObjects, lights: LIGHTS, seed: 1, flicker: true });
    const masks: number[][] = [];
    let ghostlightShare: number | undefined;
    for (const renderer of renderers) {
      await renderer.load(flickerScene, size, { flickerEvery: FLICKER_EVERY });
      const result = await renderer.run(FRAMES, { flickerEvery: FLICKER_EVERY });
      masks.push(result.ghostMasks);
      // After the run, with the ghosts as they ended: a peer that cannot switch a light shows here.
      const frame = await renderer.readPixels();
      const share = renderer === ghostlight ? requireLit(renderer.name, frame, flickerScene.clearColor) : litShare(frame, flickerScene.clearColor);
      if (renderer === ghostlight) ghostlightShare = share;
      else requireLit(renderer.name, frame, flickerScene.clearColor, ghostlightShare);
      const { median, worst } = summary(result);
      const switches = result.ghostMasks.filter((mask, i) => i > 0 && mask !== result.ghostMasks[i - 1]).length;
      lines.push(
        `  flicker ${String(flickerObjects).padStart(5)} objects  ${renderer.name.padEnd(NAME_WIDTH)} median ${ms(median)}  worst ${ms(worst)}  ` +
          `worst/median ${(worst / median).toFixed(2)}  links ${result.programLinksAtLoad}, ${result.programLinks}  (${switches} ghost switches)  lit ${(share * 100).toFixed(1)} %`,
      );
    }
    console.log(lines.join('\n'));
    renderers.slice(1).forEach((renderer, i) => {
      expect(masks[i + 1], `${renderer.name} switched the same ghost lights in the same frames as the GhostSystem`).toEqual(masks[0]);
    });
  });
}
