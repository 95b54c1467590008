// The frame's distinct light selections, packed once each into the Lights block's layout: the same
// selection always finds the same set, and a set's bytes are its lights, in slot order, as std140
// lays out three vec4 arrays of its count.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MAX_LIGHT_COUNT } from '../../src/lighting/limits';
import { createLightSetup, offerLight } from '../../src/lighting/lightSetup';
import { createLightSelection } from '../../src/render/lightSelection';
import { createLightSets, lightSetOf, resetLightSets } from '../../src/render/lightSets';

const ALIGNMENT = 256;
/** What createLightSets asks of GL. */
const fakeGl = { UNIFORM_BUFFER_OFFSET_ALIGNMENT: 0x8a34, createBuffer: () => ({}), getParameter: () => ALIGNMENT } as unknown as WebGL2RenderingContext;

const setup = createLightSetup();
for (let i = 0; i < 40; i++) offerLight(setup, i + 1, -i, [i, 2 * i, -i], [i / 40, 1, 0.5], [0.1 * i, 0, 1]);
// Far from the origin: each light goes up relative to it, so packing must subtract it in float64.
const CAMERA = [1e7 + 0.3, -2.5, 3.25e6 + 0.125] as const;

const selectionArbitrary = fc.uniqueArray(fc.integer({ min: 0, max: 39 }), { maxLength: MAX_LIGHT_COUNT }).map((slots) => slots.sort((a, b) => a - b));

function selectionOf(slots: readonly number[]) {
  const selection = createLightSelection();
  selection.count = slots.length;
  selection.indices.fill(0);
  selection.indices.set(slots);
  selection.leading = slots.every((slot, i) => slot === i);
  return selection;
}

describe('light sets', () => {
  it('give equal selections one set and different ones different sets, each packed as the Lights block', () => {
    const sets = createLightSets(fakeGl);
    fc.assert(
      fc.property(fc.array(selectionArbitrary, { maxLength: 60 }), (selections) => {
        resetLightSets(sets);
        const idOf = new Map<string, number>();
        for (const slots of selections) {
          const id = lightSetOf(sets, selectionOf(slots), setup, CAMERA);
          const key = slots.join(',');
          if (!idOf.has(key)) idOf.set(key, id);
          expect(id, key).toBe(idOf.get(key));
        }
        expect(sets.count).toBe(idOf.size);
        expect(new Set(idOf.values()).size).toBe(idOf.size);
        for (const [key, id] of idOf) {
          const slots = key === '' ? [] : key.split(',').map(Number);
          const offset = sets.byteOffset[id]!;
          expect(offset % ALIGNMENT).toBe(0);
          const count = slots.length;
          const at = offset / 4;
          slots.forEach((slot, i) => {
            for (let k = 0; k < 3; k++) {
              // Relative to the camera, subtracted in float64 before the float32 store.
              expect(sets.data[at + i * 4 + k]).toBe(Math.fround(setup.position[slot * 3 + k]! - CAMERA[k]!));
              expect(sets.data[at + (count + i) * 4 + k]).toBe(setup.color[slot * 3 + k]);
              expect(sets.data[at + (2 * count + i) * 4 + k]).toBe(setup.attenuation[slot * 3 + k]);
            }
          });
        }
      }),
      { numRuns: 200 },
    );
  });

  it('do not overlap, and hold more sets than they started with', () => {
    const sets = createLightSets(fakeGl);
    const ids = Array.from({ length: 40 }, (_, slot) => lightSetOf(sets, selectionOf([slot]), setup, CAMERA));
    expect(new Set(ids).size).toBe(40);
    const offsets = ids.map((id) => sets.byteOffset[id]!);
    offsets.slice(1).forEach((offset, i) => expect(offset - offsets[i]!).toBeGreaterThanOrEqual(48));
    // Found again after the tables grew.
    expect(lightSetOf(sets, selectionOf([3]), setup, CAMERA)).toBe(ids[3]);
  });
});
