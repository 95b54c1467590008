// Every renderer's frame of the mirror-floor scene (the field over a floor of reflectance
// MIRROR_REFLECTANCE, bench/scenes/mirrorFloor.ts), to look at side by side and to hold to the ray
// cast with one mirror bounce (e2e/support/rayCastReference.ts): written as PNGs to
// bench/results/peers/mirror-*.png, each frame held to the lit-pixel check against Ghostlight's, and
// per renderer the error against the ray cast on the interior (no mirror), on the mirror and on the
// edges. Ghostlight draws its mirror at reflection 'full', as the peers draw theirs at the canvas's
// size. Times nothing; a few seconds per renderer.
//
//   npx playwright test -c bench/playwright.config.ts mirrorFrames
//   GHOSTLIGHT_BENCH_PEERS=three.js,Babylon.js (peers by name)

import { mkdirSync } from 'node:fs';
import { test } from '@playwright/test';
import { ghostlightBench } from './ghostlightBench';
import { requireLit } from './litPixels';
import { MIRROR_REFLECTANCE, mirrorQuality, rayCastOfBenchScene, rayCastText } from './mirrorReference';
import { peerBench, primePeerPages, selectedPeers } from './pages/peerDriver';
import { writePng } from './pngFile';
import { benchScene } from './scenes/benchScene';

const OUT = 'bench/results/peers';
const SIZE = { width: 640, height: 480 };
const OBJECTS = 100;
const LIGHTS = 8;

const fileName = (renderer: string): string => `mirror-${renderer.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/-$/, '')}.png`;

test(`every renderer's mirror floor at ${SIZE.width}×${SIZE.height}, ${OBJECTS} objects`, async ({ browser, page }) => {
  test.setTimeout(600_000);
  mkdirSync(OUT, { recursive: true });
  const peers = selectedPeers();
  await primePeerPages(browser, peers);
  const scene = benchScene({ objects: OBJECTS, lights: LIGHTS, seed: 1, mirrorFloor: { reflectance: MIRROR_REFLECTANCE } });
  const reference = rayCastOfBenchScene(scene, SIZE);
  const lines: string[] = [];

  const ghostlight = ghostlightBench(page);
  await ghostlight.load(scene, SIZE, { quality: mirrorQuality() });
  const ghostlightFrame = await ghostlight.readPixels();
  const ghostlightShare = requireLit('Ghostlight', ghostlightFrame, scene.clearColor);
  writePng(`${OUT}/${fileName('Ghostlight')}`, ghostlightFrame);
  lines.push(`Ghostlight: ${(ghostlightShare * 100).toFixed(1)} % lit, ${JSON.stringify(await ghostlight.frameStats())}; ${rayCastText(ghostlightFrame, reference)}`);

  for (const peer of peers) {
    const bench = peerBench(page, peer);
    await bench.load(scene, SIZE);
    const frame = await bench.readPixels();
    writePng(`${OUT}/${fileName(peer.name)}`, frame);
    const share = requireLit(peer.name, frame, scene.clearColor, ghostlightShare);
    lines.push(`${peer.name}: ${(share * 100).toFixed(1)} % lit, ${JSON.stringify(await bench.frameStats())}; ${rayCastText(frame, reference)}`);
  }
  console.log(lines.join('\n'));
});
