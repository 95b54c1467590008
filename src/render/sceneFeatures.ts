// Which terms of the seed's formula a scene's draws need (litVariant.ts, FEATURE_*): a material
// of zero specular needs no specular code, and lights at attenuation (0, 0, 1) no attenuation
// maths. When a scene loads, the feature sets it can use are built (useSceneFeatures); per draw,
// its material and its lights say which it uses.

import { ALL_FEATURES, FEATURE_ATTENUATION, FEATURE_SPECULAR } from './litVariant.js';

/** FEATURE_SPECULAR unless a material's specular is zero in every channel. */
export function materialFeatures(specular: ArrayLike<number>): number {
  return specular[0] === 0 && specular[1] === 0 && specular[2] === 0 ? 0 : FEATURE_SPECULAR;
}

/** Whether a light's attenuation is exactly (0, 0, 1): attFactor 1 at every distance. */
export function isUnattenuated(attenuation: ArrayLike<number>, offset = 0): boolean {
  return attenuation[offset] === 0 && attenuation[offset + 1] === 0 && attenuation[offset + 2] === 1;
}

/**
 * The feature sets a scene's draws can need, the full set first: with a material of zero specular
 * among its lit objects, and with a light at attenuation (0, 0, 1) among its lights (enabled or not).
 */
export function featureSets(hasDiffuseOnly: boolean, hasUnattenuated: boolean): number[] {
  const sets = [ALL_FEATURES];
  if (hasDiffuseOnly) sets.push(ALL_FEATURES & ~FEATURE_SPECULAR);
  if (hasUnattenuated) sets.push(ALL_FEATURES & ~FEATURE_ATTENUATION);
  if (hasDiffuseOnly && hasUnattenuated) sets.push(0);
  return sets;
}
