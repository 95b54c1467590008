// Accurate anywhere: one lit scene translated by (t, 0, t), camera and lights with it, up to the
// position limit, must draw the frame it draws at the origin, and match the ray-cast reference
// (which shares nothing with the GPU's path) as well there as at the origin. The draw subtracts the
// camera in float64 before anything becomes float32 (docs/precision.md); without that, t = 1e5
// was 93/255 off.

import { expect, test } from '@playwright/test';
import type { Vec3 } from '../src/lighting/model';
import { MAX_COORDINATE } from '../src/lighting/limits';
import type { SceneDescription } from '../src/scene/description';
import { frameDifference } from './support/frameDifference';
import { openGhostlight } from './support/ghostlightPage';
import { openGame, type GamePage } from './support/gamePage';
import { compareToRayCast, describeRayCastComparison, rayCast, rayCastSceneFromDescription } from './support/rayCastReference';
import type { PixelReadback } from '../src/testing/instruments';
import { LIGHTING_MODES, type LightingMode } from '../src/render/options';
import { QUALITY_PRESETS } from '../src/settings/quality';

const WIDTH = 128;
const HEIGHT = 96;
/** The bound at the default preset: 1/255 from the untranslated frame. */
const WORST_ALLOWED = 1;

const LAMP: Vec3 = [0.3, 1.6, 1.1];

function baseScene(): SceneDescription {
  const stone = { diffuse: [0.6, 0.55, 0.5] as Vec3, specular: [0.4, 0.4, 0.4] as Vec3, shininess: 16 };
  return {
    globalAmbient: [0.04, 0.04, 0.05],
    camera: { position: [0.2, 2.3, 4.1], lookAt: [0, 0.4, 0], fovY: 55, near: 0.05, far: 100 },
    entities: [
      { name: 'ground', mesh: 'plane', scale: [5, 1, 5], position: [0, 0, 0], material: stone },
      { name: 'crate', mesh: 'box', position: [-1, 0.5, -0.3], rotation: [0, 25, 0], material: { diffuse: [0.7, 0.4, 0.2], specular: [0.3, 0.3, 0.3], shininess: 8 } },
      { name: 'ball', mesh: 'sphere', scale: 0.6, position: [1.1, 0.6, -0.6], material: { diffuse: [0.2, 0.5, 0.8], specular: [0.8, 0.8, 0.8], shininess: 40 } },
      { name: 'lamp', mesh: 'sphere', scale: 0.07, position: LAMP, emissive: [1, 0.9, 0.7], light: { color: [1, 0.9, 0.7], attenuation: [0.15, 0.05, 1] } },
      { name: 'sky', position: [-20, 30, 12], light: { color: [0.25, 0.25, 0.35] } },
    ],
  };
}

function moved(position: Vec3, t: number): Vec3 {
  return [position[0] + t, position[1], position[2] + t];
}

/** The whole scene, camera and lights with it, translated by (t, 0, t) in float64. */
function translated(scene: SceneDescription, t: number): SceneDescription {
  return {
    ...scene,
    camera: { ...scene.camera, position: moved(scene.camera.position, t), lookAt: moved(scene.camera.lookAt, t) },
    entities: scene.entities.map((entity) => ({ ...entity, position: moved(entity.position, t) })),
  };
}


/** Offsets tried: decades up to the limit, and as far as the scene (±30 around t) can go inside it. */
const DECADES = [0, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15].filter((t) => t < MAX_COORDINATE - 50);
const AT_LIMIT = MAX_COORDINATE - 50;

/** The default preset over every decade; the other lighting modes at a few offsets (each costs a few seconds). */
const MODES: Array<{ lighting: LightingMode; offsets: number[] }> = [
  { lighting: QUALITY_PRESETS.high.lighting, offsets: [...DECADES, AT_LIMIT] },
  ...LIGHTING_MODES.filter((mode) => mode !== QUALITY_PRESETS.high.lighting).map((lighting) => ({ lighting, offsets: [0, 1e7, AT_LIMIT] })),
];

for (const { lighting, offsets } of MODES) {
  test(`${lighting} lighting: a scene translated up to ${AT_LIMIT} draws the frame it draws at the origin`, async ({ page }) => {
    test.setTimeout(180_000);
    const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
    await page.evaluate((quality) => window.ghostlight!.setQuality(quality), { ...QUALITY_PRESETS.high, lighting });
    let origin: PixelReadback | null = null;
    let originInterior = 0;
    for (const t of offsets) {
      const scene = translated(baseScene(), t);
      await ghostlight.loadScene(scene);
      await ghostlight.step(1);
      const frame = await ghostlight.readFrame();
      origin ??= frame;
      const difference = frameDifference(frame, origin);
      const reference = compareToRayCast(frame, rayCast(rayCastSceneFromDescription(scene, WIDTH, HEIGHT)));
      console.log(
        `${lighting}, t = ${t.toExponential(2)}: against the frame at the origin worst ${difference.worst}/255 on ${difference.pixels} pixels; ` +
          describeRayCastComparison('ray cast', reference),
      );
      expect(difference.worst, `t = ${t}: worst channel difference from the frame at the origin`).toBeLessThanOrEqual(WORST_ALLOWED);
      if (t === 0) originInterior = reference.interior.worst;
      // The ray cast is exact at every t: the frame must be as close to it far out as at the origin.
      expect(reference.interior.worst, `t = ${t}: ray cast, interior`).toBeLessThanOrEqual(originInterior + WORST_ALLOWED);
      expect(reference.interior.pixels).toBeGreaterThan(WIDTH * HEIGHT * 0.6);
    }
    await ghostlight.expectClean();
  });
}

test('level 1 laid at (1e7, 1e7) plays the same game and draws the same frames as at the origin', async ({ browser }) => {
  test.setTimeout(240_000);
  const pages = [await browser.newPage(), await browser.newPage()];
  const games = [
    await openGame(pages[0]!, { level: 'level1', play: true, width: 160, height: 120 }),
    await openGame(pages[1]!, { level: 'level1', play: true, width: 160, height: 120, origin: '1e7,1e7' }),
  ];
  const frame = (game: GamePage) => game.page.evaluate(() => window.ghostlightInstruments!.readFrame());
  let worst = 0;
  let differing = 0;
  // A walk through the maze, the same keys on both pages, with the frame and the state held to each other.
  for (const key of ['ArrowLeft', 'ArrowUp', 'ArrowRight', 'ArrowUp', 'ArrowLeft', 'ArrowDown', 'ArrowRight', 'ArrowDown', 'ArrowLeft', 'ArrowUp']) {
    for (const game of games) {
      await game.press(key);
      await game.step(40);
    }
    const [here, far] = [await games[0]!.state(), await games[1]!.state()];
    expect(far, `after ${key}`).toEqual(here);
    const difference = frameDifference(await frame(games[0]!), await frame(games[1]!));
    worst = Math.max(worst, difference.worst);
    differing += difference.pixels;
  }
  console.log(`level 1 at (1e7, 1e7) against the origin over 400 frames: the same state; frames worst ${worst}/255, ${differing} pixel-frames differing`);
  expect(worst).toBeLessThanOrEqual(WORST_ALLOWED);
  expect((await games[0]!.state()).score, 'the walk ate something').toBeGreaterThan(0);
  for (const game of games) await game.expectClean();
});
