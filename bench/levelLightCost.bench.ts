// Issue 6's target: the game's biggest level at 640×480 holding its frame time within 1.5 times
// that of a scene with the same geometry and a single light. Two game pages, both at the default
// quality and deterministic, timed in alternating rounds (bench/interleave.ts):
//   (a) "shipped": the biggest bundled level (by tiles) as shipped, with all its lights: the
//       player's, the ghost lights (its ghost-lights header) and the wall lamps;
//   (b) "one light": the same text with the header's ghost-lights set to 0, and its lamps' lights
//       switched off (Light.enabled) after each restart, so that only the player's light shines.
// The lamps stay `L` tiles in (b): made `#`, the walls would be the same, but the lamps' small
// emissive spheres would go with their lights, and the geometry would no longer be identical. The
// benchmark checks that both draw the same number of drawables (lit and emissive) and prints both
// renderers' frameStats.
//
// Each round, on each page: restart the level, press left (the player runs along its corridor so
// its light moves, as mazeFrameTime.bench.ts plays it), WARMUP untimed frames, then FRAMES timed
// frames, each game.step(1) and a 1-pixel gl.readPixels (the GPU has finished it), without
// deterministic mode's per-frame gl.getError() (the real-time game makes none). So every round
// times the same stretch of the level. Prints the medians and the median of the per-round ratios
// (a / b), writes bench/results/level-light-cost.json; asserts nothing about time.
//
// Environment:
//   GHOSTLIGHT_LEVEL_ROUNDS   rounds (20)
//   GHOSTLIGHT_LEVEL_FRAMES   timed frames per page per round (10)
//   GHOSTLIGHT_LEVEL_WARMUP   untimed frames after each restart (5)
//   GHOSTLIGHT_LEVEL_OUT      where the JSON goes (bench/results)

import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { openGame } from '../e2e/support/gamePage';
import { DEFAULT_QUALITY, QUALITY_PRESETS } from '../src/settings/quality';
import { BUNDLED_LEVELS } from '../src/maze/bundledLevels';
import { parseLevel, type Level } from '../src/maze/level';
import { envInteger, interleave, median, ratioText, summarise } from './interleave';

const ROUNDS = envInteger('GHOSTLIGHT_LEVEL_ROUNDS', 20);
const FRAMES = envInteger('GHOSTLIGHT_LEVEL_FRAMES', 10);
const WARMUP = envInteger('GHOSTLIGHT_LEVEL_WARMUP', 5, 0);
const OUT = process.env.GHOSTLIGHT_LEVEL_OUT ?? 'bench/results';
/** A light cut-off to play both sides at instead of the default quality's (0): how far a cut-off brings the ratio down. */
const CUTOFF = process.env.GHOSTLIGHT_LEVEL_CUTOFF === undefined ? undefined : Number(process.env.GHOSTLIGHT_LEVEL_CUTOFF);
if (CUTOFF !== undefined && !(CUTOFF >= 0 && CUTOFF <= 1)) throw new Error(`GHOSTLIGHT_LEVEL_CUTOFF is ${process.env.GHOSTLIGHT_LEVEL_CUTOFF}; expected a number from 0 to 1`);
const QUALITY = { ...QUALITY_PRESETS[DEFAULT_QUALITY], ...(CUTOFF === undefined ? {} : { lightCutoff: CUTOFF }) };
const QUALITY_LABEL = CUTOFF === undefined ? DEFAULT_QUALITY : `${DEFAULT_QUALITY} with lightCutoff ${CUTOFF}`;
const SIZE = { width: 640, height: 480 };
const SEED = 7;
/** Issue 6: the full level within this many times the one-light scene's frame time. */
const TARGET = 1.5;

