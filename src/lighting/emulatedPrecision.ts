// The seed's formula at a chosen float precision, to show where `mediump` breaks on phones.
//
// SwiftShader (the tests' GPU) runs `mediump` as 32-bit, so a 16-bit failure can never show in a
// browser test here; most phone GPUs run it as IEEE binary16 (max 65504, 11-bit significand,
// subnormals down to 2^-24). This file replays `shade` of model.ts with every input and every
// arithmetic result rounded by a given function (toFloat32 or toFloat16), in two forms:
// - 'safe': exactly the operations of src/shaders/lighting.glsl, lightSum.glsl and lit.frag.glsl
//   (vectors scaled by their largest component first: to_light by its reciprocal, sharing one
//   inversesqrt between length and direction, the normal and to_camera by a division; Horner
//   att_factor and one reciprocal of it; the specular fade; the material's colours applied after
//   the sum over the lights). Every value at one precision: the shaders keep the geometry highp,
//   so this is the worse case of a GPU that ran all of it at 16 bits;
// - 'naive': the seed as written: length = sqrt(dot(v, v)), normalize = v / length,
//   attFactor = x·d² + y·d + z. The guards that are not about range (phong^0 = 1, no specular
//   where lambert <= 0, the fade) are kept, so the two forms differ only where range matters.
// Each operation is rounded once, from its exact (float64) result: for + − × ÷ and sqrt that is
// what correctly rounded float16/float32 hardware gives (float64 carries more than twice the bits,
// so rounding twice changes nothing). pow and inversesqrt are rounded the same way, which real
// GPUs only approximate to a few ulps: the emulation shows range failures, not ulp-level noise.

import { SPECULAR_FADE_SLOPE } from './limits.js';
import type { ShadingInput, Vec3 } from './model.js';

export type Round = (x: number) => number;
export type EmulatedForm = 'safe' | 'naive';

export const toFloat32: Round = Math.fround;

/** Largest finite binary16 value. */
export const FLOAT16_MAX = 65504;
/** Smallest positive normal binary16 value (2^-14), and the subnormal step (2^-24). */
export const FLOAT16_MIN_NORMAL = 2 ** -14;
export const FLOAT16_MIN_SUBNORMAL = 2 ** -24;

/** round-half-to-even of a non-negative number. */
function roundHalfEven(x: number): number {
  const floor = Math.floor(x);
  const fraction = x - floor;
  if (fraction > 0.5) return floor + 1;
  if (fraction < 0.5) return floor;
  return floor % 2 === 0 ? floor : floor + 1;
}

/**
 * x rounded to the nearest IEEE 754 binary16 value, ties to even; beyond the largest finite value
 * (from 65520 on, the midpoint to 2^16) it is ±Infinity; subnormals are kept (GPUs that flush them
 * would break sooner still). NaN stays NaN, −0 stays −0.
 */
export function toFloat16(x: number): number {
  if (Number.isNaN(x) || x === 0 || !Number.isFinite(x)) return x;
  const sign = x < 0 ? -1 : 1;
  const a = Math.abs(x);
  // The step between neighbours: 2^(e − 10) for a normal number in [2^e, 2^(e+1)), 2^-24 below
  // 2^-14. Dividing by a power of two is exact in float64, so only roundHalfEven rounds.
  let step = FLOAT16_MIN_SUBNORMAL;
  if (a >= FLOAT16_MIN_NORMAL) {
    let exponent = Math.floor(Math.log2(a));
    // log2 can land one off just below or at a power of two.
    if (2 ** exponent > a) exponent--;
    else if (2 ** (exponent + 1) <= a) exponent++;
    step = 2 ** (exponent - 10);
  }
  const rounded = roundHalfEven(a / step) * step;
  return sign * (rounded > FLOAT16_MAX ? Infinity : rounded);
}

type V = [number, number, number];

/** The operations of the shaders, each result rounded. */
function arithmetic(round: Round) {
  const add = (a: number, b: number): number => round(a + b);
  const mul = (a: number, b: number): number => round(a * b);
  const div = (a: number, b: number): number => round(a / b);
  const dot = (a: V, b: V): number => add(add(mul(a[0], b[0]), mul(a[1], b[1])), mul(a[2], b[2]));
  const vec = (v: Vec3): V => [round(v[0]), round(v[1]), round(v[2])];
  const sub3 = (a: V, b: V): V => [round(a[0] - b[0]), round(a[1] - b[1]), round(a[2] - b[2])];
  const add3 = (a: V, b: V): V => [add(a[0], b[0]), add(a[1], b[1]), add(a[2], b[2])];
  const scale3 = (v: V, k: number): V => [mul(v[0], k), mul(v[1], k), mul(v[2], k)];
  const div3 = (v: V, k: number): V => [div(v[0], k), div(v[1], k), div(v[2], k)];
  const maxComponent = (v: V): number => Math.max(Math.max(Math.abs(v[0]), Math.abs(v[1])), Math.abs(v[2]));

  // src/shaders/lighting.glsl's length_and_direction (|v| for to_light: v times the reciprocal of
  // its largest component, one inversesqrt for the length) and safe_normalize (v divided by it).
  const safeLength = (v: V): number => {
    const m = maxComponent(v);
    if (!(m > 0)) return 0;
    const s = scale3(v, round(1 / m));
    const square = dot(s, s);
    return mul(m, mul(square, round(1 / Math.sqrt(square))));
  };
  const safeDirection = (v: V): V => {
    const m = maxComponent(v);
    if (!(m > 0)) return [0, 0, 0];
    const s = scale3(v, round(1 / m));
    return scale3(s, round(1 / Math.sqrt(dot(s, s))));
  };
  const safeNormalize = (v: V): V => {
    const m = maxComponent(v);
    if (!(m > 0)) return [0, 0, 0];
    const s = div3(v, m);
    return scale3(s, round(1 / Math.sqrt(dot(s, s))));
  };
  // The seed's length and normalize: no guard, d² formed directly.
  const naiveLength = (v: V): number => round(Math.sqrt(dot(v, v)));
  const naiveNormalize = (v: V): V => div3(v, naiveLength(v));

  return { add, mul, div, dot, vec, sub3, add3, safeLength, safeDirection, safeNormalize, naiveLength, naiveNormalize };
}

