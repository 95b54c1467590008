// The renderer's speed-for-accuracy options, and the quality presets a player picks in the
// settings, each a set of them. A shader variant is compiled when its option is chosen (at start
// or by setQuality, behind a menu), never inside a frame.

import { MAX_LIGHT_COUNT } from '../lighting/limits.js';
import {
  FRAGMENT_PRECISIONS, LIGHTING_MODES, MAX_LOD_PIXEL_ERROR, MAX_TRIANGLE_PIXELS, MIN_TRIANGLE_PIXELS, REFLECTED_OBJECTS, REFLECTION_RESOLUTIONS,
  type FragmentPrecision, type LightingMode, type ReflectedObjects, type ReflectionResolution, type RenderOptions,
} from '../render/options.js';
import { describeValue } from '../core/describe.js';
import { GhostlightInputError } from '../core/errors.js';

/** How finely built-in spheres are tessellated (rings × segments), applied when a scene loads. */
export type Tessellation = 'coarse' | 'standard' | 'fine';
export const TESSELLATIONS: Readonly<Record<Tessellation, { rings: number; segments: number }>> = {
  coarse: { rings: 8, segments: 12 },
  standard: { rings: 16, segments: 24 },
  fine: { rings: 32, segments: 48 },
};

/** The renderer's options (render/options.ts), the drawing buffer's resolution scale, and the sphere tessellation. */
export interface RenderQuality extends RenderOptions {
  /** Drawing-buffer pixels per CSS pixel, before the device pixel ratio (0.25 to 1). */
  resolutionScale: number;
  tessellation: Tessellation;
}

/** What the optional fields of RenderQualityOptions default to. */
export const QUALITY_DEFAULTS = {
  lightCutoff: 0, precision: 'highp', tessellation: 'standard', lodPixelError: 0.5, maxTrianglePixels: 256,
  reflection: 'full', reflectedObjects: 'all', reflectionDistance: Infinity,
} as const satisfies Partial<RenderQuality>;

/** A RenderQuality as callers give it: all but the first three fields may be left out (QUALITY_DEFAULTS). */
export type RenderQualityOptions = Pick<RenderQuality, 'resolutionScale' | 'lighting' | 'lightBudget'> &
  Partial<Pick<RenderQuality, 'lightCutoff' | 'precision' | 'tessellation' | 'lodPixelError' | 'maxTrianglePixels' | 'reflection' | 'reflectedObjects' | 'reflectionDistance'>>;

export type QualityName = 'low' | 'medium' | 'high';

export const QUALITY_NAMES: readonly QualityName[] = ['low', 'medium', 'high'];

/**
 * Chosen from the Pareto fronts of bench/results/speed-accuracy.md (100 frames a point, 6 groups, the
 * run after batching and level of detail, with these presets):
 * - high, fully per fragment at full resolution, is the one within 1/255 of the reference. It is on
 *   five fronts, and 0.4 ms off an equally exact row in the sixth. The seed's split is as accurate
 *   and 1.2 to 3.3 times slower.
 * - medium, Gouraud at full resolution, is on five fronts. Against fragment lighting at 75 %, the
 *   previous medium, it has less error in all five groups that measured both: worst 47 to 72/255
 *   against 186 to 219, mean 0.37 to 1.15/255 against 0.98 to 10.9. It is faster in all three
 *   640×480 groups (up to 1.7 times) and slower at 128×128 (up to 1.4 times).
 * - low, per fragment at 50 %, is on five of the six fronts.
 * Surfaces tessellate to 256 px triangles (128 for medium, whose vertices light the surface); the
 * figures for the choice are in docs/precision.md.
 */
export const QUALITY_PRESETS: Readonly<Record<QualityName, Readonly<RenderQuality>>> = {
  low: { resolutionScale: 0.5, lighting: 'fragment', lightBudget: 8, ...QUALITY_DEFAULTS, reflection: 'quarter', reflectedObjects: 'light-sources' },
  medium: { resolutionScale: 1, lighting: 'vertex', lightBudget: 8, ...QUALITY_DEFAULTS, maxTrianglePixels: 128, reflection: 'half' },
  high: { resolutionScale: 1, lighting: 'fragment', lightBudget: 8, ...QUALITY_DEFAULTS },
};

/**
 * The quality a game or an embed starts with when none is asked for or saved: the one preset within
 * 1/255 of the float64 reference (a smaller buffer, upscaled, is up to 219/255 off at edges).
 */
export const DEFAULT_QUALITY: QualityName = 'high';

/**
 * Checks a RenderQuality from outside (mount options, setQuality) and returns a frozen copy, so a
 * caller changing its object later changes nothing. Errors name `where`, the field, the value and
 * what is expected.
 */
