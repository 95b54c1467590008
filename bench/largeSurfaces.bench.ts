// How far a large built-in surface is from the ray-cast reference (e2e/support/rayCastReference.ts)
// under a grazing light, per lighting mode and ground size, drawn tessellated to the screen
// (render/surfaceTessellation.ts, the high preset's maxTrianglePixels) and as its two triangles
// (maxTrianglePixels 0), where SwiftShader's interpolation across huge triangles and Gouraud's
// vertices only at the corners show; the surface-probe reference sees neither. Prints figures;
// asserts only that the frame covers the ground.

import { expect, test } from '@playwright/test';
import type { Vec3 } from '../src/lighting/model';
import { LIGHTING_MODES } from '../src/render/options';
import { QUALITY_PRESETS } from '../src/settings/quality';
import type { SceneDescription } from '../src/scene/description';
import { openGhostlight } from '../e2e/support/ghostlightPage';
import { compareToRayCast, describeRayCastComparison, rayCast, rayCastSceneFromDescription } from '../e2e/support/rayCastReference';

const WIDTH = 128;
const HEIGHT = 96;

/** A ground of side `side` seen from 6 units up, lit by a lamp 0.5 above it 4 units ahead (grazing). */
function groundScene(side: number): SceneDescription {
  const stone = { diffuse: [0.6, 0.55, 0.5] as Vec3, specular: [0.3, 0.3, 0.3] as Vec3, shininess: 12 };
  return {
    globalAmbient: [0.03, 0.03, 0.04],
    camera: { position: [0, 6, 8], lookAt: [0, 0, -4], fovY: 60, near: 0.05, far: Math.max(200, side * 2) },
    entities: [
      { name: 'ground', mesh: 'plane', scale: [side, 1, side], position: [0, 0, 0], material: stone },
      { name: 'lamp', position: [0.5, 0.5, -4], light: { color: [1, 0.9, 0.8], attenuation: [0.05, 0.02, 1] } },
    ],
  };
}

test('large grounds against the ray cast, per lighting mode', async ({ page }) => {
  test.setTimeout(600_000);
  const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
  for (const [lighting, maxTrianglePixels] of LIGHTING_MODES.flatMap((mode) => [[mode, QUALITY_PRESETS.high.maxTrianglePixels], [mode, 0]] as const)) {
    await page.evaluate((quality) => window.ghostlight!.setQuality(quality), { ...QUALITY_PRESETS.high, lighting, maxTrianglePixels });
    for (const side of [20, 400, 1e4, 1e6]) {
      const scene = groundScene(side);
      await ghostlight.loadScene(scene);
      await ghostlight.step(1);
      const result = compareToRayCast(await ghostlight.readFrame(), rayCast(rayCastSceneFromDescription(scene, WIDTH, HEIGHT)));
      console.log(describeRayCastComparison(`${lighting}, ${maxTrianglePixels} px triangles, ground of side ${side}`, result));
      expect(result.interior.pixels).toBeGreaterThan(WIDTH * HEIGHT * 0.3);
    }
  }
});
