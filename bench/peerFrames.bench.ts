// Every renderer's frame of the same scene, to look at side by side: Ghostlight and each peer
// configuration at 640×480 with 100 objects (and the mirror-floor scene), written as PNGs to
// bench/results/peers/, each frame held to the lit-pixel check (bench/litPixels.ts) against
// Ghostlight's. Times nothing; a few seconds per renderer.
//
//   npx playwright test -c bench/playwright.config.ts peerFrames

import { mkdirSync } from 'node:fs';
import { test } from '@playwright/test';
import { QUALITY_PRESETS } from '../src/settings/quality';
import { ghostlightBench } from './ghostlightBench';
import { litShare, requireLit } from './litPixels';
import { peerBench, primePeerPages, selectedPeers } from './pages/peerDriver';
import type { PixelFrame } from './pages/threeDriver';
import { writePng } from './pngFile';
import { benchScene } from './scenes/benchScene';

const OUT = 'bench/results/peers';
const SIZE = { width: 640, height: 480 };
const OBJECTS = 100;
const LIGHTS = 8;

/** Per channel, in 1/255 steps: the mean and largest difference, and the share of pixels more than 8 steps off. */
function differenceText(a: PixelFrame, b: PixelFrame): string {
  let sum = 0;
  let worst = 0;
  let off = 0;
  const pixels = a.width * a.height;
  for (let i = 0; i < pixels; i++) {
    let pixelWorst = 0;
    for (let c = 0; c < 3; c++) pixelWorst = Math.max(pixelWorst, Math.abs(a.rgba[i * 4 + c]! - b.rgba[i * 4 + c]!));
    for (let c = 0; c < 3; c++) sum += Math.abs(a.rgba[i * 4 + c]! - b.rgba[i * 4 + c]!);
    worst = Math.max(worst, pixelWorst);
    if (pixelWorst > 8) off++;
  }
  return `mean ${(sum / (pixels * 3)).toFixed(2)}, worst ${worst}, ${((off / pixels) * 100).toFixed(2)} % of pixels > 8 off`;
}

const fileName = (renderer: string, scene: string): string => `${scene}-${renderer.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/-$/, '')}.png`;

test(`every renderer's frame at ${SIZE.width}×${SIZE.height}, ${OBJECTS} objects`, async ({ browser, page }) => {
  test.setTimeout(600_000);
  mkdirSync(OUT, { recursive: true });
  const peers = selectedPeers();
  await primePeerPages(browser, peers);
  const scene = benchScene({ objects: OBJECTS, lights: LIGHTS, seed: 1 });
  const lines: string[] = [];

  const ghostlight = ghostlightBench(page);
  await ghostlight.load(scene, SIZE, { quality: QUALITY_PRESETS.high });
  const ghostlightFrame = await ghostlight.readPixels();
  const ghostlightShare = requireLit('Ghostlight', ghostlightFrame, scene.clearColor);
  writePng(`${OUT}/${fileName('Ghostlight', 'field')}`, ghostlightFrame);
  lines.push(`Ghostlight: ${(ghostlightShare * 100).toFixed(1)} % lit, ${JSON.stringify(await ghostlight.frameStats())}`);

  for (const peer of peers) {
    const bench = peerBench(page, peer);
    await bench.load(scene, SIZE);
    const frame = await bench.readPixels();
    writePng(`${OUT}/${fileName(peer.name, 'field')}`, frame);
    const share = litShare(frame, scene.clearColor);
    lines.push(`${peer.name}: ${(share * 100).toFixed(1)} % lit, ${JSON.stringify(await bench.frameStats())}, against Ghostlight's frame ${differenceText(frame, ghostlightFrame)}`);
    requireLit(peer.name, frame, scene.clearColor, ghostlightShare);
  }
  console.log(lines.join('\n'));
});
