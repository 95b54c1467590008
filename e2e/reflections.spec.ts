// Planar reflections held to the float64 ray cast with one mirror bounce (e2e/support/
// rayCastReference.ts), which shares nothing with the GPU's mirrored pass: the ray hits the
// mirror, is reflected, and is cast on. The default preset's frame must match it within 2/255 in
// the interior, the mirror's interior reported apart from the rest and the edges (silhouettes, the
// mirror's own and the reflected image's) apart again; the reflected image must sit where
// geometry puts it; and the new path must hold at its extremes.

import { expect, test, type Page } from '@playwright/test';
import type { Vec3 } from '../src/lighting/model';
import type { SceneDescription } from '../src/scene/description';
import type { PixelReadback } from '../src/testing/instruments';
import { QUALITY_PRESETS, type RenderQualityOptions } from '../src/settings/quality';
import { frameDifference } from './support/frameDifference';
import { openGhostlight, type GhostlightPage } from './support/ghostlightPage';
import { GLOW, GLOW_CENTRE, mirrorScene } from './support/mirrorScene';
import {
  compareToRayCast, describeRayCastComparison, mirrorPoint, projectPoint, rayCast, rayCastSceneFromDescription, reflectedCentroid, type RayCastImage,
} from './support/rayCastReference';

const WIDTH = 160;
const HEIGHT = 120;
/** The issue's bound: the default preset's interior pixels within 2/255 of the ray cast. */
const WORST_ALLOWED = 2;
function moved(position: Vec3, t: Vec3): Vec3 {
  return [position[0] + t[0], position[1] + t[1], position[2] + t[2]];
}

/** The whole scene, camera and lights with it, translated by t in float64. */
function translated(scene: SceneDescription, t: Vec3): SceneDescription {
  return {
    ...scene,
    camera: { ...scene.camera, position: moved(scene.camera.position, t), lookAt: moved(scene.camera.lookAt, t) },
    entities: scene.entities.map((entity) => ({ ...entity, position: moved(entity.position, t) })),
  };
}

interface Drawn {
  frame: PixelReadback;
  mirroredDrawCalls: number;
  mirroredObjects: number;
}

async function draw(ghostlight: GhostlightPage, scene: SceneDescription, quality: RenderQualityOptions = QUALITY_PRESETS.high): Promise<Drawn> {
  await ghostlight.page.evaluate((q) => window.ghostlight!.setQuality(q), quality);
  await ghostlight.loadScene(scene);
  await ghostlight.step(1);
  const frame = await ghostlight.readFrame();
  const stats = await ghostlight.page.evaluate(() => {
    const { mirroredDrawCalls, mirroredObjects } = window.ghostlight!.world.renderer!.frameStats;
    return { mirroredDrawCalls, mirroredObjects };
  });
  return { frame, ...stats };
}

/** What the ray cast shows at the worst pixels of a comparison: "ball", or "floor → ball" on the mirror. */
function worstPlaces(scene: SceneDescription, image: RayCastImage, result: ReturnType<typeof compareToRayCast>): string {
  const name = (eid: number): string => scene.entities[eid]?.name ?? 'background';
  const at = (stats: { worstAt?: { x: number; y: number } }): string => {
    if (!stats.worstAt) return '–';
    const pixel = stats.worstAt.y * image.width + stats.worstAt.x;
    return image.mirror[pixel] ? `${name(image.entity[pixel]!)} → ${name(image.reflectedEntity[pixel]!)}` : name(image.entity[pixel]!);
  };
  return `worst interior on ${at(result.interior)}, worst mirror pixel on ${at(result.mirror)}`;
}

const idealOf = (scene: SceneDescription): RayCastImage => rayCast(rayCastSceneFromDescription(scene, WIDTH, HEIGHT));


