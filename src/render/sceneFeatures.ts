// Which terms of the seed's formula a scene's draws need (shaderSources.ts, FEATURE_*): a material
// of zero specular needs no specular code, and lights at attenuation (0, 0, 1) no attenuation
// maths. When a scene loads, the feature sets it can use are built (useSceneFeatures); per draw,
// its material and its lights say which it uses.

import type { GhostlightWorld } from '../ecs/world';
import { ALL_FEATURES, FEATURE_ATTENUATION, FEATURE_SPECULAR } from './shaderSources';

/** FEATURE_SPECULAR unless the entity's material has zero specular in every channel. */
export function materialFeatures(world: GhostlightWorld, eid: number): number {
  const specular = world.components.ObjectMaterial.specular[eid]!;
  return specular[0] === 0 && specular[1] === 0 && specular[2] === 0 ? 0 : FEATURE_SPECULAR;
}

/** Whether a light's attenuation is exactly (0, 0, 1): attFactor 1 at every distance. */
export function isUnattenuated(attenuation: ArrayLike<number>, offset = 0): boolean {
  return attenuation[offset] === 0 && attenuation[offset + 1] === 0 && attenuation[offset + 2] === 1;
}

/** The feature sets the scene's draws can need, the full set first: from its materials and its lights (enabled or not). */
export function sceneFeatureSets(world: GhostlightWorld): number[] {
  let diffuseOnly = false;
  for (const eid of world.queries.litDrawables()) if (materialFeatures(world, eid) === 0) diffuseOnly = true;
  let unattenuated = false;
  const { Light } = world.components;
  for (const eid of world.queries.lights()) if (isUnattenuated(Light.attenuation[eid]!)) unattenuated = true;
  const sets = [ALL_FEATURES];
  if (diffuseOnly) sets.push(ALL_FEATURES & ~FEATURE_SPECULAR);
  if (unattenuated) sets.push(ALL_FEATURES & ~FEATURE_ATTENUATION);
  if (diffuseOnly && unattenuated) sets.push(0);
  return sets;
}
