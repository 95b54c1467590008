// The speed/accuracy benchmark: every option set of bench/optionSets.ts, and every peer
// configuration (three.js, Babylon.js, PlayCanvas: bench/pages/peerDriver.ts; each frame held to
// the lit-pixel check first) on the same scene, as frame time (median and worst over FRAMES
// frames, each synchronised by a 1-pixel readPixels) against error (a frame read back, held to the float64 reference of the same scene),
// one Playwright test per size and object count, then a report with the Pareto front of each
// (bench/results/speed-accuracy.{json,md} and one SVG per group). Plus the flicker case: ghost
// lights switched by the GhostSystem (always `budget` on) and independently (how many are on
// changes, and three.js caches one program per light count).
//
// Each group writes its points to a partial file as it finishes, so a run cut short still leaves
// figures; the last hook merges them into the report and removes them once every group is in.
// It prints figures and asserts only what keeps the comparison honest: that both renderers drew
// the same flicker, and that each flicker case is the one it claims to be.
//
// GHOSTLIGHT_BENCH_FRAMES=20 shortens a trial run (the report's notes say how many were timed).

import { existsSync, readFileSync, rmSync, writeFileSync, mkdirSync, appendFileSync } from 'node:fs';
import { arch, cpus, release, totalmem, type } from 'node:os';
import { expect, test, type Page } from '@playwright/test';
import { measureError, upscaleBilinear, type ReferenceImage } from '../e2e/support/errorMeasure';
import { compareToRayCast, rayCast, rayCastSceneFromDescription, type RayCastImage } from '../e2e/support/rayCastReference';
import type { PixelReadback } from '../src/testing/instruments';
import { FEW_OPTION_SETS, OPTION_SETS, optionColumns, type OptionSet } from './optionSets';
import { ghostlightBench, independentFlickerMask } from './ghostlightBench';
import { threeBench, type BenchRunResult, type PixelFrame } from './pages/threeDriver';
import { peerBench, selectedPeers } from './pages/peerDriver';
import { litShare, requireLit } from './litPixels';
import { readReflectionRows, reflectionReport } from './reflectionReport';
import { flickerTable, markdownTable, parseResults, PEER, stringifyResults, writeReport, type BenchResults, type FlickerRow, type ResultPoint } from './report';
import { benchScene, FLICKER_BUDGET, toSceneDescription, type BenchScene } from './scenes/benchScene';
import { sphereMeshError } from '../src/render/sphereMeshError';
import { TESSELLATIONS, type Tessellation } from '../src/settings/quality';
import { sphereGeometry } from '../src/render/geometry';

/** Served by the Vite dev server to the page, which computes the reference there. */
const ERROR_MEASURE_URL = '/e2e/support/errorMeasure.ts';
type ErrorMeasure = typeof import('../e2e/support/errorMeasure');

interface Measured {
  error: NonNullable<ResultPoint['error']>;
  /** The frame itself, for the ray cast (which runs here, once per group). */
  frame: PixelReadback;
  lights: number;
  reference: { width: number; height: number; rgb: number[]; kind: number[] } | null;
}

const FRAMES = Math.max(1, Number(process.env.GHOSTLIGHT_BENCH_FRAMES ?? 100));
const LIGHTS = 8;
const SCENE_SEED = 1;
const SIZES = [
  { width: 640, height: 480 },
  { width: 128, height: 128 },
] as const;
const OBJECT_COUNTS = [100, 1_000, 5_000] as const;
/** Above this, only FEW_OPTION_SETS: SwiftShader draws 5,000 objects too slowly for all of them. */
const ALL_SETS_UP_TO = 1_000;

const FLICKER_SIZE = { width: 640, height: 480 };
const FLICKER_OBJECTS = 1_000;
const FLICKER_EVERY = 6;
/** At least 40 even in a shortened run: fewer would show too few switches and recompiles. */
const FLICKER_FRAMES = Math.max(FRAMES, 40);
/** Prime periods, so the four ghosts' on/off pattern (and the light count) keeps changing. */
const FLICKER_PERIODS = [3, 5, 7, 11];

