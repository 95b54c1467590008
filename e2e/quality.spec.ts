// Render quality in the browser: every preset draws the room cleanly at its resolution scale, the
// light budget decides how many lights reach the GPU, and per-vertex (Gouraud) lighting is held to
// the float64 reference.
//
// The Gouraud reference: the float64 formula (`shade`) is evaluated at each vertex of a known mesh,
// from the vertex's world position and its normal through the inverse-transpose of the model
// matrix, and interpolated to every covered pixel with the barycentric coordinates of the point
// that pixel shows. That point comes from the surface probe (camera − the interpolated to_camera),
// which rasterises the same triangles with the same matrices, so it sits at the same barycentric
// coordinates the GPU interpolates the per-vertex colour with (linear in world space is what
// perspective-correct interpolation is). What is left between GPU and reference is float32
// rounding: ~1e-6 of each vertex colour. In bytes that can only move a value across a rounding
// boundary, so the bound is 1/255; in the float frame (unclamped) it is 1e-5, 1/400 of a byte
// step (measured: 0/255 and 3.7e-7), far below what a wrong or missing term changes (the ambient
// alone is 12/255 here). Finding the triangle a pixel shows takes care at edges, see below.
// So that this cannot pass by drawing per-fragment lighting instead, the same scene must differ
// from the per-fragment reference by far more than the bound: a close light between vertices.

import { expect, test, type Page } from '@playwright/test';
import { dot, safeLength, shade, subtract, toDisplayByte, type Vec3 } from '../src/lighting/model';
import { MAX_LIGHT_COUNT } from '../src/lighting/limits';
import { litVariant, litVariantIndex } from '../src/render/litVariant';
import { PROBE_KIND } from '../src/testing/probeLabels';
import { checkRenderQuality, QUALITY_NAMES, QUALITY_PRESETS, type RenderQualityOptions } from '../src/settings/quality';
import type { PixelReadback, ShadingInputsReadback, SurfaceProbeReadback } from '../src/testing/instruments';
import type { GeometryDescription, SceneDescription } from '../src/scene/description';
import { openGhostlight, type GhostlightPage } from './support/ghostlightPage';
import { compareToReference, describeComparison } from './support/referenceComparison';

/** Float frame against the Gouraud reference: float32 rounding of a few terms of size ~1, with margin. */
const FLOAT_BOUND = 1e-5;

const WIDTH = 160;
const HEIGHT = 120;

async function setQuality(page: Page, quality: RenderQualityOptions): Promise<void> {
  await page.evaluate((q) => window.ghostlight!.setQuality(q), quality);
}

/** What the page says is in force: the instance's quality, the renderer's mode, the buffer and CSS sizes. */
async function pageState(page: Page) {
  return page.evaluate(() => {
    const g = window.ghostlight!;
    return {
      quality: { ...g.quality },
      lighting: g.world.renderer!.lighting,
      lightBudget: g.world.renderer!.lightBudget,
      canvas: { width: g.canvas.width, height: g.canvas.height, cssWidth: g.canvas.clientWidth, cssHeight: g.canvas.clientHeight },
      // The page's shared drawing buffer only grows: it must hold the frame, in its corner.
      sharedBufferHoldsFrame: g.world.renderer!.gl.drawingBufferWidth >= g.canvas.width && g.world.renderer!.gl.drawingBufferHeight >= g.canvas.height,
    };
  });
}

/** Fraction of pixels brighter than 8/255 in some channel, and the brightest byte. */
function brightness(frame: PixelReadback): { lit: number; max: number } {
  let lit = 0;
  let max = 0;
  for (let pixel = 0; pixel < frame.width * frame.height; pixel++) {
    const top = Math.max(frame.rgba[pixel * 4]!, frame.rgba[pixel * 4 + 1]!, frame.rgba[pixel * 4 + 2]!);
    if (top > 8) lit++;
    max = Math.max(max, top);
  }
  return { lit: lit / (frame.width * frame.height), max };
}

