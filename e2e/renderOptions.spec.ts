// The renderer's speed-for-accuracy options on the GPU: the fully per-fragment variant and the
// mediump variants held to the float64 reference, the light cut-off skipping exactly the lights it
// should, tessellation applied with the next scene, and no program ever linked inside a frame.

import { expect, test, type Page } from '@playwright/test';
import type { Vec3 } from '../src/lighting/model';
import { QUALITY_PRESETS, type RenderQualityOptions } from '../src/settings/quality';
import type { SceneDescription } from '../src/scene/description';
import { openGhostlight } from './support/ghostlightPage';
import { entityAt } from './support/errorMeasure';
import { compareToReference, describeComparison, type PixelComparison } from './support/referenceComparison';
import type { PixelReadback, ShadingInputsReadback, SurfaceProbeReadback } from '../src/testing/instruments';
import { roomScene } from '../src/scene/room';

const high = QUALITY_PRESETS.high;

async function setQuality(page: Page, quality: RenderQualityOptions): Promise<void> {
  await page.evaluate((q) => window.ghostlight!.setQuality(q), quality);
}

test.beforeEach(async ({ page }) => {
  // Counts every program link in the page, from before the renderer exists.
  await page.addInitScript(() => {
    const link = WebGL2RenderingContext.prototype.linkProgram;
    (window as unknown as { links: number }).links = 0;
    WebGL2RenderingContext.prototype.linkProgram = function (program) {
      (window as unknown as { links: number }).links++;
      return link.call(this, program);
    };
  });
});

const links = (page: Page) => page.evaluate(() => (window as unknown as { links: number }).links);

test('the fully per-fragment and the mediump variants match the reference on the room; frames link nothing', async ({ page }) => {
  const ghostlight = await openGhostlight(page, { width: 160, height: 120 });
  await ghostlight.step(30);
  for (const [lighting, precision] of [['fragment', 'highp'], ['split', 'mediump'], ['fragment', 'mediump']] as const) {
    const label = `${lighting} ${precision}`;
    await setQuality(page, { ...high, lighting, precision });
    const linksBefore = await links(page);
    await ghostlight.step(5);
    expect(await links(page), `${label}: programs linked by frames`).toBe(linksBefore);
    const comparison = compareToReference(await ghostlight.readFrame(), await ghostlight.probeSurface(), await ghostlight.shadingInputs());
    console.log(describeComparison(label, comparison));
    expect(comparison.compared).toBeGreaterThan(10_000);
    // SwiftShader runs mediump as 32-bit, so it meets the same bound here (phones may not).
    expect(comparison.worst, describeComparison(label, comparison)).toBeLessThanOrEqual(2);
  }
  // Each variant was built once, when setQuality first asked for it: going back builds nothing.
  const linksBefore = await links(page);
  await setQuality(page, { ...high, lighting: 'fragment', precision: 'highp' });
  await setQuality(page, high);
  expect(await links(page)).toBe(linksBefore);
  await ghostlight.expectClean();
});

/** The worst channel error per entity of a comparison, by name. */
function worstByEntity(comparison: PixelComparison, frame: PixelReadback, probe: SurfaceProbeReadback, inputs: ShadingInputsReadback): Record<string, number> {
  const worst: Record<string, number> = {};
  for (let pixel = 0; pixel < frame.width * frame.height; pixel++) {
    if (comparison.referenceBytes[pixel * 3]! < 0) continue;
    const name = inputs.names[entityAt(probe, pixel)] ?? '?';
    for (let channel = 0; channel < 3; channel++) {
      const error = Math.abs(frame.rgba[pixel * 4 + channel]! - comparison.referenceBytes[pixel * 3 + channel]!);
      worst[name] = Math.max(worst[name] ?? 0, error);
    }
  }
  return worst;
}