/** The mean pixel centre of the mirror's pixels whose colour is `colour` within 2/255 (the GPU's own picture of a reflected emitter). */
function centroidOfColour(frame: PixelReadback, image: RayCastImage, colour: Vec3): { x: number; y: number; count: number } {
  const bytes = colour.map((c) => Math.round(Math.min(c, 1) * 255));
  let sumX = 0;
  let sumY = 0;
  let count = 0;
  for (let pixel = 0; pixel < frame.width * frame.height; pixel++) {
    if (!image.mirror[pixel]) continue;
    if (![0, 1, 2].every((k) => Math.abs(frame.rgba[pixel * 4 + k]! - bytes[k]!) <= 2)) continue;
    sumX += (pixel % frame.width) + 0.5;
    sumY += Math.floor(pixel / frame.width) + 0.5;
    count++;
  }
  return { x: sumX / count, y: sumY / count, count };
}

test.describe('planar reflections against the ray cast with one mirror bounce', () => {
  test.setTimeout(120_000);

  for (const lighting of ['fragment', 'split', 'vertex'] as const) {
    test(`${lighting} lighting: the frame matches the mirror-bounce ray cast, the mirror's interior within 2/255 at the default preset`, async ({ page }) => {
      const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
      const scene = mirrorScene();
      const drawn = await draw(ghostlight, scene, { ...QUALITY_PRESETS.high, lighting });
      const ideal = idealOf(scene);
      const result = compareToRayCast(drawn.frame, ideal);
      console.log(`${describeRayCastComparison(`${lighting}, r = 0.5`, result)}; ${worstPlaces(scene, ideal, result)}`);
      expect(drawn.mirroredDrawCalls, 'the mirrored pass drew').toBeGreaterThan(0);
      expect(result.mirror.pixels, 'the mirror covers a good part of the frame').toBeGreaterThan(WIDTH * HEIGHT * 0.25);
      // The default preset is held to the bound; the others are measured (bench/results/speed-accuracy.md).
      if (lighting === QUALITY_PRESETS.high.lighting) {
        expect(result.mirror.worst, 'mirror interior').toBeLessThanOrEqual(WORST_ALLOWED);
        expect(result.interior.worst, 'interior off the mirror').toBeLessThanOrEqual(WORST_ALLOWED);
      }
      expect(result.mismatches.backgroundForSurface + result.mismatches.surfaceForBackground).toBe(0);
      await ghostlight.expectClean();
    });
  }

  test("a mirrored emitter's centre lies within half a pixel of where the ray cast puts it", async ({ page }) => {
    const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
    // A perfect mirror shows the bead's own colour, so the GPU's reflected bead is found by colour alone.
    const scene = mirrorScene(1);
    const drawn = await draw(ghostlight, scene);
    const ideal = idealOf(scene);
    const glowId = scene.entities.findIndex((entity) => entity.name === 'glow');
    const expected = reflectedCentroid(ideal, glowId);
    const shown = centroidOfColour(drawn.frame, ideal, GLOW);
    const geometric = projectPoint(rayCastSceneFromDescription(scene, WIDTH, HEIGHT).camera, WIDTH, HEIGHT, mirrorPoint(GLOW_CENTRE, [0, 0, 0], [0, 1, 0]));
    console.log(
      `mirrored bead: ray cast (${expected.x.toFixed(3)}, ${expected.y.toFixed(3)}) over ${expected.count} px, GPU (${shown.x.toFixed(3)}, ${shown.y.toFixed(3)}) over ${shown.count} px; ` +
        `the mirrored centre projects to (${geometric.x.toFixed(3)}, ${geometric.y.toFixed(3)})`,
    );
    expect(expected.count).toBeGreaterThan(20);
    expect(Math.abs(shown.count - expected.count), 'as many pixels as the ray cast').toBeLessThanOrEqual(Math.max(4, expected.count * 0.15));
    expect(Math.hypot(shown.x - expected.x, shown.y - expected.y)).toBeLessThan(0.5);
    await ghostlight.expectClean();
  });
});