test.describe('checkRenderQuality (the checks behind the mount option and setQuality)', () => {
  test('accepts every preset and returns a frozen copy', () => {
    for (const name of QUALITY_NAMES) {
      const preset = { ...QUALITY_PRESETS[name] };
      const checked = checkRenderQuality('setQuality', preset);
      expect(checked).toEqual(preset);
      expect(checked).not.toBe(preset);
      expect(Object.isFrozen(checked)).toBe(true);
    }
  });

  const high = QUALITY_PRESETS.high;
  for (const [value, message] of [
    [undefined, 'setQuality: quality is undefined; expected { resolutionScale, lighting, lightBudget }, such as QUALITY_PRESETS.high'],
    ['low', 'setQuality: quality is "low"; expected { resolutionScale, lighting, lightBudget }, such as QUALITY_PRESETS.high'],
    [{ ...high, resolutionScale: 0.2 }, 'setQuality: quality.resolutionScale is 0.2; expected a number from 0.25 to 1'],
    [{ ...high, resolutionScale: 1.5 }, 'setQuality: quality.resolutionScale is 1.5; expected a number from 0.25 to 1'],
    [{ ...high, resolutionScale: Number.NaN }, 'setQuality: quality.resolutionScale is NaN; expected a number from 0.25 to 1'],
    [{ ...high, resolutionScale: '1' }, 'setQuality: quality.resolutionScale is "1"; expected a number from 0.25 to 1'],
    [{ ...high, lighting: 'pixel' }, 'setQuality: quality.lighting is "pixel"; expected one of "vertex", "split", "fragment"'],
    [{ ...high, lightCutoff: -0.1 }, 'setQuality: quality.lightCutoff is -0.1; expected a number from 0 (skip nothing) to 1'],
    [{ ...high, precision: 'lowp' }, 'setQuality: quality.precision is "lowp"; expected "highp" or "mediump"'],
    [{ ...high, tessellation: 'smooth' }, 'setQuality: quality.tessellation is "smooth"; expected one of "coarse", "standard", "fine"'],
    [{ ...high, lightBudget: 0 }, 'setQuality: quality.lightBudget is 0; expected a whole number of lights from 1 to 8 (MAX_LIGHT_COUNT)'],
    [{ ...high, lightBudget: 9 }, 'setQuality: quality.lightBudget is 9; expected a whole number of lights from 1 to 8 (MAX_LIGHT_COUNT)'],
    [{ ...high, lightBudget: 2.5 }, 'setQuality: quality.lightBudget is 2.5; expected a whole number of lights from 1 to 8 (MAX_LIGHT_COUNT)'],
    [{ resolutionScale: 1, lighting: 'split' }, 'setQuality: quality.lightBudget is undefined; expected a whole number of lights from 1 to 8 (MAX_LIGHT_COUNT)'],
    [{ ...high, lightbudget: 4 }, 'setQuality: quality.lightbudget is not a RenderQuality field; expected only resolutionScale, lighting, lightBudget, lightCutoff, precision, tessellation'],
  ] as const) {
    test(`refuses ${JSON.stringify(value) ?? String(value)}`, () => {
      expect(() => checkRenderQuality('setQuality', value)).toThrow(message);
    });
  }
});

