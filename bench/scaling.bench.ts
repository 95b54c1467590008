// Issue 6's scaling curves: frame time against the number of objects (8 lights) and against the
// number of lights in the scene (1,000 objects), at 128×128 and 640×480, Ghostlight at its default
// quality and every peer configuration (three.js, Babylon.js, Babylon.js frozen, PlayCanvas,
// PlayCanvas clustered; GHOSTLIGHT_BENCH_PEERS picks some by name) on the same benchScene in the
// same run. Per point all pages stay loaded and are timed in rotating rounds (bench/interleave.ts
// interleaveAll), so the ratios are measured side by side; each timed frame ends with a 1-pixel
// gl.readPixels (the GPU has finished it). Every page's first frame is held to the lit-pixel check
// (bench/litPixels.ts) before it is timed. After the rounds each page reports what its last frame
// drew: draw calls and lights evaluated.
//
// A renderer that cannot load a point (three.js may fail to link a program for 64 or 256 point
// lights on SwiftShader, or take longer than GHOSTLIGHT_SCALING_LOAD_SECONDS to) is recorded as
// failed with its reason, the other is timed alone, and the run goes on. The results are written
// after every point (so a run cut short keeps what it measured): bench/results/scaling.json,
// scaling.md and the plots scaling-{objects,lights}-WxH.svg, one per size. Prints figures and asserts
// nothing about time; part of `npm run bench`.
//
// Environment (the defaults are estimated, from the head-to-head figures, to keep the whole run
// under 20 minutes on the 2-core development machine; POINT_SECONDS caps any one point):
//   GHOSTLIGHT_SCALING_ROUNDS          rounds per point (8)
//   GHOSTLIGHT_SCALING_FRAMES          frames per renderer per round (4)
//   GHOSTLIGHT_SCALING_POINT_SECONDS   stop a point's rounds once it has taken this long, after 3 rounds (150)
//   GHOSTLIGHT_SCALING_LOAD_SECONDS    give up on a renderer whose load takes longer (240)
//   GHOSTLIGHT_SCALING_OBJECTS         the object sweep, comma-separated (100,1000,5000,20000)
//   GHOSTLIGHT_SCALING_LIGHTS          the light sweep (1,8,64,256)
//   GHOSTLIGHT_SCALING_SIZES           the sizes (128x128,640x480)
//   GHOSTLIGHT_SCALING_OUT             where the files go (bench/results)

import { mkdirSync, writeFileSync } from 'node:fs';
import { arch, cpus, release, totalmem, type } from 'node:os';
import { join } from 'node:path';
import { test, type Browser, type Page } from '@playwright/test';
import { DEFAULT_QUALITY, QUALITY_PRESETS } from '../src/settings/quality';
import { SCENE_LIGHT_LIMIT } from '../src/lighting/limits';
import { ghostlightBench } from './ghostlightBench';
import { envInteger, interleaveAll, median, roundRatios, summarise, type TimeSummary } from './interleave';
import { requireLit } from './litPixels';
import { peerBench, primePeerPages, selectedPeers, THREE, type PeerPage } from './pages/peerDriver';
import type { FrameCounts, RendererBench } from './pages/threeDriver';
import { escapeXml, svgLinePlot, type LineSeries } from './report';
import { benchScene, MAX_OBJECTS } from './scenes/benchScene';

const ROUNDS = envInteger('GHOSTLIGHT_SCALING_ROUNDS', 8);
const FRAMES_PER_ROUND = envInteger('GHOSTLIGHT_SCALING_FRAMES', 4);
const POINT_SECONDS = envInteger('GHOSTLIGHT_SCALING_POINT_SECONDS', 150);
const LOAD_SECONDS = envInteger('GHOSTLIGHT_SCALING_LOAD_SECONDS', 240);
const OUT = process.env.GHOSTLIGHT_SCALING_OUT ?? 'bench/results';

function envList(name: string, fallback: string, max: number): number[] {
  const raw = process.env[name]?.trim() || fallback;
  const values = raw.split(',').map((part) => Number(part.trim()));
  if (values.some((v) => !Number.isInteger(v) || v < 1 || v > max)) throw new Error(`${name} is "${raw}"; expected whole numbers from 1 to ${max}, comma-separated`);
  return values;
}

