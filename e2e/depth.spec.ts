// Depth that holds at any range (render/depth.ts): a plate 1e-3 above a ground, seen from 50 to
// 5,000 units with near 1e-3 and a far plane at 1e5 or at infinity, must win at every pixel where
// the ray cast (which shares nothing with the GPU's depth) says it is the nearer surface; a ground
// seen with the nearest accepted near plane must not vanish anywhere. Both surfaces are emissive,
// so a pixel's colour says which one won. The standard projection (the fallback, last test) loses
// the plate on about a third of its pixels already at 50 units with these clip distances.

import { expect, test, type Page } from '@playwright/test';
import type { Vec3 } from '../src/lighting/model';
import { MIN_NEAR } from '../src/lighting/limits';
import { DEPTH_RESOLUTION } from '../src/render/depth';
import type { SceneDescription } from '../src/scene/description';
import { openGhostlight } from './support/ghostlightPage';
import { rayCast, rayCastSceneFromDescription, silhouetteMask } from './support/rayCastReference';
import type { PixelReadback } from '../src/testing/instruments';

const WIDTH = 96;
const HEIGHT = 72;
const PLATE: Vec3 = [1, 0, 0];
const GROUND: Vec3 = [0, 0, 1];
const GAP = 1e-3;

/** The plate `gap` above the ground at the centre of the view, the camera `distance` from it at 30° above the ground. */
function plateScene(distance: number, near: number, far: number, gap = GAP): SceneDescription {
  const elevation = Math.PI / 6;
  return {
    camera: { position: [0, distance * Math.sin(elevation), distance * Math.cos(elevation)], lookAt: [0, 0, 0], fovY: 50, near, far },
    entities: [
      { name: 'ground', mesh: 'plane', scale: [distance * 4, 1, distance * 4], position: [0, 0, 0], emissive: GROUND },
      { name: 'plate', mesh: 'plane', scale: [distance * 0.5, 1, distance * 0.5], position: [0, gap, 0], emissive: PLATE },
    ],
  };
}

/** A ground to the horizon under a camera 2 units above it: what a too-small near plane loses first. */
function horizonScene(near: number, far: number): SceneDescription {
  return {
    camera: { position: [0, 2, 0], lookAt: [0, 0, -40], fovY: 60, near, far },
    entities: [{ name: 'ground', mesh: 'plane', scale: [2e5, 1, 2e5], position: [0, 0, 0], emissive: GROUND }],
  };
}

interface DepthResult {
  /** Whether the frame was drawn with the float depth buffer (render/depth.ts decides by the clip range). */
  floatDepth: boolean;
  /** Interior pixels where the ray cast hits each entity. */
  expected: Record<string, number>;
  /** Of those, the pixels that show something else: the other surface, or nothing. */
  wrong: Record<string, number>;
}

/** Which surface each pixel shows against which the ray cast says is nearest, away from every edge. */
async function drawAndJudge(page: Page, scene: SceneDescription): Promise<DepthResult> {
  const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
  await ghostlight.loadScene(scene);
  await ghostlight.step(1);
  const frame: PixelReadback = await ghostlight.readFrame();
  const names = scene.entities.map((entity) => entity.name);
  const image = rayCast(rayCastSceneFromDescription(scene, WIDTH, HEIGHT));
  const mask = silhouetteMask(image);
  const floatDepth = await page.evaluate(() => window.ghostlight!.world.renderer!.floatDepth);
  const result: DepthResult = { floatDepth, expected: {}, wrong: {} };
  for (const name of names) {
    result.expected[name] = 0;
    result.wrong[name] = 0;
  }
  for (let pixel = 0; pixel < WIDTH * HEIGHT; pixel++) {
    const entity = image.entity[pixel]!;
    if (mask[pixel] || entity < 0) continue;
    const name = names[entity]!;
    const [r, , b] = [frame.rgba[pixel * 4]!, frame.rgba[pixel * 4 + 1]!, frame.rgba[pixel * 4 + 2]!];
    const shows = r > 128 && b < 128 ? 'plate' : b > 128 && r < 128 ? 'ground' : 'nothing';
    result.expected[name]!++;
    if (shows !== name) result.wrong[name]!++;
  }
  await ghostlight.expectClean();
  return result;
}