/**
 * I for one shaded point, as the shaders compute it with every value held at `round`'s precision
 * (both stages: the vertex stage's light − P and camera − P, then the fragment stage). Unclamped.
 */
export function shadeEmulated(input: ShadingInput, round: Round, form: EmulatedForm): Vec3 {
  const op = arithmetic(round);
  const length = form === 'safe' ? op.safeLength : op.naiveLength;
  const normalize = form === 'safe' ? op.safeNormalize : op.naiveNormalize;
  const attFactor = (attenuation: V, d: number): number =>
    form === 'safe'
      ? op.add(op.mul(op.add(op.mul(attenuation[0], d), attenuation[1]), d), attenuation[2])
      : op.add(op.add(op.mul(attenuation[0], op.mul(d, d)), op.mul(attenuation[1], d)), attenuation[2]);

  // Vertex stage.
  const point = op.vec(input.point);
  const toCamera = op.sub3(op.vec(input.camera), point);
  const normalIn = op.vec(input.normal);

  // Fragment stage (lit.frag.glsl's main and lighting.glsl's light_weights).
  const material = input.material;
  const diffuse = op.vec(material.diffuse);
  const specular = op.vec(material.specular);
  const n = normalize(normalIn);
  const v = normalize(toCamera);
  const diffuseSum: V = [0, 0, 0];
  const specularSum: V = [0, 0, 0];
  for (const light of input.lights) {
    const toLight = op.sub3(op.vec(light.position), point);
    const d = length(toLight);
    const s = form === 'safe' ? op.safeDirection(toLight) : normalize(toLight);
    const lambert = Math.max(op.dot(n, s), 0);
    let specularValue = 0;
    if (form === 'safe') {
      // lighting.glsl's phong_term and specular_term: h = s + v unscaled (|h| <= 2), phong^0 = 1
      // by a select, the fade 0 where lambert is.
      const h = op.add3(s, v);
      const square = op.dot(h, h);
      const phong = op.mul(Math.max(op.dot(n, h), 0), square > 0 ? round(1 / Math.sqrt(square)) : 0);
      const power = material.shininess === 0 ? 1 : round(Math.pow(phong, material.shininess));
      specularValue = op.mul(Math.min(op.mul(lambert, SPECULAR_FADE_SLOPE), 1), power);
    } else if (lambert > 0) {
      const phong = Math.max(op.dot(n, normalize(op.add3(s, v))), 0);
      const power = material.shininess === 0 ? 1 : phong > 0 ? round(Math.pow(phong, material.shininess)) : 0;
      specularValue = op.mul(Math.min(op.mul(lambert, SPECULAR_FADE_SLOPE), 1), power);
    }
    const att = attFactor(op.vec(light.attenuation), d);
    // light_weights: one reciprocal of attFactor for both terms (the naive form divides twice).
    const inverseAtt = form === 'safe' ? round(1 / att) : Number.NaN;
    const diffuseWeight = form === 'safe' ? op.mul(lambert, inverseAtt) : op.div(lambert, att);
    const specularWeight = form === 'safe' ? op.mul(specularValue, inverseAtt) : op.div(specularValue, att);
    const color = op.vec(light.color);
    for (let c = 0; c < 3; c++) {
      diffuseSum[c] = op.add(diffuseSum[c]!, op.mul(color[c]!, diffuseWeight));
      specularSum[c] = op.add(specularSum[c]!, op.mul(color[c]!, specularWeight));
    }
  }
  // The material's colours once, after the sum (lightSum.glsl and lit.frag.glsl).
  const intensity: V = [0, 0, 0];
  for (let c = 0; c < 3; c++) intensity[c] = op.add(op.mul(diffuse[c]!, diffuseSum[c]!), op.mul(specular[c]!, specularSum[c]!));
  const globalAmbient = op.vec(input.globalAmbient);
  const ambient = op.vec(material.ambient);
  for (let c = 0; c < 3; c++) intensity[c] = op.add(intensity[c]!, op.mul(globalAmbient[c]!, ambient[c]!));
  return intensity;
}

/**
 * How far an emulated colour is from the float64 one on screen, in 1/255 steps: the largest
 * channel difference after both are clamped to [0, 1] as the framebuffer clamps (not rounded to
 * bytes, so that fractions of a step show). NaN when the emulated colour has a NaN, which the
 * framebuffer would store as whatever the GPU makes of it.
 */
export function displayError(emulated: Vec3, exact: Vec3): number {
  let worst = 0;
  for (let c = 0; c < 3; c++) {
    const e = emulated[c]!;
    if (Number.isNaN(e)) return Number.NaN;
    const clamp = (x: number): number => Math.min(Math.max(x, 0), 1);
    worst = Math.max(worst, Math.abs(clamp(e) - clamp(exact[c]!)) * 255);
  }
  return worst;
}
