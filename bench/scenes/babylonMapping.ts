// How the seed's model is carried over to Babylon.js 9 (StandardMaterial, PointLight), as
// benchScene.ts does it for three.js. Pure data, no DOM, so that the tests can read it too.
//
// Babylon.js 9 (Shaders/ShadersInclude/lightsFragmentFunctions computeLighting, default.fragment), per
// point light with diffuse colour C_d and specular colour C_s (both × light.intensity):
//   att  = max(0, 1 − d/range)                            (the one falloff StandardMaterial has)
//   diffuse  += max(n·l, 0) · C_d · att
//   specular += max(n·h, 0)^max(1, specularPower) · C_s · att    (Blinn's half vector, no n·l, no Fresnel)
//   out = clamp(diffuse · m_d + emissive + ambientColor · scene.ambientColor, 0, 1) + specular · m_s
// Light.falloffType (physical, glTF, standard) is read by the PBR materials only: StandardMaterial
// always falls off linearly to zero at `range`, which no choice of range and intensity makes 1/d²
// (the tangent at the nearest point, say, reaches zero at 1.5 × the light's height, where the seed
// still gives 0.44 of its value there).
//
// The mapping (babylonLight, babylonMaterial, babylonAmbient below):
//   - Attenuation: a MaterialPluginBase (bench/pages/babylon.ts SeedFalloffPlugin), Babylon's public
//     way to change a material's shader, replaces that one line by att = 1/(d²/range + z) with
//     range = 1/x, which is the seed's 1/(x·d² + z) exactly (y = 0 here, as for three.js). The page
//     checks that the compiled shader holds the replacement, so a Babylon whose line reads
//     otherwise fails loudly instead of drawing the linear falloff.
//   - Light: diffuse = specular = C, intensity 1.
//   - Material: diffuseColor = m_d, specularColor = m_s, specularPower = f (no normalisation to
//     cancel: Babylon's highlight is the seed's (n·h)^f), ambientColor = m_d with scene.ambientColor =
//     global_ambient: ambient I_gaf·m_d, as the seed's with its ambient set to the diffuse.
//   - Linear output: scene.imageProcessingConfiguration.isEnabled = false (its default pass would
//     convert to linear and back, an identity up to rounding); no fog, no tone mapping.
//   - Axes: scene.useRightHandedSystem = true. Babylon is left-handed by default, which would draw
//     the field mirrored left to right.
//   - Geometry: Ghostlight's own box and sphere (src/render/geometry.ts), so the triangles are the
//     same (three.js's sphere splits its quads along the other diagonal).
//
// What remains different (largest first):
//   1. The highlight has no fade: the seed scales the specular by min(8·lambert, 1), 0 where the
//      light is behind the surface; Babylon keeps (n·h)^f there, so a face turned just away from a
//      light can still show the rim of a highlight, and highlights within 7.2° of the horizon are
//      up to 8× brighter than the seed's.
//   2. The diffuse sum is clamped to 1 before the specular is added, the seed clamps the total:
//      the same colour wherever a channel's diffuse reaches 1 (both show 1), so no difference.
//   3. Light count: Babylon evaluates every light of a material (maxSimultaneousLights is raised to
//      the scene's count), Ghostlight at most 8 per object; see the same-picture row
//      (bench/samePicture.bench.ts), where Babylon is given Ghostlight's selection per object
//      (BenchScene.objectLights → light.includedOnlyMeshes) and the pictures agree: 0.07/255 mean,
//      6/255 worst off the ray cast with the same lights per shape, at 32 lights.
//   4. Precision and space: Babylon lights in world space as Ghostlight does; rounding only.

import type { BenchLight, BenchMaterial, Vec3 } from './benchScene';

/** PointLight values for the seed's x·d² + z with SeedFalloffPlugin (which reads z from the scene). */
export function babylonLight(light: BenchLight): { diffuse: Vec3; specular: Vec3; intensity: 1; range: number } {
  const [x, y] = light.attenuation;
  if (!(x > 0) || y !== 0) {
    throw new RangeError(`babylonLight: attenuation (${light.attenuation.join(', ')}); the bench's falloff plugin models only (x > 0, 0, z)`);
  }
  return { diffuse: light.color, specular: light.color, intensity: 1, range: 1 / x };
}

/** The z the falloff plugin adds to d²/range: one value for the whole scene, as a GLSL literal's number. */
export function babylonFalloffZ(lights: readonly BenchLight[]): number {
  const zs = [...new Set(lights.map((light) => light.attenuation[2]))];
  if (zs.length !== 1 || !(zs[0]! > 0)) throw new RangeError(`babylonFalloffZ: the lights' z are ${zs.join(', ')}; the falloff plugin takes one z > 0 for the scene`);
  // The shader adds it to d²/range = x·d², so the attenuation is the seed's 1/(x·d² + z).
  return zs[0]!;
}

export function babylonMaterial(material: BenchMaterial): { diffuse: Vec3; specular: Vec3; ambient: Vec3; specularPower: number } {
  return { diffuse: material.diffuse, specular: material.specular, ambient: material.diffuse, specularPower: material.shininess };
}

export function babylonAmbient(globalAmbient: Vec3): Vec3 {
  return globalAmbient;
}
