// How far a frame is from the float64 reference, as one set of numbers per frame, so that a
// renderer option (per-vertex lighting, a smaller drawing buffer, a light budget) can be weighed
// by what it costs in accuracy. Pure functions with no Playwright import: the browser tests, the
// vitest tests and the benchmark scripts all load this file.
//
// The reference of a frame is built from the surface probe, which reads back the exact
// interpolated to_light (one per uploaded light slot), to_camera and normal of every pixel. The
// probe always draws the per-fragment inputs of every light in the LightSetup, so the reference is
// the full-quality frame whatever option the measured frame was drawn with.

import { shadeFragment, toDisplayByte, type Vec3 } from '../../src/lighting/model';
import { PROBE_KIND } from '../../src/testing/probeLabels';
import type { PixelReadback, ShadingInputsReadback, SurfaceProbeReadback } from '../../src/testing/instruments';

export interface ReferenceImage {
  width: number;
  height: number;
  /** Unclamped float64 colour, three per pixel, bottom row first like the readbacks. */
  rgb: Float64Array;
  /** The PROBE_KIND of each pixel. */
  kind: Uint8Array;
}

export interface ErrorStats {
  /** Pixels measured (the reference's size; a smaller frame is upscaled to it first). */
  pixels: number;
  /** Largest |frame − reference| over all pixels and channels, in 1/255 steps. */
  worst: number;
  /** Mean absolute channel error, in 1/255 steps. */
  mean: number;
  /** Peak signal-to-noise ratio over all channels in dB (peak 255); Infinity when identical. */
  psnr: number;
  /** Share (0 to 1) of pixels with some channel more than 2/255 off. */
  over2: number;
  /** Where the worst error is (x, y from the bottom-left, channel 0 to 2); absent when worst is 0. */
  worstAt?: { x: number; y: number; channel: number };
}

export function vectorAt(values: readonly number[], pixel: number): Vec3 {
  return [values[pixel * 4]!, values[pixel * 4 + 1]!, values[pixel * 4 + 2]!];
}

export const kindAt = (probe: SurfaceProbeReadback, pixel: number): number => probe.normal[pixel * 4 + 3]!;

export const entityAt = (probe: SurfaceProbeReadback, pixel: number): number => probe.toCameraAndEntity[pixel * 4 + 3]!;

/**
 * Which lights the reference sums: every light of the scene (so that a light budget, a cut-off or
 * a light left out of an object's selection shows as error), or with `selected` only the lights
 * each entity was given (inputs.selections), which holds the shading of those lights to the
 * reference while the lights dropped are measured apart.
 */
export interface ReferenceOptions {
  selected?: boolean;
}

/** The reference's unclamped intensity where a lit object was drawn; null elsewhere. */
export function referenceAt(probe: SurfaceProbeReadback, inputs: ShadingInputsReadback, pixel: number, options: ReferenceOptions = {}): Vec3 | null {
  if (kindAt(probe, pixel) !== PROBE_KIND.lit) return null;
  const entity = entityAt(probe, pixel);
  const material = inputs.materials[entity];
  if (!material) throw new Error(`probe names entity ${entity}, which has no material in the shading inputs`);
  if (probe.toLight.length !== inputs.lights.length) {
    throw new Error(`probe read ${probe.toLight.length} to_light slots for ${inputs.lights.length} uploaded lights`);
  }
  let slots: readonly number[] | undefined;
  if (options.selected) {
    slots = inputs.selections[entity];
    if (!slots) throw new Error(`no light selection for entity ${entity} in the shading inputs`);
  }
  const shaded = slots ?? inputs.lights.map((_, slot) => slot);
  return shadeFragment({
    normal: vectorAt(probe.normal, pixel),
    toCamera: vectorAt(probe.toCameraAndEntity, pixel),
    lights: shaded.map((slot) => {
      const light = inputs.lights[slot]!;
      return { toLight: vectorAt(probe.toLight[slot]!, pixel), color: light.color, attenuation: light.attenuation };
    }),
    material,
    globalAmbient: inputs.globalAmbient,
  });
}

/** What a pixel nothing lit was drawn on must show: its emitter's colour, or the clear colour. */
export function unlitColorAt(probe: SurfaceProbeReadback, inputs: ShadingInputsReadback, pixel: number): Vec3 {
  const kind = kindAt(probe, pixel);
  if (kind !== PROBE_KIND.emitter) return inputs.clearColor;
  const entity = entityAt(probe, pixel);
  const colour = inputs.emissive[entity];
  if (!colour) throw new Error(`probe marks pixel ${pixel} as drawn by emitter ${entity}, which the shading inputs do not know`);
  return colour;
}

/** The float64 reference of a whole frame: lit pixels shaded, emitters and background their colours. */
export function referenceImage(probe: SurfaceProbeReadback, inputs: ShadingInputsReadback, options: ReferenceOptions = {}): ReferenceImage {
  const pixels = probe.width * probe.height;
  const rgb = new Float64Array(pixels * 3);
  const kind = new Uint8Array(pixels);
  for (let pixel = 0; pixel < pixels; pixel++) {
    kind[pixel] = kindAt(probe, pixel);
    const colour = referenceAt(probe, inputs, pixel, options) ?? unlitColorAt(probe, inputs, pixel);
    rgb[pixel * 3] = colour[0];
    rgb[pixel * 3 + 1] = colour[1];
    rgb[pixel * 3 + 2] = colour[2];
  }
  return { width: probe.width, height: probe.height, rgb, kind };
}