/** The bundled level with the most tiles (the first of equals), with its text as shipped. */
function biggestLevel(): { file: string; text: string; level: Level } {
  const levels = BUNDLED_LEVELS.map(({ file }) => {
    const text = readFileSync(new URL(`../public/${file}`, import.meta.url), 'utf8');
    return { file, text, level: parseLevel(text, file) };
  });
  return levels.reduce((best, next) => (next.level.width * next.level.height > best.level.width * best.level.height ? next : best));
}

/** The level's text with `ghost-lights: 0` in its header (replacing the key, or added to the header). */
function withoutGhostLights(text: string): string {
  const lines = text.split(/\r?\n/);
  const end = lines.findIndex((line) => line.trim() === '---');
  if (end < 0) return `ghost-lights: 0\n---\n${text}`;
  const key = lines.findIndex((line, i) => i < end && /^\s*ghost-lights\s*:/.test(line));
  if (key >= 0) lines[key] = 'ghost-lights: 0';
  else lines.splice(end, 0, 'ghost-lights: 0');
  return lines.join('\n');
}

interface RoundResult {
  times: number[];
  stats: { drawCalls: number; objectsDrawn: number; lightsEvaluated: number };
  drawables: { lit: number; emissive: number };
  /** Enabled lights by name in the last frame timed, and how many the LightSetup held. */
  lightsOn: string[];
  lightSetup: number;
  phase: string;
}

/** One round on one page: restart, warm up, time `frames` frames. */
function playRound(page: Page, frames: number, lampsOff: boolean): Promise<RoundResult> {
  return page.evaluate(
    ({ frames, warmup, lampsOff }) => {
      const game = window.ghostlightGame!;
      game.restart();
      const world = game.instance.world;
      const { Light, Name } = world.components;
      if (lampsOff) for (const eid of world.queries.lights()) if (/^lamp-\d+$/.test(Name[eid] ?? '')) Light.enabled[eid] = false;
      game.press('ArrowLeft');
      game.step(warmup);
      const renderer = world.renderer!;
      const gl = renderer.gl;
      const pixel = new Uint8Array(4);
      const checkErrors = renderer.checkErrors;
      renderer.checkErrors = false;
      const times: number[] = [];
      try {
        for (let i = 0; i < frames; i++) {
          const start = performance.now();
          game.step(1);
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
          times.push(performance.now() - start);
        }
      } finally {
        renderer.checkErrors = checkErrors;
      }
      return {
        times,
        stats: { ...renderer.frameStats },
        drawables: { lit: world.queries.litDrawables().length, emissive: world.queries.emissiveDrawables().length },
        lightsOn: world.queries.lights().filter((eid) => Light.enabled[eid]).map((eid) => Name[eid] ?? `entity ${eid}`),
        lightSetup: world.lightSetup.count,
        phase: game.state().phase,
      };
    },
    { frames, warmup: WARMUP, lampsOff },
  );
}