const OBJECT_COUNTS = envList('GHOSTLIGHT_SCALING_OBJECTS', '100,1000,5000,20000', MAX_OBJECTS);
const LIGHT_COUNTS = envList('GHOSTLIGHT_SCALING_LIGHTS', '1,8,64,256', SCENE_LIGHT_LIMIT);
const SIZES = (process.env.GHOSTLIGHT_SCALING_SIZES?.trim() || '128x128,640x480').split(',').map((text) => {
  const match = /^(\d+)x(\d+)$/.exec(text.trim());
  if (!match) throw new Error(`GHOSTLIGHT_SCALING_SIZES has "${text}"; expected WIDTHxHEIGHT, like 640x480`);
  return { width: Number(match[1]), height: Number(match[2]) };
});
/** The lights of the object sweep and the objects of the light sweep. */
const SWEEP_LIGHTS = 8;
const SWEEP_OBJECTS = 1_000;
const SCENE_SEED = 1;

const GHOSTLIGHT = 'ghostlight';
type Sweep = 'objects' | 'lights';

interface Figures extends TimeSummary, FrameCounts {
  loadSeconds: number;
}

type Outcome = { ok: true; figures: Figures } | { ok: false; failed: string };

interface ScalingPoint {
  size: { width: number; height: number };
  objects: number;
  lights: number;
  sweeps: Sweep[];
  rounds: number;
  framesPerRound: number;
  ghostlight: Outcome;
  three: Outcome;
  /** Median over rounds of (Ghostlight's median frame in the round / three.js's); null unless both ran. */
  ratioMedian: number | null;
  ratioRange: [number, number] | null;
  /** Every peer configuration timed in the same rounds (three.js too), by name, with Ghostlight's ratio to it. */
  peers: Record<string, { outcome: Outcome; ratioMedian: number | null; ratioRange: [number, number] | null }>;
}

function points(): { size: { width: number; height: number }; objects: number; lights: number; sweeps: Sweep[] }[] {
  const list: ReturnType<typeof points> = [];
  for (const size of SIZES) {
    const add = (objects: number, lights: number, sweep: Sweep): void => {
      const known = list.find((p) => p.size === size && p.objects === objects && p.lights === lights);
      if (known) known.sweeps.push(sweep);
      else list.push({ size, objects, lights, sweeps: [sweep] });
    };
    for (const objects of OBJECT_COUNTS) add(objects, SWEEP_LIGHTS, 'objects');
    for (const lights of LIGHT_COUNTS) add(SWEEP_OBJECTS, lights, 'lights');
  }
  return list;
}

const message = (error: unknown): string => (error instanceof Error ? error.message : String(error)).split('\n')[0]!.slice(0, 400);

async function withTimeout<T>(promise: Promise<T>, seconds: number, what: string): Promise<T> {
  let timer: NodeJS.Timeout | undefined;
  const timeout = new Promise<never>((_, reject) => {
    timer = setTimeout(() => reject(new Error(`${what} did not finish within ${seconds} s`)), seconds * 1000);
  });
  try {
    return await Promise.race([promise, timeout]);
  } finally {
    clearTimeout(timer);
  }
}

/** One renderer's page for one point: opened, loaded (or failed), run, closed. */
interface Side<B extends RendererBench = RendererBench> {
  bench: B;
  page: Page;
  loadSeconds: number;
  failed: string | null;
}

async function openSide<B extends RendererBench>(
  browser: Browser, make: (page: Page) => B, load: (bench: B) => Promise<void>, checkFrame: (bench: B) => Promise<void>,
): Promise<Side<B>> {
  const page = await browser.newPage();
  const bench = make(page);
  const start = Date.now();
  try {
    await withTimeout(load(bench), LOAD_SECONDS, `${bench.name}'s load`);
    const loadSeconds = (Date.now() - start) / 1000;
    // A renderer that draws nothing fails here, loudly, rather than being timed.
    await checkFrame(bench);
    return { bench, page, loadSeconds, failed: null };
  } catch (error) {
    const side = { bench, page, loadSeconds: (Date.now() - start) / 1000, failed: `load: ${message(error)}` };
    // At once: a load still compiling would otherwise take the CPU from the other renderer's frames.
    await closeSide(side);
    return side;
  }
}

async function closeSide(side: Side): Promise<void> {
  await withTimeout(side.page.close(), 60, 'closing the page').catch(() => undefined);
}

