// Holds a GPU frame to the float64 reference pixel by pixel: for every pixel a lit object covers,
// the surface probe gives the exact interpolated to_light, to_camera and normal the fragment stage
// received; the reference's fragment stage shades those same inputs, and both are compared as the
// bytes an RGBA8 canvas stores. The vertex stage (to_light = light − P) is checked on its own.

import { expect } from '@playwright/test';
import { safeLength, toDisplayByte, type Vec3 } from '../../src/lighting/model';
import { PROBE_KIND } from '../../src/testing/probeLabels';
import type { PixelReadback, ShadingInputsReadback, SurfaceProbeReadback } from '../../src/testing/instruments';
import { entityAt, kindAt, referenceAt, unlitColorAt, vectorAt, type ReferenceOptions } from './errorMeasure';

// The per-pixel reference lives in errorMeasure.ts (free of Playwright, so Node scripts share it);
// re-exported here for the tests that import it from this file.
export { referenceAt };

export interface PixelComparison {
  /** Pixels covered by a lit object and compared. */
  compared: number;
  /** Largest |GPU − reference| over all compared pixels and channels, in 1/255 steps. */
  worst: number;
  /** Where the worst error is (x, y from the bottom-left, channel, GPU byte, reference byte, entity). */
  worstAt: { x: number; y: number; channel: number; gpu: number; reference: number; entity: string } | null;
  /** How many compared channel values differ by exactly 0, 1, 2 and more than 2. */
  histogram: [number, number, number, number];
  /** The reference's unclamped intensity per pixel (NaN where nothing lit was drawn). */
  referenceIntensity: Float64Array;
  /** Reference bytes per pixel (RGB), -1 where nothing lit was drawn. */
  referenceBytes: Int16Array;
  /** worstVertexStageError of the probe. */
  vertexStageError: number;
  /** Emitter and background pixels, held to their own colour and the clear colour. */
  unlitCompared: number;
  unlitWorst: number;
  /**
   * With `reflectiveApart`, the pixels of reflective surfaces, left uncompared: what they mirror
   * is not in the probe (it shades the surface only); a ray cast with the mirror bounce holds them.
   */
  reflective: number;
}

export interface ComparisonOptions extends ReferenceOptions {
  reflectiveApart?: boolean;
}

/**
 * The vertex stage, checked apart: per covered pixel and light, the interpolated to_light against
 * light_position − P with P = camera − to_camera, relative to the size of the numbers subtracted
 * (float32 keeps about 1e-7 of them). Returns the worst relative difference.
 */
export function worstVertexStageError(probe: SurfaceProbeReadback, inputs: ShadingInputsReadback): number {
  let worst = 0;
  for (let pixel = 0; pixel < probe.width * probe.height; pixel++) {
    if (kindAt(probe, pixel) !== PROBE_KIND.lit) continue;
    const toCamera = vectorAt(probe.toCameraAndEntity, pixel);
    const point: Vec3 = [inputs.camera[0] - toCamera[0], inputs.camera[1] - toCamera[1], inputs.camera[2] - toCamera[2]];
    inputs.lights.forEach((light, slot) => {
      const toLight = vectorAt(probe.toLight[slot]!, pixel);
      const expected: Vec3 = [light.position[0] - point[0], light.position[1] - point[1], light.position[2] - point[2]];
      const scale = Math.max(safeLength(light.position), safeLength(inputs.camera), safeLength(toCamera), 1e-30);
      const difference = safeLength([toLight[0] - expected[0], toLight[1] - expected[1], toLight[2] - expected[2]]);
      worst = Math.max(worst, difference / scale);
    });
  }
  return worst;
}

export function compareToReference(
  frame: PixelReadback, probe: SurfaceProbeReadback, inputs: ShadingInputsReadback, options: ComparisonOptions = {},
): PixelComparison {
  if (frame.width !== probe.width || frame.height !== probe.height) {
    throw new Error(`frame ${frame.width}×${frame.height} and probe ${probe.width}×${probe.height} differ in size`);
  }
  const pixels = frame.width * frame.height;
  const referenceIntensity = new Float64Array(pixels * 3).fill(Number.NaN);
  const referenceBytes = new Int16Array(pixels * 3).fill(-1);
  const histogram: [number, number, number, number] = [0, 0, 0, 0];
  let compared = 0;
  let worst = 0;
  let worstAt: PixelComparison['worstAt'] = null;
  let unlitCompared = 0;
  let unlitWorst = 0;
  let reflective = 0;
  for (let pixel = 0; pixel < pixels; pixel++) {
    if (options.reflectiveApart && kindAt(probe, pixel) === PROBE_KIND.lit && (inputs.materials[entityAt(probe, pixel)]?.reflectance ?? 0) > 0) {
      reflective++;
      continue;
    }
    const intensity = referenceAt(probe, inputs, pixel, options);
    if (!intensity) {
      const expected = unlitColorAt(probe, inputs, pixel);
      unlitCompared++;
      for (let channel = 0; channel < 3; channel++) {
        unlitWorst = Math.max(unlitWorst, Math.abs(frame.rgba[pixel * 4 + channel]! - toDisplayByte(expected[channel]!)));
      }
      continue;
    }
    compared++;
    for (let channel = 0; channel < 3; channel++) {
      const reference = toDisplayByte(intensity[channel]!);
      const gpu = frame.rgba[pixel * 4 + channel]!;
      referenceIntensity[pixel * 3 + channel] = intensity[channel]!;
      referenceBytes[pixel * 3 + channel] = reference;
      const error = Math.abs(gpu - reference);
      histogram[Math.min(error, 3)]!++;
      if (worstAt === null || error > worst) {
        worst = error;
        const entity = entityAt(probe, pixel);
        worstAt = { x: pixel % frame.width, y: Math.floor(pixel / frame.width), channel, gpu, reference, entity: inputs.names[entity] ?? String(entity) };
      }
    }
  }
  return {
    compared, worst, worstAt, histogram, referenceIntensity, referenceBytes,
    vertexStageError: worstVertexStageError(probe, inputs), unlitCompared, unlitWorst, reflective,
  };
}

