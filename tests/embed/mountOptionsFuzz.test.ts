// Hostile mount options, fuzzed with fast-check: anything at all as the options or as any option's
// value (NaN, Infinity, -0, huge numbers, BigInts, symbols, megabyte strings, cyclic objects,
// getters that throw, Proxies, revoked Proxies, prototype-polluting keys). checkMountOptions
// either accepts them, and then returns a new object holding exactly what was given (checked
// against a reference written here from the option table of docs/embedding.md), or throws a
// GhostlightInputError naming the option and what it takes, in a short message; never anything
// else. resolveLevels the same for any level string.

import fc from 'fast-check';
import { afterEach, describe, expect, it } from 'vitest';
import { QUALITY_NAMES } from '../../src/settings/quality';
import { MAX_LEVEL_URL_LENGTH, checkMountOptions, resolveLevels } from '../../src/embed/options';
import type { GhostlightMountOptions } from '../../src/embed/api';
import { GhostlightInputError } from '../../src/core/errors';

const OPTION_NAMES = ['level', 'seed', 'quality', 'muted', 'controls', 'maxPixelRatio', 'deterministic', 'fixedStep', 'size', 'skipTitle', 'reduceFlashing', 'autofocus', 'label', 'loading', 'storage'] as const;
/** Longest message a refusal may have: a few lines, whatever was passed. */
const MAX_MESSAGE_LENGTH = 300;

const isBoolean = (value: unknown): boolean => typeof value === 'boolean';
const isPlainData = (value: unknown): value is Record<string, unknown> => typeof value === 'object' && value !== null && !Array.isArray(value);
const wholeIn = (min: number, max: number) => (value: unknown): boolean => typeof value === 'number' && Number.isInteger(value) && value >= min && value <= max;

/** The option table of docs/embedding.md, as predicates: what each option takes. */
const TAKES: Readonly<Record<(typeof OPTION_NAMES)[number], (value: unknown) => boolean>> = {
  level: (value) => typeof value === 'string',
  seed: wholeIn(0, 4294967295),
  quality: (value) => (QUALITY_NAMES as readonly unknown[]).includes(value),
  muted: isBoolean,
  controls: isBoolean,
  deterministic: isBoolean,
  skipTitle: isBoolean,
  reduceFlashing: isBoolean,
  autofocus: isBoolean,
  label: (value) => typeof value === 'string' && value.trim() !== '' && value.length <= 200,
  loading: (value) => value === 'eager' || value === 'lazy',
  maxPixelRatio: (value) => typeof value === 'number' && value >= 0.25 && value <= 8,
  fixedStep: (value) => typeof value === 'number' && value > 0 && value <= 1,
  size: (value) =>
    isPlainData(value) &&
    Object.keys(value).every((key) => key === 'width' || key === 'height') &&
    Object.hasOwn(value, 'width') && Object.hasOwn(value, 'height') &&
    wholeIn(1, 8192)(value.width) && wholeIn(1, 8192)(value.height),
  storage: (value) => value === null || (isPlainData(value) && typeof value.getItem === 'function' && typeof value.setItem === 'function'),
};

/**
 * For options made of plain data (no getters, no Proxies): what checkMountOptions must return, or
 * null when it must refuse.
 */
function reference(options: unknown): GhostlightMountOptions | null {
  if (options === undefined) return {};
  if (!isPlainData(options)) return null;
  if (!Object.keys(options).every((key) => (OPTION_NAMES as readonly string[]).includes(key))) return null;
  const expected: Record<string, unknown> = {};
  for (const name of OPTION_NAMES) {
    // Inherited options are refused, but Object.prototype's own names (none are options) are not theirs to give.
    if (!Object.hasOwn(options, name) && name in options && !Object.hasOwn(Object.prototype, name)) return null;
    if (!Object.hasOwn(options, name) || options[name] === undefined) continue;
    if (!TAKES[name](options[name])) return null;
    const value = options[name];
    expected[name] = name === 'size' ? { width: (value as { width: number }).width, height: (value as { height: number }).height } : value;
  }
  return expected;
}

type Outcome = { accepted: GhostlightMountOptions } | { refused: string };

/** Checks, and holds a refusal to the house rules: a GhostlightInputError, named, with what is right, short. */
function outcomeOf(options: unknown): Outcome {
  try {
    return { accepted: checkMountOptions(options) };
  } catch (error) {
    if (!(error instanceof GhostlightInputError)) throw error;
    const { message } = error;
    expect(message.length, message.slice(0, 200)).toBeLessThanOrEqual(MAX_MESSAGE_LENGTH);
    expect(message).toMatch(/^mount options: (is |unknown option |reading |(level|seed|quality|muted|controls|maxPixelRatio|deterministic|fixedStep|size|skipTitle|reduceFlashing|autofocus|label|loading|storage)[ .])/);
    expect(message).toContain('expected');
    return { refused: message };
  }
}

