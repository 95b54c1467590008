// Where a frame of the head-to-head's 640×480, 100-object scene goes, per renderer: its geometry
// (vertices, triangle setup, draws) against its pixels. Each renderer draws the scene at 640×480
// and at 80×60 (the same view, an eighth of the size each way) in the same interleaved rounds: the
// small frame has the same triangles and next to no pixels, so its time is the geometry's, and the
// difference is the pixels'. Ghostlight runs at its default and at lodPixelError 0 (every sphere at
// its own mesh, the triangles the peers draw). The floor (bench/pages/floor.ts) is the pixels with
// nothing else. Prints figures and writes bench/results/pixel-split.json; asserts nothing about time.
//
//   npx playwright test -c bench/playwright.config.ts pixelSplit
//   GHOSTLIGHT_BENCH_ROUNDS=10 (rounds), GHOSTLIGHT_BENCH_PEERS=Babylon.js (peers by name)

import { mkdirSync, writeFileSync } from 'node:fs';
import { test } from '@playwright/test';
import { QUALITY_PRESETS } from '../src/settings/quality';
import { benchScene } from './scenes/benchScene';
import { ghostlightBench } from './ghostlightBench';
import { envInteger, interleaveAll, median, roundRatios } from './interleave';
import { requireLit } from './litPixels';
import { floorPage, peerBench, primePeerPages, selectedPeers, type PeerPage } from './pages/peerDriver';
import type { RendererBench } from './pages/threeDriver';

const ROUNDS = envInteger('GHOSTLIGHT_BENCH_ROUNDS', 10);
const FRAMES_PER_ROUND = 5;
const OBJECTS = 100;
const LIGHTS = 8;
const FULL = { width: 640, height: 480 };
const SMALL = { width: 80, height: 60 };

interface Split {
  name: string;
  /** Median frame at 640×480 and at 80×60, ms. */
  full: number;
  small: number;
  /** Median over rounds of the round's full − small, ms. */
  pixels: number;
  /** Median over rounds of Ghostlight's (lodPixelError 0) part over this renderer's. */
  ghostlightOverThis: { full: number; small: number; pixels: number };
}

const LOD_OFF = 'Ghostlight (lodPixelError 0)';

test(`the ${FULL.width}×${FULL.height}, ${OBJECTS}-object frame split into geometry and pixels, every renderer`, async ({ browser }) => {
  test.setTimeout(3_600_000);
  const peers = selectedPeers();
  await primePeerPages(browser, peers);
  const scene = benchScene({ objects: OBJECTS, lights: LIGHTS, seed: 1 });
  const names: string[] = [];
  const sides: ((frames: number) => Promise<number[]>)[] = [];
  const open = async (name: string, make: (size: typeof FULL) => Promise<{ bench: RendererBench; run: (frames: number) => Promise<number[]> }>, litShareOf?: number) => {
    const shares: number[] = [];
    for (const size of [FULL, SMALL]) {
      const { bench, run } = await make(size);
      shares.push(requireLit(`${name} at ${size.width}×${size.height}`, await bench.readPixels(), scene.clearColor, litShareOf));
      sides.push(run);
    }
    names.push(name);
    return shares;
  };
  const ghostlight = (quality: typeof QUALITY_PRESETS.high) => async (size: typeof FULL) => {
    const bench = ghostlightBench(await browser.newPage());
    await bench.load(scene, size, { quality });
    return { bench, run: (frames: number) => bench.run(frames, { glErrorCheck: false }).then((result) => result.times) };
  };
  const [ghostlightShare] = await open('Ghostlight', ghostlight(QUALITY_PRESETS.high));
  await open(LOD_OFF, ghostlight({ ...QUALITY_PRESETS.high, lodPixelError: 0 }), ghostlightShare);
  // A peer page, or the floor's, which is one too: its page may depend on the size (the floor's pixel count).
  const peerPageAt = (pageAt: (size: typeof FULL) => PeerPage) => async (size: typeof FULL) => {
    const bench = peerBench(await browser.newPage(), pageAt(size));
    await bench.load(scene, size);
    return { bench, run: (frames: number) => bench.run(frames).then((result) => result.times) };
  };
  for (const peer of peers) await open(peer.name, peerPageAt(() => peer), ghostlightShare);
  const pixelsAt = (size: typeof FULL): number => Math.round(ghostlightShare! * size.width * size.height);
  await open('pixels × lights floor', peerPageAt((size) => floorPage(pixelsAt(size))), ghostlightShare);

  const measured = await interleaveAll(sides, { rounds: ROUNDS, framesPerRound: FRAMES_PER_ROUND });
  const full = (renderer: number): number => 2 * renderer;
  const small = (renderer: number): number => 2 * renderer + 1;
  const pixelPart = (renderer: number): number[] => measured.roundMedians[full(renderer)]!.map((value, round) => value - measured.roundMedians[small(renderer)]![round]!);
  const reference = names.indexOf(LOD_OFF);
  const splits: Split[] = names.map((name, renderer) => ({
    name,
    full: median(measured.times[full(renderer)]!),
    small: median(measured.times[small(renderer)]!),
    pixels: median(pixelPart(renderer)),
    ghostlightOverThis: {
      full: median(roundRatios(measured, full(reference), full(renderer))),
      small: median(roundRatios(measured, small(reference), small(renderer))),
      pixels: median(pixelPart(reference).map((value, round) => value / pixelPart(renderer)[round]!)),
    },
  }));
  for (const split of splits) {
    console.log(
      `${split.name}: ${FULL.width}×${FULL.height} ${split.full.toFixed(1)} ms, ${SMALL.width}×${SMALL.height} (geometry) ${split.small.toFixed(1)} ms, pixels ${split.pixels.toFixed(1)} ms; ` +
        `${LOD_OFF} over it: frame ${split.ghostlightOverThis.full.toFixed(2)}, geometry ${split.ghostlightOverThis.small.toFixed(2)}, pixels ${split.ghostlightOverThis.pixels.toFixed(2)}`,
    );
  }
  mkdirSync('bench/results', { recursive: true });
  writeFileSync(
    'bench/results/pixel-split.json',
    `${JSON.stringify({ date: new Date().toISOString(), objects: OBJECTS, lights: LIGHTS, full: FULL, small: SMALL, rounds: measured.rounds, framesPerRound: FRAMES_PER_ROUND, ghostlightLitShare: ghostlightShare, splits }, null, 2)}\n`,
  );
});
