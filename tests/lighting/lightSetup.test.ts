// Holds src/lighting/lightSetup.ts (the seed's LightSetup: the scene's lights each frame) to its packing, ordering and budget rules.
// The ordering and budget rules are the same at any capacity; most cases use a setup of eight (EIGHT)
// to keep the arrays short enough to write out.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { clearLightSetup, createLightSetup, offerLight, setLightCapacity, type LightSetup } from '../../src/lighting/lightSetup';
import { GhostlightInputError } from '../../src/core/errors';
import { SCENE_LIGHT_LIMIT } from '../../src/lighting/limits';

const EIGHT = 8;

/** A setup of capacity EIGHT. */
function eightLightSetup(): LightSetup {
  const setup = createLightSetup();
  setLightCapacity(setup, EIGHT);
  return setup;
}

/** A light whose vec3s are all derived from its id, exactly representable in float32. */
function lightOf(id: number): { position: number[]; color: number[]; attenuation: number[] } {
  return {
    position: [id, id + 0.5, -id],
    color: [id / 4, 1, id * 2],
    attenuation: [id / 8, 0, 1],
  };
}

function offer(setup: LightSetup, id: number, influence: number): boolean {
  const l = lightOf(id);
  return offerLight(setup, id, influence, l.position, l.color, l.attenuation);
}

/** The slot's vec3 out of a packed array. */
function slot(array: Float32Array | Float64Array, index: number): number[] {
  return Array.from(array.subarray(index * 3, index * 3 + 3));
}

/** Every filled slot i holds exactly the light its source id names. */
function expectSlotsMatchSources(setup: LightSetup): void {
  for (let i = 0; i < setup.count; i++) {
    const id = setup.source[i]!;
    const l = lightOf(id);
    expect(slot(setup.position, i)).toEqual(l.position);
    expect(slot(setup.color, i)).toEqual(l.color);
    expect(slot(setup.attenuation, i)).toEqual(l.attenuation);
  }
}

/** The first EIGHT slots' sources. */
function sources(setup: LightSetup): number[] {
  return Array.from(setup.source.subarray(0, EIGHT));
}

describe('createLightSetup', () => {
  it('starts empty: count 0, dropped 0, SCENE_LIGHT_LIMIT slots, sources -1', () => {
    const setup = createLightSetup();
    expect(SCENE_LIGHT_LIMIT).toBe(256);
    expect(setup.count).toBe(0);
    expect(setup.dropped).toBe(0);
    expect(setup.position).toHaveLength(768);
    expect(setup.color).toHaveLength(768);
    expect(setup.attenuation).toHaveLength(768);
    expect(setup.source).toHaveLength(256);
    expect(Array.from(setup.source).every((source) => source === -1)).toBe(true);
    expect(Array.from(setup.position).every((v) => v === 0)).toBe(true);
  });
});

