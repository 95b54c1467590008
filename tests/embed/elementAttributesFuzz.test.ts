// The <ghostlight-game> element's attributes, fuzzed with fast-check: any string in any attribute
// (any code unit, graphemes, numbers as JavaScript and other languages write them: "1e999",
// "NaN", "-0", "0x10", "١٢", megabytes). parseGameAttributes either accepts a value, and then its
// option means what the value says (checked against a reference written here from the grammar in
// element.ts's header), or throws a GhostlightInputError naming the attribute, quoting at most the
// start of the value, saying what would be right; a level's own text that does not parse is a
// LevelError naming the attribute. Never another error.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { GAME_ATTRIBUTES, LEVEL_ATTRIBUTE_FILE, parseGameAttributes, type GameAttributeName } from '../../src/embed/options';
import type { GhostlightMountOptions } from '../../src/embed/api';
import { LevelError, parseLevel } from '../../src/maze/level';
import { GhostlightInputError } from '../../src/core/errors';

/** Longest message a refusal may have, whatever the value's length. */
const MAX_MESSAGE_LENGTH = 300;

const asciiLower = (value: string): string => value.replace(/[A-Z]/g, (letter) => letter.toLowerCase());
const DECIMAL = /^([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][+-]?[0-9]+)?$/;

/** What each attribute's value must give, by the grammar in element.ts's header; undefined: refused. */
const MEANS: Readonly<Record<GameAttributeName, (value: string) => GhostlightMountOptions | undefined>> = {
  level: (value) => {
    if (value.trim() === '') return undefined;
    if (/^level[0-9]+$/.test(value) && !['level1', 'level2', 'level3'].includes(value)) return undefined;
    if (/[\r\n]/.test(value)) return { level: value }; // judged by parseLevel: see the property below
    return value.length <= 2048 ? { level: value } : undefined;
  },
  seed: (value) => (/^[0-9]+$/.test(value) && Number(value) <= 4294967295 ? { seed: Number(value) } : undefined),
  quality: (value) => (['low', 'medium', 'high'].includes(asciiLower(value)) ? { quality: asciiLower(value) as 'low' } : undefined),
  muted: (value) => (['', 'muted', 'true'].includes(asciiLower(value)) ? { muted: true } : asciiLower(value) === 'false' ? { muted: false } : undefined),
  controls: (value) => (['', 'on', 'true', 'controls'].includes(asciiLower(value)) ? { controls: true } : ['off', 'false'].includes(asciiLower(value)) ? { controls: false } : undefined),
  'max-pixel-ratio': (value) => {
    const ratio = DECIMAL.test(value) ? Number(value) : NaN;
    return ratio >= 0.25 && ratio <= 8 ? { maxPixelRatio: ratio } : undefined;
  },
  deterministic: (value) => (['', 'deterministic', 'true'].includes(asciiLower(value)) ? { deterministic: true } : asciiLower(value) === 'false' ? {} : undefined),
  'fixed-step': (value) => {
    const fraction = /^([0-9]+)\/([0-9]+)$/.exec(value);
    const seconds = fraction ? Number(fraction[1]) / Number(fraction[2]) : DECIMAL.test(value) ? Number(value) : NaN;
    return seconds > 0 && seconds <= 1 ? { fixedStep: seconds } : undefined;
  },
  size: (value) => {
    const match = /^([0-9]+)x([0-9]+)$/.exec(value);
    const [width, height] = [Number(match?.[1]), Number(match?.[2])];
    return match && width >= 1 && width <= 8192 && height >= 1 && height <= 8192 ? { size: { width, height } } : undefined;
  },
  'skip-title': (value) => (['', 'skip-title', 'true'].includes(asciiLower(value)) ? { skipTitle: true } : asciiLower(value) === 'false' ? {} : undefined),
  'reduce-flashing': (value) => (['', 'reduce-flashing', 'true'].includes(asciiLower(value)) ? { reduceFlashing: true } : asciiLower(value) === 'false' ? { reduceFlashing: false } : undefined),
  autofocus: (value) => (['', 'autofocus', 'true'].includes(asciiLower(value)) ? { autofocus: true } : asciiLower(value) === 'false' ? {} : undefined),
  label: (value) => (value.trim() !== '' && value.length <= 200 ? { label: value } : undefined),
  loading: (value) => (['eager', 'lazy'].includes(asciiLower(value)) ? { loading: asciiLower(value) as 'lazy' } : undefined),
};