async function figuresOf(side: Side, times: number[]): Promise<Outcome> {
  if (side.failed !== null) return { ok: false, failed: side.failed };
  try {
    const counts = await side.bench.frameStats();
    return { ok: true, figures: { ...summarise(times), ...counts, loadSeconds: side.loadSeconds } };
  } catch (error) {
    return { ok: false, failed: `frameStats: ${message(error)}` };
  }
}

// ---------------------------------------------------------------------------------------------
// Report

const ms = (value: number): string => value.toFixed(1);

function cells(outcome: Outcome): string[] {
  if (!outcome.ok) return [`failed: ${outcome.failed.replace(/\|/g, '\\|')}`, '', '', ''];
  const f = outcome.figures;
  return [`${ms(f.median)} (${ms(f.worst)})`, String(f.frames), String(f.drawCalls), String(f.lightsEvaluated)];
}

/** Every peer configuration at every point: its median (worst) frame, draws, and Ghostlight's ratio to it. */
function peersTable(rows: readonly ScalingPoint[]): string {
  const names = [...new Set(rows.flatMap((p) => Object.keys(p.peers)))];
  const lines = [
    `| size | objects | lights | ${names.map((name) => `${name} ms, median (worst) · draws · ratio G / it`).join(' | ')} |`,
    `| --- | ---: | ---: | ${names.map(() => '---').join(' | ')} |`,
  ];
  for (const p of rows) {
    const cellOf = (name: string): string => {
      const peer = p.peers[name];
      if (!peer) return '–';
      if (!peer.outcome.ok) return `failed: ${peer.outcome.failed.replace(/\|/g, '\\|')}`;
      const f = peer.outcome.figures;
      return `${ms(f.median)} (${ms(f.worst)}) · ${f.drawCalls} · ${peer.ratioMedian === null ? '–' : peer.ratioMedian.toFixed(2)}`;
    };
    lines.push(`| ${p.size.width}×${p.size.height} | ${p.objects} | ${p.lights} | ${names.map(cellOf).join(' | ')} |`);
  }
  return lines.join('\n');
}

function table(rows: readonly ScalingPoint[], sweep: Sweep): string {
  const lines = [
    `| size | objects | lights | Ghostlight ms, median (worst) | frames | draw calls | lights evaluated | three.js ms, median (worst) | frames | draw calls | lights evaluated¹ | ratio G / t, median (range) | rounds × frames |`,
    `| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | --- |`,
  ];
  for (const p of rows.filter((r) => r.sweeps.includes(sweep))) {
    const ratio = p.ratioMedian === null ? '–' : `${p.ratioMedian.toFixed(2)} (${p.ratioRange![0].toFixed(2)} to ${p.ratioRange![1].toFixed(2)})`;
    lines.push(
      `| ${p.size.width}×${p.size.height} | ${p.objects} | ${p.lights} | ${cells(p.ghostlight).join(' | ')} | ${cells(p.three).join(' | ')} | ${ratio} | ${p.rounds} × ${p.framesPerRound} |`,
    );
  }
  return lines.join('\n');
}

const NOTES = [
  `Ghostlight at its default quality (${DEFAULT_QUALITY}: ${JSON.stringify(QUALITY_PRESETS[DEFAULT_QUALITY])}), the default light budget and cut-off; three.js MeshPhongMaterial (bench/pages/three.ts). Scene: benchScene({ objects, lights, seed: ${SCENE_SEED} }).`,
  `A frame: Ghostlight's step(1) or three.js's render(), then a 1-pixel gl.readPixels, so the GPU has finished it. Ghostlight is timed without deterministic mode's per-step gl.getError() (three.js makes no such call).`,
  `Per point both pages are loaded and timed in rounds of the given frames each, alternately (the order swapped every round); the ratio is the median over rounds of Ghostlight's round median over three.js's. Median = the ⌊n/2⌋-th of the sorted frame times, worst = the largest. A point stops early once it has taken ${POINT_SECONDS} s (after 3 rounds).`,
  `Draw calls and lights evaluated are those of the last frame timed. Ghostlight: its renderer's frameStats (src/render/renderer.ts): each lit draw evaluates the at most 8 lights that reach its object most strongly, summed over the draws. ¹ three.js evaluates every visible point light in every draw, so its figure is its draw calls (renderer.info.render.calls) × the scene's point lights.`,
  `A failed renderer (a program that does not link, a load over ${LOAD_SECONDS} s) is listed with its reason; the other renderer is then timed alone and the point has no ratio.`,
];

