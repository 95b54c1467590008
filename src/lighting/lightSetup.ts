// The seed's LightSetup resource: the lights uploaded this frame, packed as the shaders read them.
// When more lights are enabled than MAX_LIGHT_COUNT, the ones that reach the camera most strongly
// are kept, and the rest are counted in `dropped` so a scene can tell it is over budget.

import { MAX_LIGHT_COUNT } from './limits';

export interface LightSetup {
  /** The seed's light_count: how many slots below hold a light this frame. */
  count: number;
  /** light_position, light_color, light_attenuation: MAX_LIGHT_COUNT vec3s each, as uploaded. */
  readonly position: Float32Array;
  readonly color: Float32Array;
  readonly attenuation: Float32Array;
  /** The entity each slot came from. */
  readonly source: Int32Array;
  /** How strongly each slot's light reaches the camera (max colour / attFactor); the choice rule. */
  readonly influence: Float64Array;
  /** Enabled lights this frame that did not fit in MAX_LIGHT_COUNT. */
  dropped: number;
}

export function createLightSetup(): LightSetup {
  return {
    count: 0,
    position: new Float32Array(MAX_LIGHT_COUNT * 3),
    color: new Float32Array(MAX_LIGHT_COUNT * 3),
    attenuation: new Float32Array(MAX_LIGHT_COUNT * 3),
    source: new Int32Array(MAX_LIGHT_COUNT).fill(-1),
    influence: new Float64Array(MAX_LIGHT_COUNT),
    dropped: 0,
  };
}

export function clearLightSetup(setup: LightSetup): void {
  setup.count = 0;
  setup.dropped = 0;
  setup.position.fill(0);
  setup.color.fill(0);
  setup.attenuation.fill(0);
  setup.source.fill(-1);
  setup.influence.fill(0);
}

function copySlot(setup: LightSetup, from: number, to: number): void {
  setup.position.copyWithin(to * 3, from * 3, from * 3 + 3);
  setup.color.copyWithin(to * 3, from * 3, from * 3 + 3);
  setup.attenuation.copyWithin(to * 3, from * 3, from * 3 + 3);
  setup.source[to] = setup.source[from]!;
  setup.influence[to] = setup.influence[from]!;
}

/**
 * Offers one light. Slots stay sorted by influence, strongest first, and ties keep the order of
 * offering, so the choice is deterministic. Returns false when the light did not fit.
 */
export function offerLight(
  setup: LightSetup,
  source: number,
  influence: number,
  position: ArrayLike<number>,
  color: ArrayLike<number>,
  attenuation: ArrayLike<number>,
): boolean {
  let slot = setup.count;
  while (slot > 0 && setup.influence[slot - 1]! < influence) slot--;
  if (slot >= MAX_LIGHT_COUNT) {
    setup.dropped++;
    return false;
  }
  if (setup.count === MAX_LIGHT_COUNT) setup.dropped++;
  const last = Math.min(setup.count, MAX_LIGHT_COUNT - 1);
  for (let i = last; i > slot; i--) copySlot(setup, i - 1, i);
  for (let k = 0; k < 3; k++) {
    setup.position[slot * 3 + k] = position[k]!;
    setup.color[slot * 3 + k] = color[k]!;
    setup.attenuation[slot * 3 + k] = attenuation[k]!;
  }
  setup.source[slot] = source;
  setup.influence[slot] = influence;
  setup.count = Math.min(setup.count + 1, MAX_LIGHT_COUNT);
  return true;
}
