// Which of the scene's lights each object evaluates: at most MAX_LIGHT_COUNT (or the quality's
// lower light budget) of the LightSetup's up to SCENE_LIGHT_LIMIT. A light is judged by the most it
// can add anywhere on the object: its brightest channel over attFactor at the object's nearest
// point (its bounding sphere's), the same measure the LightSetup uses at the camera. The strongest
// `budget` lights at or above the cut-off are kept and listed in slot order (so the shader sums
// them in the order the full set would). A light whose strength is under the cut-off has passed
// its reach, where 1/attFactor times its brightest channel drops under the threshold: past that it
// costs the object nothing on the GPU.

import type { LightSetup } from '../lighting/lightSetup.js';
import { MAX_LIGHT_COUNT, SCENE_LIGHT_LIMIT } from '../lighting/limits.js';

export interface LightSelection {
  /** How many lights the object evaluates: the light count of the program it draws with. */
  count: number;
  /** The LightSetup slots it evaluates, ascending; entries past `count` are 0. */
  readonly indices: Int32Array;
  /** Whether the selection is the first `count` slots in order (every light of a small scene). */
  leading: boolean;
}

export function createLightSelection(): LightSelection {
  return { count: 0, indices: new Int32Array(MAX_LIGHT_COUNT), leading: true };
}

/** Every slot a draw can hold, in order: what the seed's light_index says when lights are packed. */
export const ALL_LIGHTS: Readonly<Int32Array> = Int32Array.from({ length: MAX_LIGHT_COUNT }, (_, slot) => slot);

export function sameSelection(a: LightSelection, b: LightSelection): boolean {
  if (a.count !== b.count) return false;
  for (let i = 0; i < a.count; i++) if (a.indices[i] !== b.indices[i]) return false;
  return true;
}

export function copySelection(from: LightSelection, to: LightSelection): void {
  to.count = from.count;
  to.indices.set(from.indices);
  to.leading = from.leading;
}

// Scratch for the strongest lights found so far, strongest first: a selection allocates nothing.
const keptSlot = new Int32Array(MAX_LIGHT_COUNT);
const keptStrength = new Float64Array(MAX_LIGHT_COUNT);

/**
 * The most light `slot` can add, per unit of material colour, to any point within `radius` of
 * `centre`. Zero distance (the light inside the sphere) gives attFactor(0) = z.
 */
export function lightStrengthAt(setup: LightSetup, slot: number, centre: ArrayLike<number>, radius: number): number {
  const p = setup.position;
  const dx = p[slot * 3]! - centre[0]!;
  const dy = p[slot * 3 + 1]! - centre[1]!;
  const dz = p[slot * 3 + 2]! - centre[2]!;
  // Not Math.hypot, which allocates for its arguments on every call (V8); coordinates are within
  // ±MAX_COORDINATE, so the squares stay far inside float64.
  const distance = Math.sqrt(dx * dx + dy * dy + dz * dz);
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
  const count = Math.min(setup.count, SCENE_LIGHT_LIMIT);
  const most = Math.min(budget, MAX_LIGHT_COUNT);
  if (count <= most && cutoff <= 0) {
    // Everything: the common case of a small scene, with no strength to compute.
    out.count = count;
    out.indices.set(ALL_LIGHTS);
    out.indices.fill(0, count);
    out.leading = true;
    return out;
  }
  // The strongest `most` at or above the cut-off, by insertion into a list of at most eight; a light
  // as strong as one already kept goes after it, so ties keep the earlier slot.
  let kept = 0;
  for (let slot = 0; slot < count; slot++) {
    const strength = lightStrengthAt(setup, slot, centre, radius);
    if (!(strength >= cutoff && strength > 0)) continue;
    if (kept === most && !(strength > keptStrength[kept - 1]!)) continue;
    let at = Math.min(kept, most - 1);
    while (at > 0 && keptStrength[at - 1]! < strength) {
      keptStrength[at] = keptStrength[at - 1]!;
      keptSlot[at] = keptSlot[at - 1]!;
      at--;
    }
    keptStrength[at] = strength;
    keptSlot[at] = slot;
    if (kept < most) kept++;
  }
  // Slot order, by insertion (at most eight).
  out.count = kept;
  let leading = true;
  for (let i = 0; i < kept; i++) {
    const slot = keptSlot[i]!;
    let at = i;
    while (at > 0 && out.indices[at - 1]! > slot) {
      out.indices[at] = out.indices[at - 1]!;
      at--;
    }
    out.indices[at] = slot;
  }
  for (let i = 0; i < kept; i++) if (out.indices[i] !== i) leading = false;
  out.indices.fill(0, kept);
  out.leading = leading;
  return out;
}