describe('offerLight', () => {
  it('packs position, colour and attenuation into the slot\'s 3 floats, and the source id', () => {
    const setup = eightLightSetup();
    expect(offerLight(setup, 42, 1, [1.5, -2, 3], [0.6, 0.3, 1.2], [0.1, 0, 1])).toBe(true);
    expect(setup.count).toBe(1);
    expect(setup.source[0]).toBe(42);
    expect(slot(setup.position, 0)).toEqual([1.5, -2, 3]);
    // Float32 storage: 0.6 etc. are the nearest float32s.
    expect(slot(setup.color, 0)).toEqual([Math.fround(0.6), Math.fround(0.3), Math.fround(1.2)]);
    expect(slot(setup.attenuation, 0)).toEqual([Math.fround(0.1), 0, 1]);
    // The rest stays untouched.
    expect(Array.from(setup.position.subarray(3)).every((v) => v === 0)).toBe(true);
    expect(sources(setup).slice(1)).toEqual([-1, -1, -1, -1, -1, -1, -1]);
  });

  it('keeps slots sorted by influence, strongest first, moving each light\'s data with it', () => {
    const setup = eightLightSetup();
    // offered: id 1 (0.5), id 2 (2), id 3 (1), id 4 (0.1), id 5 (3)
    offer(setup, 1, 0.5);
    offer(setup, 2, 2);
    offer(setup, 3, 1);
    offer(setup, 4, 0.1);
    offer(setup, 5, 3);
    expect(setup.count).toBe(5);
    expect(sources(setup)).toEqual([5, 2, 3, 1, 4, -1, -1, -1]);
    expect(Array.from(setup.influence.subarray(0, 5))).toEqual([3, 2, 1, 0.5, 0.1]);
    expect(setup.dropped).toBe(0);
    expectSlotsMatchSources(setup);
  });

  it('ties keep the order of offering', () => {
    const setup = eightLightSetup();
    offer(setup, 10, 1);
    offer(setup, 11, 2);
    offer(setup, 12, 1);
    offer(setup, 13, 2);
    offer(setup, 14, 1);
    expect(sources(setup).slice(0, 5)).toEqual([11, 13, 10, 12, 14]);
    expectSlotsMatchSources(setup);
  });

  it('once EIGHT are in, a weaker light is refused and counted in dropped', () => {
    const setup = eightLightSetup();
    for (let id = 1; id <= 8; id++) expect(offer(setup, id, 10 - id)).toBe(true); // 9, 8, ..., 2
    expect(setup.count).toBe(8);
    expect(setup.dropped).toBe(0);
    const before = sources(setup);
    expect(before).toEqual([1, 2, 3, 4, 5, 6, 7, 8]);

    expect(offer(setup, 99, 1)).toBe(false); // weaker than the weakest (2)
    expect(setup.dropped).toBe(1);
    // A tie with the weakest does not displace it either (earlier offers win ties).
    expect(offer(setup, 98, 2)).toBe(false);
    expect(setup.dropped).toBe(2);
    expect(setup.count).toBe(8);
    expect(sources(setup)).toEqual(before);
    expectSlotsMatchSources(setup);
  });

  it('a stronger light displaces the weakest, which is counted in dropped', () => {
    const setup = eightLightSetup();
    for (let id = 1; id <= 8; id++) offer(setup, id, 10 - id); // influences 9..2
    expect(offer(setup, 50, 5.5)).toBe(true);
    expect(setup.count).toBe(8);
    expect(setup.dropped).toBe(1);
    // 5.5 goes between 6 (id 4) and 5 (id 5); id 8 (influence 2) falls off the end.
    expect(sources(setup)).toEqual([1, 2, 3, 4, 50, 5, 6, 7]);
    expect(Array.from(setup.influence.subarray(0, EIGHT))).toEqual([9, 8, 7, 6, 5.5, 5, 4, 3]);
    expectSlotsMatchSources(setup);

    expect(offer(setup, 60, 100)).toBe(true); // new strongest
    expect(setup.dropped).toBe(2);
    expect(sources(setup)).toEqual([60, 1, 2, 3, 4, 50, 5, 6]);
    expectSlotsMatchSources(setup);
  });

  it('property: the kept lights are the strongest offered, sorted, ties in offering order; dropped counts the rest', () => {
    fc.assert(
      fc.property(fc.array(fc.integer({ min: 0, max: 6 }), { maxLength: 30 }), (influences) => {
        const setup = eightLightSetup();
        influences.forEach((influence, id) => offer(setup, id, influence));
        // Independent model: stable sort by influence descending, keep the first eight.
        const expected = influences
          .map((influence, id) => ({ influence, id }))
          .sort((a, b) => b.influence - a.influence || a.id - b.id)
          .slice(0, EIGHT);
        expect(setup.count).toBe(expected.length);
        expect(setup.dropped).toBe(influences.length - expected.length);
        expect(sources(setup).slice(0, setup.count)).toEqual(expected.map((e) => e.id));
        expect(Array.from(setup.influence.subarray(0, setup.count))).toEqual(expected.map((e) => e.influence));
        expect(sources(setup).slice(setup.count)).toEqual(new Array(EIGHT - setup.count).fill(-1));
        expectSlotsMatchSources(setup);
      }),
      { numRuns: 500 },
    );
  });
});

describe('clearLightSetup', () => {
  it('resets count, dropped, the packed arrays and the sources (-1)', () => {
    const setup = eightLightSetup();
    for (let id = 1; id <= 10; id++) offer(setup, id, id);
    expect(setup.count).toBe(8);
    expect(setup.dropped).toBe(2);

    clearLightSetup(setup);
    expect(setup.count).toBe(0);
    expect(setup.dropped).toBe(0);
    for (const array of [setup.position, setup.color, setup.attenuation, setup.influence]) {
      // Every slot, not only the eight in use.
      expect(Array.from(array).every((v) => v === 0)).toBe(true);
    }
    expect(sources(setup)).toEqual([-1, -1, -1, -1, -1, -1, -1, -1]);

    // Usable again: the next frame starts from slot 0.
    expect(offer(setup, 3, 0.25)).toBe(true);
    expect(setup.count).toBe(1);
    expect(setup.source[0]).toBe(3);
    expectSlotsMatchSources(setup);
  });
});

