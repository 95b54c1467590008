// Ghostlight's default quality against every peer configuration (three.js, Babylon.js, Babylon.js
// frozen, PlayCanvas, PlayCanvas clustered) on the same scene, interleaved: all pages stay loaded,
// and ROUNDS rounds each time FRAMES_PER_ROUND frames of every renderer in turn (the order rotated
// every round, bench/interleave.ts interleaveAll), so that a slow spell of this shared machine
// falls on all alike. Each page's frame is held to the lit-pixel check first (bench/litPixels.ts),
// so a peer drawing nothing fails the run instead of looking fast. Per workload it prints each
// renderer's median frame and the median of the per-round ratios (Ghostlight / peer), and writes
// bench/results/head-to-head.json: the three.js fields as before (ghostlightMedian, threeMedian,
// ratioMedian, ratioRange) and every peer under `peers`. The pixels × lights floor (bench/pages/floor.ts:
// as many pixels as Ghostlight's frame covers, each shaded once with every light, nothing else) runs
// in the same rounds, under `floor` with every renderer's per-round ratio over it. Ghostlight also
// runs at lodPixelError 0 (`lodOff`: every sphere at its own mesh, the triangles every peer draws),
// the like-for-like geometry beside the default. Part of `npm run bench`; asserts nothing about time.
//
//   npx playwright test -c bench/playwright.config.ts headToHead
//   GHOSTLIGHT_BENCH_ROUNDS=20 (rounds), GHOSTLIGHT_BENCH_PEERS=three.js,Babylon.js (peers by name)

import { mkdirSync, writeFileSync } from 'node:fs';
import { test } from '@playwright/test';
import { DEFAULT_QUALITY, QUALITY_PRESETS } from '../src/settings/quality';
import { benchScene } from './scenes/benchScene';
import { ghostlightBench } from './ghostlightBench';
import { interleaveAll, median, roundRatios } from './interleave';
import { HEAD_TO_HEAD_WORKLOADS } from './workloads';
import { requireLit } from './litPixels';
import { floorPage, peerBench, primePeerPages, selectedPeers, THREE } from './pages/peerDriver';

const ROUNDS = Number(process.env.GHOSTLIGHT_BENCH_ROUNDS ?? 20);
const FRAMES_PER_ROUND = 5;
const LIGHTS = 8;

interface PeerFigures {
  name: string;
  median: number;
  /** Median over rounds of (Ghostlight's median frame in the round / this peer's). */
  ratioMedian: number;
  ratioRange: [number, number];
  /** Share of the frame's pixels lit (bench/litPixels.ts), and the last frame's draw calls. */
  litShare: number;
  drawCalls: number;
}

/** The pixels × lights floor (bench/pages/floor.ts) in the same rounds, and how far above it each renderer is. */
interface FloorFigures {
  /** The pixels it shades: Ghostlight's lit share of the frame. */
  pixels: number;
  median: number;
  /** Median over rounds of (the renderer's median frame in the round / the floor's), by renderer name. */
  overFloor: Record<string, number>;
}

/** Ghostlight at lodPixelError 0 in the same rounds. */
interface LodOffFigures {
  median: number;
  /** Median over rounds of (the default's median frame / this one's). */
  defaultOverThis: number;
  /** Median over rounds of (this one's median frame / the peer's), by peer name. */
  overPeer: Record<string, number>;
  drawCalls: number;
}

const LOD_OFF = 'Ghostlight (lodPixelError 0)';

interface Row {
  width: number;
  height: number;
  objects: number;
  rounds: number;
  framesPerRound: number;
  ghostlightMedian: number;
  ghostlightLitShare: number;
  /** three.js's figures, as the rows held them before the other peers (null when three.js was left out). */
  threeMedian: number | null;
  ratioMedian: number | null;
  ratioRange: [number, number] | null;
  peers: PeerFigures[];
  lodOff: LodOffFigures;
  floor: FloorFigures;
}

