// The same-picture row for many lights: a field under LIGHTS point lights, more than Ghostlight's
// budget of 8 per object, where Babylon.js is limited per mesh to exactly Ghostlight's selection
// (light.includedOnlyMeshes from the objectLights Ghostlight's page reports, bench/lightSelection.ts)
// so that both draw the same picture, while three.js and PlayCanvas evaluate every light (labelled
// so). Every frame is measured against the ray cast restricted to Ghostlight's per-object lights
// (RayCastShape.lights) and against the ray cast with every light, then all are timed interleaved
// as headToHead.bench.ts does. Prints per renderer the median frame, Ghostlight / it, draws and both
// errors; writes bench/results/same-picture.json. Asserts nothing about time.
//
//   npx playwright test -c bench/playwright.config.ts samePicture
//   GHOSTLIGHT_BENCH_ROUNDS=20 (rounds), GHOSTLIGHT_BENCH_PEERS=Babylon.js,three.js (peers by name)

import { mkdirSync, writeFileSync } from 'node:fs';
import { test } from '@playwright/test';
import { QUALITY_PRESETS } from '../src/settings/quality';
import { ghostlightBench } from './ghostlightBench';
import { envInteger, interleaveAll, median, roundRatios } from './interleave';
import { ghostlightObjectLights, rayCastWithObjectLights } from './lightSelection';
import { requireLit } from './litPixels';
import { mirrorError, rayCastOfBenchScene, type MirrorError } from './mirrorReference';
import { BABYLON, BABYLON_FROZEN, peerBench, primePeerPages, selectedPeers } from './pages/peerDriver';
import { benchScene } from './scenes/benchScene';

const ROUNDS = envInteger('GHOSTLIGHT_BENCH_ROUNDS', 20);
const FRAMES_PER_ROUND = 5;
const SIZE = { width: 640, height: 480 };
const OBJECTS = 100;
const LIGHTS = 32;

interface Figures {
  name: string;
  /** "Ghostlight's lights per object" (the same picture) or "every light". */
  lights: string;
  median: number;
  ratioMedian: number;
  ratioRange: [number, number];
  drawCalls: number;
  againstSelection: MirrorError['interior'];
  againstEveryLight: MirrorError['interior'];
}

const stats = (e: MirrorError['interior']): string => `worst ${e.worst}, mean ${e.mean.toFixed(2)}`;

test(`the same-picture row: ${LIGHTS} lights, Babylon.js limited to Ghostlight's lights per object`, async ({ browser }) => {
  test.setTimeout(3_600_000);
  const peers = selectedPeers();
  await primePeerPages(browser, peers);
  const scene = benchScene({ objects: OBJECTS, lights: LIGHTS, seed: 1 });
  const ghostlightPage = await browser.newPage();
  const ghostlight = ghostlightBench(ghostlightPage);
  await ghostlight.load(scene, SIZE, { quality: QUALITY_PRESETS.high });
  const ghostlightFrame = await ghostlight.readPixels();
  const ghostlightLitShare = requireLit('Ghostlight', ghostlightFrame, scene.clearColor);
  const objectLights = await ghostlightObjectLights(ghostlightPage, scene);
  const selected = rayCastWithObjectLights(scene, SIZE, objectLights);
  const everyLight = rayCastOfBenchScene(scene, SIZE);
  const errors = (frame: typeof ghostlightFrame): Pick<Figures, 'againstSelection' | 'againstEveryLight'> => ({
    againstSelection: mirrorError(frame, selected).interior,
    againstEveryLight: mirrorError(frame, everyLight).interior,
  });
  const ghostlightErrors = errors(ghostlightFrame);

  const sides = [];
  for (const peer of peers) {
    const limited = peer === BABYLON || peer === BABYLON_FROZEN;
    const page = await browser.newPage();
    const bench = peerBench(page, peer);
    await bench.load(limited ? { ...scene, objectLights } : scene, SIZE);
    const frame = await bench.readPixels();
    requireLit(peer.name, frame, scene.clearColor, ghostlightLitShare);
    sides.push({ peer, page, bench, lights: limited ? "Ghostlight's lights per object (same picture)" : 'every light', ...errors(frame) });
  }
  const measured = await interleaveAll(
    [(frames: number) => ghostlight.run(frames, { glErrorCheck: false }).then((r) => r.times), ...sides.map((side) => (frames: number) => side.bench.run(frames).then((r) => r.times))],
    { rounds: ROUNDS, framesPerRound: FRAMES_PER_ROUND },
  );
  const renderers: Figures[] = [{
    name: 'Ghostlight', lights: 'its own selection (at most 8 per object)', median: median(measured.times[0]!), ratioMedian: 1, ratioRange: [1, 1],
    drawCalls: (await ghostlight.frameStats()).drawCalls, ...ghostlightErrors,
  }];
  for (const [i, side] of sides.entries()) {
    const ratios = roundRatios(measured, 0, i + 1);
    renderers.push({
      name: side.peer.name, lights: side.lights, median: median(measured.times[i + 1]!), ratioMedian: median(ratios), ratioRange: [Math.min(...ratios), Math.max(...ratios)],
      drawCalls: (await side.bench.frameStats()).drawCalls, againstSelection: side.againstSelection, againstEveryLight: side.againstEveryLight,
    });
    await side.page.close();
  }
  await ghostlightPage.close();
  const perObject = objectLights.map((lights) => lights.length);
  console.log(
    `same-picture row, ${SIZE.width}×${SIZE.height}, ${OBJECTS} objects, ${LIGHTS} lights (Ghostlight keeps ${Math.min(...perObject)} to ${Math.max(...perObject)} per object), ${measured.rounds} rounds; interior error against the ray cast with Ghostlight's lights per object / with every light:\n` +
      renderers
        .map((f) => `  ${f.name} [${f.lights}]: ${f.median.toFixed(1)} ms, Ghostlight / it ${f.ratioMedian.toFixed(2)} (rounds ${f.ratioRange[0].toFixed(2)} to ${f.ratioRange[1].toFixed(2)}), ${f.drawCalls} draws; ${stats(f.againstSelection)} / ${stats(f.againstEveryLight)}`)
        .join('\n'),
  );
  mkdirSync('bench/results', { recursive: true });
  writeFileSync('bench/results/same-picture.json', `${JSON.stringify({ date: new Date().toISOString(), quality: 'high', objects: OBJECTS, lights: LIGHTS, rounds: measured.rounds, framesPerRound: FRAMES_PER_ROUND, renderers }, null, 2)}\n`);
});
