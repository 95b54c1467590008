// The reflection options' rows of the speed/accuracy trade: each option (no mirror, the mirror image
// at full, half or quarter resolution, only light sources mirrored, a distance cut-off) on the
// default preset, timed in interleaved rounds (every option's page in turn each round, the order
// rotated), its cost as the per-round ratio to "off", and its error against the float64 ray cast
// with one mirror bounce (e2e/support/rayCastReference.ts), the mirror's interior apart from the
// rest. Workloads: the mirror scene of the reflection checks (e2e/support/mirrorScene.ts) at two
// sizes, the head-to-head's scene on a mirror floor, and level 1 as played. Writes bench/results/reflections.json and .md; asserts nothing
// about time.

import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { expect, test, type Browser, type Page } from '@playwright/test';
import { parseLevel } from '../src/maze/level';
import { QUALITY_PRESETS, type RenderQuality } from '../src/settings/quality';
import type { PixelReadback, ShadingInputsReadback } from '../src/testing/instruments';
import type { SceneDescription } from '../src/scene/description';
import { cameraOfDescription, compareToRayCast, rayCast, rayCastSceneFromInputs, type RayCastImage } from '../e2e/support/rayCastReference';
import { liveMazeRayCast } from '../e2e/support/liveMazeRayCast';
import { mirrorErrorByReflected } from '../e2e/support/mirrorErrors';
import { upscaleBilinear } from '../e2e/support/errorMeasure';
import { mirrorScene } from '../e2e/support/mirrorScene';
import { envInteger, median } from './interleave';
import { readReflectionRows, REFLECTION_RESULTS, reflectionReport, type ReflectionError, type ReflectionRow } from './reflectionReport';
import { benchScene, toSceneDescription } from './scenes/benchScene';

const ROUNDS = envInteger('GHOSTLIGHT_BENCH_ROUNDS', 10);
const FRAMES_PER_ROUND = 5;
const LEVEL1 = parseLevel(readFileSync(new URL('../public/levels/level1.txt', import.meta.url), 'utf8'), 'level1.txt');

interface Option {
  label: string;
  quality: RenderQuality;
}

const high = QUALITY_PRESETS.high;
/** `cut`: the workload's distance cut-off, shorter than its farthest reflected paths. */
const optionsFor = (cut: number): readonly Option[] => [
  { label: 'off', quality: { ...high, reflection: 'off' } },
  { label: 'full', quality: { ...high, reflection: 'full' } },
  { label: 'half', quality: { ...high, reflection: 'half' } },
  { label: 'quarter', quality: { ...high, reflection: 'quarter' } },
  { label: 'full, light sources', quality: { ...high, reflectedObjects: 'light-sources' } },
  { label: `full, cut at ${cut}`, quality: { ...high, reflectionDistance: cut } },
  { label: 'preset medium', quality: { ...QUALITY_PRESETS.medium } },
  { label: 'preset low', quality: { ...QUALITY_PRESETS.low } },
];

/** The frame (upscaled to the ray cast's size where a preset draws smaller, as the browser shows it) against the ray cast. */
function errorOf(frame: PixelReadback, image: RayCastImage, apart?: { label: string; entities: ReadonlySet<number> }): ReflectionError {
  const shown = frame.width === image.width ? frame : upscaleBilinear(frame, image.width, image.height);
  const result = compareToRayCast(shown, image);
  const interior = { worst: result.interior.worst, mean: result.interior.mean };
  if (!apart) return { interior, mirror: { worst: result.mirror.worst, mean: result.mirror.mean, pixels: result.mirror.pixels }, apart: null };
  const groups = mirrorErrorByReflected(shown, image, result.mask, (entity) => (apart.entities.has(entity) ? 'apart' : 'rest'));
  const rest = groups.get('rest') ?? { pixels: 0, worst: 0 };
  const set = groups.get('apart') ?? { pixels: 0, worst: 0 };
  return { interior, mirror: { worst: rest.worst, mean: result.mirror.mean, pixels: rest.pixels }, apart: { label: apart.label, worst: set.worst, pixels: set.pixels } };
}