function describe(result: DepthResult): string {
  return Object.keys(result.expected).map((name) => `${name} wrong on ${result.wrong[name]} of ${result.expected[name]} pixels`).join(', ');
}

for (const far of [1e5, Infinity]) {
  test(`a plate ${GAP} above the ground wins from 50 to 5,000 units (near 1e-3, far ${far})`, async ({ page }) => {
    for (const distance of [50, 200, 500, 1000, 5000]) {
      const result = await drawAndJudge(page, plateScene(distance, 1e-3, far));
      console.log(`reversed-Z, far ${far}, ${distance} units: ${describe(result)}`);
      expect(result.floatDepth, 'a clip range of 1e8 needs the float buffer').toBe(true);
      expect(result.expected.plate, 'the plate covers a good part of the frame').toBeGreaterThan(400);
      expect(result.wrong, `${distance} units`).toEqual({ ground: 0, plate: 0 });
    }
  });
}

test(`with the nearest accepted near plane (${MIN_NEAR}) the ground reaches the horizon, and the plate still wins`, async ({ page }) => {
  for (const far of [1e6, Infinity]) {
    const result = await drawAndJudge(page, horizonScene(MIN_NEAR, far));
    console.log(`near ${MIN_NEAR}, far ${far}, ground to the horizon: ${describe(result)}`);
    expect(result.expected.ground).toBeGreaterThan((WIDTH * HEIGHT) / 3);
    expect(result.wrong).toEqual({ ground: 0 });
  }
  const plate = await drawAndJudge(page, plateScene(5000, MIN_NEAR, Infinity));
  console.log(`near ${MIN_NEAR}, far Infinity, 5000 units: ${describe(plate)}`);
  expect(plate.wrong).toEqual({ ground: 0, plate: 0 });
});

test(`a clip range the canvas's 24-bit buffer resolves to ${DEPTH_RESOLUTION} of the distance draws straight into the canvas, and holds that`, async ({ page }) => {
  // The widest such range for near 0.05 (depth.ts): far − near = DEPTH_RESOLUTION · near · 2^24.
  const near = 0.05;
  const widest = near + DEPTH_RESOLUTION * near * 2 ** 24;
  for (const distance of [50, 200, widest * 0.95]) {
    // A gap of 4 depth steps at the far plane, in proportion to the distance.
    const result = await drawAndJudge(page, plateScene(distance, near, widest, 4 * DEPTH_RESOLUTION * distance));
    console.log(`24-bit, near ${near}, far ${widest.toFixed(2)}, ${distance.toFixed(0)} units, gap ${(4 * DEPTH_RESOLUTION * distance).toFixed(3)}: ${describe(result)}`);
    expect(result.floatDepth).toBe(false);
    expect(result.wrong).toEqual({ ground: 0, plate: 0 });
  }
  expect((await drawAndJudge(page, plateScene(50, near, widest * 1.01))).floatDepth, 'just past it, the float buffer').toBe(true);
});

test('without EXT_clip_control the renderer falls back to a standard projection into the float buffer', async ({ page }) => {
  await page.addInitScript(() => {
    type GetExtension = (this: WebGL2RenderingContext, name: string) => unknown;
    const prototype = WebGL2RenderingContext.prototype as unknown as { getExtension: GetExtension };
    const original = prototype.getExtension;
    prototype.getExtension = function (name) {
      return name === 'EXT_clip_control' ? null : original.call(this, name);
    };
  });
  // A standard projection resolves the gap only with a near plane far from the camera.
  const standard = await drawAndJudge(page, plateScene(50, 1, 1e3));
  expect(standard.floatDepth, 'a clip range of 1e3 from 1: the canvas buffer').toBe(false);
  expect(await page.evaluate(() => window.ghostlight!.world.renderer!.depth.reversed)).toBe(false);
  console.log(`standard fallback, near 1, far 1e3, 50 units: ${describe(standard)}`);
  expect(standard.wrong).toEqual({ ground: 0, plate: 0 });
  // With near 1e-3 it is no better than a 24-bit buffer: measured, not asserted.
  for (const distance of [50, 500, 5000]) {
    const result = await drawAndJudge(page, plateScene(distance, 1e-3, 1e5));
    expect(result.floatDepth).toBe(true);
    console.log(`standard fallback (float buffer), near 1e-3, far 1e5, ${distance} units: ${describe(result)}`);
  }
});