test(`Ghostlight (${DEFAULT_QUALITY}) against every peer, interleaved`, async ({ browser }) => {
  test.setTimeout(4 * 3_600_000);
  const peers = selectedPeers();
  await primePeerPages(browser, peers);
  const rows: Row[] = [];
  for (const { width, height, objects } of HEAD_TO_HEAD_WORKLOADS) {
    const size = { width, height };
    const scene = benchScene({ objects, lights: LIGHTS, seed: 1 });
    const ghostlightPage = await browser.newPage();
    const ghostlight = ghostlightBench(ghostlightPage);
    await ghostlight.load(scene, size, { quality: QUALITY_PRESETS[DEFAULT_QUALITY] });
    const ghostlightLitShare = requireLit('Ghostlight', await ghostlight.readPixels(), scene.clearColor);
    const lodOffPage = await browser.newPage();
    const lodOff = ghostlightBench(lodOffPage);
    await lodOff.load(scene, size, { quality: { ...QUALITY_PRESETS[DEFAULT_QUALITY], lodPixelError: 0 } });
    requireLit(LOD_OFF, await lodOff.readPixels(), scene.clearColor, ghostlightLitShare);
    const sides = [];
    for (const peer of peers) {
      const page = await browser.newPage();
      const bench = peerBench(page, peer);
      await bench.load(scene, size);
      const litShare = requireLit(peer.name, await bench.readPixels(), scene.clearColor, ghostlightLitShare);
      sides.push({ peer, page, bench, litShare });
    }
    const pixels = Math.round(ghostlightLitShare * width * height);
    const floorPageOpen = await browser.newPage();
    const floor = peerBench(floorPageOpen, floorPage(pixels));
    await floor.load(scene, size);
    requireLit('the floor', await floor.readPixels(), scene.clearColor, ghostlightLitShare);
    const timed = [...sides.map((side) => side.bench), floor];
    const measured = await interleaveAll(
      [
        (frames: number) => ghostlight.run(frames, { glErrorCheck: false }).then((r) => r.times),
        ...timed.map((bench) => (frames: number) => bench.run(frames).then((r) => r.times)),
        (frames: number) => lodOff.run(frames, { glErrorCheck: false }).then((r) => r.times),
      ],
      { rounds: ROUNDS, framesPerRound: FRAMES_PER_ROUND },
    );
    const figures: PeerFigures[] = [];
    for (const [i, side] of sides.entries()) {
      const ratios = roundRatios(measured, 0, i + 1);
      figures.push({
        name: side.peer.name, median: median(measured.times[i + 1]!), ratioMedian: median(ratios), ratioRange: [Math.min(...ratios), Math.max(...ratios)],
        litShare: side.litShare, drawCalls: (await side.bench.frameStats()).drawCalls,
      });
      await side.page.close();
    }
    const floorIndex = timed.length;
    const lodOffIndex = timed.length + 1;
    const overFloor = (index: number): number => median(roundRatios(measured, index, floorIndex));
    const floorFigures: FloorFigures = {
      pixels, median: median(measured.times[floorIndex]!),
      overFloor: Object.fromEntries([['Ghostlight', overFloor(0)], [LOD_OFF, overFloor(lodOffIndex)], ...sides.map((side, i) => [side.peer.name, overFloor(i + 1)])]),
    };
    const lodOffFigures: LodOffFigures = {
      median: median(measured.times[lodOffIndex]!),
      defaultOverThis: median(roundRatios(measured, 0, lodOffIndex)),
      overPeer: Object.fromEntries(sides.map((side, i) => [side.peer.name, median(roundRatios(measured, lodOffIndex, i + 1))])),
      drawCalls: (await lodOff.frameStats()).drawCalls,
    };
    await lodOffPage.close();
    await floorPageOpen.close();
    await ghostlightPage.close();
    const three = figures.find((f) => f.name === THREE.name);
    const row: Row = {
      width, height, objects, rounds: measured.rounds, framesPerRound: FRAMES_PER_ROUND,
      ghostlightMedian: median(measured.times[0]!), ghostlightLitShare,
      threeMedian: three?.median ?? null, ratioMedian: three?.ratioMedian ?? null, ratioRange: three?.ratioRange ?? null,
      peers: figures,
      lodOff: lodOffFigures,
      floor: floorFigures,
    };
    rows.push(row);
    console.log(
      `${width}×${height}, ${objects} objects: Ghostlight ${row.ghostlightMedian.toFixed(1)} ms; ` +
        figures.map((f) => `${f.name} ${f.median.toFixed(1)} ms (ratio ${f.ratioMedian.toFixed(2)}, rounds ${f.ratioRange[0].toFixed(2)} to ${f.ratioRange[1].toFixed(2)})`).join('; ') +
        `; ${LOD_OFF} ${lodOffFigures.median.toFixed(1)} ms (default over it ${lodOffFigures.defaultOverThis.toFixed(2)}; over each peer ` +
        Object.entries(lodOffFigures.overPeer).map(([name, ratio]) => `${name} ${ratio.toFixed(2)}`).join(', ') +
        `); the floor (${pixels} px × ${LIGHTS} lights) ${floorFigures.median.toFixed(1)} ms, each over it: ` +
        Object.entries(floorFigures.overFloor).map(([name, ratio]) => `${name} ${ratio.toFixed(2)}`).join(', '),
    );
  }
  mkdirSync('bench/results', { recursive: true });
  writeFileSync('bench/results/head-to-head.json', `${JSON.stringify({ date: new Date().toISOString(), quality: DEFAULT_QUALITY, lights: LIGHTS, rows }, null, 2)}\n`);
});