const RESULTS = 'bench/results';
const NAME = 'speed-accuracy';
const groupKey = (size: { width: number; height: number }, objects: number): string => `${size.width}x${size.height}-${objects}`;
const partialPath = (key: string): string => `${RESULTS}/${NAME}.partial-${key}.json`;
const GROUP_KEYS = SIZES.flatMap((size) => OBJECT_COUNTS.map((objects) => groupKey(size, objects)));
const FLICKER_KEY = 'flicker';

/** The spheres' mesh error at each tessellation (the boxes are exact): the surface the pixel error cannot see. */
const meshErrorOf = (tessellation: Tessellation): number => sphereMeshError(sphereGeometry(TESSELLATIONS[tessellation].rings, TESSELLATIONS[tessellation].segments));

interface Partial {
  date: string;
  machine: string;
  frames: number;
  points?: ResultPoint[];
  flicker?: FlickerRow[];
}

function summary(times: readonly number[]): { median: number; worst: number } {
  const sorted = [...times].sort((a, b) => a - b);
  return { median: sorted[Math.floor(sorted.length / 2)]!, worst: sorted[sorted.length - 1]! };
}

let machine: string | null = null;

/** The OS and CPUs from Node; the browser and its GL renderer from the page (SwiftShader, normally). */
async function describeMachine(page: Page): Promise<string> {
  if (machine !== null) return machine;
  const gl = await page.evaluate(() => {
    const context = window.ghostlight!.world.renderer!.gl;
    const info = context.getExtension('WEBGL_debug_renderer_info');
    return {
      renderer: String(context.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : context.RENDERER)),
      version: String(context.getParameter(context.VERSION)),
    };
  });
  const processors = cpus();
  machine =
    `${type()} ${release()} ${arch()}, ${processors.length} × ${processors[0]?.model.trim() ?? 'unknown CPU'}, ` +
    `${Math.round(totalmem() / 2 ** 30)} GiB; Chromium ${page.context().browser()?.version() ?? '?'} headless; ` +
    `GL renderer "${gl.renderer}" (${gl.version})`;
  return machine;
}

function writePartial(key: string, content: Omit<Partial, 'date' | 'machine' | 'frames'>, machineText: string, frames = FRAMES): void {
  mkdirSync(RESULTS, { recursive: true });
  const partial: Partial = { date: new Date().toISOString(), machine: machineText, frames, ...content };
  // stringifyResults keeps a PSNR of Infinity (an exact frame), which plain JSON would make null.
  writeFileSync(partialPath(key), stringifyResults(partial as unknown as BenchResults));
}

const errorOf = (frame: PixelFrame, reference: ReferenceImage): NonNullable<ResultPoint['error']> => {
  const { worst, mean, psnr, over2 } = measureError(frame, reference);
  return { worst, mean, psnr, over2 };
};

/** The frame against the ray cast of the scene (upscaled to its size first, as for the other reference). */
function rayCastErrorOf(frame: PixelReadback, image: RayCastImage): NonNullable<ResultPoint['rayCast']> {
  const shown = frame.width === image.width && frame.height === image.height ? frame : upscaleBilinear(frame, image.width, image.height);
  const { interior, silhouette, mismatches } = compareToRayCast(shown, image);
  return { worst: interior.worst, mean: interior.mean, silhouetteMean: silhouette.mean, mismatches: mismatches.backgroundForSurface + mismatches.surfaceForBackground };
}

/** The label of each peer configuration's row: its material model and set-up. */
const PEER_LABELS: Record<string, string> = {
  [PEER]: 'three.js Phong',
  'Babylon.js': 'Babylon.js StandardMaterial',
  'Babylon.js (frozen)': 'Babylon.js StandardMaterial, frozen',
  PlayCanvas: 'PlayCanvas StandardMaterial, forward',
  'PlayCanvas (clustered)': 'PlayCanvas StandardMaterial, clustered',
};

