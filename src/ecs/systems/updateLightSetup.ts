// The seed's UpdateLightSetup: every frame, collect every enabled Light that has a Transformation
// into the LightSetup resource. Beyond MAX_LIGHT_COUNT the lights that reach the camera most
// strongly are kept (see lighting/lightSetup.ts). Lights are rechecked here because game code may
// write their components directly: a bad value stops the frame with the entity named, instead of
// reaching the GPU as NaN.

import { FLOAT32_MAX, FLOAT32_MIN_NORMAL } from '../../lighting/limits';
import { attFactor } from '../../lighting/model';
import { clearLightSetup, offerLight } from '../../lighting/lightSetup';
import { checkAttenuation, checkColor, checkVec3, describeEntity } from '../../lighting/validate';
import type { GhostlightWorld } from '../world';

export function updateLightSetupSystem(world: GhostlightWorld): void {
  const { Light, Transformation, Name } = world.components;
  const setup = world.lightSetup;
  const camera = world.view.cameraPosition;
  clearLightSetup(setup);
  for (const eid of world.queries.lights()) {
    if (!Light.enabled[eid]) continue;
    const position = Transformation.position[eid]!;
    const color = Light.color[eid]!;
    const attenuation = Light.attenuation[eid]!;
    if (!isUploadable(position, color, attenuation)) {
      const where = `Light of ${describeEntity(eid, Name[eid])}`;
      checkVec3(where, 'Transformation.position', position);
      checkColor(where, 'color', color);
      checkAttenuation(where, attenuation);
    }
    const d = Math.hypot(position[0]! - camera[0]!, position[1]! - camera[1]!, position[2]! - camera[2]!);
    const influence = Math.max(color[0]!, color[1]!, color[2]!) / attFactor(attenuation, d);
    offerLight(setup, eid, influence, position, color, attenuation);
  }
}

/** False for NaN and ±Infinity too, since every comparison with them fails. */
const fitsFloat32 = (value: number): boolean => Math.abs(value) <= FLOAT32_MAX;
// (Values a hair above FLOAT32_MAX that still round to it take the slow, exact path.)

/**
 * The cheap common case, which the full checks always accept: numbers that fit a float32, a
 * non-negative colour, and no negative attenuation term with z a normal float32 (then attFactor >= z).
 */
function isUploadable(position: ArrayLike<number>, color: ArrayLike<number>, attenuation: ArrayLike<number>): boolean {
  for (let k = 0; k < 3; k++) {
    if (!fitsFloat32(position[k]!) || !fitsFloat32(color[k]!) || !(color[k]! >= 0)) return false;
    if (!fitsFloat32(attenuation[k]!) || !(attenuation[k]! >= 0)) return false;
  }
  return attenuation[2]! >= FLOAT32_MIN_NORMAL;
}