test.describe('the mirrored pass at its extremes', () => {
  test.setTimeout(180_000);

  test('reflectance 0 and reflections off draw exactly the scene without a mirror; reflectance 1 shows the mirror alone, as the ray cast does', async ({ page }) => {
    const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
    const plain = mirrorScene();
    plain.entities[0] = { ...plain.entities[0]!, material: { ...plain.entities[0]!.material!, reflectance: undefined } };
    const without = await draw(ghostlight, plain);
    const zero = await draw(ghostlight, mirrorScene(0));
    const off = await draw(ghostlight, mirrorScene(0.5), { ...QUALITY_PRESETS.high, reflection: 'off' });
    expect(without.mirroredDrawCalls + zero.mirroredDrawCalls + off.mirroredDrawCalls, 'no mirrored pass').toBe(0);
    expect(frameDifference(zero.frame, without.frame).pixels, 'r = 0: byte for byte').toBe(0);
    expect(frameDifference(off.frame, without.frame).pixels, 'reflections off: byte for byte').toBe(0);
    const one = await draw(ghostlight, mirrorScene(1));
    const ideal = idealOf(mirrorScene(1));
    const result = compareToRayCast(one.frame, ideal);
    console.log(`${describeRayCastComparison('r = 1', result)}; ${worstPlaces(mirrorScene(1), ideal, result)}`);
    expect(result.mirror.worst).toBeLessThanOrEqual(WORST_ALLOWED);
    await ghostlight.expectClean();
  });

  test('a camera grazing the mirror, in its plane and below it: no NaN, the mirror where the ray cast has it, and no pass where it has none', async ({ page }) => {
    const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
    // 1e-5 above, the near plane (0.01) cuts the mirror away but for a sliver at the horizon.
    const cases: Array<{ label: string; y: number; pass: boolean; mirrorPixels: number }> = [
      { label: 'grazing, 0.02 above', y: 0.02, pass: true, mirrorPixels: 4000 },
      { label: 'grazing, 1e-5 above', y: 1e-5, pass: true, mirrorPixels: 0 },
      { label: 'in the plane', y: 0, pass: false, mirrorPixels: 0 },
      { label: 'below', y: -0.8, pass: false, mirrorPixels: 0 },
    ];
    for (const { label, y, pass, mirrorPixels } of cases) {
      // Over the mirror, looking along it: grazing, the mirror fills the lower half of the frame.
      const scene = mirrorScene(0.5, { position: [0.2, y, 2.8], lookAt: [0, y * 0.5, -1], fovY: 55, near: 0.01, far: 100 });
      const drawn = await draw(ghostlight, scene);
      const float = await ghostlight.readFloatFrame();
      const nonFinite = Array.from(float.rgba).filter((value) => !Number.isFinite(value)).length;
      const ideal = idealOf(scene);
      const result = compareToRayCast(drawn.frame, ideal);
      console.log(`${label}: ${drawn.mirroredDrawCalls} mirrored draws; ${describeRayCastComparison('', result)}; ${worstPlaces(scene, ideal, result)}`);
      expect(nonFinite, `${label}: non-finite values written`).toBe(0);
      expect(drawn.mirroredDrawCalls > 0, `${label}: mirrored pass`).toBe(pass);
      expect(result.interior.worst, `${label}: interior off the mirror`).toBeLessThanOrEqual(WORST_ALLOWED);
      if (result.mirror.pixels > 0) expect(result.mirror.worst, `${label}: the mirror's interior`).toBeLessThanOrEqual(WORST_ALLOWED);
      if (pass) expect(result.mirror.pixels, `${label}: mirror pixels away from every edge`).toBeGreaterThanOrEqual(mirrorPixels);
      else expect(result.mirror.pixels, `${label}: the ray cast sees no mirror either`).toBe(0);
    }
    await ghostlight.expectClean();
  });

  test('a mirror 1e7 from the origin draws the frame it draws at the origin, and matches the ray cast as well there', async ({ page }) => {
    const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
    const origin = await draw(ghostlight, mirrorScene());
    const originResult = compareToRayCast(origin.frame, idealOf(mirrorScene()));
    for (const t of [[1e7, 0, 1e7], [1e7, 1e7, -1e7]] as Vec3[]) {
      const scene = translated(mirrorScene(), t);
      const far = await draw(ghostlight, scene);
      const difference = frameDifference(far.frame, origin.frame);
      const result = compareToRayCast(far.frame, idealOf(scene));
      console.log(`at ${JSON.stringify(t)}: worst ${difference.worst}/255 against the origin's frame on ${difference.pixels} pixels; ${describeRayCastComparison('ray cast', result)}`);
      expect(far.mirroredDrawCalls).toBeGreaterThan(0);
      expect(difference.worst, 'against the frame at the origin').toBeLessThanOrEqual(1);
      expect(result.mirror.worst).toBeLessThanOrEqual(Math.max(WORST_ALLOWED, originResult.mirror.worst + 1));
    }
    await ghostlight.expectClean();
  });
});

