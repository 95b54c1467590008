// Speed against accuracy, measured: the room's frame under the default options and under the
// cheaper renderer options, each against the same full-quality float64 reference (built from the
// surface probe at full resolution, every light of the LightSetup included). The per-fragment frame
// is the reference's own formula on float32, so it measures within 1/255; per-vertex (Gouraud)
// lighting and a half-size drawing buffer trade that accuracy for speed, and must show it.

import { expect, test, type Page } from '@playwright/test';
import type { RenderQuality } from '../src/settings/quality';
import { openGhostlight } from './support/ghostlightPage';
import { describeError, measureError, referenceImage } from './support/errorMeasure';

const WIDTH = 160;
const HEIGHT = 120;

/**
 * The quality in force with some options changed. Built from the page's own quality so that
 * options this test does not name keep their values (and their defaults, whatever they become).
 */
async function changeQuality(page: Page, change: Partial<RenderQuality>): Promise<RenderQuality> {
  return page.evaluate((c) => {
    const g = window.ghostlight!;
    g.setQuality({ ...g.quality, ...c });
    return { ...g.quality };
  }, change);
}

test('per-fragment, Gouraud and half-resolution frames of the room against one float64 reference', async ({ page }) => {
  const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
  // The default is full size, per-fragment lambert and phong, every light (quality.spec.ts holds
  // it to be); this frame and its probe are the full-quality reference for every option below.
  const initial = await page.evaluate(() => ({ ...window.ghostlight!.quality }));
  expect(initial.resolutionScale).toBe(1);
  expect(initial.lighting).not.toBe('vertex');
  const inputs = await ghostlight.shadingInputs();
  const probe = await ghostlight.probeSurface();
  const reference = referenceImage(probe, inputs);
  expect([reference.width, reference.height]).toEqual([WIDTH, HEIGHT]);
  expect(inputs.droppedLights, 'every light of the room reached the reference').toBe(0);

  const perFragment = measureError(await ghostlight.readFrame(), reference);
  console.log(describeError(`room, per fragment ("${initial.lighting}", ${inputs.lights.length} lights)`, perFragment));
  expect(perFragment.pixels).toBe(WIDTH * HEIGHT);
  expect(perFragment.worst).toBeLessThanOrEqual(1);

  // No step in between: the scene stands still, only the renderer option changes.
  await changeQuality(page, { resolutionScale: 1, lighting: 'vertex', lightBudget: 8 });
  const gouraudFrame = await ghostlight.readFrame();
  expect([gouraudFrame.width, gouraudFrame.height]).toEqual([WIDTH, HEIGHT]);
  expect((await ghostlight.shadingInputs()).lights).toEqual(inputs.lights);
  const gouraud = measureError(gouraudFrame, reference);
  console.log(describeError('room, per vertex (Gouraud)', gouraud));
  // Clearly larger: the room's close lights between a box's or the floor's vertices leave
  // highlights and falloff Gouraud cannot interpolate, far beyond rounding.
  expect(gouraud.worst).toBeGreaterThan(4 * Math.max(perFragment.worst, 1));
  expect(gouraud.mean).toBeGreaterThan(4 * perFragment.mean);
  expect(gouraud.over2).toBeGreaterThan(0.01);
  expect(gouraud.psnr).toBeLessThan(perFragment.psnr);

  await changeQuality(page, { resolutionScale: 0.5, lighting: initial.lighting, lightBudget: 8 });
  const halfFrame = await ghostlight.readFrame();
  expect([halfFrame.width, halfFrame.height]).toEqual([WIDTH / 2, HEIGHT / 2]);
  const half = measureError(halfFrame, reference);
  console.log(describeError('room, per fragment at half resolution (80×60, upscaled bilinearly)', half));
  expect(half.pixels).toBe(WIDTH * HEIGHT);
  // Upscaling blurs every edge between objects and the background: well above rounding.
  expect(half.worst).toBeGreaterThan(4 * Math.max(perFragment.worst, 1));
  expect(half.mean).toBeGreaterThan(4 * perFragment.mean);

  await changeQuality(page, { resolutionScale: 0.5, lighting: 'vertex', lightBudget: 4 });
  const low = measureError(await ghostlight.readFrame(), reference);
  console.log(describeError('room, the low preset (Gouraud, half resolution, 4 lights)', low));
  expect(low.mean).toBeGreaterThan(perFragment.mean);

  await ghostlight.expectClean();
});