describe('light budget (capacity)', () => {
  it('defaults to SCENE_LIGHT_LIMIT and survives clearLightSetup', () => {
    const setup = createLightSetup();
    expect(setup.capacity).toBe(SCENE_LIGHT_LIMIT);
    setLightCapacity(setup, 3);
    clearLightSetup(setup);
    expect(setup.capacity).toBe(3);
  });

  for (let capacity = 1; capacity <= EIGHT; capacity++) {
    it(`capacity ${capacity}: keeps exactly the ${capacity} strongest of 12, strongest first, and drops the rest`, () => {
      const setup = eightLightSetup();
      setLightCapacity(setup, capacity);
      // Influences in a scrambled order, all distinct: 7, 2, 11, 0, 5, 9, 1, 10, 4, 8, 3, 6.
      const influences = [7, 2, 11, 0, 5, 9, 1, 10, 4, 8, 3, 6];
      influences.forEach((influence, id) => offer(setup, id, influence));
      const expected = influences
        .map((influence, id) => ({ influence, id }))
        .sort((a, b) => b.influence - a.influence)
        .slice(0, capacity);
      expect(setup.count).toBe(capacity);
      expect(setup.dropped).toBe(influences.length - capacity);
      expect(sources(setup).slice(0, capacity)).toEqual(expected.map((e) => e.id));
      expect(Array.from(setup.influence.subarray(0, capacity))).toEqual(expected.map((e) => e.influence));
      // Nothing is written past the budget.
      expect(sources(setup).slice(capacity)).toEqual(new Array(EIGHT - capacity).fill(-1));
      expect(Array.from(setup.color.subarray(capacity * 3)).every((v) => v === 0)).toBe(true);
      expectSlotsMatchSources(setup);
    });
  }

  it('property: for any capacity, the kept lights are the strongest offered, ties in offering order', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: EIGHT }),
        fc.array(fc.integer({ min: 0, max: 6 }), { maxLength: 20 }),
        (capacity, influences) => {
          const setup = eightLightSetup();
          setLightCapacity(setup, capacity);
          influences.forEach((influence, id) => expect(offer(setup, id, influence)).toBe(
            // Whether it fits now: fewer than `capacity` earlier lights are at least as strong.
            influences.slice(0, id).filter((earlier) => earlier >= influence).length < capacity,
          ));
          const expected = influences
            .map((influence, id) => ({ influence, id }))
            .sort((a, b) => b.influence - a.influence || a.id - b.id)
            .slice(0, capacity);
          expect(setup.count).toBe(expected.length);
          expect(setup.dropped).toBe(influences.length - expected.length);
          expect(sources(setup).slice(0, setup.count)).toEqual(expected.map((e) => e.id));
          expect(sources(setup).slice(setup.count)).toEqual(new Array(EIGHT - setup.count).fill(-1));
          expectSlotsMatchSources(setup);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('lowering the capacity of a full setup keeps its strongest and counts the others as dropped', () => {
    const setup = eightLightSetup();
    for (let id = 1; id <= 10; id++) offer(setup, id, id); // keeps 10..3, drops 2
    expect(setup.dropped).toBe(2);
    setLightCapacity(setup, 3);
    expect(setup.count).toBe(3);
    expect(setup.dropped).toBe(7);
    expect(sources(setup)).toEqual([10, 9, 8, -1, -1, -1, -1, -1]);
    expect(Array.from(setup.position.subarray(9)).every((v) => v === 0)).toBe(true);
    expectSlotsMatchSources(setup);
    // Raising it again takes effect from the next offers (the next frame refills).
    setLightCapacity(setup, EIGHT);
    expect(offer(setup, 11, 0.5)).toBe(true);
    expect(sources(setup).slice(0, 4)).toEqual([10, 9, 8, 11]);
  });

  it.each([
    [0, 'capacity is 0'],
    [257, 'capacity is 257'],
    [-1, 'capacity is -1'],
    [2.5, 'capacity is 2.5'],
    [Number.NaN, 'capacity is NaN'],
    [Number.POSITIVE_INFINITY, 'capacity is Infinity'],
    ['4', 'capacity is "4"'],
    [undefined, 'capacity is undefined'],
    [null, 'capacity is null'],
  ])('refuses capacity %s with the value and the expected range, leaving the setup unchanged', (bad, shown) => {
    const setup = eightLightSetup();
    setLightCapacity(setup, 5);
    offer(setup, 1, 1);
    const call = (): void => setLightCapacity(setup, bad);
    expect(call).toThrow(GhostlightInputError);
    expect(call).toThrow(`setLightCapacity: ${shown}; expected a whole number of lights from 1 to 256 (SCENE_LIGHT_LIMIT)`);
    expect(setup.capacity).toBe(5);
    expect(setup.count).toBe(1);
  });
});