/** Counts gl.linkProgram calls from the page's start. */
async function countLinks(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const state = window as unknown as { links: string[] };
    state.links = [];
    const link = WebGL2RenderingContext.prototype.linkProgram;
    WebGL2RenderingContext.prototype.linkProgram = function (this: WebGL2RenderingContext, program: WebGLProgram) {
      state.links.push(String(this.getAttachedShaders(program)?.length));
      return link.call(this, program);
    };
  });
}

test.describe('what reflections cost a scene', () => {
  test('a scene with no reflective material builds no mirror program and draws no mirrored pass; one with a mirror builds them as it loads', async ({ page }) => {
    await countLinks(page);
    const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
    const names = () => page.evaluate(() => {
      const renderer = window.ghostlight!.world.renderer!;
      return [...renderer.shared.litPrograms, renderer.shared.emissiveMirrored].filter((program) => program).map((program) => program!.name);
    });
    const plain = mirrorScene(0);
    const drawn = await draw(ghostlight, plain);
    expect(drawn.mirroredDrawCalls).toBe(0);
    expect((await names()).filter((name) => /mirrored|reflective/.test(name)), 'mirror programs built for a plain scene').toEqual([]);
    const linksBefore = await page.evaluate(() => (window as unknown as { links: string[] }).links.length);
    const mirror = await draw(ghostlight, mirrorScene(0.5));
    expect(mirror.mirroredDrawCalls).toBeGreaterThan(0);
    const built = (await names()).filter((name) => /mirrored|reflective/.test(name));
    console.log(`a reflective scene built ${built.length} more programs: ${built.join(', ')}`);
    // Per light count, one mirrored and one reflective lit program, and the mirrored emitters'.
    expect(built.length).toBe(2 * 9 + 1);
    const linksAfterLoad = await page.evaluate(() => (window as unknown as { links: string[] }).links.length);
    expect(linksAfterLoad - linksBefore).toBe(built.length);
    // Nothing links while it plays.
    await ghostlight.step(30);
    expect(await page.evaluate(() => (window as unknown as { links: string[] }).links.length)).toBe(linksAfterLoad);
    await ghostlight.expectClean();
  });

  test('the options: a smaller mirror image, only light sources, a distance cut-off', async ({ page }) => {
    const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
    const scene = mirrorScene();
    const ideal = idealOf(scene);
    const full = await draw(ghostlight, scene);
    const fullResult = compareToRayCast(full.frame, ideal);
    for (const reflection of ['half', 'quarter'] as const) {
      const drawn = await draw(ghostlight, scene, { ...QUALITY_PRESETS.high, reflection });
      const result = compareToRayCast(drawn.frame, ideal);
      console.log(`${reflection}: ${describeRayCastComparison('', result)}`);
      expect(drawn.mirroredObjects).toBe(full.mirroredObjects);
      // Upscaled, the mirror image blurs: measured (speed-accuracy.md), never better than full.
      expect(result.mirror.mean).toBeGreaterThan(fullResult.mirror.mean);
    }
    // Light sources: the pearl, the glowing bead and the lamp (emitters); no lit object of this scene carries a light.
    const sources = await draw(ghostlight, scene, { ...QUALITY_PRESETS.high, reflectedObjects: 'light-sources' });
    expect(sources.mirroredObjects).toBe(3);
    expect(full.mirroredObjects).toBe(7 - 1); // everything drawn but the mirror itself
    // A cut-off shorter than the nearest object's reflected path: nothing is mirrored, the image holds only the background.
    const cut = await draw(ghostlight, scene, { ...QUALITY_PRESETS.high, reflectionDistance: 0.5 });
    expect(cut.mirroredObjects).toBe(0);
    await ghostlight.expectClean();
  });
});
