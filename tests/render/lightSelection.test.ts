// Per-object light selection: which uploaded lights an object evaluates under a light budget and a
// cut-off, judged by the most each can add on the object's bounding sphere.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MAX_LIGHT_COUNT } from '../../src/lighting/limits';
import { createLightSetup, offerLight } from '../../src/lighting/lightSetup';
import { createLightSelection, lightStrengthAt, selectLights } from '../../src/render/lightSelection';

/** A setup with lights at x = 1, 2, 3, ... on the x axis, colour (c, c, c), attenuation (1, 0, 1). */
function setupWithLights(colors: number[]) {
  const setup = createLightSetup();
  colors.forEach((c, i) => offerLight(setup, i + 1, -i, [i + 1, 0, 0], [c, c, c], [1, 0, 1]));
  return setup;
}

const ORIGIN = [0, 0, 0];

describe('lightStrengthAt', () => {
  it('is the brightest channel over attFactor at the sphere\'s nearest point', () => {
    const setup = setupWithLights([1, 2]);
    // Light 1 at distance 2 from the origin; radius 0.5 → nearest point 1.5 away: 2 / (1.5² + 1).
    expect(lightStrengthAt(setup, 1, ORIGIN, 0.5)).toBeCloseTo(2 / (1.5 * 1.5 + 1), 12);
    // A light inside the sphere reaches it undimmed by distance: colour / z.
    expect(lightStrengthAt(setup, 0, ORIGIN, 5)).toBe(1);
  });
});

describe('selectLights', () => {
  it('selects every light, in slot order, with a full budget and no cut-off', () => {
    const setup = setupWithLights([1, 1, 1]);
    const selection = selectLights(setup, ORIGIN, 0, 8, 0, createLightSelection());
    expect(selection.count).toBe(3);
    expect(Array.from(selection.indices.slice(0, 3))).toEqual([0, 1, 2]);
    expect(selection.leading).toBe(true);
  });

  it('keeps the strongest lights within the budget, listed in slot order', () => {
    // Strengths at the origin: 1/2, 4/5, 9/10, 0.5/17: the middle two and the third are strongest.
    const setup = setupWithLights([1, 4, 9, 0.5]);
    const selection = selectLights(setup, ORIGIN, 0, 2, 0, createLightSelection());
    // 4/5 = 0.8 and 9/10 = 0.9 beat 1/2 and 0.5/17.
    expect(selection.count).toBe(2);
    expect(Array.from(selection.indices.slice(0, 2))).toEqual([1, 2]);
    expect(selection.leading).toBe(false);
    // Unused entries are zeroed, never stale.
    expect(Array.from(selection.indices.slice(2))).toEqual([0, 0, 0, 0, 0, 0]);
  });

  it('skips every light below the cut-off, whatever the budget', () => {
    const setup = setupWithLights([1, 4, 9, 0.5]);
    const selection = selectLights(setup, ORIGIN, 0, 8, 0.6, createLightSelection());
    expect(Array.from(selection.indices.slice(0, selection.count))).toEqual([1, 2]);
  });

  it('drops the later slot of two equally strong lights when over budget', () => {
    const setup = createLightSetup();
    offerLight(setup, 1, 1, [1, 0, 0], [1, 1, 1], [1, 0, 1]);
    offerLight(setup, 2, 1, [-1, 0, 0], [1, 1, 1], [1, 0, 1]);
    const selection = selectLights(setup, ORIGIN, 0, 1, 0, createLightSelection());
    expect(Array.from(selection.indices.slice(0, selection.count))).toEqual([0]);
  });

  it('selects nothing from an empty setup', () => {
    const selection = selectLights(createLightSetup(), ORIGIN, 1, 2, 0.1, createLightSelection());
    expect(selection).toMatchObject({ count: 0, leading: true });
  });

  it('takes at most MAX_LIGHT_COUNT of a scene of 64 lights, the strongest at the object', () => {
    // 64 lights of equal colour on the x axis at 1, 2, ..., 64: the nearest eight are strongest.
    const setup = setupWithLights(Array.from({ length: 64 }, () => 1));
    expect(setup.count).toBe(64);
    const selection = selectLights(setup, [10.2, 0, 0], 0, 8, 0, createLightSelection());
    // Nearest to x = 10.2: 10, 11, 9, 12, 8, 13, 7, 14 (slots 9, 10, 8, 11, 7, 12, 6, 13), in slot order.
    expect(Array.from(selection.indices.slice(0, selection.count))).toEqual([6, 7, 8, 9, 10, 11, 12, 13]);
    expect(selection.leading).toBe(false);
  });

  it('property: the kept lights are the strongest at or above the cut-off, in slot order, ties to the earlier slot', () => {
    fc.assert(
      fc.property(
        fc.array(fc.record({ x: fc.double({ min: -50, max: 50, noNaN: true }), brightness: fc.constantFrom(0, 0.5, 1, 2, 1, 1) }), { maxLength: 80 }),
        fc.integer({ min: 1, max: MAX_LIGHT_COUNT }),
        fc.constantFrom(0, 0.001, 0.01, 0.1),
        fc.double({ min: 0, max: 3, noNaN: true }),
        (lights, budget, cutoff, radius) => {
          const setup = createLightSetup();
          // Offered with falling influence so the slots keep the offering order.
          lights.forEach(({ x, brightness }, i) => offerLight(setup, i + 1, -i, [x, 0, 0], [brightness, brightness, brightness], [1, 0, 1]));
          const selection = selectLights(setup, ORIGIN, radius, budget, cutoff, createLightSelection());
          // Brute force: every slot's strength, sorted strongest first, ties by slot.
          const candidates = lights
            .map((_, slot) => ({ slot, strength: lightStrengthAt(setup, slot, ORIGIN, radius) }))
            .filter(({ strength }) => strength >= cutoff && strength > 0)
            .sort((a, b) => b.strength - a.strength || a.slot - b.slot);
          // A scene within the budget and no cut-off takes every light, without judging any.
          const expected = lights.length <= budget && cutoff <= 0
            ? lights.map((_, slot) => slot)
            : candidates.slice(0, budget).map(({ slot }) => slot).sort((a, b) => a - b);
          expect(Array.from(selection.indices.slice(0, selection.count))).toEqual(expected);
          expect(Array.from(selection.indices.slice(selection.count)).every((index) => index === 0)).toBe(true);
          expect(selection.leading).toBe(expected.every((slot, i) => slot === i));
        },
      ),
      { numRuns: 300 },
    );
  });
});