const THREE_OPTIONS = {
  lighting: 'three.js Phong',
  scale: '100%',
  budget: LIGHTS,
  cutoff: 0,
  precision: 'highp',
  tessellation: 'standard',
  // Every peer draws each sphere at its own mesh.
  lod: 0,
};

for (const size of SIZES) {
  for (const objects of OBJECT_COUNTS) {
    test(`speed/accuracy ${size.width}×${size.height}, ${objects} objects`, async ({ page }) => {
      test.setTimeout(1_800_000);
      const scene = benchScene({ objects, lights: LIGHTS, seed: SCENE_SEED });
      const sets: readonly OptionSet[] = objects > ALL_SETS_UP_TO ? FEW_OPTION_SETS : OPTION_SETS;
      const ghostlight = ghostlightBench(page);
      const points: ResultPoint[] = [];
      // three.js is held to the reference of the first set (split 100% b8, standard tessellation, every light).
      let standard: ReferenceImage | null = null;
      let machineText = '';
      const ideal = rayCast(rayCastSceneFromDescription(toSceneDescription(scene), size.width, size.height));

      for (const set of sets) {
        await ghostlight.load(scene, size, { quality: set.quality });
        machineText ||= await describeMachine(page);
        const result = await ghostlight.run(FRAMES, { glErrorCheck: false });
        // The probe and the reference stay in the page: only the figures cross (a 640×480 probe is
        // 12 million numbers, which took Playwright longer to carry than the frames took to draw).
        await page.evaluate(`import('${ERROR_MEASURE_URL}').then((module) => { window.__errorMeasure = module; })`);
        const measured: Measured = await page.evaluate(
          ({ reference, keep }) => {
            const measure = (window as unknown as { __errorMeasure: ErrorMeasure }).__errorMeasure;
            const game = window.ghostlight!;
            const instruments = window.ghostlightInstruments!;
            game.step(1);
            const frame = instruments.readFrame();
            // Full resolution, everything else (tessellation, lights) as drawn: see the report's notes.
            game.setQuality(reference);
            game.step(1);
            const inputs = instruments.shadingInputs();
            const image = measure.referenceImage(instruments.probeSurface(), inputs);
            const { worst, mean, psnr, over2 } = measure.measureError(frame, image);
            return {
              error: { worst, mean, psnr, over2 },
              frame: { width: frame.width, height: frame.height, rgba: Array.from(frame.rgba) },
              lights: inputs.lights.length,
              reference: keep ? { width: image.width, height: image.height, rgb: Array.from(image.rgb), kind: Array.from(image.kind) } : null,
            };
          },
          { reference: { ...set.quality, resolutionScale: 1 }, keep: standard === null && set.quality.tessellation === 'standard' },
        );
        expect(measured.lights, 'every light of the scene is uploaded, so the reference has them all').toBe(LIGHTS);
        if (measured.reference) {
          const { width, height, rgb, kind } = measured.reference;
          standard = { width, height, rgb: Float64Array.from(rgb), kind: Uint8Array.from(kind) };
        }
        points.push({
          ...point('ghostlight', set.label, optionColumns(set.quality), size, objects, result, measured.error),
          meshError: meshErrorOf(set.quality.tessellation),
          rayCast: rayCastErrorOf(measured.frame, ideal),
        });
      }

      if (!standard) throw new Error('no standard-tessellation reference: the option sets measured none');
      // The last option set's frame: the yardstick of the peers' lit-pixel check.
      const ghostlightShare = litShare(await ghostlight.readPixels(), scene.clearColor);
      for (const peer of selectedPeers()) {
        const bench = peerBench(page, peer);
        await bench.load(scene, size);
        const peerFrame = await bench.readPixels();
        requireLit(peer.name, peerFrame, scene.clearColor, ghostlightShare);
        const result = await bench.run(FRAMES);
        // Each peer is held to the standard set's reference and to the ray cast, as three.js is:
        // three.js's spheres have the standard sphere's vertices (the other diagonal of each quad,
        // its mirror image: the same depth); Babylon's and PlayCanvas's are Ghostlight's own mesh.
        points.push({
          ...point(peer.name, PEER_LABELS[peer.name] ?? peer.name, { ...THREE_OPTIONS, lighting: PEER_LABELS[peer.name] ?? peer.name }, size, objects, result, errorOf(peerFrame, standard)),
          meshError: meshErrorOf('standard'),
          rayCast: rayCastErrorOf(peerFrame, ideal),
        });
      }

      writePartial(groupKey(size, objects), { points }, machineText);
      console.log(`${size.width}×${size.height}, ${objects} objects, ${LIGHTS} lights, ${FRAMES} frames\n${markdownTable({ date: '', machine: '', points })}`);
    });
  }
}

