// Large surfaces against the ray cast (support/rayCastReference.ts, which shares nothing with the
// GPU's rasterisation): a ground of side MAX_SCALE under a grazing lamp, at the origin and 1e7 from
// it, at the default preset, within 1/255 in the interior with no pixel of the wrong surface. The
// medium preset's error there is printed, and held to be below that of the same ground drawn as its
// two triangles (maxTrianglePixels 0), where Gouraud has vertices only at the corners.

import { expect, test } from '@playwright/test';
import { DEFAULT_QUALITY, QUALITY_PRESETS, type RenderQuality } from '../src/settings/quality';
import { MAX_SCALE } from '../src/lighting/limits';
import type { Vec3 } from '../src/lighting/model';
import type { SceneDescription } from '../src/scene/description';
import { openGhostlight, type GhostlightPage } from './support/ghostlightPage';
import { compareToRayCast, describeRayCastComparison, rayCast, rayCastSceneFromDescription, type RayCastComparison } from './support/rayCastReference';

const WIDTH = 160;
const HEIGHT = 120;

/** A ground of side `side` centred at `at`, seen from 6 units up, lit by a lamp 0.5 above it 4 units ahead. */
function groundScene(side: number, at: Vec3): SceneDescription {
  const [x, y, z] = at;
  return {
    globalAmbient: [0.03, 0.03, 0.04],
    camera: { position: [x, y + 6, z + 8], lookAt: [x, y, z - 4], fovY: 60, near: 0.05, far: Infinity },
    entities: [
      { name: 'ground', mesh: 'plane', scale: [side, 1, side], position: at, material: { diffuse: [0.6, 0.55, 0.5], specular: [0.3, 0.3, 0.3], shininess: 12 } },
      { name: 'lamp', position: [x + 0.5, y + 0.5, z - 4], light: { color: [1, 0.9, 0.8], attenuation: [0.05, 0.02, 1] } },
    ],
  };
}

async function compare(ghostlight: GhostlightPage, quality: RenderQuality, scene: SceneDescription): Promise<RayCastComparison> {
  await ghostlight.page.evaluate((q) => window.ghostlight!.setQuality(q), quality);
  await ghostlight.loadScene(scene);
  await ghostlight.step(1);
  return compareToRayCast(await ghostlight.readFrame(), rayCast(rayCastSceneFromDescription(scene, WIDTH, HEIGHT)));
}

test.describe('large surfaces against the ray cast', () => {
  test.describe.configure({ timeout: 120_000 });

  for (const at of [[0, 0, 0], [1e7, 0, 1e7]] as Vec3[]) {
    test(`a ground of side ${MAX_SCALE} at (${at.join(', ')}) under a grazing lamp: within 1/255 at the default preset`, async ({ page }) => {
      const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
      const scene = groundScene(MAX_SCALE, at);
      const result = await compare(ghostlight, QUALITY_PRESETS[DEFAULT_QUALITY], scene);
      console.log(describeRayCastComparison(`${DEFAULT_QUALITY}, ground of side ${MAX_SCALE} at (${at.join(', ')})`, result));
      expect(result.interior.pixels).toBeGreaterThan(WIDTH * HEIGHT * 0.3);
      expect(result.interior.worst).toBeLessThanOrEqual(1);
      expect(result.mismatches.backgroundForSurface + result.mismatches.surfaceForBackground).toBe(0);
      const stats = await page.evaluate(() => ({ ...window.ghostlight!.world.renderer!.frameStats }));
      expect(stats.tessellatedObjects).toBe(1);
      expect(stats.coarsenedObjects).toBe(0);
    });
  }

  test('the medium preset (Gouraud) there: its error, below that of the ground as two triangles', async ({ page }) => {
    const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
    const scene = groundScene(MAX_SCALE, [0, 0, 0]);
    const tessellated = await compare(ghostlight, QUALITY_PRESETS.medium, scene);
    const untessellated = await compare(ghostlight, { ...QUALITY_PRESETS.medium, maxTrianglePixels: 0 }, scene);
    console.log(describeRayCastComparison(`medium (${QUALITY_PRESETS.medium.maxTrianglePixels} px triangles), ground of side ${MAX_SCALE}`, tessellated));
    console.log(describeRayCastComparison(`medium as two triangles, ground of side ${MAX_SCALE}`, untessellated));
    expect(tessellated.interior.mean).toBeLessThan(untessellated.interior.mean / 2);
    expect(tessellated.interior.worst).toBeLessThan(untessellated.interior.worst);
  });

  test('a surface small on screen is drawn with its own mesh: nothing is tessellated', async ({ page }) => {
    const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
    await page.evaluate((q) => window.ghostlight!.setQuality(q), QUALITY_PRESETS[DEFAULT_QUALITY]);
    await ghostlight.loadScene({ ...groundScene(2, [0, 0, -30]), camera: { position: [0, 6, 8], lookAt: [0, 0, -30], fovY: 60 } });
    await ghostlight.step(1);
    const stats = await page.evaluate(() => ({ ...window.ghostlight!.world.renderer!.frameStats }));
    expect(stats.objectsDrawn).toBeGreaterThan(0);
    expect(stats.tessellatedObjects).toBe(0);
  });
});