test.describe('every preset on the room', () => {
  test('renders with no GL error, not black, the drawing buffer following resolutionScale; fragment presets match the reference', async ({ page }) => {
    const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
    // Today's behaviour is the default: full size, per fragment, every light.
    expect(await pageState(page)).toMatchObject({
      quality: QUALITY_PRESETS.high,
      lighting: 'fragment',
      lightBudget: MAX_LIGHT_COUNT,
      canvas: { width: WIDTH, height: HEIGHT, cssWidth: WIDTH, cssHeight: HEIGHT },
    });
    // The starting (high) quality's full 8-light program, and the emitters'.
    const fullEight = litVariantIndex(litVariant('fragment', 'highp', 8));
    await page.evaluate((index) => {
      const { programs, litPrograms } = window.ghostlight!.world.renderer!;
      (window as unknown as { programsAtStart: unknown[] }).programsAtStart = [litPrograms[index]!.program, programs.emissive.program];
    }, fullEight);
    // Back to a smaller buffer after a larger one too.
    for (const name of ['low', 'medium', 'high', 'low'] as const) {
      const preset = QUALITY_PRESETS[name];
      await setQuality(page, preset);
      await ghostlight.step(3);
      const width = Math.round(WIDTH * preset.resolutionScale);
      const height = Math.round(HEIGHT * preset.resolutionScale);
      const state = await pageState(page);
      expect(state, name).toEqual({
        quality: preset,
        lighting: preset.lighting,
        lightBudget: preset.lightBudget,
        // The CSS size stays put: the browser upscales the smaller buffer.
        canvas: { width, height, cssWidth: WIDTH, cssHeight: HEIGHT },
        sharedBufferHoldsFrame: true,
      });
      const frame = await ghostlight.readFrame();
      expect([frame.width, frame.height], `${name}: frame read back`).toEqual([width, height]);
      const { lit, max } = brightness(frame);
      console.log(`${name} (${width}×${height}, ${preset.lighting}, ${preset.lightBudget} lights): ${(lit * 100).toFixed(1)}% of pixels above 8/255, brightest ${max}/255`);
      // The room at this camera shows lit floor and walls over most of the frame.
      expect(lit, `${name}: share of pixels brighter than 8/255`).toBeGreaterThan(0.3);
      expect(max, `${name}: brightest byte`).toBeGreaterThan(100);
      const inputs = await ghostlight.shadingInputs();
      // The LightSetup uploads every light; the budget is what each object evaluates of them.
      expect(inputs.lights.length, `${name}: lights uploaded`).toBeLessThanOrEqual(MAX_LIGHT_COUNT);
      if (preset.lighting !== 'vertex') {
        const comparison = compareToReference(frame, await ghostlight.probeSurface(), inputs);
        console.log(describeComparison(`room, ${name}`, comparison));
        expect(comparison.compared).toBeGreaterThan(0.3 * width * height);
        expect(comparison.worst, describeComparison(`room, ${name}`, comparison)).toBeLessThanOrEqual(2);
      }
      expect(await ghostlight.glErrors(), `${name}: gl.getError()`).toEqual([]);
    }
    // Switching replaced none of the programs built at start-up (medium, Gouraud, built its own when first set).
    expect(await page.evaluate((index) => {
      const { programs, litPrograms } = window.ghostlight!.world.renderer!;
      const before = (window as unknown as { programsAtStart: unknown[] }).programsAtStart;
      return [litPrograms[index]!.program, programs.emissive.program].every((p, k) => p === before[k]);
    }, fullEight)).toBe(true);
    await ghostlight.expectClean();
  });

  test('a refused quality changes nothing', async ({ page }) => {
    const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
    await setQuality(page, QUALITY_PRESETS.medium);
    const before = await pageState(page);
    const error = await page.evaluate(() => {
      try {
        window.ghostlight!.setQuality({ resolutionScale: 0.5, lighting: 'vertex', lightBudget: 0 });
        return 'no error';
      } catch (e) {
        return `${(e as Error).name}: ${(e as Error).message}`;
      }
    });
    expect(error).toBe('GhostlightInputError: setQuality: quality.lightBudget is 0; expected a whole number of lights from 1 to 8 (MAX_LIGHT_COUNT)');
    expect(await pageState(page)).toEqual(before);
    await ghostlight.expectClean();
  });

  test('following the container: the buffer is its CSS size × the capped device pixel ratio × resolutionScale', async ({ browser }) => {
    const context = await browser.newContext({ viewport: { width: 301, height: 203 }, deviceScaleFactor: 2 });
    const page = await context.newPage();
    await page.goto('/?scene=room&deterministic');
    await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
    for (const [scale, width, height] of [[1, 602, 406], [0.75, 452, 305], [0.5, 301, 203], [0.25, 151, 102]] as const) {
      await setQuality(page, { ...QUALITY_PRESETS.high, resolutionScale: scale });
      expect((await pageState(page)).canvas, `scale ${scale}`).toEqual({ width, height, cssWidth: 301, cssHeight: 203 });
    }
    await context.close();
  });
});