/** Strings of every kind, with each attribute's own words and numbers mixed in so that both outcomes are reached. */
function anyAttributeValue(): fc.Arbitrary<string> {
  const words = ['', ' ', 'reduce-flashing', 'autofocus', 'eager', 'LAZY', 'Lazy', 'true', 'TRUE', 'false', 'False', 'on', 'off', 'OFF', 'muted', 'deterministic', 'skip-title', 'controls', 'low', 'Medium', 'HIGH', 'level1', 'level3', 'level0', 'levels/a.txt', '480x320', '1x1', '8192x8192', '8193x1', '0x0', '1/60', '2/3', '0/0', '1/0', '999999999999999999999/1'];
  const numbers = ['1e999', '-1e999', 'NaN', 'Infinity', '-0', '0', '+1', '0x10', '0b1', '0o7', '1_000', '1,5', ' 2', '2 ', '2\n', '.5', '5.', '.', 'e5', '1e-400', '2e0', '4294967295', '4294967296', '00000000000000000000042', '١٢', '１２', '²', '½', '٫5'];
  return fc.oneof(
    { weight: 3, arbitrary: fc.constantFrom(...words, ...numbers) },
    fc.double().map(String),
    fc.double({ min: 0, max: 10, noNaN: true }).map(String),
    fc.bigInt({ min: 0n, max: 2n ** 40n }).map(String),
    fc.tuple(fc.integer({ min: 0, max: 9000 }), fc.integer({ min: 0, max: 9000 })).map(([w, h]) => `${w}x${h}`),
    fc.tuple(fc.nat(100), fc.nat(100)).map(([a, b]) => `${a}/${b}`),
    fc.string({ unit: 'binary', maxLength: 40 }),
    fc.string({ unit: 'grapheme', maxLength: 40 }),
  );
}

/** Megabytes and near-limits, each of which every attribute is given. */
const HUGE_VALUES = ['7'.repeat(1_000_000), ' '.repeat(1_000_000), `${'\u200B'.repeat(100_000)}low`, `level${'1'.repeat(5_000)}`, `https://example.com/${'a'.repeat(3_000)}`, `${'#'.repeat(70_000)}\n`, `${'1'.repeat(400)}x${'1'.repeat(400)}`, `${'9'.repeat(400)}/${'9'.repeat(401)}`];

type Outcome = { options: GhostlightMountOptions } | { error: Error };

function outcomeOf(name: GameAttributeName, value: string): Outcome {
  try {
    return { options: parseGameAttributes({ [name]: value }) };
  } catch (error) {
    if (!(error instanceof GhostlightInputError)) throw error;
    expect(error.message.length, error.message.slice(0, 200)).toBeLessThanOrEqual(MAX_MESSAGE_LENGTH);
    expect(error.message).toContain('expected');
    if (error instanceof LevelError) expect(error.file).toBe(LEVEL_ATTRIBUTE_FILE);
    else expect(error.message.startsWith(`ghostlight-game: attribute ${name} is "`)).toBe(true);
    return { error };
  }
}