/** Numbers that break naive checks. */
const NASTY_NUMBERS = [Number.NaN, Infinity, -Infinity, -0, 0, -1, 0.5, 1, 2, 1e-300, 5e-324, 2 ** 32, 2 ** 32 - 1, 2 ** 53, 2 ** 53 + 2, Number.MAX_VALUE, 1e21, 8, 8.000001, 0.25, 0.2499, 8192, 8193];

/** Values of every kind, with the ones each option takes mixed in so that acceptance is reached too. */
function anyValue(): fc.Arbitrary<unknown> {
  return fc.oneof(
    fc.anything({ withBigInt: true, withBoxedValues: true, withDate: true, withMap: true, withSet: true, withNullPrototype: true, withObjectString: true, withSparseArray: true, withTypedArray: true }),
    fc.constantFrom(...NASTY_NUMBERS),
    fc.double(),
    fc.bigInt(),
    fc.constantFrom(...QUALITY_NAMES, 'HIGH', 'level1', 'level2', 'level9', '###\n#P.G#\n###', '', ' ', true, false, null, undefined),
    fc.record({ width: fc.constantFrom(...NASTY_NUMBERS, '480'), height: fc.constantFrom(...NASTY_NUMBERS, 320) }),
    fc.record({ getItem: fc.constant(() => null), setItem: fc.constant(() => {}) }),
    fc.string().map((text) => Symbol(text)),
    fc.constantFrom('x'.repeat(1_000_000), `${'\u200B'.repeat(50_000)}level1`, '9'.repeat(400)),
  );
}

/** Options each of which the option table of docs/embedding.md takes. */
const goodOptions = fc.record(
  {
    level: fc.constantFrom('level1', 'level3', 'levels/mine.txt', '#####\n#P.G#\n#####'),
    seed: fc.oneof(fc.integer({ min: 0, max: 2 ** 32 - 1 }), fc.constantFrom(0, -0, 2 ** 32 - 1)),
    quality: fc.constantFrom(...QUALITY_NAMES),
    muted: fc.boolean(),
    controls: fc.boolean(),
    maxPixelRatio: fc.double({ min: 0.25, max: 8, noNaN: true }),
    deterministic: fc.boolean(),
    fixedStep: fc.double({ min: Number.MIN_VALUE, max: 1, noNaN: true }),
    size: fc.record({ width: fc.integer({ min: 1, max: 8192 }), height: fc.integer({ min: 1, max: 8192 }) }),
    skipTitle: fc.boolean(),
    reduceFlashing: fc.boolean(),
    autofocus: fc.boolean(),
    label: fc.string({ minLength: 1, maxLength: 200 }).filter((text) => text.trim() !== ''),
    loading: fc.constantFrom('eager', 'lazy'),
    storage: fc.constantFrom(null, { getItem: () => null, setItem: () => {} }),
  },
  { requiredKeys: [] },
);

/** Option objects: good options with a few keys (option names or others) added or replaced, each with any value. */
function optionObjects(): fc.Arbitrary<Record<string, unknown>> {
  const key = fc.oneof({ weight: 6, arbitrary: fc.constantFrom(...OPTION_NAMES) }, fc.constantFrom('levels', 'Seed', 'colour', 'constructor', 'toString', 'hasOwnProperty', '__proto__', ''), fc.string());
  return fc.tuple(goodOptions, fc.array(fc.tuple(key, anyValue()), { maxLength: 3 })).map(([good, changes]) => {
    const entries = [...Object.entries(good), ...changes];
    const object: Record<string, unknown> = {};
    // defineProperty, so that "__proto__" or "constructor" become own keys rather than setting the prototype.
    for (const [name, value] of entries) Object.defineProperty(object, name, { value, enumerable: true, configurable: true, writable: true });
    return object;
  });
}