test.describe('the light budget', () => {
  test('each object evaluates only its strongest `lightBudget` lights, from the next frame on', async ({ page }) => {
    const ghostlight = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
    // Six infinite lights at one spot, of distinct brightness: at the plane, strength is their colour.
    const brightnessOf = [0.05, 0.3, 0.1, 0.25, 0.15, 0.2];
    const scene = (colours: readonly number[]): SceneDescription => ({
      globalAmbient: [0.02, 0.02, 0.02],
      camera: { position: [0, 2.2, 2.6], lookAt: [0, 0, 0], fovY: 60 },
      entities: [
        { name: 'surface', mesh: 'plane', scale: [4, 1, 4], position: [0, 0, 0], material: { diffuse: [0.7, 0.6, 0.5], specular: [0.3, 0.3, 0.3], shininess: 12 } },
        ...colours.map((c, index) => ({ name: `light-${index}`, position: [0.2, 1.5, 0.1] as Vec3, light: { color: [c, c, c] as Vec3, attenuation: [0, 0, 1] as Vec3 } })),
      ],
    });
    /** The frame of the scene with only the `budget` brightest lights, every one evaluated: what a budget must give. */
    const expectedFor = async (budget: number) => {
      const kept = brightnessOf.filter((c) => [...brightnessOf].sort((a, b) => b - a).slice(0, budget).includes(c));
      await setQuality(page, QUALITY_PRESETS.high);
      await ghostlight.loadScene(scene(kept));
      await ghostlight.step(1);
      return { probe: await ghostlight.probeSurface(), inputs: await ghostlight.shadingInputs() };
    };
    for (const budget of [1, 2, 4, 6, 8]) {
      const expected = await expectedFor(budget);
      await setQuality(page, { ...QUALITY_PRESETS.high, lightBudget: budget });
      await ghostlight.loadScene(scene(brightnessOf));
      await ghostlight.step(1);
      const inputs = await ghostlight.shadingInputs();
      expect(inputs.lights.length, `budget ${budget}: every light is still uploaded`).toBe(brightnessOf.length);
      const frame = await ghostlight.readFrame();
      const comparison = compareToReference(frame, expected.probe, expected.inputs);
      expect(comparison.worst, describeComparison(`budget ${budget} against its strongest lights`, comparison)).toBeLessThanOrEqual(2);
      // It discriminates: below six, the frame is not the all-lights picture.
      const all = compareToReference(frame, await ghostlight.probeSurface(), inputs);
      if (budget < brightnessOf.length) expect(all.worst, `budget ${budget} against all six`).toBeGreaterThan(2);
    }
    // A lower budget applies to the running world from its next frame.
    const expected = await expectedFor(3);
    await setQuality(page, QUALITY_PRESETS.high);
    await ghostlight.loadScene(scene(brightnessOf));
    await ghostlight.step(1);
    await setQuality(page, { ...QUALITY_PRESETS.high, lightBudget: 3 });
    await ghostlight.step(1);
    const comparison = compareToReference(await ghostlight.readFrame(), expected.probe, expected.inputs);
    expect(comparison.worst, describeComparison('budget lowered to 3 while running', comparison)).toBeLessThanOrEqual(2);
    await ghostlight.expectClean();
  });
});

