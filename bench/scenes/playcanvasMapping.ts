// How the seed's model is carried over to PlayCanvas 2 (StandardMaterial without metalness, omni
// lights), as benchScene.ts does it for three.js. Pure data, no DOM.
//
// PlayCanvas 2.24 (shader-lib glsl chunks lit/frag: lightFunctionLight, falloffInvSquared,
// lightSpecularBlinn, lightDiffuseLambert, litForwardBackend, combine), per omni light of linear
// colour C' (the light's sRGB colour decoded, × intensity, or × intensity^2.2 below 1):
//   falloff  = 16 / (d² + 1) · saturate(1 − (d/range)⁴)²     (LIGHTFALLOFF_INVERSESQUARED)
//   dAtten   = falloff · max(n·l, 0)
//   diffuse  += dAtten · C'
//   specular += (n·h)^p · (p + 2)/8 · dAtten · C' · m_s'   with p = 2^(11·gloss); no Fresnel for omni lights
//   ambient  = global_ambient' · (1 − m_s') · m_amb'         (the ambient, taken before the lights, loses
//                                                              the specularity's share, then the tint)
//   out = m_d' · (ambient + diffuse) + specular
// Every colour a PlayCanvas Color holds (light, material, ambient) is sRGB-encoded and decoded to
// linear on upload (Color.linear: the exact sRGB curve), so the mapping encodes the linear values
// with the inverse curve (srgbEncode) and the shader sees them as given.
//
// The mapping (playcanvasLight, playcanvasMaterial, playcanvasAmbient below) for (x, 0, z):
//   - Light: colour C, intensity 1/(16·x), falloff inverse squared, range 2 × the distance where the
//     light's brightest channel over x·d² falls to 1/255 (PLAYCANVAS_RANGE_OVER_REACH): then
//     diffuse = C·m_d·lambert/(x·(d² + 1)) · window, the window above 0.879 out to that reach and
//     above 0.99 out to half of it.
//   - Material: diffuse m_d; specular m_s' = m_s · 8/(f + 2), cancelling the (p + 2)/8
//     normalisation; gloss = log2(f)/11, so p = f exactly; ambient tint m_amb' = 1/(1 − m_s') per
//     channel, cancelling the (1 − m_s') the ambient loses: ambient I_gaf·m_d, as the seed's with its
//     ambient set to the diffuse. useMetalness false (specular colour workflow).
//   - Output: camera gammaCorrection GAMMA_NONE, toneMapping TONEMAP_LINEAR (× exposure 1): linear.
//   - Geometry: Ghostlight's own box and sphere (src/render/geometry.ts). PlayCanvas is right-handed
//     with the camera looking down −z, as Ghostlight.
//
// What remains different (largest first):
//   1. The specular is weighted by n·l (dAtten holds it), as three.js's is; the seed's is not past
//      its fade (min(8·lambert, 1)): highlights dimmer by the factor lambert where the light is not
//      overhead (0.71 at 45°).
//   2. The falloff is 1/(d² + 1), not 1/d²: dimmer by 1/(1 + 1/d²), 2.7 % at d = 6 (a light
//      straight above an object's top: the nearest lit points are at d ≥ 4.5, 4.7 %).
//   3. The range window (item above): under 0.13/255 of the light where it is cut.
//   4. Light count: every light is evaluated; clustered lighting holds at most 255 lights per cell
//      (LightingParams.maxLightsPerCell's limit), so at 256 lights reaching everywhere one is dropped.
//   5. Precision and space (world space, as Ghostlight): rounding only.

import type { BenchLight, BenchMaterial, Vec3 } from './benchScene';

/** Range over the distance where a light's brightest channel falls to 1/255: the window's margin. */
export const PLAYCANVAS_RANGE_OVER_REACH = 2;

/** The inverse of PlayCanvas's Color.linear (the exact sRGB curve), so that linear values arrive unchanged. */
export function srgbEncode(linear: number): number {
  return linear <= 0.0031308 ? linear * 12.92 : 1.055 * Math.pow(linear, 1 / 2.4) - 0.055;
}

export const srgbEncodeColor = (value: Vec3): Vec3 => [srgbEncode(value[0]), srgbEncode(value[1]), srgbEncode(value[2])];

/** The intensity to give a light so that its colour is scaled by `scale` (PlayCanvas raises one below 1 to 2.2). */
export function playcanvasIntensity(scale: number): number {
  return scale >= 1 ? scale : Math.pow(scale, 1 / 2.2);
}

export function playcanvasLight(light: BenchLight): { color: Vec3; intensity: number; range: number } {
  const [x, y] = light.attenuation;
  if (!(x > 0) || y !== 0) {
    throw new RangeError(`playcanvasLight: attenuation (${light.attenuation.join(', ')}); PlayCanvas models only (x > 0, 0, ~0) as inverse squared`);
  }
  const brightest = Math.max(...light.color);
  const reach = Math.sqrt((255 * brightest) / x);
  return { color: srgbEncodeColor(light.color), intensity: playcanvasIntensity(1 / (16 * x)), range: PLAYCANVAS_RANGE_OVER_REACH * reach };
}

export function playcanvasMaterial(material: BenchMaterial): { diffuse: Vec3; specular: Vec3; ambient: Vec3; gloss: number } {
  const k = 8 / (material.shininess + 2);
  const specular = material.specular.map((value) => value * k) as unknown as Vec3;
  if (specular.some((value) => value >= 1)) throw new RangeError(`playcanvasMaterial: specular ${specular.join(', ')} reaches 1, where the ambient tint cannot cancel (1 − specularity)`);
  const ambient = specular.map((value) => 1 / (1 - value)) as unknown as Vec3;
  return { diffuse: srgbEncodeColor(material.diffuse), specular: srgbEncodeColor(specular), ambient: srgbEncodeColor(ambient), gloss: Math.log2(material.shininess) / 11 };
}

export function playcanvasAmbient(globalAmbient: Vec3): Vec3 {
  return srgbEncodeColor(globalAmbient);
}
