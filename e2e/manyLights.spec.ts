// A scene with more lights than one draw evaluates: the 64-lamp test level (e2e/levels/
// sixtyFourLamps.txt) with its 8 ghosts (2 of them lit at a time) and the player, 67 lights at once. Each object is drawn
// with the (at most) 8 that reach it most strongly, and is held to the float64 reference of those
// lights to 1/255; every light that reaches an object above the cut-off must be among them; what
// the dropped lights would have added is measured against the reference of all 69.

import { expect, test } from '@playwright/test';
import { openGame } from './support/gamePage';

const CUTOFF = 0.05;

test('64 lamps, 8 ghosts and the player: each object gets the lights that reach it, and matches the reference of them', async ({ page }, testInfo) => {
  test.setTimeout(240_000);
  const game = await openGame(page, { level: 'sixtyFourLamps', play: true, width: 240, height: 160 });
  // The floor's mirror off: this reference shades the point the GPU drew, which knows nothing of
  // what a mirror shows (reflections.spec.ts and gameScreens.spec.ts hold the mirror).
  await page.evaluate((lightCutoff) => {
    window.ghostlightGame!.instance.setQuality({ resolutionScale: 1, lighting: 'fragment', lightBudget: 8, lightCutoff, reflection: 'off' });
  }, CUTOFF);
  await game.press('ArrowUp');
  await game.step(30);
  const result = await page.evaluate(async (cutoff) => {
    type Measure = typeof import('./support/errorMeasure');
    type Selection = typeof import('../src/render/lightSelection');
    type Sphere = typeof import('../src/render/boundingSphere');
    // Served by the dev server: the page computes the reference itself (69 probe passes would be
    // too many numbers to carry out of it).
    const load = (url: string): Promise<unknown> => import(/* @vite-ignore */ url);
    const measure = (await load('/e2e/support/errorMeasure.ts')) as Measure;
    const selection = (await load('/src/render/lightSelection.ts')) as Selection;
    const sphere = (await load('/src/render/boundingSphere.ts')) as Sphere;
    const instance = window.ghostlightGame!.instance;
    const instruments = window.ghostlightInstruments!;
    const frame = instruments.readFrame();
    const inputs = instruments.shadingInputs();
    const probe = instruments.probeSurface();
    const ofSelected = measure.measureError(frame, measure.referenceImage(probe, inputs, { selected: true }));
    const ofAll = measure.measureError(frame, measure.referenceImage(probe, inputs));
    // Every light at or above the cut-off at an object, by the selection's own measure in float64.
    const world = instance.world;
    const centre = [0, 0, 0];
    let objects = 0;
    let overBudget = 0;
    let missed = 0;
    let mostSelected = 0;
    const overNames: string[] = [];
    for (const eid of world.queries.litDrawables()) {
      objects++;
      const radius = sphere.boundingSphere(world, eid, centre);
      const reaching: number[] = [];
      for (let slot = 0; slot < world.lightSetup.count; slot++) {
        if (selection.lightStrengthAt(world.lightSetup, slot, centre, radius) >= cutoff) reaching.push(slot);
      }
      const selected = inputs.selections[eid]!;
      mostSelected = Math.max(mostSelected, selected.length);
      if (reaching.length > 8) {
        overBudget++;
        if (overNames.length < 6) overNames.push(`${world.components.Name[eid] ?? eid} (${reaching.length}: ${reaching.map((slot) => world.components.Name[world.lightSetup.source[slot]!]).join(' ')})`);
      }
      else missed += reaching.filter((slot) => !selected.includes(slot)).length;
    }
    return { overNames, lights: inputs.lights.length, objects, overBudget, missed, mostSelected, ofSelected, ofAll, describe: [measure.describeError('of the selected lights', ofSelected), measure.describeError('of all lights', ofAll)] };
  }, CUTOFF);
  console.log(`${result.lights} lights, ${result.objects} lit objects, at most ${result.mostSelected} lights a draw; ` +
    `objects with more than 8 lights above the cut-off: ${result.overBudget}; lights above it left out: ${result.missed}${result.overNames.map((name) => `\n  over: ${name}`).join('')}\n${result.describe.join('\n')}`);
  // The player, 64 lamps and the 2 ghost lights the level lets shine.
  expect(result.lights).toBe(67);
  expect(result.mostSelected).toBeLessThanOrEqual(8);
  expect(result.overBudget, 'objects reached by more than 8 lights above the cut-off').toBe(0);
  expect(result.missed, 'lights above the cut-off left out of an object').toBe(0);
  expect(result.ofSelected.pixels).toBe(240 * 160);
  expect(result.ofSelected.worst, result.describe[0]).toBeLessThanOrEqual(1);
  // The dropped lights are each under 5 % of their colour where they are dropped; together they
  // may add a few steps, which is the cost of the cut-off, not an error of the shading.
  expect(result.ofAll.worst).toBeGreaterThanOrEqual(result.ofSelected.worst);
  // For a person to look at: test-results/…/sixty-four-lamps.png.
  await page.locator('#app').screenshot({ path: testInfo.outputPath('sixty-four-lamps.png') });
  await game.expectClean();
});