test('the cut-off skips a light for an object it reaches too weakly, and only there', async ({ page }) => {
  const ghostlight = await openGhostlight(page, { width: 160, height: 120 });
  // Two plates of bounding radius 1.41: the near one under the lamp (strength there 0.98), the far
  // one 8 units away (strength 1 / attFactor(8.25 - 1.41) = 0.30). A cut-off of 0.5 skips it there.
  const scene: SceneDescription = {
    globalAmbient: [0.1, 0.1, 0.1],
    camera: { position: [4, 6, 8], lookAt: [4, 0, 0], fovY: 60 },
    entities: [
      { name: 'near', mesh: 'plane', position: [0, 0, 0], scale: [2, 1, 2], material: { diffuse: [0.8, 0.8, 0.8] } },
      { name: 'far', mesh: 'plane', position: [8, 0, 0], scale: [2, 1, 2], material: { diffuse: [0.8, 0.8, 0.8] } },
      { name: 'lamp', position: [0, 2, 0], light: { color: [1, 1, 1] as Vec3, attenuation: [0.05, 0, 1] as Vec3 } },
    ],
  };
  await setQuality(page, { ...high, lightCutoff: 0.5 });
  await ghostlight.loadScene(scene);
  await ghostlight.step(1);
  const frame = await ghostlight.readFrame();
  const probe = await ghostlight.probeSurface();
  const inputs = await ghostlight.shadingInputs();
  const withLamp = worstByEntity(compareToReference(frame, probe, inputs), frame, probe, inputs);
  const noLamp = { probe: { ...probe, toLight: [] }, inputs: { ...inputs, lights: [] } };
  const withoutLamp = worstByEntity(compareToReference(frame, noLamp.probe, noLamp.inputs), frame, probe, inputs);
  console.log(`cut-off 0.5: worst against the lamp's full light ${JSON.stringify(withLamp)}, against no lamp ${JSON.stringify(withoutLamp)}`);
  // The near plate evaluates the lamp; the far one does not, and shows ambient only.
  expect(withLamp.near).toBeLessThanOrEqual(2);
  expect(withoutLamp.far).toBeLessThanOrEqual(2);
  // Both discriminate: the lamp's light on the far plate is well over 2/255, as is its absence on the near one.
  expect(withLamp.far).toBeGreaterThan(2);
  expect(withoutLamp.near).toBeGreaterThan(2);
  // Without the cut-off the far plate has its light again.
  await setQuality(page, high);
  await ghostlight.step(1);
  const uncut = compareToReference(await ghostlight.readFrame(), await ghostlight.probeSurface(), await ghostlight.shadingInputs());
  expect(uncut.worst, describeComparison('no cut-off', uncut)).toBeLessThanOrEqual(2);
  await ghostlight.expectClean();
});

test('tessellation applies from the next scene, and the frame still matches its reference', async ({ page }) => {
  const ghostlight = await openGhostlight(page, { width: 160, height: 120 });
  const sphereOf = () => page.evaluate(() => {
    const meshes = window.ghostlight!.world.meshes;
    const id = [...meshes.byName.keys()].find((name) => name.startsWith('sphere-'))!;
    return { name: id, vertices: meshes.geometries[meshes.byName.get(id)!]!.positions.length / 3 };
  });
  expect(await sphereOf()).toEqual({ name: 'sphere-16x24', vertices: 17 * 25 });
  for (const [tessellation, name, vertices] of [['coarse', 'sphere-8x12', 9 * 13], ['fine', 'sphere-32x48', 33 * 49]] as const) {
    await setQuality(page, { ...high, tessellation });
    expect((await sphereOf()).name, 'the running scene keeps its meshes').not.toBe(name);
    await ghostlight.loadScene(roomScene());
    expect(await sphereOf()).toEqual({ name, vertices });
    await ghostlight.step(1);
    const comparison = compareToReference(await ghostlight.readFrame(), await ghostlight.probeSurface(), await ghostlight.shadingInputs());
    expect(comparison.worst, describeComparison(`room, ${tessellation} spheres`, comparison)).toBeLessThanOrEqual(2);
  }
  await ghostlight.expectClean();
});
