// The numerical extremes rendered on the GPU: each scene's float frame must hold no NaN or
// Infinity, its canvas frame must match the float64 reference within 2/255 on every covered
// pixel, and no pixel may be an isolated firefly or black hole that the reference does not have.

import { expect, test } from '@playwright/test';
import type { Vec3 } from '../src/lighting/model';
import { MAX_COORDINATE, SCENE_LIGHT_LIMIT } from '../src/lighting/limits';
import type { EntityDescription, GeometryDescription, SceneDescription } from '../src/scene/description';
import { PROBE_KIND } from '../src/testing/probeLabels';
import { openGhostlight, type GhostlightPage } from './support/ghostlightPage';
import { compareToReference, describeComparison, isolatedOutliers, nonFiniteValues } from './support/referenceComparison';

const WIDTH = 128;
const HEIGHT = 96;
const WORST_ALLOWED = 2;
/** float32 keeps ~6e-8 of each number; a few roundings in the subtraction and interpolation. */
const VERTEX_STAGE_BOUND = 1e-5;
/** A pixel this much (in 1/255) above or below all eight neighbours, unlike the reference, is an outlier. */
const OUTLIER_MARGIN = 24;

const MATERIAL = { diffuse: [0.7, 0.6, 0.5] as Vec3, specular: [0.5, 0.5, 0.5] as Vec3, shininess: 24 };
const GLOBAL_AMBIENT: Vec3 = [0.05, 0.05, 0.05];
const CAMERA = { position: [0, 2.2, 2.6] as Vec3, lookAt: [0, 0, 0] as Vec3, fovY: 60 };
const INFINITE: Vec3 = [0, 0, 1];

function quad(name: string, normalOf: (x: number) => Vec3): GeometryDescription {
  const corners: Array<[number, number]> = [[-2, 2], [2, 2], [2, -2], [-2, -2]];
  return {
    name,
    positions: corners.flatMap(([x, z]) => [x, 0, z]),
    normals: corners.flatMap(([x]) => [...normalOf(x)]),
    indices: [0, 1, 2, 0, 2, 3],
  };
}

function scene(surface: Partial<EntityDescription>, lights: Array<{ position: Vec3; color?: Vec3; attenuation?: Vec3 }>, camera = CAMERA): SceneDescription {
  return {
    globalAmbient: GLOBAL_AMBIENT,
    camera,
    entities: [
      { name: 'surface', mesh: 'plane', scale: [4, 1, 4], position: [0, 0, 0], material: MATERIAL, ...surface },
      ...lights.map((light, index) => ({
        name: `light-${index}`,
        position: light.position,
        light: { color: light.color ?? [1, 1, 1], attenuation: light.attenuation ?? INFINITE },
      })),
    ],
  };
}

const OVERHEAD = { position: [0.4, 1.5, 0.3] as Vec3, color: [0.8, 0.8, 0.8] as Vec3, attenuation: [0.2, 0.1, 1] as Vec3 };

interface Summary {
  scenes: number;
  pixels: number;
  worst: number;
}
const summary: Summary = { scenes: 0, pixels: 0, worst: 0 };

async function renderAndCheck(ghostlight: GhostlightPage, label: string, description: SceneDescription) {
  await ghostlight.loadScene(description);
  await ghostlight.step(1);
  const float = await ghostlight.readFloatFrame();
  const bad = nonFiniteValues(float);
  expect(bad.count, `${label}: NaN or Infinity written by the shader at ${bad.first.join('; ')}`).toBe(0);
  const inputs = await ghostlight.shadingInputs();
  const probe = await ghostlight.probeSurface();
  const frame = await ghostlight.readFrame();
  // Each object against the lights it was given (all of them, in a scene of up to eight).
  const comparison = compareToReference(frame, probe, inputs, { selected: true });
  console.log(describeComparison(label, comparison));
  expect(comparison.compared, `${label}: pixels covered by the surface`).toBeGreaterThan(1000);
  expect(comparison.worst, describeComparison(label, comparison)).toBeLessThanOrEqual(WORST_ALLOWED);
  expect(comparison.unlitWorst, `${label}: background pixels against the clear colour`).toBeLessThanOrEqual(WORST_ALLOWED);
  expect(comparison.vertexStageError, `${label}: interpolated to_light against light − P, relative`).toBeLessThan(VERTEX_STAGE_BOUND);
  const outliers = isolatedOutliers(frame, comparison.referenceBytes, OUTLIER_MARGIN);
  expect(outliers, `${label}: fireflies or black holes`).toEqual([]);
  summary.scenes++;
  summary.pixels += comparison.compared;
  summary.worst = Math.max(summary.worst, comparison.worst);
  return { frame, probe, inputs, comparison };
}

