// Which of the frame's uploaded lights each object evaluates. With a light budget below the number
// of lights, or a cut-off, a light is judged by the most it can add anywhere on the object: its
// brightest channel over attFactor at the object's nearest point (its bounding sphere's), the
// same measure the LightSetup uses at the camera. The strongest `budget` lights at or above the
// cut-off are kept, in slot order (so the shader sums them in the order the full set would).

import type { LightSetup } from '../lighting/lightSetup';
import { MAX_LIGHT_COUNT } from '../lighting/limits';

export interface LightSelection {
  /** How many lights the object evaluates: the light_count it draws with. */
  count: number;
  /** The slots it evaluates, ascending: its light_index. */
  readonly indices: Int32Array;
  /** Bit i set when slot i is selected: one number to compare with what was uploaded last. */
  mask: number;
}

export function createLightSelection(): LightSelection {
  return { count: 0, indices: new Int32Array(MAX_LIGHT_COUNT), mask: 0 };
}

/** Every slot in order: what the frame's scene uniforms upload, and what a full budget selects. */
export const ALL_LIGHTS: Readonly<Int32Array> = Int32Array.from({ length: MAX_LIGHT_COUNT }, (_, slot) => slot);

export function allLightsMask(count: number): number {
  return (1 << count) - 1;
}

// Scratch for the strengths, so a selection allocates nothing.
const strength = new Float64Array(MAX_LIGHT_COUNT);

/**
 * The most light `slot` can add, per unit of material colour, to any point within `radius` of
 * `centre`. Zero distance (the light inside the sphere) gives attFactor(0) = z.
 */
export function lightStrengthAt(setup: LightSetup, slot: number, centre: ArrayLike<number>, radius: number): number {
  const p = setup.position;
  const distance = Math.hypot(p[slot * 3]! - centre[0]!, p[slot * 3 + 1]! - centre[1]!, p[slot * 3 + 2]! - centre[2]!);
  const c = setup.color;
  const brightest = Math.max(c[slot * 3]!, c[slot * 3 + 1]!, c[slot * 3 + 2]!);
  const a = setup.attenuation;
  const d = Math.max(0, distance - radius);
  // attFactor of lighting/model.ts, Horner form, read in place instead of through a copied vector.
  return brightest / ((a[slot * 3]! * d + a[slot * 3 + 1]!) * d + a[slot * 3 + 2]!);
}

export function selectLights(
  setup: LightSetup, centre: ArrayLike<number>, radius: number, budget: number, cutoff: number, out: LightSelection,
): LightSelection {
  const count = setup.count;
  if (budget >= count && cutoff <= 0) {
    // Everything: the common case, with no strength to compute.
    out.count = count;
    out.indices.set(ALL_LIGHTS);
    out.mask = allLightsMask(count);
    return out;
  }
  let mask = 0;
  let kept = 0;
  for (let slot = 0; slot < count; slot++) {
    strength[slot] = lightStrengthAt(setup, slot, centre, radius);
    if (strength[slot]! >= cutoff && strength[slot]! > 0) {
      mask |= 1 << slot;
      kept++;
    }
  }
  // Over budget: drop the weakest kept light until it fits (ties drop the later slot).
  while (kept > budget) {
    let weakest = -1;
    for (let slot = 0; slot < count; slot++) {
      if ((mask & (1 << slot)) !== 0 && (weakest < 0 || strength[slot]! <= strength[weakest]!)) weakest = slot;
    }
    mask &= ~(1 << weakest);
    kept--;
  }
  out.count = 0;
  for (let slot = 0; slot < count; slot++) if ((mask & (1 << slot)) !== 0) out.indices[out.count++] = slot;
  for (let i = out.count; i < MAX_LIGHT_COUNT; i++) out.indices[i] = 0;
  out.mask = mask;
  return out;
}
