// The seeded random generator (mulberry32): the same seed gives the same sequence on every machine.

export interface RandomGenerator {
  /** The next number in [0, 1). */
  next(): number;
  /** A number in [min, max). */
  range(min: number, max: number): number;
  /** A whole number in [0, count). */
  integer(count: number): number;
  /** The seed it was created with. */
  readonly seed: number;
}

export function createRandom(seed: number): RandomGenerator {
  if (!Number.isInteger(seed) || seed < 0 || seed > 0xffffffff) {
    throw new RangeError(`random seed is ${seed}; expected a whole number from 0 to ${0xffffffff}`);
  }
  // In a typed array, not a closure variable: a number that is no small integer (most uint32
  // states) is boxed on the heap each time it is stored in a variable a closure shares, while an
  // element store writes in place, and wraps to uint32 by itself.
  const state = new Uint32Array([seed]);
  const next = (): number => {
    state[0] = state[0]! + 0x6d2b79f5;
    let t = state[0]!;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  return {
    seed,
    next,
    range: (min, max) => min + (max - min) * next(),
    integer: (count) => Math.floor(next() * count),
  };
}