describe('parseGameAttributes on any string', { timeout: 60_000 }, () => {
  it.each(GAME_ATTRIBUTES.map((name) => [name]))('%s: accepted meaning what the value says, or refused naming the attribute', (name) => {
    fc.assert(
      fc.property(fc.oneof({ weight: 30, arbitrary: anyAttributeValue() }, fc.constantFrom(...HUGE_VALUES)), (value) => {
        const outcome = outcomeOf(name, value);
        const expected = MEANS[name](value);
        if (name === 'level' && expected && /[\r\n]/.test(value)) {
          // A level's own text: accepted exactly when it parses, refused with the parser's own error.
          let parses = true;
          try {
            parseLevel(value, LEVEL_ATTRIBUTE_FILE);
          } catch {
            parses = false;
          }
          expect(outcome).toEqual(parses ? { options: expected } : { error: expect.any(LevelError) });
          return;
        }
        if (expected === undefined) expect(outcome).toHaveProperty('error');
        else expect(outcome).toEqual({ options: expected });
      }),
      { numRuns: 1000 },
    );
  });

  it('reaches both outcomes for every attribute (the values are not all refusals)', () => {
    const values = fc.sample(anyAttributeValue(), { numRuns: 1000, seed: 5 });
    for (const name of GAME_ATTRIBUTES) {
      const outcomes = values.map((value) => ('options' in outcomeOf(name, value) ? 'accepted' : 'refused'));
      expect(new Set(outcomes), name).toEqual(new Set(['accepted', 'refused']));
    }
  });

  it('quotes only the start of a huge value, escaping what would not show', () => {
    expect(outcomeOf('seed', '7'.repeat(1_000_000))).toEqual({
      error: new GhostlightInputError(`ghostlight-game: attribute seed is "${'7'.repeat(40)}…" (1000000 characters); expected a whole number from 0 to 4294967295`),
    });
    expect(outcomeOf('quality', `${'\u200B'.repeat(100_000)}low`)).toEqual({
      error: new GhostlightInputError(`ghostlight-game: attribute quality is "${'\\u200b'.repeat(6)}…" (100003 characters); expected low, medium or high`),
    });
    expect(outcomeOf('level', ' '.repeat(1_000_000))).toHaveProperty('error.message', expect.stringMatching(/^ghostlight-game: attribute level is " {40}…" \(1000000 characters\); expected a bundled level's name/));
  });

  it.each([
    ['max-pixel-ratio', '1e999', 'a number from 0.25 to 8, like 2'],
    ['max-pixel-ratio', 'NaN', 'a number from 0.25 to 8, like 2'],
    ['max-pixel-ratio', '-0', 'a number from 0.25 to 8, like 2'],
    ['fixed-step', '1e999', 'seconds per frame in (0, 1], like 0.02 or 1/60'],
    ['fixed-step', '1/0', 'seconds per frame in (0, 1], like 0.02 or 1/60'],
    ['fixed-step', '999999999999999999999999999999999/999999999999999999999999999999999e999', 'seconds per frame in (0, 1], like 0.02 or 1/60'],
    ['seed', '0x10', 'a whole number from 0 to 4294967295'],
    ['seed', '-0', 'a whole number from 0 to 4294967295'],
    ['seed', '١٢', 'a whole number from 0 to 4294967295'],
    ['size', '0x10', 'WIDTHxHEIGHT in pixels (1 to 8192 each), like 480x320'],
    ['size', '1e3x1e3', 'WIDTHxHEIGHT in pixels (1 to 8192 each), like 480x320'],
    ['level', 'level0', "a bundled level's name: level1, level2, level3"],
  ] as const)('refuses %s=%j', (name, value, expected) => {
    const outcome = outcomeOf(name, value);
    expect(outcome).toHaveProperty('error.message', expect.stringMatching(new RegExp(`^ghostlight-game: attribute ${name} is ".*"(?: \\(\\d+ characters\\))?; expected ${expected.replace(/[()[\].*+?^$|\\]/g, '\\$&')}$`)));
  });

  it('refuses a level URL over 2048 characters, quoting its start', () => {
    expect(outcomeOf('level', `https://example.com/${'a'.repeat(3_000)}`)).toEqual({
      error: new GhostlightInputError(
        'ghostlight-game: attribute level is "https://example.com/aaaaaaaaaaaaaaaaaaaa…" (3020 characters); expected a URL of at most 2048 characters, or a level\'s text (which has a line break)',
      ),
    });
  });

  it('refuses a level text that does not parse with a LevelError naming the attribute, line and column', () => {
    expect(() => parseGameAttributes({ level: '#####\n#P.x#\n#####' })).toThrow(
      new LevelError(LEVEL_ATTRIBUTE_FILE, 2, 4, 'unknown character "x"; expected one of # L . o P G or space'),
    );
    expect(() => parseGameAttributes({ level: '#####\n#P.x#\n#####' })).toThrow('ghostlight-game attribute level:2:4: unknown character "x"');
    // Over 64 KiB, refused before it is read.
    expect(() => parseGameAttributes({ level: `${'#'.repeat(1_000_000)}\n` })).toThrow(/^ghostlight-game attribute level:1:1: file is over 65536 characters long/);
  });
});