export function checkRenderQuality(where: string, value: unknown): Readonly<RenderQuality> {
  const fail = (field: string, message: string): never => {
    throw new GhostlightInputError(`${where}: ${field} ${message}`);
  };
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    fail('quality', `is ${describeValue(value)}; expected { resolutionScale, lighting, lightBudget }, such as QUALITY_PRESETS.high`);
  }
  const quality = value as Record<string, unknown>;
  for (const key of Object.keys(quality)) {
    // A misspelt field would otherwise be ignored while its intended setting silently stays default.
    if (!QUALITY_FIELDS.includes(key)) fail(`quality.${key}`, `is not a RenderQuality field; expected only ${QUALITY_FIELDS.join(', ')}`);
  }
  const { resolutionScale, lighting, lightBudget } = quality;
  const { lightCutoff = QUALITY_DEFAULTS.lightCutoff, precision = QUALITY_DEFAULTS.precision, tessellation = QUALITY_DEFAULTS.tessellation } = quality;
  const { lodPixelError = QUALITY_DEFAULTS.lodPixelError, maxTrianglePixels = QUALITY_DEFAULTS.maxTrianglePixels } = quality;
  const { reflection = QUALITY_DEFAULTS.reflection, reflectedObjects = QUALITY_DEFAULTS.reflectedObjects, reflectionDistance = QUALITY_DEFAULTS.reflectionDistance } = quality;
  if (typeof resolutionScale !== 'number' || !(resolutionScale >= MIN_RESOLUTION_SCALE && resolutionScale <= 1)) {
    fail('quality.resolutionScale', `is ${describeValue(resolutionScale)}; expected a number from ${MIN_RESOLUTION_SCALE} to 1`);
  }
  if (!LIGHTING_MODES.includes(lighting as LightingMode)) {
    fail('quality.lighting', `is ${describeValue(lighting)}; expected one of ${LIGHTING_MODES.map((mode) => `"${mode}"`).join(', ')}`);
  }
  if (typeof lightBudget !== 'number' || !Number.isInteger(lightBudget) || lightBudget < 1 || lightBudget > MAX_LIGHT_COUNT) {
    fail('quality.lightBudget', `is ${describeValue(lightBudget)}; expected a whole number of lights from 1 to ${MAX_LIGHT_COUNT} (MAX_LIGHT_COUNT)`);
  }
  if (typeof lightCutoff !== 'number' || !(lightCutoff >= 0 && lightCutoff <= 1)) {
    fail('quality.lightCutoff', `is ${describeValue(lightCutoff)}; expected a number from 0 (skip nothing) to 1`);
  }
  if (!FRAGMENT_PRECISIONS.includes(precision as FragmentPrecision)) {
    fail('quality.precision', `is ${describeValue(precision)}; expected "highp" or "mediump"`);
  }
  if (typeof tessellation !== 'string' || !Object.hasOwn(TESSELLATIONS, tessellation)) {
    fail('quality.tessellation', `is ${describeValue(tessellation)}; expected one of ${Object.keys(TESSELLATIONS).map((name) => `"${name}"`).join(', ')}`);
  }
  if (typeof lodPixelError !== 'number' || !(lodPixelError >= 0 && lodPixelError <= MAX_LOD_PIXEL_ERROR)) {
    fail('quality.lodPixelError', `is ${describeValue(lodPixelError)}; expected a number of pixels from 0 (no level of detail) to ${MAX_LOD_PIXEL_ERROR}`);
  }
  if (typeof maxTrianglePixels !== 'number' || !(maxTrianglePixels === 0 || (maxTrianglePixels >= MIN_TRIANGLE_PIXELS && maxTrianglePixels <= MAX_TRIANGLE_PIXELS))) {
    fail(
      'quality.maxTrianglePixels',
      `is ${describeValue(maxTrianglePixels)}; expected 0 (faces as they are) or a number of pixels from ${MIN_TRIANGLE_PIXELS} to ${MAX_TRIANGLE_PIXELS}`,
    );
  }
  if (!REFLECTION_RESOLUTIONS.includes(reflection as ReflectionResolution)) {
    fail('quality.reflection', `is ${describeValue(reflection)}; expected one of ${REFLECTION_RESOLUTIONS.map((name) => `"${name}"`).join(', ')}`);
  }
  if (!REFLECTED_OBJECTS.includes(reflectedObjects as ReflectedObjects)) {
    fail('quality.reflectedObjects', `is ${describeValue(reflectedObjects)}; expected one of ${REFLECTED_OBJECTS.map((name) => `"${name}"`).join(', ')}`);
  }
  if (typeof reflectionDistance !== 'number' || !(reflectionDistance > 0)) {
    fail('quality.reflectionDistance', `is ${describeValue(reflectionDistance)}; expected a distance > 0, or Infinity to mirror everything`);
  }
  return Object.freeze({
    resolutionScale: resolutionScale as number,
    lighting: lighting as LightingMode,
    lightBudget: lightBudget as number,
    lightCutoff: lightCutoff as number,
    precision: precision as FragmentPrecision,
    tessellation: tessellation as Tessellation,
    lodPixelError: lodPixelError as number,
    maxTrianglePixels: maxTrianglePixels as number,
    reflection: reflection as ReflectionResolution,
    reflectedObjects: reflectedObjects as ReflectedObjects,
    reflectionDistance: reflectionDistance as number,
  });
}

const QUALITY_FIELDS: readonly string[] = [
  'resolutionScale', 'lighting', 'lightBudget', 'lightCutoff', 'precision', 'tessellation', 'lodPixelError', 'maxTrianglePixels', 'reflection', 'reflectedObjects', 'reflectionDistance',
];
const MIN_RESOLUTION_SCALE = 0.25;