// A bumpy heightfield, coarse enough that a close light changes a lot between vertices.
const GRID = 6;
function heightfield(): GeometryDescription {
  const positions: number[] = [];
  const normals: number[] = [];
  const indices: number[] = [];
  for (let j = 0; j <= GRID; j++) {
    for (let i = 0; i <= GRID; i++) {
      const x = -1 + (2 * i) / GRID;
      const z = -1 + (2 * j) / GRID;
      const y = 0.12 * Math.sin(2 * x + 1) * Math.cos(3 * z);
      positions.push(x, y, z);
      // The surface's own normal, tilted a little more so per-vertex normals differ strongly.
      const dx = 0.24 * Math.cos(2 * x + 1) * Math.cos(3 * z) + 0.1 * z;
      const dz = -0.36 * Math.sin(2 * x + 1) * Math.sin(3 * z);
      normals.push(-dx, 1, -dz);
    }
  }
  const at = (i: number, j: number): number => j * (GRID + 1) + i;
  for (let j = 0; j < GRID; j++) {
    for (let i = 0; i < GRID; i++) {
      // Counter-clockwise seen from above (+y), as the back-face culling wants.
      indices.push(at(i, j + 1), at(i + 1, j + 1), at(i + 1, j), at(i, j + 1), at(i + 1, j), at(i, j));
    }
  }
  return { name: 'gouraud-heightfield', positions, normals, indices };
}

const GOURAUD_MESH = heightfield();
const GOURAUD_SCENE: SceneDescription = {
  globalAmbient: [0.06, 0.05, 0.07],
  clearColor: [0, 0, 0],
  camera: { position: [0, 2.6, 2.4], lookAt: [0, 0, -0.1], fovY: 60 },
  entities: [
    {
      name: 'surface', mesh: GOURAUD_MESH, position: [0.1, 0, -0.2], scale: [2.4, 1, 1.8],
      material: { diffuse: [0.6, 0.5, 0.4], specular: [0.5, 0.45, 0.4], ambient: [0.8, 0.8, 0.9], shininess: 16 },
    },
    // Close and attenuated: falls off sharply between vertices (where per-fragment differs most).
    { name: 'near', position: [0.5, 0.35, 0.1], light: { color: [1, 0.8, 0.6], attenuation: [0.8, 0.2, 1] } },
    { name: 'far', position: [-6, 9, 4], light: { color: [0.3, 0.35, 0.5], attenuation: [0, 0, 1] } },
    { name: 'side', position: [-1.2, 0.6, -0.8], light: { color: [0.2, 0.6, 0.3], attenuation: [0.5, 0.5, 1] } },
  ],
};

/** About how far past a triangle's edge (in barycentric weight) a pixel it rasterised may lie. */
const EDGE_TOLERANCE = 1e-3;
/** About how far off its triangle's plane a probed point lies, relative to the triangle's size. */
const PLANE_TOLERANCE = 1e-6;

interface GouraudReference {
  /** Unclamped reference intensity per pixel (RGB), NaN where the surface is not drawn. */
  intensity: Float64Array;
  covered: number;
}

/**
 * The reference Gouraud frame: `shade` at every vertex, interpolated with the barycentric
 * coordinates (in the xz plane, which a heightfield covers once) of the point each pixel shows.
 */
