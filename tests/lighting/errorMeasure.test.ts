// Holds the per-pixel error measure (e2e/support/errorMeasure.ts) to hand-computed statistics, the
// browser-style bilinear upscale to hand-interpolated values, and the reference image of a
// hand-built probe to the formula.

import { describe, expect, it } from 'vitest';
import { measureError, referenceImage, upscaleBilinear, type ReferenceImage } from '../../e2e/support/errorMeasure';
import { shadeFragment, type Vec3 } from '../../src/lighting/model';
import { PROBE_BACKGROUND, PROBE_KIND } from '../../src/testing/probeLabels';
import type { PixelReadback, ShadingInputsReadback, SurfaceProbeReadback } from '../../src/testing/instruments';

/** A reference whose every value is an exact byte b/255, so its display bytes are b. */
function referenceOfBytes(width: number, height: number, bytes: number[]): ReferenceImage {
  return { width, height, rgb: Float64Array.from(bytes, (b) => b / 255), kind: new Uint8Array(width * height).fill(PROBE_KIND.lit) };
}

/** RGBA frame from RGB bytes, alpha 255. */
function frameOfBytes(width: number, height: number, bytes: number[]): PixelReadback {
  const rgba: number[] = [];
  for (let pixel = 0; pixel < width * height; pixel++) rgba.push(bytes[pixel * 3]!, bytes[pixel * 3 + 1]!, bytes[pixel * 3 + 2]!, 255);
  return { width, height, rgba };
}

// 4×2 pixels of assorted bytes, reused by the statistics tests.
const BYTES = [10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160, 170, 180, 190, 200, 210, 220, 230, 240];

describe('measureError', () => {
  it('measures an identical frame as worst 0, mean 0, PSNR Infinity, none over 2/255', () => {
    const stats = measureError(frameOfBytes(4, 2, BYTES), referenceOfBytes(4, 2, BYTES));
    expect(stats).toEqual({ pixels: 8, worst: 0, mean: 0, psnr: Infinity, over2: 0 });
  });

  for (const k of [1, 2, 3, 7]) {
    it(`measures one channel of one pixel off by ${k}/255 exactly`, () => {
      const bytes = [...BYTES];
      bytes[5 * 3 + 1]! += k; // pixel 5 = (1, 1) in a 4-wide frame, green
      const stats = measureError(frameOfBytes(4, 2, bytes), referenceOfBytes(4, 2, BYTES));
      // 8 pixels × 3 channels = 24 values, one of them k off: mean k/24, mean square k²/24.
      expect(stats.pixels).toBe(8);
      expect(stats.worst).toBe(k);
      expect(stats.mean).toBeCloseTo(k / 24, 12);
      expect(stats.psnr).toBeCloseTo(10 * Math.log10((255 * 255 * 24) / (k * k)), 10);
      expect(stats.over2).toBe(k > 2 ? 1 / 8 : 0);
      expect(stats.worstAt).toEqual({ x: 1, y: 1, channel: 1 });
    });
  }

  it('computes PSNR as 10·log10(255² / MSE) on a hand-worked case', () => {
    // One pixel, errors (3, 4, 0): MSE = (9 + 16 + 0) / 3 = 25/3, PSNR = 10·log10(65025 · 3 / 25)
    // = 10·log10(7803) = 38.9226... dB (log10(7803) = 3.892262...).
    const stats = measureError(frameOfBytes(1, 1, [103, 96, 100]), referenceOfBytes(1, 1, [100, 100, 100]));
    expect(stats.psnr).toBeCloseTo(38.92262, 4);
    expect(stats.mean).toBeCloseTo(7 / 3, 12);
    expect(stats.worst).toBe(4);
    expect(stats.over2).toBe(1);
    expect(stats.worstAt).toEqual({ x: 0, y: 0, channel: 1 });
  });

  it('clamps and rounds the reference the way the framebuffer does before taking differences', () => {
    // Over-saturated 3.5 shows as 255, negative as 0, 0.5 as round(127.5) = 128.
    const reference: ReferenceImage = { width: 1, height: 1, rgb: Float64Array.from([3.5, -0.2, 0.5]), kind: Uint8Array.of(PROBE_KIND.lit) };
    expect(measureError(frameOfBytes(1, 1, [255, 0, 128]), reference).worst).toBe(0);
    expect(measureError(frameOfBytes(1, 1, [255, 0, 127]), reference).worst).toBe(1);
  });

  it('refuses a frame larger than its reference', () => {
    expect(() => measureError(frameOfBytes(2, 1, [0, 0, 0, 0, 0, 0]), referenceOfBytes(1, 1, [0, 0, 0]))).toThrow('larger than its reference');
  });

  it('upscales a smaller frame before measuring it', () => {
    // A uniform 2×2 frame upscales to the same uniform 4×4, whatever the filter weights are.
    const uniform = new Array<number>(12).fill(77);
    expect(measureError(frameOfBytes(2, 2, uniform), referenceOfBytes(4, 4, new Array<number>(48).fill(77))).worst).toBe(0);
    expect(measureError(frameOfBytes(2, 2, uniform), referenceOfBytes(4, 4, new Array<number>(48).fill(80)))).toMatchObject({ pixels: 16, worst: 3, over2: 1 });
  });
});

