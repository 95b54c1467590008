// The seed's LightSetup resource: the scene's lights this frame, packed as the shaders read them.
// The seed uploaded all of it to every object, so a scene could hold no more than MAX_LIGHT_COUNT
// lights; here it holds up to SCENE_LIGHT_LIMIT and each draw gets the MAX_LIGHT_COUNT (or fewer)
// that reach its object most strongly (render/lightSelection.ts). When more lights are enabled than
// its capacity (SCENE_LIGHT_LIMIT, or a lower budget a scene sets), the ones that reach the camera
// most strongly are kept, and the rest are counted in `dropped` so a scene can tell it is over budget.

import { SCENE_LIGHT_LIMIT } from './limits.js';
import { GhostlightInputError } from '../core/errors.js';

export interface LightSetup {
  /** The seed's light_count: how many slots below hold a light this frame. */
  count: number;
  /**
   * light_position (float64, absolute: the draw uploads it relative to the camera), light_color,
   * light_attenuation: SCENE_LIGHT_LIMIT vec3s each.
   */
  readonly position: Float64Array;
  readonly color: Float32Array;
  readonly attenuation: Float32Array;
  /** The entity each slot came from. */
  readonly source: Int32Array;
  /** How strongly each slot's light reaches the camera (max colour / attFactor); the choice rule. */
  readonly influence: Float64Array;
  /** Enabled lights this frame that did not fit in `capacity`. */
  dropped: number;
  /**
   * The light budget: at most this many slots are filled (1 to SCENE_LIGHT_LIMIT). Change it with
   * setLightCapacity, which checks it; clearLightSetup keeps it.
   */
  readonly capacity: number;
}

export function createLightSetup(): LightSetup {
  return {
    count: 0,
    position: new Float64Array(SCENE_LIGHT_LIMIT * 3),
    color: new Float32Array(SCENE_LIGHT_LIMIT * 3),
    attenuation: new Float32Array(SCENE_LIGHT_LIMIT * 3),
    source: new Int32Array(SCENE_LIGHT_LIMIT).fill(-1),
    influence: new Float64Array(SCENE_LIGHT_LIMIT),
    dropped: 0,
    capacity: SCENE_LIGHT_LIMIT,
  };
}

/**
 * Sets the light budget. A setup already holding more lights keeps its strongest `capacity` and
 * counts the others in `dropped`, so count <= capacity holds between frames too (the instruments
 * read the setup then).
 */
export function setLightCapacity(setup: LightSetup, capacity: unknown): void {
  if (typeof capacity !== 'number' || !Number.isInteger(capacity) || capacity < 1 || capacity > SCENE_LIGHT_LIMIT) {
    const shown = typeof capacity === 'number' ? String(capacity) : JSON.stringify(capacity) ?? String(capacity);
    throw new GhostlightInputError(
      `setLightCapacity: capacity is ${shown}; expected a whole number of lights from 1 to ${SCENE_LIGHT_LIMIT} (SCENE_LIGHT_LIMIT)`,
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
  // Only the slots in use: a slot past count is never read, and offerLight writes a slot whole
  // before it counts it (so a scene of few lights does not clear the whole SCENE_LIGHT_LIMIT).
  const used = Math.max(setup.count, 0);
  setup.position.fill(0, 0, used * 3);
  setup.color.fill(0, 0, used * 3);
  setup.attenuation.fill(0, 0, used * 3);
  setup.source.fill(-1, 0, used);
  setup.influence.fill(0, 0, used);
  setup.count = 0;
  setup.dropped = 0;
}

// Element by element: typed-array copyWithin costs more than these few numbers, and a scene of a
// few hundred lights shifts slots tens of thousands of times a frame while sorting them in.
function copySlot(setup: LightSetup, from: number, to: number): void {
  const { position, color, attenuation } = setup;
  for (let k = 0; k < 3; k++) {
    position[to * 3 + k] = position[from * 3 + k]!;
    color[to * 3 + k] = color[from * 3 + k]!;
    attenuation[to * 3 + k] = attenuation[from * 3 + k]!;
  }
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
  oneOffer.influence = influence;
  return offerLightBy(setup, source, oneOffer, position, color, attenuation);
}

/** How strongly an offered light reaches the camera, as a field: see offerLightBy. */
export interface LightOffer {
  influence: number;
}

const oneOffer: LightOffer = { influence: 0 };

/**
 * offerLight with the influence passed in an object: the frame loop's way. V8 boxes a fractional
 * number passed to a call it does not inline (16 bytes on the heap each time), while a number
 * field of a reused object is written in place.
 */
export function offerLightBy(
  setup: LightSetup,
  source: number,
  offer: LightOffer,
  position: ArrayLike<number>,
  color: ArrayLike<number>,
  attenuation: ArrayLike<number>,
): boolean {
  const influence = offer.influence;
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