function gouraudReference(probe: SurfaceProbeReadback, inputs: ShadingInputsReadback): GouraudReference {
  const eid = Number(Object.keys(inputs.names).find((id) => inputs.names[Number(id)] === 'surface'));
  const transform = inputs.transformations[eid]!;
  expect(transform.rotation).toEqual([0, 0, 0, 1]);
  const material = inputs.materials[eid]!;
  const { position: offset, scale } = transform;
  const vertexCount = GOURAUD_MESH.positions.length / 3;
  const world: Vec3[] = [];
  const colour: Vec3[] = [];
  for (let v = 0; v < vertexCount; v++) {
    const p = GOURAUD_MESH.positions.slice(v * 3, v * 3 + 3);
    const n = GOURAUD_MESH.normals.slice(v * 3, v * 3 + 3);
    const point: Vec3 = [offset[0] + scale[0] * p[0]!, offset[1] + scale[1] * p[1]!, offset[2] + scale[2] * p[2]!];
    // The inverse-transpose of a scale is the reciprocal scale.
    const normal: Vec3 = [n[0]! / scale[0], n[1]! / scale[1], n[2]! / scale[2]];
    world.push(point);
    colour.push(shade({ point, normal, camera: inputs.camera, material, lights: inputs.lights, globalAmbient: inputs.globalAmbient }));
  }
  const pixels = probe.width * probe.height;
  const intensity = new Float64Array(pixels * 3).fill(Number.NaN);
  let covered = 0;
  let worstInside = Infinity;
  let worstScore = 0;
  const foreign = new Set<number>();
  const triangles = GOURAUD_MESH.indices.length / 3;
  for (let pixel = 0; pixel < pixels; pixel++) {
    const kind = probe.normal[pixel * 4 + 3];
    if (kind !== PROBE_KIND.lit) continue;
    if (probe.toCameraAndEntity[pixel * 4 + 3] !== eid) foreign.add(probe.toCameraAndEntity[pixel * 4 + 3]!);
    const point: Vec3 = [0, 1, 2].map((k) => inputs.camera[k]! - probe.toCameraAndEntity[pixel * 4 + k]!) as unknown as Vec3;
    let best = { score: Infinity, inside: -Infinity, weights: [0, 0, 0], corners: [0, 0, 0] };
    for (let t = 0; t < triangles; t++) {
      const corners = GOURAUD_MESH.indices.slice(t * 3, t * 3 + 3);
      const [a, b, c] = corners.map((index) => world[index]!) as [Vec3, Vec3, Vec3];
      // Barycentric coordinates of the point's projection onto the triangle's plane (least
      // squares): in a projection onto a fixed plane instead, a steep triangle would magnify the
      // probe's float32 rounding across the plane into its weights.
      const e1 = subtract(b, a);
      const e2 = subtract(c, a);
      const q = subtract(point, a);
      const d11 = dot(e1, e1);
      const d12 = dot(e1, e2);
      const d22 = dot(e2, e2);
      const q1 = dot(q, e1);
      const q2 = dot(q, e2);
      const determinant = d11 * d22 - d12 * d12;
      const wb = (d22 * q1 - d12 * q2) / determinant;
      const wc = (d11 * q2 - d12 * q1) / determinant;
      const wa = 1 - wb - wc;
      const inside = Math.min(wa, wb, wc);
      const offPlane = safeLength(subtract(q, [wb * e1[0] + wc * e2[0], wb * e1[1] + wc * e2[1], wb * e1[2] + wc * e2[2]])) / Math.sqrt(d11);
      // The triangle the point lies on: in its plane (to the probe's float32 rounding), and inside
      // it but for the rasteriser's snapping, which may give a pixel at an edge to the triangle
      // whose plane equations then extrapolate a little past it (weights down to -1e-3 seen).
      // Off-plane distance decides between the two triangles of a fold; where they are almost
      // coplanar, being inside does.
      const score = offPlane / PLANE_TOLERANCE + Math.max(-inside, 0) / EDGE_TOLERANCE;
      if (score < best.score) best = { score, inside, weights: [wa, wb, wc], corners };
    }
    worstInside = Math.min(worstInside, best.inside);
    worstScore = Math.max(worstScore, best.score);
    covered++;
    for (let channel = 0; channel < 3; channel++) {
      intensity[pixel * 3 + channel] = best.weights.reduce((sum, w, k) => sum + w * colour[best.corners[k]!]![channel]!, 0);
    }
  }
  expect([...foreign], 'lit entities other than the surface').toEqual([]);
  // Every probed point lies on a triangle of the mesh, to float32 precision.
  expect(worstInside, 'most negative barycentric coordinate of a probed point').toBeGreaterThan(-10 * EDGE_TOLERANCE);
  expect(worstScore, 'how far a probed point lies off its triangle, in the tolerances above').toBeLessThan(10);
  return { intensity, covered };
}