function point(
  renderer: string,
  label: string,
  options: Record<string, string | number>,
  size: { width: number; height: number },
  objects: number,
  result: BenchRunResult,
  error: NonNullable<ResultPoint['error']>,
): ResultPoint {
  const { median, worst } = summary(result.times);
  return { renderer, label, options, size: { ...size }, objects, lights: LIGHTS, frameTime: { median, worst, frames: result.times.length }, error };
}

test(`flicker at ${FLICKER_SIZE.width}×${FLICKER_SIZE.height}, ${FLICKER_OBJECTS} objects`, async ({ page }) => {
  test.setTimeout(900_000);
  const scene: BenchScene = benchScene({ objects: FLICKER_OBJECTS, lights: LIGHTS, seed: SCENE_SEED, flicker: true });
  const ghostlight = ghostlightBench(page);
  const three = threeBench(page);
  const rows: FlickerRow[] = [];
  const row = (renderer: string, flicker: string, result: BenchRunResult): FlickerRow => {
    const { median, worst } = summary(result.times);
    const on = result.ghostMasks.map((mask) => mask.toString(2).replace(/0/g, '').length);
    const switches = result.ghostMasks.filter((mask, i) => i > 0 && mask !== result.ghostMasks[i - 1]).length;
    return {
      renderer, flicker, programLinksAtLoad: result.programLinksAtLoad, programLinksDuringRun: result.programLinks,
      median, worst, worstOverMedian: worst / median, ghostsOn: `${Math.min(...on)}–${Math.max(...on)}`, switches, frames: result.times.length,
    };
  };

  // (a) The game's flicker: the GhostSystem picks exactly `budget` ghosts every FLICKER_EVERY frames.
  await ghostlight.load(scene, FLICKER_SIZE, { flickerEvery: FLICKER_EVERY });
  const machineText = await describeMachine(page);
  const ghostSystem = await ghostlight.run(FLICKER_FRAMES, { flickerEvery: FLICKER_EVERY, glErrorCheck: false });
  await three.load(scene, FLICKER_SIZE, { flickerEvery: FLICKER_EVERY });
  const threeGhostSystem = await three.run(FLICKER_FRAMES, { flickerEvery: FLICKER_EVERY });
  expect(threeGhostSystem.ghostMasks, 'three.js switched the same ghosts in the same frames as the GhostSystem').toEqual(ghostSystem.ghostMasks);
  for (const mask of ghostSystem.ghostMasks) expect(mask.toString(2).replace(/0/g, '').length, 'the GhostSystem keeps exactly budget ghosts on').toBe(FLICKER_BUDGET);
  rows.push(row('ghostlight', 'GhostSystem', ghostSystem), row(PEER, 'GhostSystem', threeGhostSystem));

  // (b) Each ghost on its own period: the number of lights on changes from frame to frame.
  await ghostlight.load(scene, FLICKER_SIZE, { ghostSystem: false });
  const independent = await ghostlight.run(FLICKER_FRAMES, { independentFlicker: FLICKER_PERIODS, glErrorCheck: false });
  await three.load(scene, FLICKER_SIZE);
  const threeIndependent = await three.run(FLICKER_FRAMES, { independentFlicker: FLICKER_PERIODS });
  const expected = Array.from({ length: FLICKER_FRAMES }, (_, i) => independentFlickerMask(i, FLICKER_PERIODS));
  expect(independent.ghostMasks, 'Ghostlight switched its ghost lights on their periods').toEqual(expected);
  expect(threeIndependent.ghostMasks, 'three.js switched its ghost lights on the same periods').toEqual(expected);
  rows.push(row('ghostlight', 'independent', independent), row(PEER, 'independent', threeIndependent));

  writePartial(FLICKER_KEY, { flicker: rows }, machineText, FLICKER_FRAMES);
  console.log(flickerTable(rows));
});

