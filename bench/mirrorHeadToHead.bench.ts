// The mirror-floor workload of the head-to-head: the field over a floor of reflectance
// MIRROR_REFLECTANCE (bench/scenes/mirrorFloor.ts), Ghostlight at reflection 'full' (its mirror at
// the canvas's size, every object in it) against each peer's own planar mirror at the canvas's
// size, interleaved as headToHead.bench.ts does (all pages loaded, ROUNDS rounds of
// FRAMES_PER_ROUND frames of every renderer in turn, the order rotated every round). Each page's
// frame is held to the lit-pixel check and measured against the one-bounce ray cast first
// (bench/mirrorReference.ts), so a mirror that draws wrong shows beside its time. Per workload it
// prints each renderer's median frame, the median of the per-round ratios (Ghostlight / peer, as
// headToHead's: above 1 the peer is faster), draw calls, and the error against the ray cast; and
// writes bench/results/mirror-head-to-head.json. Asserts nothing about time.
//
//   npx playwright test -c bench/playwright.config.ts mirrorHeadToHead
//   GHOSTLIGHT_BENCH_ROUNDS=20 (rounds), GHOSTLIGHT_BENCH_PEERS=three.js,Babylon.js (peers by name),
//   GHOSTLIGHT_MIRROR_WORKLOADS=0,2 (workloads by index; default all)

import { mkdirSync, writeFileSync } from 'node:fs';
import { test } from '@playwright/test';
import { ghostlightBench } from './ghostlightBench';
import { envInteger, interleaveAll, median, roundRatios } from './interleave';
import { requireLit } from './litPixels';
import { MIRROR_REFLECTANCE, mirrorError, mirrorQuality, rayCastOfBenchScene, type MirrorError } from './mirrorReference';
import { peerBench, primePeerPages, selectedPeers } from './pages/peerDriver';
import { benchScene } from './scenes/benchScene';

const ROUNDS = envInteger('GHOSTLIGHT_BENCH_ROUNDS', 20);
const FRAMES_PER_ROUND = 5;
const LIGHTS = 8;
// No 5 000-object row: its one-bounce ray cast would take minutes of this shared machine.
const WORKLOADS = [
  { width: 640, height: 480, objects: 100 },
  { width: 640, height: 480, objects: 1_000 },
  { width: 128, height: 128, objects: 1_000 },
];

function selectedWorkloads(env = process.env.GHOSTLIGHT_MIRROR_WORKLOADS): typeof WORKLOADS {
  if (!env?.trim()) return WORKLOADS;
  const indices = env.split(',').map((text) => Number(text.trim()));
  const bad = indices.filter((index) => !(Number.isInteger(index) && index >= 0 && index < WORKLOADS.length));
  if (bad.length > 0) throw new Error(`GHOSTLIGHT_MIRROR_WORKLOADS is "${env}"; expected indices from 0 to ${WORKLOADS.length - 1}`);
  return WORKLOADS.filter((_, index) => indices.includes(index));
}

interface Figures {
  name: string;
  median: number;
  /** Median over rounds of (Ghostlight's median frame in the round / this renderer's); 1 for Ghostlight. */
  ratioMedian: number;
  ratioRange: [number, number];
  litShare: number;
  drawCalls: number;
  rayCast: MirrorError;
}

interface Row {
  width: number;
  height: number;
  objects: number;
  reflectance: number;
  rounds: number;
  framesPerRound: number;
  renderers: Figures[];
}

const errorText = (e: MirrorError): string =>
  `interior worst ${e.interior.worst} mean ${e.interior.mean.toFixed(2)}, mirror worst ${e.mirror.worst} mean ${e.mirror.mean.toFixed(2)}`;

test('the mirror floor: Ghostlight (reflection full) against every peer\'s planar mirror, interleaved', async ({ browser }) => {
  test.setTimeout(4 * 3_600_000);
  const peers = selectedPeers();
  await primePeerPages(browser, peers);
  const rows: Row[] = [];
  for (const { width, height, objects } of selectedWorkloads()) {
    const size = { width, height };
    const scene = benchScene({ objects, lights: LIGHTS, seed: 1, mirrorFloor: { reflectance: MIRROR_REFLECTANCE } });
    const reference = rayCastOfBenchScene(scene, size);
    const ghostlightPage = await browser.newPage();
    const ghostlight = ghostlightBench(ghostlightPage);
    await ghostlight.load(scene, size, { quality: mirrorQuality() });
    const ghostlightFrame = await ghostlight.readPixels();
    const ghostlightLitShare = requireLit('Ghostlight', ghostlightFrame, scene.clearColor);
    const ghostlightError = mirrorError(ghostlightFrame, reference);
    const sides = [];
    for (const peer of peers) {
      const page = await browser.newPage();
      const bench = peerBench(page, peer);
      await bench.load(scene, size);
      const frame = await bench.readPixels();
      const litShare = requireLit(peer.name, frame, scene.clearColor, ghostlightLitShare);
      sides.push({ peer, page, bench, litShare, rayCast: mirrorError(frame, reference) });
    }
    const measured = await interleaveAll(
      [(frames: number) => ghostlight.run(frames, { glErrorCheck: false }).then((r) => r.times), ...sides.map((side) => (frames: number) => side.bench.run(frames).then((r) => r.times))],
      { rounds: ROUNDS, framesPerRound: FRAMES_PER_ROUND },
    );
    const renderers: Figures[] = [{
      name: 'Ghostlight', median: median(measured.times[0]!), ratioMedian: 1, ratioRange: [1, 1],
      litShare: ghostlightLitShare, drawCalls: (await ghostlight.frameStats()).drawCalls, rayCast: ghostlightError,
    }];
    for (const [i, side] of sides.entries()) {
      const ratios = roundRatios(measured, 0, i + 1);
      renderers.push({
        name: side.peer.name, median: median(measured.times[i + 1]!), ratioMedian: median(ratios), ratioRange: [Math.min(...ratios), Math.max(...ratios)],
        litShare: side.litShare, drawCalls: (await side.bench.frameStats()).drawCalls, rayCast: side.rayCast,
      });
      await side.page.close();
    }
    await ghostlightPage.close();
    rows.push({ width, height, objects, reflectance: MIRROR_REFLECTANCE, rounds: measured.rounds, framesPerRound: FRAMES_PER_ROUND, renderers });
    console.log(
      `mirror floor r = ${MIRROR_REFLECTANCE}, ${width}×${height}, ${objects} objects, ${measured.rounds} rounds:\n` +
        renderers
          .map((f) => `  ${f.name}: ${f.median.toFixed(1)} ms, Ghostlight / it ${f.ratioMedian.toFixed(2)} (rounds ${f.ratioRange[0].toFixed(2)} to ${f.ratioRange[1].toFixed(2)}), ${f.drawCalls} draws; against the ray cast ${errorText(f.rayCast)}`)
          .join('\n'),
    );
  }
  mkdirSync('bench/results', { recursive: true });
  writeFileSync('bench/results/mirror-head-to-head.json', `${JSON.stringify({ date: new Date().toISOString(), quality: 'high, reflection full, reflectedObjects all', lights: LIGHTS, rows }, null, 2)}\n`);
});