describe('checkMountOptions on anything', { timeout: 60_000 }, () => {
  it('anything at all as the options: accepted exactly as the reference says, or refused clearly', () => {
    fc.assert(
      fc.property(fc.oneof(anyValue(), optionObjects()), (options) => {
        const outcome = outcomeOf(options);
        const expected = reference(options);
        if (expected === null) expect(outcome).toHaveProperty('refused');
        else expect(outcome).toEqual({ accepted: expected });
      }),
      { numRuns: 3000 },
    );
  });

  it('reaches both outcomes for every option (the generators are not all refusals)', () => {
    const accepted = new Set<string>();
    const refused = new Set<string>();
    for (const options of fc.sample(optionObjects(), { numRuns: 3000, seed: 11 })) {
      const outcome = outcomeOf(options);
      if ('accepted' in outcome) for (const name of Object.keys(outcome.accepted)) accepted.add(name);
      else refused.add(/^mount options: (\w+)/.exec(outcome.refused)?.[1] ?? '');
    }
    for (const name of OPTION_NAMES) {
      expect(accepted, `accepted ${name}`).toContain(name);
      expect(refused, `refused ${name}`).toContain(name);
    }
  });

  it('returns a new object, with a new size, and leaves the given options untouched', () => {
    const size = { width: 480, height: 320 };
    const given = { seed: 7, size, quality: 'low' as const };
    const checked = checkMountOptions(given);
    expect(checked).toEqual(given);
    expect(checked).not.toBe(given);
    expect(checked.size).not.toBe(size);
    expect(given).toEqual({ seed: 7, size: { width: 480, height: 320 }, quality: 'low' });
  });

  it.each([
    [{ seed: -0 }, { seed: -0 }],
    [{ seed: 2 ** 32 - 1 }, { seed: 4294967295 }],
    [{ maxPixelRatio: 0.25, fixedStep: 1 }, { maxPixelRatio: 0.25, fixedStep: 1 }],
    [{ seed: undefined, level: undefined }, {}],
    [Object.create(null), {}],
  ])('accepts %j', (options, checked) => {
    expect(checkMountOptions(options)).toEqual(checked);
  });

  it.each([
    [{ seed: Infinity }, 'mount options: seed is Infinity; expected a whole number from 0 to 4294967295'],
    [{ seed: 2 ** 32 }, 'mount options: seed is 4294967296; expected a whole number from 0 to 4294967295'],
    [{ seed: 10n }, 'mount options: seed is 10n (a BigInt); expected a whole number from 0 to 4294967295'],
    [{ seed: 10n ** 400n }, 'mount options: seed is a BigInt of 401 digits; expected a whole number from 0 to 4294967295'],
    [{ seed: Symbol('seven') }, 'mount options: seed is a symbol ("seven"); expected a whole number from 0 to 4294967295'],
    [{ seed: { valueOf: () => 7 } }, 'mount options: seed is an object; expected a whole number from 0 to 4294967295'],
    [{ maxPixelRatio: -0 }, 'mount options: maxPixelRatio is -0; expected a number from 0.25 to 8'],
    [{ maxPixelRatio: '2' }, 'mount options: maxPixelRatio is "2"; expected a number from 0.25 to 8'],
    [{ maxPixelRatio: Number.NaN }, 'mount options: maxPixelRatio is NaN; expected a number from 0.25 to 8'],
    [{ fixedStep: '0.02' }, 'mount options: fixedStep is "0.02"; expected seconds in (0, 1]'],
    [{ fixedStep: Symbol.iterator }, 'mount options: fixedStep is a symbol ("Symbol.iterator"); expected seconds in (0, 1]'],
    [{ fixedStep: -Infinity }, 'mount options: fixedStep is -Infinity; expected seconds in (0, 1]'],
    [{ size: '480x320' }, 'mount options: size is "480x320"; expected { width, height } in whole pixels from 1 to 8192'],
    [{ size: null }, 'mount options: size is null; expected { width, height } in whole pixels from 1 to 8192'],
    [{ size: [480, 320] }, 'mount options: size is [480,320]; expected { width, height } in whole pixels from 1 to 8192'],
    [{ size: { width: 480 } }, 'mount options: size.height is undefined; expected whole pixels from 1 to 8192'],
    [{ size: { width: 1e9, height: 1 } }, 'mount options: size.width is 1000000000; expected whole pixels from 1 to 8192'],
    [{ size: { width: 4, height: 4, depth: 4 } }, 'mount options: size has unknown key "depth"; expected only width and height'],
    [{ storage: 'localStorage' }, 'mount options: storage is "localStorage"; expected a Storage such as localStorage (getItem and setItem), or null for nowhere'],
    [{ storage: { getItem: () => null } }, 'mount options: storage is an object; expected a Storage such as localStorage (getItem and setItem), or null for nowhere'],
    [{ level: 42 }, "mount options: level is 42; expected a bundled level's name (level1, level2, level3), a URL of a level file, or a level's text"],
    [{ quality: 'x'.repeat(1_000_000) }, `mount options: quality is "${'x'.repeat(40)}…" (1000000 characters); expected one of low, medium, high`],
    [{ ['y'.repeat(100_000)]: 1 }, `mount options: unknown option "${'y'.repeat(40)}…" (100000 characters); expected one of level, seed, quality, muted, controls, maxPixelRatio, deterministic, fixedStep, size, skipTitle, reduceFlashing, autofocus, label, loading, storage`],
    [JSON.parse('{"__proto__": {"seed": 1}}'), 'mount options: unknown option "__proto__"; expected one of level, seed, quality, muted, controls, maxPixelRatio, deterministic, fixedStep, size, skipTitle, reduceFlashing, autofocus, label, loading, storage'],
    [{ constructor: Object }, 'mount options: unknown option "constructor"; expected one of level, seed, quality, muted, controls, maxPixelRatio, deterministic, fixedStep, size, skipTitle, reduceFlashing, autofocus, label, loading, storage'],
    [10n, "mount options: is 10n (a BigInt); expected an object such as { level: 'level1' }"],
    [Symbol('options'), 'mount options: is a symbol ("options"); expected an object such as { level: \'level1\' }'],
    [() => ({}), "mount options: is a function; expected an object such as { level: 'level1' }"],
    ['level1', "mount options: is \"level1\"; expected an object such as { level: 'level1' }"],
  ])('refuses %s', (options, message) => {
    expect(() => checkMountOptions(options)).toThrow(new GhostlightInputError(message));
  });

  it('refuses cyclic options and values without a TypeError from JSON.stringify', () => {
    const cyclicArray: unknown[] = [];
    cyclicArray.push(cyclicArray);
    const cyclic: Record<string, unknown> = { seed: 'x' };
    cyclic.self = cyclic;
    const cyclicValue: Record<string, unknown> = {};
    cyclicValue.again = cyclicValue;
    expect(outcomeOf(cyclicArray)).toEqual({ refused: "mount options: is [an array]; expected an object such as { level: 'level1' }" });
    expect(outcomeOf(cyclic)).toEqual({ refused: expect.stringMatching(/^mount options: unknown option "self"/) });
    expect(outcomeOf({ seed: cyclicValue })).toEqual({ refused: 'mount options: seed is an object; expected a whole number from 0 to 4294967295' });
    expect(outcomeOf({ size: { width: cyclicValue, height: 1 } })).toEqual({ refused: 'mount options: size.width is an object; expected whole pixels from 1 to 8192' });
  });

  it('names the option whose getter throws, whatever it throws, and reads each option once', () => {
    const throwing = (thrown: unknown) => Object.defineProperty({}, 'seed', { enumerable: true, get: () => { throw thrown; } });
    expect(outcomeOf(throwing(new RangeError('no seed today')))).toEqual({ refused: 'mount options: reading seed threw (RangeError: "no seed today"); expected plain values' });
    expect(outcomeOf(throwing('m'.repeat(1_000_000)))).toEqual({ refused: `mount options: reading seed threw ("${'m'.repeat(40)}…" (1000000 characters)); expected plain values` });
    expect(outcomeOf(throwing(Symbol('boom')))).toEqual({ refused: 'mount options: reading seed threw (a symbol ("boom")); expected plain values' });
    expect(outcomeOf(throwing(new Proxy({}, { getPrototypeOf: () => { throw new Error('again'); } })))).toEqual({ refused: 'mount options: reading seed threw (an object); expected plain values' });
    const sized = Object.defineProperty({}, 'size', { enumerable: true, value: Object.defineProperty({ width: 2 }, 'height', { enumerable: true, get: () => { throw new Error('tall'); } }) });
    expect(outcomeOf(sized)).toEqual({ refused: 'mount options: reading size.height threw (Error: "tall"); expected plain values' });

    // A getter that shows the check one value and the game another: read once, so the game gets what was checked.
    let reads = 0;
    const fickle = Object.defineProperty({}, 'seed', { enumerable: true, get: () => (reads++ === 0 ? 5 : 'not a seed') });
    const checked = checkMountOptions(fickle);
    expect(checked).toEqual({ seed: 5 });
    expect(reads).toBe(1);
    expect(Object.getOwnPropertyDescriptor(checked, 'seed')).toMatchObject({ value: 5 });
  });

  it('Proxies: traps that throw, a revoked Proxy, and one whose answers change are refused or read once', () => {
    const trapThrows = (trap: keyof ProxyHandler<object>) => new Proxy({ seed: 1 }, { [trap]: () => { throw new Error(`${trap} trap`); } });
    expect(outcomeOf(trapThrows('ownKeys'))).toEqual({ refused: 'mount options: reading the option names threw (Error: "ownKeys trap"); expected plain values' });
    expect(outcomeOf(trapThrows('get'))).toEqual({ refused: 'mount options: reading seed threw (Error: "get trap"); expected plain values' });
    expect(outcomeOf(trapThrows('getOwnPropertyDescriptor'))).toHaveProperty('refused', expect.stringMatching(/^mount options: reading (the option names|level) threw \(Error: "getOwnPropertyDescriptor trap"\)/));
    expect(outcomeOf(trapThrows('has'))).toHaveProperty('refused');
    const { proxy, revoke } = Proxy.revocable({}, {});
    revoke();
    expect(outcomeOf(proxy)).toEqual({ refused: 'mount options: reading the options threw (TypeError: "Cannot perform \'IsArray\' on a proxy that…" (57 characters)); expected plain values' });
    let gets = 0;
    const shifty = new Proxy({ quality: 'low' }, { get: (target, key) => (key === 'quality' && gets++ > 0 ? 'ultra' : Reflect.get(target, key)) });
    expect(checkMountOptions(shifty)).toEqual({ quality: 'low' });
  });

  it('inherited options are refused, except from a polluted Object.prototype, which is never read', () => {
    expect(outcomeOf(Object.create({ seed: 5 }))).toEqual({ refused: "mount options: seed is inherited from the object's prototype; expected it as the object's own property" });
    class Options {
      get quality(): string {
        return 'low';
      }
    }
    expect(outcomeOf(new Options())).toEqual({ refused: "mount options: quality is inherited from the object's prototype; expected it as the object's own property" });
    const prototype = Object.prototype as Record<string, unknown>;
    try {
      prototype.seed = 'polluted';
      prototype.size = { width: -1 };
      expect(checkMountOptions({ level: 'level1' })).toEqual({ level: 'level1' });
      expect(checkMountOptions({ size: { width: 2, height: 3 } })).toEqual({ size: { width: 2, height: 3 } });
    } finally {
      delete prototype.seed;
      delete prototype.size;
    }
  });

  afterEach(() => {
    // A failed test above must not leave Object.prototype polluted for the others.
    expect(Object.hasOwn(Object.prototype, 'seed') || Object.hasOwn(Object.prototype, 'size')).toBe(false);
  });
});