/** Largest |frame − reference| over covered pixels: bytes for an RGBA8 frame, floats for a float frame. */
function worstAgainst(frame: PixelReadback, reference: GouraudReference, asBytes: boolean): { worst: number; at: string } {
  let worst = 0;
  let at = 'nowhere';
  for (let pixel = 0; pixel < frame.width * frame.height; pixel++) {
    for (let channel = 0; channel < 3; channel++) {
      const expected = reference.intensity[pixel * 3 + channel]!;
      if (Number.isNaN(expected)) continue;
      const gpu = frame.rgba[pixel * 4 + channel]!;
      const error = Math.abs(gpu - (asBytes ? toDisplayByte(expected) : expected));
      if (error > worst) {
        worst = error;
        at = `(${pixel % frame.width}, ${Math.floor(pixel / frame.width)}) channel ${'RGB'[channel]}: GPU ${gpu}, reference ${asBytes ? toDisplayByte(expected) : expected}`;
      }
    }
  }
  return { worst, at };
}

test.describe('per-vertex (Gouraud) lighting against the float64 reference', () => {
  test('every covered pixel is the reference evaluated at the vertices and interpolated', async ({ page }) => {
    const ghostlight: GhostlightPage = await openGhostlight(page, { width: WIDTH, height: HEIGHT });
    await ghostlight.loadScene(GOURAUD_SCENE);
    await setQuality(page, { ...QUALITY_PRESETS.high, lighting: 'vertex' });
    await ghostlight.step(1);
    const inputs = await ghostlight.shadingInputs();
    expect(inputs.lights).toHaveLength(3);
    const probe = await ghostlight.probeSurface();
    const reference = gouraudReference(probe, inputs);
    expect(reference.covered, 'pixels covered by the surface').toBeGreaterThan(0.5 * WIDTH * HEIGHT);

    const frame = await ghostlight.readFrame();
    const bytes = worstAgainst(frame, reference, true);
    const float = worstAgainst(await ghostlight.readFloatFrame(), reference, false);
    console.log(
      `Gouraud: ${reference.covered} pixels, worst ${bytes.worst}/255 at ${bytes.at}; ` +
        `float frame worst ${float.worst.toExponential(2)} at ${float.at}`,
    );
    expect(bytes.worst, `RGBA8 frame against the interpolated vertex reference, worst at ${bytes.at}`).toBeLessThanOrEqual(1);
    expect(float.worst, `float frame against the interpolated vertex reference, worst at ${float.at}`).toBeLessThan(FLOAT_BOUND);

    // The check discriminates: this scene's per-vertex and per-fragment lighting differ widely, so
    // drawing per fragment would fail the bound above many times over (and the reverse).
    const perFragment = compareToReference(frame, probe, inputs);
    console.log(describeComparison('Gouraud frame against the per-fragment reference', perFragment));
    expect(perFragment.worst).toBeGreaterThan(20);
    await setQuality(page, { ...QUALITY_PRESETS.high, lighting: 'split' });
    await ghostlight.step(1);
    const fragmentFrame = await ghostlight.readFrame();
    const fragmentAgainstGouraud = worstAgainst(fragmentFrame, reference, true);
    console.log(`per-fragment frame against the Gouraud reference: worst ${fragmentAgainstGouraud.worst}/255`);
    expect(fragmentAgainstGouraud.worst).toBeGreaterThan(20);
    const fragment = compareToReference(fragmentFrame, await ghostlight.probeSurface(), inputs);
    expect(fragment.worst, describeComparison('per-fragment frame', fragment)).toBeLessThanOrEqual(2);
    await ghostlight.expectClean();
  });
});