// After the last group (and after a failed one too: whatever finished is reported). The partial
// files go only once every group is in, so that a worker restarted after a failure, which runs this
// hook again with the later groups, still finds the earlier ones.
test.afterAll(() => {
  const partials = new Map<string, Partial>();
  for (const key of [...GROUP_KEYS, FLICKER_KEY]) {
    if (existsSync(partialPath(key))) partials.set(key, parseResults(readFileSync(partialPath(key), 'utf8')) as unknown as Partial);
  }
  if (partials.size === 0) return;
  const points = GROUP_KEYS.flatMap((key) => partials.get(key)?.points ?? []);
  const flicker = partials.get(FLICKER_KEY)?.flicker ?? [];
  const frames = [...new Set(GROUP_KEYS.flatMap((key) => (partials.has(key) ? [partials.get(key)!.frames] : [])))];
  const flickerFrames = partials.get(FLICKER_KEY)?.frames;
  const missing = [...GROUP_KEYS, FLICKER_KEY].filter((key) => !partials.has(key));
  const results: BenchResults & { flicker: FlickerRow[] } = {
    date: [...partials.values()].map((p) => p.date).sort()[0]!,
    machine: [...partials.values()][0]!.machine,
    notes: [
      `${frames.join(' / ')} frames timed per point, each frame Ghostlight's step(1) or a peer's render() then a 1-pixel gl.readPixels (the GPU finished); ` +
        `median = the ⌊n/2⌋-th of the sorted times, worst = the largest. Headless Chromium on SwiftShader (the CPU draws): other processes on the machine show in the times, the worst ones most.`,
      `Ghostlight is timed without its per-frame gl.getError() check (ghostlightBench's glErrorCheck: false; deterministic mode makes that round trip every step, no peer does).`,
      `Scene: benchScene({ objects, lights: ${LIGHTS}, seed: ${SCENE_SEED} }), boxes and spheres under ${LIGHTS} point lights; each option set loads it afresh with setQuality before loadScene (so the tessellation applies). ` +
        `${OPTION_SETS.length} option sets up to ${ALL_SETS_UP_TO} objects, ${FEW_OPTION_SETS.length} at 5,000 (${FEW_OPTION_SETS.map((s) => s.label).join(', ')}); the presets are measured as the player meets them; where a preset is the same quality as a labelled set, the pair of rows measures one setting twice, a check on the noise.`,
      `Error: after the timed frames, one more step and the frame read back (readFrame) at the option set's own quality, against the float64 reference of the same scene ` +
        `(e2e/support/errorMeasure.ts): the surface probe and shading inputs taken after setQuality({ ...quality, resolutionScale: 1 }) and a step, i.e. full resolution, the same tessellation and every uploaded light (all ${LIGHTS}), so a light budget or cut-off shows as error; ` +
        `a frame drawn at a lower resolution scale is upscaled bilinearly to the reference first, as the browser stretches the canvas. The reference is the exact shading of the rasterised surface: ` +
        `tessellation changes the surface itself, so the coarse/fine rows' pixel error measures shading only; how far the facets fall inside the true spheres is the "mesh err %" column (src/render/sphereMeshError.ts, exact, as a share of the radius: ` +
        `coarse ${(meshErrorOf('coarse') * 100).toFixed(3)}%, standard ${(meshErrorOf('standard') * 100).toFixed(3)}%, fine ${(meshErrorOf('fine') * 100).toFixed(3)}%), and a row with a coarser mesh than the standard is kept off the front, since it draws a different scene. ` +
        `The reference is taken for every option set, in its page (the probe and the float64 shading never leave the browser).`,
      `The "ray-cast" columns hold the same frame against the ray cast of the described scene (e2e/support/rayCastReference.ts: analytic boxes and spheres, every light, float64), which shares nothing with the GPU's rasterisation, so level of detail, sphere tessellation and interpolation show there: ` +
        `worst and mean over the interior, the mean over the silhouette (pixels within 1 px of an edge in either image), and the interior pixels showing another surface or the background. The front is still taken on the surface reference's mean error.`,
      `Each peer (three.js MeshPhongMaterial; Babylon.js StandardMaterial, default and frozen; PlayCanvas StandardMaterial, forward and clustered: bench/pages/) is measured against the reference of the first set (split 100% b8: standard tessellation, every light; every set with those has the same reference), ` +
        `its frame first held to the lit-pixel check against Ghostlight's. Their lighting differs from the seed's formula in ways bench/scenes/benchScene.ts and the mappings (bench/scenes/*Mapping.ts) list ` +
        `(three.js: specular weighted by n·l, Schlick Fresnel on the specular colour, the other diagonal of each sphere quad; PlayCanvas: its own falloff), so a peer's error is partly model, not precision.`,
      `Flicker (${FLICKER_SIZE.width}×${FLICKER_SIZE.height}, ${FLICKER_OBJECTS} objects, quality high, ${flickerFrames ?? '–'} frames): four of the ${LIGHTS} lights are ghosts. "GhostSystem": the game's flicker, exactly ${FLICKER_BUDGET} on, a new pick every ${FLICKER_EVERY} frames, three.js mirroring it; ` +
        `"independent": ghost k on while ⌊frame / period_k⌋ is even, periods ${FLICKER_PERIODS.join(', ')} frames, Ghostlight through Light.enabled of the lights named ghost-light-N (loaded without the GhostSystem), three.js through light.visible, so the number on changes and three.js links a program per light count it meets. See the flicker table.`,
      ...(missing.length > 0 ? [`Incomplete run: no figures for ${missing.join(', ')}.`] : []),
    ],
    points,
    referenceMeshError: meshErrorOf('standard'),
    flicker,
  };
  const reflections = readReflectionRows();
  writeReport(results, RESULTS, NAME, reflections ? [`## Reflection options (bench/results/reflections.json, its own run of ${reflections.date})\n\n${reflectionReport(reflections.rounds, reflections.framesPerRound, reflections.rows)}`] : []);
  if (flicker.length > 0) {
    appendFileSync(`${RESULTS}/${NAME}.md`, `\n## Flicker: ${FLICKER_SIZE.width}×${FLICKER_SIZE.height}, ${FLICKER_OBJECTS} objects, quality high\n\n${flickerTable(flicker)}`);
  }
  if (missing.length === 0) for (const key of partials.keys()) rmSync(partialPath(key));

  const at = (width: number, height: number, objects: number) => (p: ResultPoint): boolean =>
    p.size.width === width && p.size.height === height && p.objects === objects;
  const lines = [`speed/accuracy summary (${results.machine})`];
  for (const { width, height } of SIZES) {
    if (points.some(at(width, height, 1_000))) lines.push('', `${width}×${height}, 1000 objects:`, markdownTable(results, at(width, height, 1_000)));
  }
  if (flicker.length > 0) lines.push(`flicker, ${FLICKER_SIZE.width}×${FLICKER_SIZE.height}, ${FLICKER_OBJECTS} objects:`, flickerTable(flicker));
  if (missing.length > 0) lines.push(`missing: ${missing.join(', ')} (partial files kept)`);
  console.log(lines.join('\n'));
});