describe('upscaleBilinear (a canvas drawn at half size, stretched by the browser)', () => {
  it('upscales 2×2 to 4×4 with centre sampling and clamped edges, as hand-interpolated', () => {
    // Source red channel (x →, y ↑ as stored): row 0 = [0, 100], row 1 = [200, 40].
    // Output pixel x maps to source (x + 0.5)/2 − 0.5 = −0.25, 0.25, 0.75, 1.25 → clamped 0, 0.25, 0.75, 1,
    // i.e. weights on the second column 0, 1/4, 3/4, 1; the same along y.
    // Row 0 (y weight 0): [0, 25, 75, 100]; row 3 (weight 1): [200, 160, 80, 40];
    // row 1 (weight 1/4): 3/4 · row 0 + 1/4 · row 3 = [50, 58.75, 76.25, 85] → [50, 59, 76, 85];
    // row 2 (weight 3/4): 1/4 · row 0 + 3/4 · row 3 = [150, 126.25, 78.75, 55] → [150, 126, 79, 55].
    const frame: PixelReadback = { width: 2, height: 2, rgba: [0, 1, 2, 255, 100, 1, 2, 255, 200, 1, 2, 255, 40, 1, 2, 255] };
    const up = upscaleBilinear(frame, 4, 4);
    expect([up.width, up.height]).toEqual([4, 4]);
    const red = up.rgba.filter((_, index) => index % 4 === 0);
    expect(red).toEqual([0, 25, 75, 100, 50, 59, 76, 85, 150, 126, 79, 55, 200, 160, 80, 40]);
    // Constant channels stay constant.
    expect(up.rgba.filter((_, index) => index % 4 === 1)).toEqual(new Array<number>(16).fill(1));
    expect(up.rgba.filter((_, index) => index % 4 === 3)).toEqual(new Array<number>(16).fill(255));
  });

  it('leaves a same-size frame as it is', () => {
    const frame = frameOfBytes(4, 2, BYTES);
    expect(upscaleBilinear(frame, 4, 2)).toEqual(frame);
  });
});