function describeMachine(browser: Browser): string {
  const processors = cpus();
  return `${type()} ${release()} ${arch()}, ${processors.length} × ${processors[0]?.model.trim() ?? 'unknown CPU'}, ${Math.round(totalmem() / 2 ** 30)} GiB; Chromium ${browser.version()} headless (SwiftShader)`;
}

/** One line per renderer (Ghostlight, then every peer configuration) for one sweep at one size. */
function plotSeries(rows: readonly ScalingPoint[], sweep: Sweep, size: { width: number; height: number }): LineSeries[] {
  const here = rows.filter((p) => p.sweeps.includes(sweep) && p.size.width === size.width && p.size.height === size.height);
  const x = (p: ScalingPoint): number => (sweep === 'objects' ? p.objects : p.lights);
  const names = [...new Set(here.flatMap((p) => Object.keys(p.peers)))];
  const renderers: [string, string, (p: ScalingPoint) => Outcome | undefined][] = [
    [GHOSTLIGHT, 'Ghostlight', (p) => p.ghostlight],
    ...names.map((name): [string, string, (p: ScalingPoint) => Outcome | undefined] => [name, name, (p) => p.peers[name]?.outcome]),
  ];
  return renderers.map(([renderer, label, pick]) => ({
    label,
    renderer,
    // The tuned configuration of an engine shares its colour: dashed to tell it apart.
    dashed: /\((frozen|clustered)\)$/.test(label),
    points: here.flatMap((p) => {
      const outcome = pick(p);
      return outcome?.ok ? [{ x: x(p), y: outcome.figures.median }] : [];
    }),
    failed: here.filter((p) => pick(p)?.ok === false).map(x),
  }));
}

const plotFile = (sweep: Sweep, size: { width: number; height: number }): string => `scaling-${sweep}-${size.width}x${size.height}.svg`;

function writeResults(rows: readonly ScalingPoint[], machine: string, date: string): void {
  mkdirSync(OUT, { recursive: true });
  const settings = { rounds: ROUNDS, framesPerRound: FRAMES_PER_ROUND, pointSeconds: POINT_SECONDS, loadSeconds: LOAD_SECONDS, sweepLights: SWEEP_LIGHTS, sweepObjects: SWEEP_OBJECTS, seed: SCENE_SEED };
  writeFileSync(join(OUT, 'scaling.json'), `${JSON.stringify({ date, machine, quality: DEFAULT_QUALITY, settings, notes: NOTES, points: rows }, null, 2)}\n`);
  const plots = (sweep: Sweep, title: string, xTitle: string): string[] =>
    SIZES.flatMap((size) => {
      const file = plotFile(sweep, size);
      writeFileSync(join(OUT, file), svgLinePlot({ title: `${title}, ${size.width}×${size.height}`, xTitle, series: plotSeries(rows, sweep, size) }));
      return [`![${escapeXml(`${title}, ${size.width}×${size.height}`)}](${file})`, ''];
    });
  const md = [
    '# scaling',
    '',
    `- date: ${date}`,
    `- machine: ${machine}`,
    ...NOTES.map((note) => `- ${note}`),
    '',
    `## Against objects (${SWEEP_LIGHTS} lights)`,
    '',
    ...plots('objects', `Frame time against objects (${SWEEP_LIGHTS} lights)`, 'objects in the scene'),
    table(rows, 'objects'),
    '',
    `## Against lights (${SWEEP_OBJECTS} objects)`,
    '',
    ...plots('lights', `Frame time against lights (${SWEEP_OBJECTS.toLocaleString('en-US')} objects)`, 'point lights in the scene'),
    table(rows, 'lights'),
    '',
    '## Every peer (the same rounds)',
    '',
    'Each configuration is timed in the same rounds as Ghostlight and three.js (bench/interleave.ts interleaveAll: every renderer in turn, the order rotated each round); the plots show every one of them.',
    '',
    peersTable(rows),
    '',
  ];
  writeFileSync(join(OUT, 'scaling.md'), md.join('\n'));
}

// ---------------------------------------------------------------------------------------------

