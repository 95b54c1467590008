// Checks lighting values at the API boundary, before they can reach a component or the GPU.
// Every error says which entity and field, what was wrong, and what would be right.

import { FLOAT32_MAX, FLOAT32_MIN_NORMAL, UINT32_MAX } from './limits';
import type { Vec3 } from './model';

export class GhostlightInputError extends Error {
  override name = 'GhostlightInputError';
}

/** "entity 12 ("ghost-2")": how errors name the thing they are about. */
export function describeEntity(eid: number, name?: string): string {
  return name ? `entity ${eid} ("${name}")` : `entity ${eid}`;
}

function fail(where: string, field: string, message: string): never {
  throw new GhostlightInputError(`${where}: ${field} ${message}`);
}

/** A number the GPU can hold: finite in float64 and still finite once rounded to float32. */
export function checkGpuNumber(where: string, field: string, value: unknown): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    fail(where, field, `is ${String(value)}; expected a finite number`);
  }
  if (!Number.isFinite(Math.fround(value))) {
    fail(where, field, `is ${value}, beyond float32 (±${FLOAT32_MAX.toExponential(4)}); the GPU would see Infinity`);
  }
  return value;
}

export function checkVec3(where: string, field: string, value: unknown): Vec3 {
  if (!isVec3Like(value)) {
    fail(where, field, `is ${JSON.stringify(value)}; expected three numbers [x, y, z]`);
  }
  return [
    checkGpuNumber(where, `${field}[0]`, value[0]),
    checkGpuNumber(where, `${field}[1]`, value[1]),
    checkGpuNumber(where, `${field}[2]`, value[2]),
  ];
}

function isVec3Like(value: unknown): value is ArrayLike<unknown> {
  return (
    (Array.isArray(value) || ArrayBuffer.isView(value)) && (value as ArrayLike<unknown>).length === 3
  );
}

/** A colour: three finite, non-negative numbers (over 1 is allowed: it over-saturates, as the seed says). */
export function checkColor(where: string, field: string, value: unknown): Vec3 {
  const color = checkVec3(where, field, value);
  color.forEach((channel, index) => {
    if (channel < 0) fail(where, `${field}[${index}]`, `is ${channel}; a colour must be >= 0`);
  });
  return color;
}

/** The seed's shininess: a GLSL uint, so a whole number from 0 to 2^32 - 1. */
export function checkShininess(where: string, value: unknown): number {
  const shininess = checkGpuNumber(where, 'shininess', value);
  if (!Number.isInteger(shininess) || shininess < 0 || shininess > UINT32_MAX) {
    fail(where, 'shininess', `is ${shininess}; expected a whole number from 0 to ${UINT32_MAX} (a GLSL uint)`);
  }
  return shininess;
}

/**
 * The smallest attFactor = x·d² + y·d + z over d >= 0, where it occurs, and the size of the terms
 * there (what float32 rounding errors scale with). x < 0 has no minimum: it falls without bound.
 */
export function attFactorMinimum(attenuation: Vec3): { minimum: number; at: number; termSize: number } {
  const [x, y, z] = attenuation;
  if (x < 0) return { minimum: -Infinity, at: Infinity, termSize: Infinity };
  if (y >= 0) return { minimum: z, at: 0, termSize: Math.abs(z) };
  if (x === 0) return { minimum: -Infinity, at: Infinity, termSize: Infinity };
  const at = -y / (2 * x);
  return { minimum: z - (y * y) / (4 * x), at, termSize: (3 * y * y) / (4 * x) + Math.abs(z) };
}

/**
 * How far above zero the smallest attFactor must stay, relative to the size of its terms, so that
 * the GPU's float32 evaluation (a few ulps of 6e-8 each) cannot round it to zero or below.
 */
export const ATT_FACTOR_RELATIVE_MARGIN = 1e-5;

/**
 * Attenuation (x, y, z): attFactor = x·d² + y·d + z divides the light, so it must stay positive for
 * every distance d >= 0, with a margin that float32 cannot round away.
 */
export function checkAttenuation(where: string, value: unknown): Vec3 {
  const attenuation = checkVec3(where, 'attenuation', value);
  const [x, y, z] = attenuation;
  const expected =
    'expected attFactor = x·d² + y·d + z > 0 for every d >= 0: z > 0, x >= 0, and y >= 0 or y² < 4·x·z ' +
    '(the seed uses (0, 0, 1), (1, 0, 1), (3, 5, 1))';
  const { minimum, at, termSize } = attFactorMinimum(attenuation);
  const formula = `attFactor = ${x}·d² + ${y}·d + ${z}`;
  if (!Number.isFinite(minimum)) {
    fail(where, 'attenuation', `is (${x}, ${y}, ${z}): ${formula} falls below 0 for large d; ${expected}`);
  }
  if (minimum <= 0) {
    fail(where, 'attenuation', `is (${x}, ${y}, ${z}): ${formula} reaches ${minimum} at d = ${at}; ${expected}`);
  }
  if (minimum < FLOAT32_MIN_NORMAL || minimum < ATT_FACTOR_RELATIVE_MARGIN * termSize) {
    fail(
      where,
      'attenuation',
      `is (${x}, ${y}, ${z}): ${formula} comes within ${minimum} of 0 at d = ${at}, too close for float32 ` +
        `(keep its minimum above ${ATT_FACTOR_RELATIVE_MARGIN} of its terms' size and above ${FLOAT32_MIN_NORMAL}); ${expected}`,
    );
  }
  return attenuation;
}
