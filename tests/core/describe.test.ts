// The one value describer every error message uses: exact for the values a caller means to pass,
// short and safe for any other (never throwing, never running the value's own code).

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { describeThrown, describeValue, MAX_DESCRIBED_LENGTH, MAX_QUOTED_CHARACTERS, quoteText } from '../../src/core/describe';

describe('describeValue', () => {
  it('shows numbers, strings, arrays and typed arrays exactly, and other things by their kind', () => {
    const cycle: Record<string, unknown> = {};
    cycle.self = cycle;
    const cyclicArray: unknown[] = [];
    cyclicArray.push(cyclicArray);
    const cases: Array<[unknown, string]> = [
      [NaN, 'NaN'], [-Infinity, '-Infinity'], [-0, '-0'], [0, '0'], [1e-7, '1e-7'], ['1', '"1"'], [true, 'true'], [undefined, 'undefined'], [null, 'null'],
      [5n, '5n (a BigInt)'], [10n ** 400n, 'a BigInt of 401 digits'], [Symbol('s'), 'a symbol ("s")'], [() => 1, 'a function'],
      [[1, NaN, 3], '[1,NaN,3]'], [[], '[]'], [[480, 320], '[480,320]'],
      // eslint-disable-next-line no-sparse-arrays
      [[1, , 3], '[1,<empty>,3]'], [new Float32Array([0.5, 2]), 'Float32Array [0.5,2]'], [[[1, 2], { x: 1 }], '[an array,an object]'],
      [{ x: 1 }, 'an object'], [cycle, 'an object'], [cyclicArray, '[an array]'], [Object.create(null), 'an object'],
      [new Array(10).fill(0), '[0,0,0,0,0,0,0,0,... (10 in all)]'],
    ];
    for (const [value, shown] of cases) expect(describeValue(value), String(shown)).toBe(shown);
  });

  it('runs none of the value\'s own code: no getter, toString, valueOf, toJSON or Proxy trap that throws escapes', () => {
    const called: string[] = [];
    const getterArray = [1, 2];
    Object.defineProperty(getterArray, 0, { get: () => called.push('getter') });
    expect(describeValue(getterArray)).toBe('[a getter,2]');
    expect(describeValue({ toString: () => called.push('toString'), valueOf: () => called.push('valueOf'), toJSON: () => called.push('toJSON') })).toBe('an object');
    expect(called).toEqual([]);
    const trap = new Proxy({}, { get: () => { throw new Error('called'); }, getPrototypeOf: () => { throw new Error('called'); } });
    expect(describeValue(trap)).toBe('an object');
    const arrayTrap = new Proxy([1], { get: () => { throw new Error('called'); }, getOwnPropertyDescriptor: () => { throw new Error('called'); } });
    expect(describeValue(arrayTrap)).toBe('an array');
    const revocable = Proxy.revocable([], {});
    revocable.revoke();
    expect(describeValue(revocable.proxy)).toBe('a revoked Proxy');
  });

  it('never grows with the value: long strings, long arrays and arrays of long strings stay within the bound', () => {
    expect(describeValue('x'.repeat(1_000_000))).toBe(`"${'x'.repeat(MAX_QUOTED_CHARACTERS)}…" (1000000 characters)`);
    const longStrings = describeValue(Array.from({ length: 20 }, () => 'y'.repeat(100)));
    expect(longStrings.length).toBeLessThanOrEqual(MAX_DESCRIBED_LENGTH);
    expect(longStrings).toContain('(20 in all)');
    fc.assert(
      fc.property(
        fc.oneof(
          fc.anything({ withBigInt: true, withBoxedValues: true, withDate: true, withMap: true, withSet: true, withNullPrototype: true, withObjectString: true, withSparseArray: true, withTypedArray: true }),
          fc.array(fc.string({ maxLength: 300 }), { maxLength: 50 }),
          fc.string().map((text) => Symbol(text)),
        ),
        (value) => {
          const shown = describeValue(value);
          expect(typeof shown).toBe('string');
          expect(shown.length).toBeLessThanOrEqual(MAX_DESCRIBED_LENGTH);
        },
      ),
      { numRuns: 2000 },
    );
  });
});

describe('quoteText and describeThrown', () => {
  it('quotes invisible characters as escapes and cuts at MAX_QUOTED_CHARACTERS', () => {
    expect(quoteText('a\u200bb')).toBe('"a\\u200bb"');
    expect(quoteText('line\nbreak')).toBe('"line\\nbreak"');
    expect(quoteText('z'.repeat(41))).toBe(`"${'z'.repeat(40)}…" (41 characters)`);
  });

  it('names what was thrown without rethrowing, whatever it was', () => {
    expect(describeThrown(new TypeError('no'))).toBe('TypeError: "no"');
    expect(describeThrown(Symbol('boom'))).toBe('a symbol ("boom")');
    expect(describeThrown(new Proxy({}, { getPrototypeOf: () => { throw new Error('again'); } }))).toBe('an object');
  });
});