test(`scaling: Ghostlight (${DEFAULT_QUALITY}) and every peer against objects and lights`, async ({ browser }) => {
  test.setTimeout(4 * 3_600_000);
  const date = new Date().toISOString();
  const machine = describeMachine(browser);
  const rows: ScalingPoint[] = [];
  const peers = selectedPeers();
  await primePeerPages(browser, peers);
  for (const { size, objects, lights, sweeps } of points()) {
    const scene = benchScene({ objects, lights, seed: SCENE_SEED });
    let ghostlightShare: number | undefined;
    const g = await openSide(browser, ghostlightBench, (bench) => bench.load(scene, size, { quality: QUALITY_PRESETS[DEFAULT_QUALITY] }), async (bench) => {
      ghostlightShare = requireLit(bench.name, await bench.readPixels(), scene.clearColor);
    });
    const peerSides: { peer: PeerPage; side: Side }[] = [];
    for (const peer of peers) {
      const side = await openSide(browser, (page) => peerBench(page, peer), (bench) => bench.load(scene, size), async (bench) => {
        requireLit(bench.name, await bench.readPixels(), scene.clearColor, ghostlightShare);
      });
      peerSides.push({ peer, side });
    }
    // A side that failed yields NaN, which the figures leave out; the other side is timed alone.
    const run = <B extends RendererBench>(side: Side<B>, timed: (bench: B, frames: number) => Promise<{ times: number[] }>) => async (frames: number): Promise<number[]> => {
      if (side.failed !== null) return [NaN];
      try {
        return (await timed(side.bench, frames)).times;
      } catch (error) {
        side.failed = `run: ${message(error)}`;
        return [NaN];
      }
    };
    const everyFailed = g.failed !== null && peerSides.every(({ side }) => side.failed !== null);
    const measured = await interleaveAll(
      [run(g, (bench, frames) => bench.run(frames, { glErrorCheck: false })), ...peerSides.map(({ side }) => run(side, (bench, frames) => bench.run(frames)))],
      { rounds: everyFailed ? 0 : ROUNDS, framesPerRound: FRAMES_PER_ROUND, maxSeconds: POINT_SECONDS },
    );
    const finite = (times: number[]): number[] => times.filter(Number.isFinite);
    const ghostlight = await figuresOf(g, finite(measured.times[0]!));
    const peerFigures: ScalingPoint['peers'] = {};
    for (const [i, { peer, side }] of peerSides.entries()) {
      const outcome = await figuresOf(side, finite(measured.times[i + 1]!));
      const ratios = ghostlight.ok && outcome.ok ? roundRatios(measured, 0, i + 1).filter(Number.isFinite) : [];
      peerFigures[peer.name] = {
        outcome,
        ratioMedian: ratios.length > 0 ? median(ratios) : null,
        ratioRange: ratios.length > 0 ? [Math.min(...ratios), Math.max(...ratios)] : null,
      };
      await closeSide(side);
    }
    await closeSide(g);
    const three = peerFigures[THREE.name] ?? { outcome: { ok: false, failed: 'not run (GHOSTLIGHT_BENCH_PEERS)' } as Outcome, ratioMedian: null, ratioRange: null };
    const row: ScalingPoint = {
      size, objects, lights, sweeps, rounds: measured.rounds, framesPerRound: FRAMES_PER_ROUND, ghostlight, three: three.outcome,
      ratioMedian: three.ratioMedian, ratioRange: three.ratioRange, peers: peerFigures,
    };
    rows.push(row);
    writeResults(rows, machine, date);
    const text = (name: string, outcome: Outcome): string =>
      outcome.ok
        ? `${name} ${ms(outcome.figures.median)} ms (worst ${ms(outcome.figures.worst)}, ${outcome.figures.frames} frames, ${outcome.figures.drawCalls} draws, ${outcome.figures.lightsEvaluated} lights evaluated, load ${outcome.figures.loadSeconds.toFixed(1)} s)`
        : `${name} FAILED (${outcome.failed})`;
    console.log(
      `${size.width}×${size.height}, ${objects} objects, ${lights} light${lights === 1 ? '' : 's'} [${sweeps.join(', ')}]: ${text('Ghostlight', ghostlight)}; ` +
        Object.entries(peerFigures).map(([name, p]) => `${text(name, p.outcome)}, ratio ${p.ratioMedian === null ? '–' : p.ratioMedian.toFixed(2)}`).join('; ') +
        ` over ${measured.rounds} rounds of ${FRAMES_PER_ROUND} frames (${measured.seconds.toFixed(0)} s)`,
    );
  }
  console.log(`scaling: wrote ${join(OUT, 'scaling.json')}, scaling.md and the plots scaling-{objects,lights}-WxH.svg`);
});