/**
 * A frame's RGBA bytes resized to width × height the way a browser upscales a canvas whose drawing
 * buffer is smaller than its CSS box: bilinear, each output pixel sampled at its centre mapped into
 * the source ((x + 0.5) · sourceWidth / width − 0.5), the four nearest source pixels weighted by
 * distance, coordinates clamped to the edge pixels (no wrap, no black border), the result rounded
 * to a byte. The filter works on the stored bytes (Chromium filters the sRGB-encoded texture, not
 * linear light), which is why no gamma conversion is made. The readbacks' bottom-row-first order
 * needs no flip: the centre mapping is symmetric, so flipping source and output together gives the
 * same image. Alpha is resampled too, for a complete RGBA image.
 */
export function upscaleBilinear(frame: PixelReadback, width: number, height: number): PixelReadback {
  const { width: sourceWidth, height: sourceHeight, rgba: source } = frame;
  const rgba = new Array<number>(width * height * 4);
  const clampTo = (value: number, top: number): number => Math.min(Math.max(value, 0), top);
  for (let y = 0; y < height; y++) {
    const sy = clampTo(((y + 0.5) * sourceHeight) / height - 0.5, sourceHeight - 1);
    const y0 = Math.floor(sy);
    const y1 = Math.min(y0 + 1, sourceHeight - 1);
    const fy = sy - y0;
    for (let x = 0; x < width; x++) {
      const sx = clampTo(((x + 0.5) * sourceWidth) / width - 0.5, sourceWidth - 1);
      const x0 = Math.floor(sx);
      const x1 = Math.min(x0 + 1, sourceWidth - 1);
      const fx = sx - x0;
      for (let channel = 0; channel < 4; channel++) {
        const at = (px: number, py: number): number => source[(py * sourceWidth + px) * 4 + channel]!;
        const bottom = at(x0, y0) * (1 - fx) + at(x1, y0) * fx;
        const top = at(x0, y1) * (1 - fx) + at(x1, y1) * fx;
        rgba[(y * width + x) * 4 + channel] = Math.round(bottom * (1 - fy) + top * fy);
      }
    }
  }
  return { width, height, rgba };
}

/**
 * The frame's error against the reference, over every pixel (lit, emitter and background) and the
 * three colour channels. The reference is first turned into the bytes an RGBA8 canvas would store
 * (toDisplayByte: clamped to [0, 1], rounded), so a perfect renderer measures 0 and over-saturated
 * colours are not counted as error. A smaller frame is upscaled with upscaleBilinear first, which
 * charges a lower resolution scale with what the player sees after the browser stretches it.
 */
export function measureError(frame: PixelReadback, reference: ReferenceImage): ErrorStats {
  if (frame.width > reference.width || frame.height > reference.height) {
    throw new Error(`frame ${frame.width}×${frame.height} is larger than its reference ${reference.width}×${reference.height}`);
  }
  const shown = frame.width === reference.width && frame.height === reference.height ? frame : upscaleBilinear(frame, reference.width, reference.height);
  const pixels = reference.width * reference.height;
  let worst = 0;
  let worstAt: ErrorStats['worstAt'];
  let absoluteSum = 0;
  let squareSum = 0;
  let over2 = 0;
  for (let pixel = 0; pixel < pixels; pixel++) {
    let pixelOver2 = false;
    for (let channel = 0; channel < 3; channel++) {
      const error = Math.abs(shown.rgba[pixel * 4 + channel]! - toDisplayByte(reference.rgb[pixel * 3 + channel]!));
      absoluteSum += error;
      squareSum += error * error;
      if (error > 2) pixelOver2 = true;
      if (error > worst) {
        worst = error;
        worstAt = { x: pixel % reference.width, y: Math.floor(pixel / reference.width), channel };
      }
    }
    if (pixelOver2) over2++;
  }
  const values = pixels * 3;
  const meanSquare = squareSum / values;
  const stats: ErrorStats = {
    pixels,
    worst,
    mean: absoluteSum / values,
    psnr: meanSquare === 0 ? Infinity : 10 * Math.log10((255 * 255) / meanSquare),
    over2: over2 / pixels,
  };
  if (worstAt) stats.worstAt = worstAt;
  return stats;
}

export function describeError(label: string, stats: ErrorStats): string {
  const at = stats.worstAt ? ` at (${stats.worstAt.x}, ${stats.worstAt.y}) channel ${'RGB'[stats.worstAt.channel]}` : '';
  return `${label}: ${stats.pixels} pixels, worst ${stats.worst}/255${at}, mean ${stats.mean.toFixed(3)}/255, PSNR ${stats.psnr.toFixed(2)} dB, ${(stats.over2 * 100).toFixed(2)}% of pixels more than 2/255 off`;
}
