// The seed's lighting formula in float64: the reference every GPU frame is held to.
//
// It mirrors src/shaders/lighting.glsl term by term and guard by guard (the formula lives in
// exactly these two places; a change to one is a change to both). The shaders order the arithmetic
// for speed (reciprocals, the material's colours applied after the sum), which changes rounding
// only: emulatedPrecision.ts replays their exact operations. With the seed's names:
//
//   d         = |to_light|                              distance from the shaded point to the light
//   lambert   = max(n·S / (|n|·|S|), 0)                 S = to_light
//   phong     = max(n·h / (|n|·|h|), 0)                 h = S/|S| + v/|v|, v = to_camera (Blinn's half vector)
//   attFactor = attenuation.x·d² + attenuation.y·d + attenuation.z
//   I = Σ ( I_d · material_d · lambert / attFactor  +  I_s · material_s · fade · phong^f / attFactor )
//       + I_gaf · material_a                            f = shininess, I_gaf = global_ambient,
//                                                       fade = min(8·lambert, 1) where lambert > 0, else 0
//
// Where the seed's formula is undefined or wrong at the extremes, both places decide the same way:
// - Vectors are normalised after dividing by their largest component, so |S| from 1e-6 to 1e19
//   (and normals of length 1e-30 or 1e30) never overflow or underflow a float32 d² or dot product.
// - A zero-length S, n or h has no direction: its lambert/phong is 0 rather than 0/0 = NaN. A light
//   exactly at the shaded point therefore adds nothing (as for a light in the surface's own plane).
// - phong^0 is 1 (shininess 0 means a uniform specular), never pow(0, 0), which GLSL leaves undefined.
// - Correction of the seed: the specular term counts only where lambert > 0. The seed's phong can be
//   positive for a light behind the surface (h leans toward the camera), which leaks a highlight
//   through the back of a wall; a surface the light does not reach reflects none of it. So that the
//   colour does not jump where a light grazes the surface (where rounding decides the sign of
//   lambert), the specular is scaled by min(lambert · SPECULAR_FADE_SLOPE, 1): full once the light
//   is above 7.2°, fading to 0 at the horizon.
// - attFactor is evaluated as (x·d + y)·d + z, so an infinite light (x = y = 0) at a huge d gives
//   z instead of 0·Infinity = NaN.
// - Over-saturation is not clamped here: like the seed, the sum may exceed 1 and the framebuffer
//   clamps it (see toDisplayByte).
//
// Planar reflections, beyond the seed (its "no reflections" limitation): a material of reflectance r
// in [0, 1] on a plane shows what the plane mirrors, blended with its own lit colour:
//
//   I_shown   = (1 − r) · I  +  r · clamp(I_mirror, 0, 1)
//
// where I is the plane's own sum above, and I_mirror is that same formula, with the same lights, at
// the point Q the camera's ray hits after reflecting off the plane: Q's own material and normal, and
// to_camera pointing back along the reflected ray (from Q toward the camera mirrored in the plane).
// I_mirror is clamped because the mirror image is an RGBA8 picture (what the surface shows); I is
// not, and the framebuffer clamps the blend. r = 0 is the seed's I exactly; r = 1 is the mirror alone.

import { SPECULAR_FADE_SLOPE } from './limits.js';

export type Vec3 = readonly [number, number, number];

export interface ReferenceMaterial {
  diffuse: Vec3;
  specular: Vec3;
  /** The material's ambient factor (the seed's material_a). */
  ambient: Vec3;
  /** The seed's f; a whole number (a GLSL uint). */
  shininess: number;
  /** r of the reflection blend (0 to 1; absent is 0, no reflection). */
  reflectance?: number;
}

export interface ReferenceLight {
  position: Vec3;
  color: Vec3;
  attenuation: Vec3;
}

export interface ShadingInput {
  /** The shaded point P in world space. */
  point: Vec3;
  /** The surface normal at P; need not be unit length, may be zero. */
  normal: Vec3;
  /** The camera position (the seed's camera_position). */
  camera: Vec3;
  material: ReferenceMaterial;
  /** The lights to sum over, in upload order (the seed's LightSetup). */
  lights: readonly ReferenceLight[];
  /** The seed's I_gaf, the uniform global_ambient. */
  globalAmbient: Vec3;
}

const ZERO: Vec3 = [0, 0, 0];

export function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

export function subtract(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

/** |v| without overflow or underflow: the largest component is factored out before squaring. */
export function safeLength(v: Vec3): number {
  const m = Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));
  if (!(m > 0)) return 0;
  const x = v[0] / m;
  const y = v[1] / m;
  const z = v[2] / m;
  return m * Math.sqrt(x * x + y * y + z * z);
}

/** v / |v|, or the zero vector when v has no direction. */
export function safeNormalize(v: Vec3): Vec3 {
  const m = Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));
  if (!(m > 0)) return ZERO;
  const x = v[0] / m;
  const y = v[1] / m;
  const z = v[2] / m;
  const inverse = 1 / Math.sqrt(x * x + y * y + z * z);
  return [x * inverse, y * inverse, z * inverse];
}

