// The quality presets a player picks in the settings: each maps to concrete renderer options.
// Every variant is built when the renderer starts, so switching preset while playing compiles
// nothing.

import { MAX_LIGHT_COUNT } from '../lighting/limits';
import { GhostlightInputError } from '../lighting/validate';

/** Where the seed's lighting formula is evaluated: per vertex (Gouraud) or per fragment (the seed's split). */
export type LightingMode = 'vertex' | 'fragment';

export interface RenderQuality {
  /** Drawing-buffer pixels per CSS pixel, before the device pixel ratio (0.25 to 1). */
  resolutionScale: number;
  lighting: LightingMode;
  /** How many lights are uploaded per frame, at most (1 to MAX_LIGHT_COUNT). */
  lightBudget: number;
}

export type QualityName = 'low' | 'medium' | 'high';

export const QUALITY_NAMES: readonly QualityName[] = ['low', 'medium', 'high'];

export const QUALITY_PRESETS: Readonly<Record<QualityName, Readonly<RenderQuality>>> = {
  low: { resolutionScale: 0.5, lighting: 'vertex', lightBudget: 4 },
  medium: { resolutionScale: 0.75, lighting: 'fragment', lightBudget: 6 },
  high: { resolutionScale: 1, lighting: 'fragment', lightBudget: 8 },
};

export const DEFAULT_QUALITY: QualityName = 'medium';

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
    fail('quality', `is ${describe(value)}; expected { resolutionScale, lighting, lightBudget }, such as QUALITY_PRESETS.high`);
  }
  const quality = value as Record<string, unknown>;
  for (const key of Object.keys(quality)) {
    // A misspelt field would otherwise be ignored while its intended setting silently stays default.
    if (!QUALITY_FIELDS.includes(key)) fail(`quality.${key}`, `is not a RenderQuality field; expected only ${QUALITY_FIELDS.join(', ')}`);
  }
  const { resolutionScale, lighting, lightBudget } = quality;
  if (typeof resolutionScale !== 'number' || !(resolutionScale >= MIN_RESOLUTION_SCALE && resolutionScale <= 1)) {
    fail('quality.resolutionScale', `is ${describe(resolutionScale)}; expected a number from ${MIN_RESOLUTION_SCALE} to 1`);
  }
  if (lighting !== 'vertex' && lighting !== 'fragment') {
    fail('quality.lighting', `is ${describe(lighting)}; expected "vertex" or "fragment"`);
  }
  if (typeof lightBudget !== 'number' || !Number.isInteger(lightBudget) || lightBudget < 1 || lightBudget > MAX_LIGHT_COUNT) {
    fail('quality.lightBudget', `is ${describe(lightBudget)}; expected a whole number of lights from 1 to ${MAX_LIGHT_COUNT} (MAX_LIGHT_COUNT)`);
  }
  return Object.freeze({ resolutionScale: resolutionScale as number, lighting: lighting as LightingMode, lightBudget: lightBudget as number });
}

const QUALITY_FIELDS: readonly string[] = ['resolutionScale', 'lighting', 'lightBudget'];
const MIN_RESOLUTION_SCALE = 0.25;

function describe(value: unknown): string {
  if (typeof value === 'number' || value === undefined || typeof value === 'function') return String(value);
  return JSON.stringify(value) ?? String(value);
}