interface Workload {
  name: string;
  width: number;
  height: number;
  options: readonly Option[];
  /** Opens the page drawing this workload at `quality`. */
  open(browser: Browser, quality: RenderQuality): Promise<Page>;
  /** The frame's error against the ray cast, in the page's present state. */
  error(page: Page): Promise<ReflectionError>;
}

/** The room page with a scene of its own, deterministic. */
function sceneWorkload(name: string, scene: SceneDescription, width: number, height: number, cut: number): Workload {
  return {
    name: `${name} ${width}×${height}`, width, height, options: optionsFor(cut),
    async open(browser, quality) {
      const page = await browser.newPage({ viewport: { width: Math.max(width, 320), height: Math.max(height, 240) } });
      await page.goto(`/?scene=room&deterministic&seed=1&size=${width}x${height}`);
      await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
      await page.evaluate(({ scene, quality }) => {
        window.ghostlight!.setQuality(quality);
        window.ghostlight!.loadScene(scene);
        window.ghostlight!.step(1);
      }, { scene, quality });
      return page;
    },
    async error(page) {
      // The scene as it stands (a bench scene's ghosts switch their lights as it runs).
      const { frame, inputs } = await page.evaluate(() => ({ frame: window.ghostlightInstruments!.readFrame(), inputs: window.ghostlightInstruments!.shadingInputs() as ShadingInputsReadback }));
      const { position: _position, ...lens } = cameraOfDescription(scene);
      return errorOf(frame, rayCast(rayCastSceneFromInputs(inputs, lens, width, height, { emitters: inputs.emitterTransformations })));
    },
  };
}

/** Level 1 being played; every page steps the same frames, so all stand in the same state. */
function levelWorkload(width: number, height: number): Workload {
  return {
    name: `level 1 ${width}×${height}`, width, height, options: optionsFor(12),
    async open(browser, quality) {
      const page = await browser.newPage({ viewport: { width, height } });
      await page.goto(`/?deterministic&seed=7&size=${width}x${height}&level=level1&play`);
      await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
      await page.evaluate((quality) => {
        window.ghostlightGame!.instance.setQuality(quality);
        window.ghostlightGame!.step(1);
      }, quality);
      return page;
    },
    async error(page) {
      const { frame, inputs } = await page.evaluate(() => ({ frame: window.ghostlightInstruments!.readFrame(), inputs: window.ghostlightInstruments!.shadingInputs() as ShadingInputsReadback }));
      const scene = liveMazeRayCast(LEVEL1, inputs, width, height);
      // Pellets are 6×8 facets on the GPU, exact spheres in the ray cast: their reflections apart.
      return errorOf(frame, rayCast(scene), { label: 'pellets', entities: scene.pelletEntities });
    },
  };
}

/** Times `frames` frames of the page's world: a step and a 1-pixel readPixels, which waits for the GPU. */
function timeFrames(page: Page, frames: number): Promise<number[]> {
  return page.evaluate((frames) => {
    const step = window.ghostlightGame ? (n: number) => window.ghostlightGame!.step(n) : (n: number) => window.ghostlight!.step(n);
    const renderer = (window.ghostlightGame?.instance ?? window.ghostlight)!.world.renderer!;
    renderer.checkErrors = false;
    const gl = renderer.gl;
    const pixel = new Uint8Array(4);
    const times: number[] = [];
    for (let i = 0; i < frames; i++) {
      const start = performance.now();
      step(1);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      times.push(performance.now() - start);
    }
    return times;
  }, frames);
}

/** The head-to-head's scene (100 objects, 8 lights) on the peers' mirror floor (bench/scenes/mirrorFloor.ts), r = 0.5. */
const BENCH_SCENE = toSceneDescription(benchScene({ objects: 100, lights: 8, seed: 1, mirrorFloor: { reflectance: 0.5 } }));

