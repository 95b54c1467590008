// Checks lighting values at the API boundary, before they can reach a component or the GPU.
// Every error says which entity and field, what was wrong, and what would be right.

import { FLOAT32_MAX, FLOAT32_MIN_NORMAL, MAX_COLOR, MAX_COORDINATE, MAX_SCALE, MIN_ATT_FACTOR, MIN_SCALE, UINT32_MAX } from './limits.js';
import type { Vec3 } from './model.js';
import { describeValue } from '../core/describe.js';
import { GhostlightInputError } from '../core/errors.js';

function fail(where: string, field: string, value: unknown, message: string): never {
  throw new GhostlightInputError(`${where}: ${field} ${message}`, field, value);
}

/** A number the GPU can hold: finite in float64 and still finite once rounded to float32. */
export function checkGpuNumber(where: string, field: string, value: unknown): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    // A string is shown bare, as it always was here (the messages of level and scene files rely on it).
    fail(where, field, value, `is ${typeof value === 'string' ? value : describeValue(value)}; expected a finite number`);
  }
  if (!Number.isFinite(Math.fround(value))) {
    fail(where, field, value, `is ${value}, beyond float32 (±${FLOAT32_MAX.toExponential(4)}); the GPU would see Infinity`);
  }
  return value;
}

export function checkVec3(where: string, field: string, value: unknown): Vec3 {
  if (!isVec3Like(value)) {
    fail(where, field, value, `is ${describeValue(value)}; expected three numbers [x, y, z]`);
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

/**
 * A colour: three numbers from 0 to MAX_COLOR (over 1 is allowed: it over-saturates, as the seed
 * says; the cap keeps every product in the shader finite).
 */
export function checkColor(where: string, field: string, value: unknown): Vec3 {
  const color = checkVec3(where, field, value);
  color.forEach((channel, index) => {
    if (channel < 0) fail(where, `${field}[${index}]`, channel, `is ${channel}; a colour must be >= 0`);
    if (channel > MAX_COLOR) fail(where, `${field}[${index}]`, channel, `is ${channel}; a colour channel must be <= ${MAX_COLOR}`);
  });
  return color;
}

/** A position: three numbers of magnitude up to MAX_COORDINATE. */
export function checkPosition(where: string, field: string, value: unknown): Vec3 {
  const position = checkVec3(where, field, value);
  position.forEach((coordinate, index) => {
    if (Math.abs(coordinate) > MAX_COORDINATE) {
      fail(where, `${field}[${index}]`, coordinate, `is ${coordinate}; expected a coordinate from -${MAX_COORDINATE} to ${MAX_COORDINATE}`);
    }
  });
  return position;
}

/**
 * A number > 0 that the GPU can hold (a radius, a speed, a half extent): one so small that float32
 * rounds it to 0 (below about 7e-46) is refused too, as a component holding float32 would store 0.
 */
export function checkPositive(where: string, field: string, value: unknown): number {
  const number = checkGpuNumber(where, field, value);
  if (!(number > 0)) fail(where, field, number, `is ${number}; expected a number > 0`);
  if (!(Math.fround(number) > 0)) fail(where, field, number, `is ${number}, which float32 rounds to 0; expected a number > 0 of at least 1.4e-45`);
  return number;
}

/**
 * A scale per axis, each from MIN_SCALE to MAX_SCALE: its inverse is the normal matrix, and both
 * must stay well inside float32.
 */
export function checkScale(where: string, field: string, value: unknown): Vec3 {
  const scale = checkVec3(where, field, value);
  scale.forEach((s, k) => {
    if (!(s >= MIN_SCALE && s <= MAX_SCALE)) fail(where, `${field}[${k}]`, s, `is ${s}; expected a number from ${MIN_SCALE} to ${MAX_SCALE}`);
  });
  return scale;
}

/**
 * How far a stored rotation's squared length may be from 1. The entity API stores unit quaternions
 * (float32 rounding leaves them within about 1e-7); a rotation written directly may drift when game
 * code composes rotations without normalising, so the margin is generous. Within it, the model
 * matrix is a rotation and scale skewed by at most a few per cent, invertible, and its entries and
 * its normal matrix's stay within about 1.03 times the scale's limits.
 */
export const ROTATION_NORM_TOLERANCE = 0.01;

/** A stored rotation: a quaternion [x, y, z, w] of length 1 (within ROTATION_NORM_TOLERANCE). */
export function checkRotationQuaternion(where: string, field: string, value: unknown): number[] {
  const list = value as ArrayLike<unknown> | null | undefined;
  if (!(Array.isArray(value) || ArrayBuffer.isView(value)) || list!.length !== 4) {
    fail(where, field, value, `is ${describeValue(value)}; expected a quaternion of four numbers [x, y, z, w]`);
  }
  const q = [0, 1, 2, 3].map((k) => checkGpuNumber(where, `${field}[${k}]`, list![k]));
  const squared = q[0]! * q[0]! + q[1]! * q[1]! + q[2]! * q[2]! + q[3]! * q[3]!;
  if (!(Math.abs(squared - 1) <= ROTATION_NORM_TOLERANCE)) {
    fail(
      where,
      field,
      q,
      `is ${describeValue(q)}, of squared length ${squared}; expected a unit quaternion (squared length within ` +
        `${ROTATION_NORM_TOLERANCE} of 1): normalise it (quat.normalize) after composing rotations`,
    );
  }
  return q;
}

/** The seed's shininess: a GLSL uint, so a whole number from 0 to 2^32 - 1. */
export function checkShininess(where: string, value: unknown): number {
  const shininess = checkGpuNumber(where, 'shininess', value);
  if (!Number.isInteger(shininess) || shininess < 0 || shininess > UINT32_MAX) {
    fail(where, 'shininess', shininess, `is ${shininess}; expected a whole number from 0 to ${UINT32_MAX} (a GLSL uint)`);
  }
  return shininess;
}

/** A material's reflectance: the r of the reflection blend, from 0 to 1. */
export function checkReflectance(where: string, value: unknown): number {
  const reflectance = checkGpuNumber(where, 'reflectance', value);
  if (!(reflectance >= 0 && reflectance <= 1)) {
    fail(where, 'reflectance', reflectance, `is ${reflectance}; expected a number from 0 (no reflection) to 1 (a perfect mirror)`);
  }
  return reflectance;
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

/** The attenuation as the GPU holds it: rounded to float32, subnormals flushed to zero. */
export function attenuationOnGpu(attenuation: ArrayLike<number>): Vec3 {
  return [flushToGpu(attenuation[0]!), flushToGpu(attenuation[1]!), flushToGpu(attenuation[2]!)];
}

/** MIN_ATT_FACTOR as float32 holds it, so that 1e-6 itself (9.99999997e-7 in float32) is allowed. */
const MIN_ATT_FACTOR_ON_GPU = Math.fround(MIN_ATT_FACTOR);

function flushToGpu(value: number): number {
  const rounded = Math.fround(value);
  return Math.abs(rounded) < FLOAT32_MIN_NORMAL ? 0 : rounded;
}

/**
 * Whether attFactor stays >= MIN_ATT_FACTOR for every d >= 0, with the float32 margin, as written
 * (float64, as the CPU reference evaluates it), as a component stores it (rounded to float32, so
 * the frame's recheck judges what a setter accepted the same way), and as the GPU evaluates it
 * (rounded, subnormals flushed): flushing can turn an attenuation that reaches 0 at some huge d
 * into a safe one on the GPU alone, e.g. (5e-324, -4.4e-162, 1), which reaches 0 at d = 4.5e161
 * in float64; and rounding alone can make x 0 while a subnormal y stays below it, e.g.
 * (3.6e-130, -7e-46, 3.4e38), which falls without bound once stored.
 * Numbers only, no allocation: cheap enough to recheck every light every frame. False for NaN.
 */
export function isAttenuationSafe(attenuation: ArrayLike<number>): boolean {
  // flushToGpu written out into a scratch, and minimumIsSafe given arrays: V8 boxes a fractional
  // number passed to or returned from a call it does not inline (16 bytes on the heap each), and
  // the frame loop checks every light this way every frame.
  for (let k = 0; k < 3; k++) {
    const rounded = Math.fround(attenuation[k]!);
    attenuationStoredScratch[k] = rounded;
    attenuationOnGpuScratch[k] = Math.abs(rounded) < FLOAT32_MIN_NORMAL ? 0 : rounded;
  }
  return minimumIsSafe(attenuation) && minimumIsSafe(attenuationStoredScratch) && minimumIsSafe(attenuationOnGpuScratch);
}

const attenuationStoredScratch = new Float64Array(3);
const attenuationOnGpuScratch = new Float64Array(3);

/** The cases of attFactorMinimum, as a yes/no with the margin; false for NaN and for terms beyond float32. */
function minimumIsSafe(attenuation: ArrayLike<number>): boolean {
  const x = attenuation[0]!;
  const y = attenuation[1]!;
  const z = attenuation[2]!;
  if (!(x >= 0) || !(Math.abs(y) <= FLOAT32_MAX) || !(Math.abs(z) <= FLOAT32_MAX)) return false;
  if (y >= 0) return z >= MIN_ATT_FACTOR_ON_GPU;
  if (x === 0) return false;
  const minimum = z - (y * y) / (4 * x);
  return minimum >= MIN_ATT_FACTOR_ON_GPU && minimum >= ATT_FACTOR_RELATIVE_MARGIN * ((3 * y * y) / (4 * x) + Math.abs(z));
}

/**
 * Attenuation (x, y, z): attFactor = x·d² + y·d + z divides the light, so it must stay positive for
 * every distance d >= 0, as the GPU computes it (float32, with a margin rounding cannot take away),
 * and at least MIN_ATT_FACTOR so no light is more than a million times its colour.
 */
export function checkAttenuation(where: string, value: unknown): Vec3 {
  const attenuation = checkVec3(where, 'attenuation', value);
  if (isAttenuationSafe(attenuation)) return attenuation;
  const [x, y, z] = attenuation;
  const expected =
    'expected attFactor = x·d² + y·d + z > 0 for every d >= 0: z > 0, x >= 0, and y >= 0 or y² < 4·x·z ' +
    '(the seed uses (0, 0, 1), (1, 0, 1), (3, 5, 1))';
  const formula = `attFactor = ${x}·d² + ${y}·d + ${z}`;
  const exact = attFactorMinimum(attenuation);
  const onGpu = attFactorMinimum(attenuationOnGpu(attenuation));
  const prefix = `is (${x}, ${y}, ${z}): ${formula}`;
  if (!Number.isFinite(exact.minimum)) fail(where, 'attenuation', attenuation, `${prefix} falls below 0 for large d; ${expected}`);
  if (exact.minimum <= 0) fail(where, 'attenuation', attenuation, `${prefix} reaches ${exact.minimum} at d = ${exact.at}; ${expected}`);
  if (!Number.isFinite(onGpu.minimum) || onGpu.minimum <= 0) {
    const [gx, gy, gz] = attenuationOnGpu(attenuation);
    fail(where, 'attenuation', attenuation, `${prefix} becomes (${gx}, ${gy}, ${gz}) in float32 on the GPU, which reaches 0 or below; ${expected}`);
  }
  const stored: Vec3 = [Math.fround(x), Math.fround(y), Math.fround(z)];
  const inStorage = attFactorMinimum(stored);
  if (!Number.isFinite(inStorage.minimum) || inStorage.minimum <= 0) {
    fail(where, 'attenuation', attenuation, `${prefix} becomes (${stored.join(', ')}) once stored as float32, which reaches 0 or below; ${expected}`);
  }
  // Positive every way but too close to 0 in one of them: name the first such.
  const closer = !minimumIsSafe(attenuation) ? exact : !minimumIsSafe(stored) ? inStorage : onGpu;
  fail(
    where,
    'attenuation',
    attenuation,
    `${prefix} comes within ${closer.minimum} of 0 at d = ${closer.at}; keep its minimum at least ${MIN_ATT_FACTOR} ` +
      `and above ${ATT_FACTOR_RELATIVE_MARGIN} of its terms' size there, so float32 cannot round it to 0; ${expected}`,
  );
}

// The same rules in numbers only, for the values stored in components, which the frame checks every
// frame (src/ecs/systems/isolateBadValues.ts): no message, no allocation, a yes or no (V8 boxes a
// fractional number returned from a call it does not inline, never a boolean). Each is written so
// that NaN and a missing element fail it, and each is at most as strict as its check above, so a
// value these refuse always gets that check's message. Most components store float32, and a limit
// that float32 cannot hold exactly may round outward there (MIN_SCALE 1e-6 is stored as
// 9.99999997e-7) and still passes; positions are float64 and hold their limit exactly.

const MAX_COORDINATE_STORED = Math.max(MAX_COORDINATE, Math.fround(MAX_COORDINATE));
const MAX_COLOR_STORED = Math.max(MAX_COLOR, Math.fround(MAX_COLOR));
const MIN_SCALE_STORED = Math.min(MIN_SCALE, Math.fround(MIN_SCALE));
const MAX_SCALE_STORED = Math.max(MAX_SCALE, Math.fround(MAX_SCALE));

/** checkPosition's rule: three coordinates within ±MAX_COORDINATE (a velocity too). */
export function isPositionSafe(v: ArrayLike<number> | undefined): boolean {
  if (v == null) return false;
  return Math.abs(v[0]!) <= MAX_COORDINATE_STORED && Math.abs(v[1]!) <= MAX_COORDINATE_STORED && Math.abs(v[2]!) <= MAX_COORDINATE_STORED;
}

/** checkColor's rule: three channels from 0 to MAX_COLOR. */
export function isColorSafe(v: ArrayLike<number> | undefined): boolean {
  if (v == null) return false;
  return v[0]! >= 0 && v[0]! <= MAX_COLOR_STORED && v[1]! >= 0 && v[1]! <= MAX_COLOR_STORED && v[2]! >= 0 && v[2]! <= MAX_COLOR_STORED;
}

/** checkScale's rule: three factors from MIN_SCALE to MAX_SCALE. */
export function isScaleSafe(v: ArrayLike<number> | undefined): boolean {
  if (v == null) return false;
  for (let k = 0; k < 3; k++) if (!(v[k]! >= MIN_SCALE_STORED && v[k]! <= MAX_SCALE_STORED)) return false;
  return true;
}

/** checkRotationQuaternion's rule: a quaternion of squared length within ROTATION_NORM_TOLERANCE of 1. */
export function isRotationSafe(q: ArrayLike<number> | undefined): boolean {
  if (q == null) return false;
  const squared = q[0]! * q[0]! + q[1]! * q[1]! + q[2]! * q[2]! + q[3]! * q[3]!;
  return Math.abs(squared - 1) <= ROTATION_NORM_TOLERANCE;
}

/** checkPositive's rule for each of three numbers (a static box's half extents). */
export function isPositiveVec3Safe(v: ArrayLike<number> | undefined): boolean {
  if (v == null) return false;
  for (let k = 0; k < 3; k++) if (!(Math.fround(v[k]!) > 0 && Math.fround(v[k]!) < Infinity)) return false;
  return true;
}

/** checkVec3 then checkPositive on each element: a static box's half extents. */
export function checkPositiveVec3(where: string, field: string, value: unknown): Vec3 {
  const checked = checkVec3(where, field, value);
  checked.forEach((h, k) => checkPositive(where, `${field}[${k}]`, h));
  return checked;
}
