// Checks the world's seeded random generator: the same seed gives the same (mulberry32) sequence everywhere, values stay in range, and bad seeds are refused.

import { describe, expect, it } from 'vitest';
import { createGhostlightWorld } from '../../src/ecs/world';
import { createRandom } from '../../src/core/random';

/** mulberry32 as published (Tommy Ettinger's algorithm, bryc's JavaScript), written out here independently. */
function referenceMulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function draw(next: () => number, count: number): number[] {
  return Array.from({ length: count }, () => next());
}

describe('createRandom', () => {
  it('gives the same sequence for the same seed', () => {
    for (const seed of [0, 1, 42, 0xffffffff]) {
      expect(draw(createRandom(seed).next, 1000)).toEqual(draw(createRandom(seed).next, 1000));
    }
  });

  it('is mulberry32, so the sequence is the same on every machine', () => {
    for (const seed of [0, 1, 7, 123456789, 0x80000000, 0xffffffff]) {
      expect(draw(createRandom(seed).next, 200)).toEqual(draw(referenceMulberry32(seed), 200));
    }
  });

  it('gives different sequences for different seeds', () => {
    const sequences = [0, 1, 2, 3, 1000, 0xffffffff].map((seed) => draw(createRandom(seed).next, 20).join(','));
    expect(new Set(sequences).size).toBe(sequences.length);
  });

  it('keeps next() in [0, 1), spread evenly', () => {
    const values = draw(createRandom(2024).next, 20000);
    for (const v of values) {
      expect(v).toBeGreaterThanOrEqual(0);
      expect(v).toBeLessThan(1);
    }
    const mean = values.reduce((a, b) => a + b, 0) / values.length;
    const variance = values.reduce((a, b) => a + (b - mean) ** 2, 0) / values.length;
    expect(mean).toBeCloseTo(0.5, 1);
    expect(variance).toBeCloseTo(1 / 12, 2);
    // Every tenth of the interval gets its share.
    const bins = new Array<number>(10).fill(0);
    for (const v of values) bins[Math.floor(v * 10)]!++;
    for (const count of bins) expect(Math.abs(count - 2000)).toBeLessThan(200);
  });

  it('keeps range(min, max) in [min, max) and integer(n) a whole number in [0, n), reaching every value', () => {
    const random = createRandom(5);
    for (let i = 0; i < 2000; i++) {
      const r = random.range(0.08, 0.45);
      expect(r).toBeGreaterThanOrEqual(0.08);
      expect(r).toBeLessThan(0.45);
    }
    const seen = new Set<number>();
    for (let i = 0; i < 600; i++) {
      const n = random.integer(6);
      expect(Number.isInteger(n)).toBe(true);
      expect(n).toBeGreaterThanOrEqual(0);
      expect(n).toBeLessThan(6);
      seen.add(n);
    }
    expect([...seen].sort()).toEqual([0, 1, 2, 3, 4, 5]);
  });

  it('remembers its seed', () => {
    expect(createRandom(31337).seed).toBe(31337);
  });

  it.each([-1, 1.5, Number.NaN, Number.POSITIVE_INFINITY, 2 ** 32, '7' as unknown as number, undefined as unknown as number])(
    'refuses the seed %s with a RangeError saying what would be right',
    (seed) => {
      expect(() => createRandom(seed)).toThrow(RangeError);
      expect(() => createRandom(seed)).toThrow(/whole number from 0 to 4294967295/);
    },
  );
});

describe('the world’s generator', () => {
  it('is seeded from the world options, and refuses a bad seed', () => {
    const a = createGhostlightWorld({ seed: 99 });
    const b = createGhostlightWorld({ seed: 99 });
    expect(a.random.seed).toBe(99);
    expect(draw(a.random.next, 50)).toEqual(draw(b.random.next, 50));
    expect(() => createGhostlightWorld({ seed: -5 })).toThrow(RangeError);
  });

  it('belongs to one world: drawing from one leaves another’s sequence alone', () => {
    const a = createGhostlightWorld({ seed: 3 });
    const b = createGhostlightWorld({ seed: 3 });
    draw(a.random.next, 17);
    expect(draw(b.random.next, 10)).toEqual(draw(createRandom(3).next, 10));
  });
});