const WORKLOADS = [
  sceneWorkload('mirror scene', mirrorScene(), 640, 480, 4),
  sceneWorkload('mirror scene', mirrorScene(), 160, 120, 4),
  sceneWorkload('bench scene, 100 objects,', BENCH_SCENE, 640, 480, 12),
  levelWorkload(640, 480),
];
const rows: ReflectionRow[] = [];

for (const workload of WORKLOADS) {
  test(`reflection options, ${workload.name}`, async ({ browser }) => {
    test.setTimeout(1_800_000);
    const pages: Page[] = [];
    for (const option of workload.options) pages.push(await workload.open(browser, option.quality));
    const times: number[][] = workload.options.map(() => []);
    const ratios: number[][] = workload.options.map(() => []);
    for (let round = 0; round < ROUNDS; round++) {
      const medians: number[] = new Array(workload.options.length).fill(0);
      for (let k = 0; k < workload.options.length; k++) {
        const index = (k + round) % workload.options.length;
        const frames = await timeFrames(pages[index]!, FRAMES_PER_ROUND);
        times[index]!.push(...frames);
        medians[index] = median(frames);
      }
      medians.forEach((value, index) => ratios[index]!.push(value / medians[0]!));
    }
    for (let index = 0; index < workload.options.length; index++) {
      const page = pages[index]!;
      const stats = await page.evaluate(() => {
        const { drawCalls, mirroredDrawCalls } = (window.ghostlightGame?.instance ?? window.ghostlight)!.world.renderer!.frameStats;
        return { drawCalls, mirroredDrawCalls };
      });
      const error = await workload.error(page);
      const row: ReflectionRow = {
        workload: workload.name, option: workload.options[index]!.label,
        medianMs: median(times[index]!), costOverOff: median(ratios[index]!), costRange: [Math.min(...ratios[index]!), Math.max(...ratios[index]!)],
        ...stats,
        ...error,
      };
      rows.push(row);
      console.log(
        `${workload.name}, ${row.option}: ${row.medianMs.toFixed(1)} ms, ×${row.costOverOff.toFixed(2)} over off (${row.costRange.map((r) => r.toFixed(2)).join(' to ')}); ` +
          `draws ${row.drawCalls} (${row.mirroredDrawCalls} mirrored); interior worst ${row.interior.worst}, mean ${row.interior.mean.toFixed(3)}; ` +
          `mirror worst ${row.mirror.worst}, mean ${row.mirror.mean.toFixed(3)} over ${row.mirror.pixels} px` +
          (row.apart ? `; ${row.apart.label} in the mirror worst ${row.apart.worst} over ${row.apart.pixels} px` : ''),
      );
      // A mirror at some resolution that drew nothing would measure nothing (light sources only, or a
      // cut-off, may rightly leave a scene's mirror empty).
      if (['full', 'half', 'quarter'].includes(row.option)) expect(row.mirroredDrawCalls, `${row.option} drew its mirror`).toBeGreaterThan(0);
      await page.close();
    }
    writeResults();
  });
}

/** This run's rows over those a run of other workloads left (`-g` runs one workload). */
function writeResults(): void {
  mkdirSync('bench/results', { recursive: true });
  const key = (row: ReflectionRow): string => `${row.workload} / ${row.option}`;
  const earlier = readReflectionRows()?.rows ?? [];
  const fresh = new Set(rows.map(key));
  const all = [...earlier.filter((row) => !fresh.has(key(row))), ...rows];
  writeFileSync(REFLECTION_RESULTS, `${JSON.stringify({ date: new Date().toISOString(), rounds: ROUNDS, framesPerRound: FRAMES_PER_ROUND, rows: all }, null, 2)}\n`);
  writeFileSync('bench/results/reflections.md', ['# Reflection options: cost and error', '', reflectionReport(ROUNDS, FRAMES_PER_ROUND, all), ''].join('\n'));
}
