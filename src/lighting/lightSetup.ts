// The seed's LightSetup resource: the lights uploaded this frame, packed as the shaders read them.
// When more lights are enabled than its capacity (MAX_LIGHT_COUNT, or a lower light budget chosen
// for speed: each evaluated light costs a full pass of the loop per fragment), the ones that reach
// the camera most strongly are kept, and the rest are counted in `dropped` so a scene can tell it
// is over budget.

import { MAX_LIGHT_COUNT } from './limits';
import { GhostlightInputError } from './validate';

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
  /** Enabled lights this frame that did not fit in `capacity`. */
  dropped: number;
  /**
   * The light budget: at most this many slots are filled (1 to MAX_LIGHT_COUNT). Change it with
   * setLightCapacity, which checks it; clearLightSetup keeps it.
   */
  readonly capacity: number;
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
    capacity: MAX_LIGHT_COUNT,
  };
}

/**
 * Sets the light budget. A setup already holding more lights keeps its strongest `capacity` and
 * counts the others in `dropped`, so count <= capacity holds between frames too (the instruments
 * read the setup then).
 */
export function setLightCapacity(setup: LightSetup, capacity: unknown): void {
  if (typeof capacity !== 'number' || !Number.isInteger(capacity) || capacity < 1 || capacity > MAX_LIGHT_COUNT) {
    const shown = typeof capacity === 'number' ? String(capacity) : JSON.stringify(capacity) ?? String(capacity);
    throw new GhostlightInputError(
      `setLightCapacity: capacity is ${shown}; expected a whole number of lights from 1 to ${MAX_LIGHT_COUNT} (MAX_LIGHT_COUNT)`,
    );
  }
  (setup as { capacity: number }).capacity = capacity;
  if (setup.count <= capacity) return;
  setup.dropped += setup.count - capacity;
  for (let slot = capacity; slot < setup.count; slot++) clearSlot(setup, slot);
  setup.count = capacity;
}

function clearSlot(setup: LightSetup, slot: number): void {
  setup.position.fill(0, slot * 3, slot * 3 + 3);
  setup.color.fill(0, slot * 3, slot * 3 + 3);
  setup.attenuation.fill(0, slot * 3, slot * 3 + 3);
  setup.source[slot] = -1;
  setup.influence[slot] = 0;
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
 * offering, so the choice is deterministic. Once `capacity` slots are full, a stronger light
 * pushes the weakest out (counted in `dropped`). Returns false when the light did not fit.
 */
export function offerLight(
  setup: LightSetup,
  source: number,
  influence: number,
  position: ArrayLike<number>,
  color: ArrayLike<number>,
  attenuation: ArrayLike<number>,
): boolean {
  const capacity = setup.capacity;
  let slot = setup.count;
  while (slot > 0 && setup.influence[slot - 1]! < influence) slot--;
  if (slot >= capacity) {
    setup.dropped++;
    return false;
  }
  if (setup.count === capacity) setup.dropped++;
  const last = Math.min(setup.count, capacity - 1);
  for (let i = last; i > slot; i--) copySlot(setup, i - 1, i);
  for (let k = 0; k < 3; k++) {
    setup.position[slot * 3 + k] = position[k]!;
    setup.color[slot * 3 + k] = color[k]!;
    setup.attenuation[slot * 3 + k] = attenuation[k]!;
  }
  setup.source[slot] = source;
  setup.influence[slot] = influence;
  setup.count = Math.min(setup.count + 1, capacity);
  return true;
}