/** Every covered pixel's byte value, which must all equal `expected` (within `tolerance`). */
function expectUniform(frame: { rgba: number[] }, covered: Int16Array, expected: number[], tolerance: number, label: string): void {
  let checked = 0;
  for (let pixel = 0; pixel < covered.length / 3; pixel++) {
    if (covered[pixel * 3]! < 0) continue;
    checked++;
    for (let channel = 0; channel < 3; channel++) {
      const value = frame.rgba[pixel * 4 + channel]!;
      if (Math.abs(value - expected[channel]!) > tolerance) {
        throw new Error(`${label}: pixel ${pixel} channel ${channel} is ${value}, expected ${expected[channel]} ± ${tolerance}`);
      }
    }
  }
  expect(checked).toBeGreaterThan(1000);
}

/** global_ambient · material_a (= diffuse here) as display bytes, computed by hand. */
const AMBIENT_ONLY = MATERIAL.diffuse.map((d, k) => Math.round(GLOBAL_AMBIENT[k]! * d * 255));

test('a light exactly at the shaded point (d = 0)', async ({ page }) => {
  // An odd-sized canvas and a camera looking straight down -z put the origin exactly on the centre
  // pixel's centre. A square made of four triangles around a vertex at the origin, with a light
  // exactly there, then gives that pixel to_light = (0, 0, 0) exactly.
  const ghostlight = await openGhostlight(page, { width: 127, height: 95 });
  const fan: GeometryDescription = {
    name: 'fan',
    positions: [0, 0, 0, -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0],
    normals: Array.from({ length: 5 }, () => [0, 0, 1]).flat(),
    indices: [0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1],
  };
  const description = scene({ mesh: fan, scale: 1 }, [{ ...OVERHEAD, position: [0.3, 0.2, 1.2] }, { position: [0, 0, 0] }], {
    position: [0, 0, 3],
    lookAt: [0, 0, 0],
    fovY: 60,
  });
  const { probe, frame, comparison, inputs } = await renderAndCheck(ghostlight, 'light at the shaded point', description);
  const centre = 47 * 127 + 63;
  // Slots are ordered by influence; find the one holding the light at the origin.
  const slot = inputs.lights.findIndex((light) => light.position.every((value) => value === 0));
  const toLight = probe.toLight[slot]!;
  expect([0, 1, 2].map((k) => toLight[centre * 4 + k]), 'to_light at the centre pixel').toEqual([0, 0, 0]);
  // The light lies in the surface's plane, so it adds nothing anywhere, the centre included.
  expect(frame.rgba.slice(centre * 4, centre * 4 + 3)).toEqual(Array.from(comparison.referenceBytes.slice(centre * 3, centre * 3 + 3)));
  await ghostlight.expectClean();
});

test.describe.configure({ mode: 'serial' });

