// Ghostlight's default quality against three.js on the same scene, interleaved: both pages stay
// loaded, and ROUNDS rounds each time FRAMES_PER_ROUND frames of one, then of the other, so that a
// slow spell of this shared machine falls on both alike. Per workload it prints each renderer's
// median frame and the median of the per-round ratios (Ghostlight / three.js), and writes
// bench/results/head-to-head.json. Part of `npm run bench`; asserts nothing about time.

import { mkdirSync, writeFileSync } from 'node:fs';
import { test } from '@playwright/test';
import { DEFAULT_QUALITY, QUALITY_PRESETS } from '../src/settings/quality';
import { benchScene } from './scenes/benchScene';
import { ghostlightBench } from './ghostlightBench';
import { threeBench } from './pages/threeDriver';

const ROUNDS = Number(process.env.GHOSTLIGHT_BENCH_ROUNDS ?? 20);
const FRAMES_PER_ROUND = 5;
const LIGHTS = 8;
const WORKLOADS = [
  { width: 640, height: 480, objects: 100 },
  { width: 640, height: 480, objects: 1_000 },
  { width: 640, height: 480, objects: 5_000 },
  { width: 128, height: 128, objects: 1_000 },
  { width: 128, height: 128, objects: 5_000 },
];

const median = (values: readonly number[]): number => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;

interface Row {
  width: number;
  height: number;
  objects: number;
  rounds: number;
  framesPerRound: number;
  ghostlightMedian: number;
  threeMedian: number;
  /** Median over rounds of (Ghostlight's median frame in the round / three.js's). */
  ratioMedian: number;
  ratioRange: [number, number];
}

test(`Ghostlight (${DEFAULT_QUALITY}) against three.js, interleaved`, async ({ browser }) => {
  test.setTimeout(1_800_000);
  const rows: Row[] = [];
  for (const { width, height, objects } of WORKLOADS) {
    const scene = benchScene({ objects, lights: LIGHTS, seed: 1 });
    const ghostlightPage = await browser.newPage();
    const threePage = await browser.newPage();
    const ghostlight = ghostlightBench(ghostlightPage);
    const three = threeBench(threePage);
    await ghostlight.load(scene, { width, height }, { quality: QUALITY_PRESETS[DEFAULT_QUALITY] });
    await three.load(scene, { width, height });
    const ghostlightTimes: number[] = [];
    const threeTimes: number[] = [];
    const ratios: number[] = [];
    for (let round = 0; round < ROUNDS; round++) {
      const g = (await ghostlight.run(FRAMES_PER_ROUND, { glErrorCheck: false })).times;
      const t = (await three.run(FRAMES_PER_ROUND)).times;
      ghostlightTimes.push(...g);
      threeTimes.push(...t);
      ratios.push(median(g) / median(t));
    }
    await ghostlightPage.close();
    await threePage.close();
    const row: Row = {
      width, height, objects, rounds: ROUNDS, framesPerRound: FRAMES_PER_ROUND,
      ghostlightMedian: median(ghostlightTimes), threeMedian: median(threeTimes),
      ratioMedian: median(ratios), ratioRange: [Math.min(...ratios), Math.max(...ratios)],
    };
    rows.push(row);
    console.log(
      `${width}×${height}, ${objects} objects: Ghostlight ${row.ghostlightMedian.toFixed(1)} ms, three.js ${row.threeMedian.toFixed(1)} ms; ` +
        `ratio ${row.ratioMedian.toFixed(2)} (rounds from ${row.ratioRange[0].toFixed(2)} to ${row.ratioRange[1].toFixed(2)})`,
    );
  }
  mkdirSync('bench/results', { recursive: true });
  writeFileSync('bench/results/head-to-head.json', `${JSON.stringify({ date: new Date().toISOString(), quality: DEFAULT_QUALITY, lights: LIGHTS, rows }, null, 2)}\n`);
});