/** Values of a float frame that are NaN or ±Infinity, with the first few pixel positions. */
export function nonFiniteValues(frame: PixelReadback): { count: number; first: string[] } {
  let count = 0;
  const first: string[] = [];
  frame.rgba.forEach((value, index) => {
    if (Number.isFinite(value)) return;
    count++;
    const pixel = Math.floor(index / 4);
    if (first.length < 5) first.push(`(${pixel % frame.width}, ${Math.floor(pixel / frame.width)}) channel ${index % 4} = ${value}`);
  });
  return { count, first };
}

/**
 * Fireflies and black holes: pixels brighter or darker than all eight neighbours by more than
 * `margin` (in 1/255) in some channel, where the reference shows no such isolated peak or pit.
 */
export function isolatedOutliers(frame: PixelReadback, referenceBytes: Int16Array, margin: number): string[] {
  const { width, height } = frame;
  const found: string[] = [];
  const isOutlier = (value: (x: number, y: number) => number, x: number, y: number): 'firefly' | 'black hole' | null => {
    const centre = value(x, y);
    let low = Infinity;
    let high = -Infinity;
    for (let dy = -1; dy <= 1; dy++) {
      for (let dx = -1; dx <= 1; dx++) {
        if (dx === 0 && dy === 0) continue;
        const neighbour = value(x + dx, y + dy);
        if (neighbour < 0) return null; // next to the background or an emitter: an edge, not a lone pixel
        low = Math.min(low, neighbour);
        high = Math.max(high, neighbour);
      }
    }
    if (centre > high + margin) return 'firefly';
    if (centre < low - margin) return 'black hole';
    return null;
  };
  for (let y = 1; y < height - 1; y++) {
    for (let x = 1; x < width - 1; x++) {
      for (let channel = 0; channel < 3; channel++) {
        if (referenceBytes[(y * width + x) * 3 + channel]! < 0) continue;
        const gpuKind = isOutlier((px, py) => (referenceBytes[(py * width + px) * 3 + channel]! < 0 ? -1 : frame.rgba[(py * width + px) * 4 + channel]!), x, y);
        if (!gpuKind) continue;
        const referenceKind = isOutlier((px, py) => referenceBytes[(py * width + px) * 3 + channel]!, x, y);
        if (referenceKind !== gpuKind) found.push(`${gpuKind} at (${x}, ${y}) channel ${channel}`);
      }
    }
  }
  return found;
}

export function describeComparison(label: string, result: PixelComparison): string {
  const at = result.worstAt;
  const where = at ? ` at (${at.x}, ${at.y}) channel ${'RGB'[at.channel]} on "${at.entity}": GPU ${at.gpu}, reference ${at.reference}` : '';
  const [exact, one, two, more] = result.histogram;
  const reflective = result.reflective > 0 ? `; ${result.reflective} reflective pixels apart` : '';
  return `${label}: ${result.compared} pixels compared, worst error ${result.worst}/255${where}; channel errors 0: ${exact}, 1: ${one}, 2: ${two}, >2: ${more}; vertex stage within ${result.vertexStageError.toExponential(1)}; ${result.unlitCompared} emitter/background pixels, worst ${result.unlitWorst}/255${reflective}`;
}

/**
 * The check a golden frame passes first: at least `minimumLit` lit pixels, each within 2/255 of the
 * reference, and every other pixel (emitters, background) within 2/255 of its expected colour;
 * with `reflectiveApart`, reflective surfaces are left to a mirror-bounce ray cast (their count returned).
 */
export function expectWholeFrameMatches(
  readbacks: { frame: PixelReadback; probe: SurfaceProbeReadback; inputs: ShadingInputsReadback },
  label: string,
  minimumLit: number,
  options: ComparisonOptions = {},
): PixelComparison {
  const { frame, probe, inputs } = readbacks;
  const result = compareToReference(frame, probe, inputs, options);
  const summary = describeComparison(label, result);
  console.log(summary);
  expect(result.compared).toBeGreaterThan(minimumLit);
  expect(result.worst, summary).toBeLessThanOrEqual(2);
  expect(result.compared + result.unlitCompared + result.reflective).toBe(frame.width * frame.height);
  expect(result.unlitWorst, summary).toBeLessThanOrEqual(2);
  return result;
}