test.describe('numerical extremes on the GPU', () => {
  let ghostlight: GhostlightPage;

  test.beforeAll(async ({ browser }) => {
    ghostlight = await openGhostlight(await browser.newPage({ viewport: { width: 320, height: 240 } }), { width: WIDTH, height: HEIGHT });
  });

  test.afterAll(async () => {
    await ghostlight.expectClean();
    console.log(`extremes: ${summary.scenes} scenes, ${summary.pixels} pixels compared, worst error ${summary.worst}/255`);
    await ghostlight.page.close();
  });

  test('a zero-length normal reflects nothing: ambient only, everywhere', async () => {
    const { frame, comparison } = await renderAndCheck(ghostlight, 'zero-length normals', scene({ mesh: quad('zero-normal', () => [0, 0, 0]) }, [OVERHEAD]));
    expectUniform(frame, comparison.referenceBytes, AMBIENT_ONLY, 0, 'zero-length normals');
  });

  test('degenerate normals (length 1e-30, 1e30, and interpolated through zero)', async () => {
    const unit = await renderAndCheck(ghostlight, 'unit normals', scene({ mesh: quad('unit-normal', () => [0, 1, 0]) }, [OVERHEAD]));
    for (const length of [1e-30, 1e30]) {
      const scaled = await renderAndCheck(ghostlight, `normals of length ${length}`, scene({ mesh: quad(`normal-${length}`, () => [0, length, 0]) }, [OVERHEAD]));
      // Only the direction of a normal matters: the picture is the unit-normal one.
      const differing = scaled.frame.rgba.filter((value, index) => Math.abs(value - unit.frame.rgba[index]!) > 1).length;
      expect(differing, `pixels where normals of length ${length} differ from unit normals`).toBe(0);
    }
    await renderAndCheck(ghostlight, 'normals interpolated through zero', scene({ mesh: quad('flip-normal', (x) => [0, x < 0 ? 1 : -1, 0]) }, [OVERHEAD]));
  });

  test('shininess 0 (phong^0 = 1, never pow(0, 0)) and shininess 10,000', async () => {
    await renderAndCheck(ghostlight, 'shininess 0', scene({ material: { ...MATERIAL, shininess: 0 } }, [OVERHEAD]));
    // Camera and a distant light mirrored about the surface normal at the origin: a tight
    // highlight at the centre of a narrow view.
    const mirrored = { position: [0, 2, 4] as Vec3, lookAt: [0, 0, 0] as Vec3, fovY: 20 };
    const { frame, comparison } = await renderAndCheck(
      ghostlight,
      'shininess 10000',
      scene({ material: { diffuse: [0.1, 0.1, 0.1], specular: [1, 1, 1], shininess: 10_000 } }, [{ position: [0, 20, -40] }], mirrored),
    );
    const centre = (HEIGHT / 2) * WIDTH + WIDTH / 2;
    expect(frame.rgba[centre * 4], 'the highlight at the mirror point').toBeGreaterThan(200);
    const highlight = Array.from(comparison.referenceIntensity.filter((_, i) => i % 3 === 0)).filter((value) => value > 0.5).length;
    console.log(`  shininess 10000 highlight covers ${highlight} pixels`);
    expect(highlight).toBeGreaterThan(4);
  });

  test('a light behind the surface leaks no specular through it', async () => {
    const behind = { position: [0.2, -0.4, -1.5] as Vec3 };
    const { frame, comparison, probe, inputs } = await renderAndCheck(ghostlight, 'light behind the surface', scene({}, [behind]));
    // The seed's raw formula would show a highlight here: its phong (half vector of S and v) is
    // positive on many pixels, though n·S < 0 on all of them.
    let seedLeaks = 0;
    for (let pixel = 0; pixel < WIDTH * HEIGHT; pixel++) {
      if (probe.normal[pixel * 4 + 3] !== PROBE_KIND.lit) continue;
      const toCamera = [0, 1, 2].map((k) => probe.toCameraAndEntity[pixel * 4 + k]!);
      const point = [0, 1, 2].map((k) => inputs.camera[k]! - toCamera[k]!);
      const s = [0, 1, 2].map((k) => behind.position[k]! - point[k]!);
      const sLength = Math.hypot(...s);
      const vLength = Math.hypot(...toCamera);
      const h = [0, 1, 2].map((k) => s[k]! / sLength + toCamera[k]! / vLength);
      if (h[1]! / Math.hypot(...h) > 0 && s[1]! < 0) seedLeaks++;
    }
    expect(seedLeaks, 'pixels where the seed formula would leak a highlight').toBeGreaterThan(1000);
    expectUniform(frame, comparison.referenceBytes, AMBIENT_ONLY, 0, 'light behind the surface');
  });

  // Up to the position limit (MAX_COORDINATE); the formula itself is tested to 1e19 in tests/lighting.
  for (const height of [1e-6, 1e-3, 1, 1e3, 1e6, MAX_COORDINATE]) {
    test(`a light at distance ${height.toExponential(0)} from the surface`, async () => {
      const { inputs } = await renderAndCheck(
        ghostlight,
        `lights at height ${height.toExponential(0)}`,
        scene({}, [
          { position: [0.1, height, 0.1], attenuation: INFINITE },
          { position: [-0.3, height, -0.2], color: [0.2, 0.9, 0.4], attenuation: [1, 0, 1] },
        ]),
      );
      // Positions are float64 (camera-relative rendering): held exactly as given.
      expect(inputs.lights.map((light) => light.position[1])).toEqual([height, height]);
    });
  }

  test('many lights at one spot saturate to white without NaN', async () => {
    const spot = { position: [0, 0.5, 0] as Vec3 };
    const { frame } = await renderAndCheck(ghostlight, 'eight lights at one spot', scene({}, Array.from({ length: 8 }, () => spot)));
    const centre = (HEIGHT / 2) * WIDTH + WIDTH / 2;
    expect(frame.rgba.slice(centre * 4, centre * 4 + 3), 'clamped to white under the spot').toEqual([255, 255, 255]);
    // The scene holds all hundred; each object is drawn with eight of them (MAX_LIGHT_COUNT).
    const { inputs } = await renderAndCheck(ghostlight, 'a hundred lights at one spot', scene({}, Array.from({ length: 100 }, () => spot)));
    expect(inputs.lights.length).toBe(100);
    expect(inputs.droppedLights).toBe(0);
    expect(Object.values(inputs.selections).every((selected) => selected.length === 8)).toBe(true);
  });

  test("the seed's over-saturation example: diffuse (0.9, 0.1, 0.1) under ten lights' worth shows white", async () => {
    // Perfectly placed infinite lights: far straight above, so lambert = 1 to within 1e-11 here.
    const above = (color: Vec3) => ({ position: [0, 1e6, 0] as Vec3, color });
    const red = { material: { diffuse: [0.9, 0.1, 0.1] as Vec3, specular: [0, 0, 0] as Vec3, shininess: 1 } };
    // The shader sums at most MAX_LIGHT_COUNT = 8: ten full lights' energy is 8 lights of 1.25.
    // I = 8 · 1.25 · (0.9, 0.1, 0.1) + ambient = (9, 1, 1) + ambient: every channel clamps to 255.
    const { frame, comparison } = await renderAndCheck(ghostlight, 'ten lights of energy on red', scene(red, Array.from({ length: 8 }, () => above([1.25, 1.25, 1.25]))));
    expectUniform(frame, comparison.referenceBytes, [255, 255, 255], 0, 'over-saturated red');
    // Ten separate full lights: one draw evaluates eight, so (7.2, 0.8, 0.8) + ambient shows as
    // (255, round(0.805 · 255) = 205, 205): pink, not white. The seed's example needs ten.
    const ten = await renderAndCheck(ghostlight, 'ten separate full lights on red', scene(red, Array.from({ length: 10 }, () => above([1, 1, 1]))));
    expect(ten.inputs.lights.length).toBe(10);
    expect(Object.values(ten.inputs.selections).every((selected) => selected.length === 8)).toBe(true);
    expectUniform(ten.frame, ten.comparison.referenceBytes, [255, 205, 205], 1, 'eight of ten lights on red');
  });

  test('light_count 0 shows ambient only; MAX_LIGHT_COUNT sums all eight', async () => {
    const { frame, comparison } = await renderAndCheck(ghostlight, 'no lights', scene({}, []));
    expectUniform(frame, comparison.referenceBytes, AMBIENT_ONLY, 0, 'no lights');
    const ring = Array.from({ length: 8 }, (_, i) => ({
      position: [1.5 * Math.cos((i * Math.PI) / 4), 0.4 + 0.1 * i, 1.5 * Math.sin((i * Math.PI) / 4)] as Vec3,
      color: [0.2 + 0.1 * i, 0.9 - 0.1 * i, 0.5] as Vec3,
      attenuation: [0.5, 0.5, 1] as Vec3,
    }));
    const { inputs } = await renderAndCheck(ghostlight, 'MAX_LIGHT_COUNT lights', scene({}, ring));
    expect(inputs.lights.length).toBe(8);
  });

  test('slots past light_count are never evaluated', async () => {
    const three = scene({}, [OVERHEAD, { position: [-1, 0.5, 0.5], color: [0.9, 0.2, 0.2] }, { position: [1, 0.3, -1], color: [0.2, 0.2, 0.9], attenuation: [1, 1, 1] }]);
    const { frame } = await renderAndCheck(ghostlight, 'three lights', three);
    for (const nan of [false, true]) {
      expect(await ghostlight.poisonUnusedLightSlots(nan)).toBe(SCENE_LIGHT_LIMIT - 3);
      const poisoned = await ghostlight.readFrame();
      const differing = poisoned.rgba.filter((value, index) => value !== frame.rgba[index]).length;
      expect(differing, `pixels changed by ${nan ? 'NaN' : 'blinding'} lights in the unused slots`).toBe(0);
    }
  });
});