describe('resolveLevels on any string', { timeout: 60_000 }, () => {
  it('is the bundled levels, an inline level, a URL of bounded length, or a short clear refusal', () => {
    const level = fc.oneof(
      fc.string({ unit: 'binary', maxLength: 100 }),
      fc.constantFrom('level1', 'level3', 'level0', 'level10', ' level1', 'LEVEL1', 'levels/a.txt', 'https://example.com/a.txt', ''),
      fc.integer({ min: 2000, max: 100_000 }).map((length) => `https://example.com/${'a'.repeat(length)}`),
      fc.integer({ min: 1, max: 200_000 }).map((length) => `${'#'.repeat(length)}\n`),
    );
    fc.assert(
      fc.property(level, (value) => {
        try {
          const { levels, startLevel } = resolveLevels(value);
          expect(levels.length).toBeGreaterThan(0);
          expect(Number.isInteger(startLevel) && startLevel >= 0 && startLevel < levels.length).toBe(true);
          if (/[\r\n]/.test(value)) expect(levels).toEqual([{ file: 'inline level', text: value }]);
          else if (levels.length === 1) expect(levels).toEqual([{ file: value, url: value }]);
          for (const source of levels) expect(source.file.length).toBeLessThanOrEqual(MAX_LEVEL_URL_LENGTH);
        } catch (error) {
          if (!(error instanceof GhostlightInputError)) throw error;
          expect(error.message).toMatch(/^mount options: level is .*; expected /);
          expect(error.message.length).toBeLessThanOrEqual(MAX_MESSAGE_LENGTH);
        }
      }),
      { numRuns: 1000 },
    );
  });

  it('refuses a URL over MAX_LEVEL_URL_LENGTH characters, quoting only its start', () => {
    expect(MAX_LEVEL_URL_LENGTH).toBe(2048);
    const url = `https://example.com/${'a'.repeat(MAX_LEVEL_URL_LENGTH)}`;
    expect(() => resolveLevels(url)).toThrow(
      new GhostlightInputError(`mount options: level is "https://example.com/aaaaaaaaaaaaaaaaaaaa…" (2068 characters); expected a URL of at most 2048 characters, or a level's text (which has a line break)`),
    );
    const longest = `https://example.com/${'a'.repeat(MAX_LEVEL_URL_LENGTH - 20)}`;
    expect(resolveLevels(longest).levels).toEqual([{ file: longest, url: longest }]);
  });
});