/** attFactor = x·d² + y·d + z, in the Horner form both places use. */
export function attFactor(attenuation: ArrayLike<number>, d: number): number {
  return (attenuation[0]! * d + attenuation[1]!) * d + attenuation[2]!;
}

/** lambert = max(n·S / (|n|·|S|), 0), with n and S already normalised. */
export function lambert(n: Vec3, s: Vec3): number {
  return Math.max(dot(n, s), 0);
}

/** phong = max(n·h / (|n|·|h|), 0), h the half vector of the unit S and v. */
export function phong(n: Vec3, s: Vec3, v: Vec3): number {
  const h = safeNormalize([s[0] + v[0], s[1] + v[1], s[2] + v[2]]);
  return Math.max(dot(n, h), 0);
}

/** phong^f with 0^0 taken as 1 and no pow of a non-positive base. */
export function specularPower(phongValue: number, shininess: number): number {
  if (shininess === 0) return 1;
  if (!(phongValue > 0)) return 0;
  return Math.pow(phongValue, shininess);
}

/**
 * phong^f where the light reaches the surface, else 0 (no highlight through the back), faded in
 * over the light's first degrees above the horizon (see SPECULAR_FADE_SLOPE).
 */
export function specularTerm(n: Vec3, s: Vec3, v: Vec3, lambertValue: number, shininess: number): number {
  if (!(lambertValue > 0)) return 0;
  return Math.min(lambertValue * SPECULAR_FADE_SLOPE, 1) * specularPower(phong(n, s, v), shininess);
}

/** One light as the fragment stage sees it: the interpolated S (to_light) and the light's uniforms. */
export interface FragmentLight {
  toLight: Vec3;
  color: Vec3;
  attenuation: Vec3;
}

/** The fragment stage's inputs: the interpolated varyings and the uniforms. */
export interface FragmentInput {
  /** The interpolated normal, not renormalised. */
  normal: Vec3;
  /** The seed's v, to_camera. */
  toCamera: Vec3;
  lights: readonly FragmentLight[];
  material: ReferenceMaterial;
  globalAmbient: Vec3;
}

/** The seed's fragment stage: I from the vectors it receives, unclamped (the framebuffer clamps). */
export function shadeFragment(input: FragmentInput): [number, number, number] {
  const { material } = input;
  const n = safeNormalize(input.normal);
  const v = safeNormalize(input.toCamera);
  let r = 0;
  let g = 0;
  let b = 0;
  for (const light of input.lights) {
    const d = safeLength(light.toLight);
    const s = safeNormalize(light.toLight);
    const lambertValue = lambert(n, s);
    const specular = specularTerm(n, s, v, lambertValue, material.shininess);
    const att = attFactor(light.attenuation, d);
    const diffuseWeight = lambertValue / att;
    const specularWeight = specular / att;
    r += light.color[0] * (material.diffuse[0] * diffuseWeight + material.specular[0] * specularWeight);
    g += light.color[1] * (material.diffuse[1] * diffuseWeight + material.specular[1] * specularWeight);
    b += light.color[2] * (material.diffuse[2] * diffuseWeight + material.specular[2] * specularWeight);
  }
  r += input.globalAmbient[0] * material.ambient[0];
  g += input.globalAmbient[1] * material.ambient[1];
  b += input.globalAmbient[2] * material.ambient[2];
  return [r, g, b];
}

/**
 * The seed's I for one shaded point, unclamped: the vertex stage's vectors (to_light = light −
 * P, to_camera = camera − P), then the fragment stage.
 */
export function shade(input: ShadingInput): [number, number, number] {
  return shadeFragment({
    normal: input.normal,
    toCamera: subtract(input.camera, input.point),
    lights: input.lights.map((light) => ({
      toLight: subtract(light.position, input.point),
      color: light.color,
      attenuation: light.attenuation,
    })),
    material: input.material,
    globalAmbient: input.globalAmbient,
  });
}

/** I_shown = (1 − r)·lit + r·clamp(reflected, 0, 1): a reflective surface's colour, unclamped (see the header). */
export function blendReflection(lit: Vec3, reflected: Vec3, reflectance: number): [number, number, number] {
  const r = reflectance;
  const clamp = (c: number): number => Math.min(Math.max(c, 0), 1);
  return [(1 - r) * lit[0] + r * clamp(reflected[0]), (1 - r) * lit[1] + r * clamp(reflected[1]), (1 - r) * lit[2] + r * clamp(reflected[2])];
}

/** What an RGBA8 framebuffer stores for a shader output c: clamped to [0, 1], rounded to 1/255. */
export function toDisplayByte(c: number): number {
  return Math.round(Math.min(Math.max(c, 0), 1) * 255);
}
