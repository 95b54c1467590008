// Per-object light selection: which uploaded lights an object evaluates under a light budget and a
// cut-off, judged by the most each can add on the object's bounding sphere.

import { describe, expect, it } from 'vitest';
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
    expect(selection.mask).toBe(0b111);
  });

  it('keeps the strongest lights within the budget, listed in slot order', () => {
    // Strengths at the origin: 1/2, 4/5, 9/10, 0.5/17: the middle two and the third are strongest.
    const setup = setupWithLights([1, 4, 9, 0.5]);
    const selection = selectLights(setup, ORIGIN, 0, 2, 0, createLightSelection());
    // 4/5 = 0.8 and 9/10 = 0.9 beat 1/2 and 0.5/17.
    expect(selection.count).toBe(2);
    expect(Array.from(selection.indices.slice(0, 2))).toEqual([1, 2]);
    expect(selection.mask).toBe(0b0110);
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
    expect(selection).toMatchObject({ count: 0, mask: 0 });
  });
});
