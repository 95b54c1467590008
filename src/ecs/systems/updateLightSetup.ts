// The seed's UpdateLightSetup: every frame, collect every enabled Light that has a Transformation
// into the LightSetup resource. Beyond its capacity (the light budget, at most MAX_LIGHT_COUNT) the
// lights that reach the camera most strongly are kept (see lighting/lightSetup.ts). Every light it
// meets was checked this frame by IsolateBadValues, which runs before it: one whose position,
// colour or attenuation went bad is isolated, and the lights query leaves it out.

import { clearLightSetup, offerLightBy, type LightOffer } from '../../lighting/lightSetup.js';
import type { GhostlightWorld } from '../world.js';

export function updateLightSetupSystem(world: GhostlightWorld): void {
  const { Light, Transformation } = world.components;
  const setup = world.lightSetup;
  const camera = world.view.cameraPosition;
  const lights = world.queries.lights();
  const { reduced, level } = world.ghostFlicker;
  clearLightSetup(setup);
  for (let i = 0; i < lights.length; i++) {
    const eid = lights[i]!;
    if (!Light.enabled[eid]) continue;
    const position = Transformation.position[eid]!;
    // A ghost light fading in or out (reduced flashing) shines at its level; any other at its colour.
    const dimmed = reduced ? level[eid] : undefined;
    const color = dimmed === undefined || dimmed === 1 ? Light.color[eid]! : scaleInto(scaledColor, Light.color[eid]!, dimmed);
    const attenuation = Light.attenuation[eid]!;
    const dx = position[0]! - camera[0]!;
    const dy = position[1]! - camera[1]!;
    const dz = position[2]! - camera[2]!;
    // Not Math.hypot, which allocates for its arguments on every call (V8); coordinates are within
    // ±MAX_COORDINATE, so the squares stay far inside float64.
    const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
    // attFactor (lighting/model.ts) written out, and the influence handed over in a reused object:
    // V8 boxes a fractional number passed to or returned from a call it does not inline.
    offer.influence = Math.max(color[0]!, color[1]!, color[2]!) / ((attenuation[0]! * d + attenuation[1]!) * d + attenuation[2]!);
    offerLightBy(setup, eid, offer, position, color, attenuation);
  }
}

const offer: LightOffer = { influence: 0 };
const scaledColor = new Float64Array(3);

function scaleInto(out: Float64Array, color: ArrayLike<number>, factor: number): Float64Array {
  out[0] = color[0]! * factor;
  out[1] = color[1]! * factor;
  out[2] = color[2]! * factor;
  return out;
}