test(`the biggest level at ${SIZE.width}×${SIZE.height}: all its lights against the player's alone`, async ({ browser }) => {
  test.setTimeout(3_600_000);
  const { file, text, level } = biggestLevel();
  const oneLightText = withoutGhostLights(text);
  // The variant must still be a level the game accepts, with the same tiles.
  const oneLight = parseLevel(oneLightText, `${file} (one light)`);
  expect(oneLight.tiles).toEqual(level.tiles);
  expect(oneLight.settings.ghostLights).toBe(0);

  const sides = {
    shipped: { name: 'shipped', lampsOff: false, text },
    oneLight: { name: 'one-light', lampsOff: true, text: oneLightText },
  };
  const pages: Record<keyof typeof sides, Page> = { shipped: await browser.newPage(), oneLight: await browser.newPage() };
  const last: Partial<Record<keyof typeof sides, RoundResult>> = {};
  for (const key of ['shipped', 'oneLight'] as const) {
    const side = sides[key];
    const game = await openGame(pages[key], { ...SIZE, seed: SEED, level: `bench-${side.name}`, levelTexts: { [`bench-${side.name}`]: side.text }, play: true });
    // Quality before the rounds' restarts, so the scene is built (tessellated) at it.
    await pages[key].evaluate((quality) => window.ghostlightGame!.setQuality(quality), DEFAULT_QUALITY);
    if (CUTOFF !== undefined) await pages[key].evaluate((quality) => window.ghostlightGame!.instance.setQuality(quality), QUALITY);
    last[key] = await playRound(pages[key], 1, side.lampsOff);
    await game.expectClean();
  }

  const timed = (key: keyof typeof sides) => async (frames: number): Promise<number[]> => {
    const result = await playRound(pages[key], frames, sides[key].lampsOff);
    last[key] = result;
    return result.times;
  };
  const measured = await interleave(timed('shipped'), timed('oneLight'), { rounds: ROUNDS, framesPerRound: FRAMES });
  const a = last.shipped!;
  const b = last.oneLight!;
  await pages.shipped.close();
  await pages.oneLight.close();

  expect(b.drawables, 'the one-light scene draws the same objects as the level as shipped').toEqual(a.drawables);
  expect(b.lightsOn, 'in the one-light scene only the player\'s light shines').toEqual(['player']);

  const figures = (result: RoundResult, times: number[]) => ({
    ...summarise(times),
    frameStats: result.stats,
    drawables: result.drawables,
    lightsOn: result.lightsOn,
    lightSetupCount: result.lightSetup,
    phaseAtEnd: result.phase,
  });
  const report = {
    date: new Date().toISOString(),
    level: { file, name: level.name, width: level.width, height: level.height, lamps: level.lamps.length, ghosts: level.ghostStarts.length, ghostLights: level.settings.ghostLights },
    size: SIZE,
    quality: QUALITY_LABEL,
    qualitySettings: QUALITY,
    rounds: measured.rounds,
    framesPerRound: FRAMES,
    warmupFrames: WARMUP,
    shipped: figures(a, measured.a),
    oneLight: figures(b, measured.b),
    ratioMedian: median(measured.ratios),
    ratioRange: [Math.min(...measured.ratios), Math.max(...measured.ratios)],
    target: TARGET,
    notes: [
      `shipped: ${file} as bundled; one light: the same text with ghost-lights: 0 and the lamps' lights switched off (the L tiles, and so their emissive spheres, kept), only the player's light shining.`,
      `Each round on each page: restart, press left, ${WARMUP} untimed frames, then ${FRAMES} timed frames (step(1) and a 1-pixel readPixels, no per-frame gl.getError()); the pages alternate, the order swapped every round. ratio = median over rounds of (shipped round median / one-light round median).`,
      `frameStats, drawables and lights are those of the last frame timed on each page.`,
    ],
  };
  mkdirSync(OUT, { recursive: true });
  const path = join(OUT, CUTOFF === undefined ? 'level-light-cost.json' : `level-light-cost-cutoff-${CUTOFF}.json`);
  writeFileSync(path, `${JSON.stringify(report, null, 2)}\n`);

  const line = (name: string, f: ReturnType<typeof figures>): string =>
    `  ${name}: median ${f.median.toFixed(2)} ms, worst ${f.worst.toFixed(2)} ms (${f.frames} frames); ${f.lightsOn.length} light${f.lightsOn.length === 1 ? '' : 's'} on (${f.lightsOn.join(', ')}); ` +
    `frameStats ${JSON.stringify(f.frameStats)}; drawables ${f.drawables.lit} lit + ${f.drawables.emissive} emissive`;
  console.log(
    [
      `${level.name} (${file}, ${level.width}×${level.height}) at ${SIZE.width}×${SIZE.height}, quality ${QUALITY_LABEL}, ${measured.rounds} rounds of ${FRAMES} frames:`,
      line('(a) shipped  ', report.shipped),
      line('(b) one light', report.oneLight),
      `  ratio a / b: ${ratioText(measured.ratios)} (target ≤ ${TARGET}); wrote ${path}`,
    ].join('\n'),
  );
});