describe('referenceImage', () => {
  // Three pixels in a row: a lit surface (entity 5), an emitter (entity 6), the background.
  const material = { diffuse: [0.5, 0.25, 0.125] as Vec3, specular: [0.25, 0.25, 0.25] as Vec3, ambient: [1, 0.5, 0] as Vec3, shininess: 16 };
  const inputs: ShadingInputsReadback = {
    camera: [0, 0, 1],
    globalAmbient: [0.1, 0.1, 0.1],
    lights: [{ position: [0, 0, 2], color: [1, 1, 1], attenuation: [1, 0, 1] }],
    materials: { 5: material },
    emitterTransformations: {},
    names: { 5: 'surface', 6: 'lamp' },
    emissive: { 6: [0.9, 0.8, 0.7] },
    clearColor: [0.01, 0.02, 0.03],
    transformations: {},
    droppedLights: 0,
    selections: { 5: [0] },
    drawnMeshes: { 5: 'box', 6: 'box' },
  };
  const probe: SurfaceProbeReadback = {
    width: 3,
    height: 1,
    // to_camera (0, 0, 1) on the surface, straight up; emitter and background carry no vectors.
    toCameraAndEntity: [0, 0, 1, 5, 0, 0, 0, 6, 0, 0, 0, PROBE_BACKGROUND],
    normal: [0, 0, 1, PROBE_KIND.lit, 0, 0, 0, PROBE_KIND.emitter, 0, 0, 0, PROBE_KIND.background],
    toLight: [[0, 0, 2, 1, 0, 0, 0, 1, 0, 0, 0, 1]],
  };

  it('shades the lit pixel with shadeFragment and gives emitters and the background their colours', () => {
    const image = referenceImage(probe, inputs);
    expect([image.width, image.height]).toEqual([3, 1]);
    expect(Array.from(image.kind)).toEqual([PROBE_KIND.lit, PROBE_KIND.emitter, PROBE_KIND.background]);
    const lit = shadeFragment({
      normal: [0, 0, 1],
      toCamera: [0, 0, 1],
      lights: [{ toLight: [0, 0, 2], color: [1, 1, 1], attenuation: [1, 0, 1] }],
      material,
      globalAmbient: [0.1, 0.1, 0.1],
    });
    expect(Array.from(image.rgb.subarray(0, 3))).toEqual(lit);
    // By hand: the light straight above, the camera too, so lambert = phong = 1, fade 1; d = 2 and
    // attFactor = 1·4 + 0 + 1 = 5; I = (diffuse + specular) / 5 + 0.1 · ambient.
    expect(lit[0]).toBeCloseTo(0.75 / 5 + 0.1, 14);
    expect(lit[1]).toBeCloseTo(0.5 / 5 + 0.05, 14);
    expect(lit[2]).toBeCloseTo(0.375 / 5, 14);
    expect(Array.from(image.rgb.subarray(3, 6))).toEqual([0.9, 0.8, 0.7]);
    expect(Array.from(image.rgb.subarray(6, 9))).toEqual([0.01, 0.02, 0.03]);
  });

  it('sums every light slot the probe read, and refuses a probe whose slots do not match the lights', () => {
    const twoLights: ShadingInputsReadback = { ...inputs, lights: [...inputs.lights, { position: [0, 0, 2], color: [1, 1, 1], attenuation: [1, 0, 1] }] };
    const twoSlots: SurfaceProbeReadback = { ...probe, toLight: [probe.toLight[0]!, probe.toLight[0]!] };
    const one = referenceImage(probe, inputs).rgb[2]!;
    // The blue channel has no ambient: two identical lights give exactly twice one.
    expect(referenceImage(twoSlots, twoLights).rgb[2]).toBeCloseTo(2 * one, 14);
    expect(() => referenceImage(probe, twoLights)).toThrow('probe read 1 to_light slots for 2 uploaded lights');
  });

  it('with `selected`, sums only the lights the entity was given, so a dropped light is not error', () => {
    const twoLights: ShadingInputsReadback = { ...inputs, lights: [...inputs.lights, { position: [0, 0, 2], color: [1, 1, 1], attenuation: [1, 0, 1] }] };
    const twoSlots: SurfaceProbeReadback = { ...probe, toLight: [probe.toLight[0]!, probe.toLight[0]!] };
    const one = referenceImage(probe, inputs).rgb[2]!;
    const onlyTheFirst = { ...twoLights, selections: { 5: [0] } };
    expect(referenceImage(twoSlots, onlyTheFirst, { selected: true }).rgb[2]).toBeCloseTo(one, 14);
    // Without `selected` every light counts, the dropped one as error.
    expect(referenceImage(twoSlots, onlyTheFirst).rgb[2]).toBeCloseTo(2 * one, 14);
    expect(() => referenceImage(twoSlots, { ...twoLights, selections: {} }, { selected: true })).toThrow('no light selection for entity 5');
  });

  it('measures a frame of its display bytes as exact', () => {
    const image = referenceImage(probe, inputs);
    // Bytes by hand: lit (0.25, 0.15, 0.075) → (64, 38, 19); emitter (230, 204, 179); clear (3, 5, 8).
    const frame = frameOfBytes(3, 1, [64, 38, 19, 230, 204, 179, 3, 5, 8]);
    expect(measureError(frame, image).worst).toBe(0);
  });
});
