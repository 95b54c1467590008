// The seed's UpdateLightSetup: every frame, collect every enabled Light that has a Transformation
// into the LightSetup resource. Beyond its capacity (the light budget, at most MAX_LIGHT_COUNT) the
// lights that reach the camera most strongly are kept (see lighting/lightSetup.ts). Lights are rechecked here because game code may
// write their components directly: a bad value stops the frame with the entity named, instead of
// reaching the GPU as NaN or Infinity.

import { MAX_COLOR, MAX_COORDINATE } from '../../lighting/limits';
import { clearLightSetup, offerLightBy, type LightOffer } from '../../lighting/lightSetup';
import { checkAttenuation, checkColor, checkPosition, describeEntity, GhostlightInputError, isAttenuationSafe } from '../../lighting/validate';
import type { GhostlightWorld } from '../world';

export function updateLightSetupSystem(world: GhostlightWorld): void {
  const { Light, Transformation } = world.components;
  const setup = world.lightSetup;
  const camera = world.view.cameraPosition;
  const lights = world.queries.lights();
  // Everything is checked before anything is replaced: a bad light leaves last frame's setup whole.
  for (let i = 0; i < lights.length; i++) {
    const eid = lights[i]!;
    if (Light.enabled[eid] && !isUploadable(Transformation.position[eid]!, Light.color[eid]!, Light.attenuation[eid]!)) {
      throwLightError(world, eid);
    }
  }
  clearLightSetup(setup);
  for (let i = 0; i < lights.length; i++) {
    const eid = lights[i]!;
    if (!Light.enabled[eid]) continue;
    const position = Transformation.position[eid]!;
    const color = Light.color[eid]!;
    const attenuation = Light.attenuation[eid]!;
    const dx = position[0]! - camera[0]!;
    const dy = position[1]! - camera[1]!;
    const dz = position[2]! - camera[2]!;
    // Not Math.hypot, which allocates for its arguments on every call (V8); coordinates are within
    // ±1e20, so the squares stay far inside float64.
    const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
    // attFactor (lighting/model.ts) written out, and the influence handed over in a reused object:
    // V8 boxes a fractional number passed to or returned from a call it does not inline.
    offer.influence = Math.max(color[0]!, color[1]!, color[2]!) / ((attenuation[0]! * d + attenuation[1]!) * d + attenuation[2]!);
    offerLightBy(setup, eid, offer, position, color, attenuation);
  }
}

const offer: LightOffer = { influence: 0 };

/** The same rules as the entity API's checks, in numbers only (no messages built per frame). */
function isUploadable(position: ArrayLike<number>, color: ArrayLike<number>, attenuation: ArrayLike<number>): boolean {
  for (let k = 0; k < 3; k++) {
    // Written so that NaN fails every test.
    if (!(Math.abs(position[k]!) <= MAX_COORDINATE)) return false;
    if (!(color[k]! >= 0 && color[k]! <= MAX_COLOR)) return false;
  }
  return isAttenuationSafe(attenuation);
}

function throwLightError(world: GhostlightWorld, eid: number): never {
  const { Light, Transformation, Name } = world.components;
  const where = `Light of ${describeEntity(eid, Name[eid])}`;
  checkPosition(where, 'Transformation.position', Transformation.position[eid]);
  checkColor(where, 'color', Light.color[eid]);
  checkAttenuation(where, Light.attenuation[eid]);
  throw new GhostlightInputError(`${where}: refused, but no single field could be named`);
}
