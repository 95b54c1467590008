// The <ghostlight-game> element's attributes as mount options: every attribute, the values it
// takes, and the exact message for each it refuses (the element fires these as `error` events).

import { describe, expect, it } from 'vitest';
import { GAME_ATTRIBUTES, parseGameAttributes } from '../../src/embed/options';
import { GhostlightGameElement, defineGhostlightGame } from '../../src/embed/element';
import { GhostlightInputError } from '../../src/core/errors';

function refusal(attributes: Record<string, string | null>): string {
  try {
    parseGameAttributes(attributes);
  } catch (error) {
    expect(error).toBeInstanceOf(GhostlightInputError);
    return (error as Error).message;
  }
  throw new Error(`expected ${JSON.stringify(attributes)} to be refused`);
}

const expected = {
  level: 'a bundled level\'s name (level1, level2, level3), a URL of a level file, or a level\'s text',
  seed: 'a whole number from 0 to 4294967295',
  quality: 'low, medium or high',
  controls: '"on" (the default) or "off"',
  maxPixelRatio: 'a number from 0.25 to 8, like 2',
  fixedStep: 'seconds per frame in (0, 1], like 0.02 or 1/60',
  size: 'WIDTHxHEIGHT in pixels (1 to 8192 each), like 480x320',
  flag: (name: string) => `no value, "${name}" or "true" to turn it on, "false" (or no attribute) for off`,
};

const message = (name: string, value: string, what: string): string =>
  `ghostlight-game: attribute ${name} is ${JSON.stringify(value)}; expected ${what}`;

describe('parseGameAttributes', () => {
  it('gives no options for no attributes, absent (null) ones, or names that are not the element\'s', () => {
    expect(parseGameAttributes({})).toEqual({});
    const absent = Object.fromEntries(GAME_ATTRIBUTES.map((name) => [name, null]));
    expect(parseGameAttributes(absent)).toEqual({});
    expect(parseGameAttributes({ id: 'game', class: 'big', style: 'color: red', seed: undefined as unknown as null })).toEqual({});
  });

  it('reads every attribute at once into its option', () => {
    expect(
      parseGameAttributes({
        level: 'level2',
        seed: '42',
        quality: 'high',
        muted: '',
        controls: 'off',
        'max-pixel-ratio': '1.5',
        deterministic: '',
        'fixed-step': '0.02',
        size: '480x320',
        'skip-title': '',
      }),
    ).toEqual({
      level: 'level2',
      seed: 42,
      quality: 'high',
      muted: true,
      controls: false,
      maxPixelRatio: 1.5,
      deterministic: true,
      fixedStep: 0.02,
      size: { width: 480, height: 320 },
      skipTitle: true,
    });
  });

  it('reports the first bad attribute in the element\'s order', () => {
    expect(refusal({ size: 'big', seed: 'abc' })).toBe(message('seed', 'abc', expected.seed));
    expect(refusal({ 'skip-title': 'yes', level: '' })).toBe(message('level', '', expected.level));
  });

  describe('level', () => {
    it('passes a name, a URL or a level\'s text on as written', () => {
      expect(parseGameAttributes({ level: 'level1' })).toEqual({ level: 'level1' });
      expect(parseGameAttributes({ level: 'levels/mine.txt' })).toEqual({ level: 'levels/mine.txt' });
      expect(parseGameAttributes({ level: 'https://example.com/a.txt' })).toEqual({ level: 'https://example.com/a.txt' });
      const text = '#####\n#P.G#\n#####\n';
      expect(parseGameAttributes({ level: text })).toEqual({ level: text });
      // Spaces are a level's floor: not trimmed.
      expect(parseGameAttributes({ level: '  level1' })).toEqual({ level: '  level1' });
    });

    it('refuses an empty or blank value', () => {
      expect(refusal({ level: '' })).toBe(message('level', '', expected.level));
      expect(refusal({ level: '   ' })).toBe(message('level', '   ', expected.level));
      expect(refusal({ level: '\n\t' })).toBe(message('level', '\n\t', expected.level));
    });
  });

  describe('seed', () => {
    it.each([
      ['0', 0],
      ['7', 7],
      ['007', 7],
      ['4294967295', 4294967295],
    ])('reads %j as %d', (value, seed) => {
      expect(parseGameAttributes({ seed: value })).toEqual({ seed });
    });

    it.each(['abc', '', ' 7', '7 ', '-1', '+1', '1.5', '1e3', '0x10', '4294967296', '99999999999999999999', '１２'])('refuses %j', (value) => {
      expect(refusal({ seed: value })).toBe(message('seed', value, expected.seed));
    });

    it('says exactly what the brief\'s example says', () => {
      expect(refusal({ seed: 'abc' })).toBe('ghostlight-game: attribute seed is "abc"; expected a whole number from 0 to 4294967295');
    });
  });

  describe('quality', () => {
    it.each(['low', 'medium', 'high'] as const)('reads %j', (quality) => {
      expect(parseGameAttributes({ quality })).toEqual({ quality });
    });

    it('matches the keyword ASCII case-insensitively, as HTML does', () => {
      expect(parseGameAttributes({ quality: 'HIGH' })).toEqual({ quality: 'high' });
      expect(parseGameAttributes({ quality: 'Low' })).toEqual({ quality: 'low' });
    });

    it.each(['ultra', '', ' low', 'medium ', 'lowest', '1'])('refuses %j', (value) => {
      expect(refusal({ quality: value })).toBe(message('quality', value, expected.quality));
    });
  });

  describe.each(['muted', 'deterministic', 'skip-title'] as const)('the boolean attribute %s', (name) => {
    const option = { muted: 'muted', deterministic: 'deterministic', 'skip-title': 'skipTitle' }[name];

    it.each(['', name, 'true', 'TRUE', name.toUpperCase()])('is on for %j', (value) => {
      expect(parseGameAttributes({ [name]: value })).toEqual({ [option]: true });
    });

    it.each(['yes', '1', '0', 'on', 'off', ' ', 'false ', 'nope'])('refuses %j', (value) => {
      expect(refusal({ [name]: value })).toBe(message(name, value, expected.flag(name)));
    });
  });

  it('reads muted="false" as sound on, overriding deterministic mode\'s default', () => {
    expect(parseGameAttributes({ muted: 'false' })).toEqual({ muted: false });
    expect(parseGameAttributes({ muted: 'FALSE', deterministic: '' })).toEqual({ muted: false, deterministic: true });
  });

  it('passes nothing for deterministic="false" or skip-title="false": the same as absent', () => {
    expect(parseGameAttributes({ deterministic: 'false', 'skip-title': 'False' })).toEqual({});
  });

  describe('controls', () => {
    it.each(['', 'on', 'ON', 'true', 'controls'])('is on for %j', (value) => {
      expect(parseGameAttributes({ controls: value })).toEqual({ controls: true });
    });

    it.each(['off', 'Off', 'false'])('is off for %j', (value) => {
      expect(parseGameAttributes({ controls: value })).toEqual({ controls: false });
    });

    it.each(['no', '0', '1', 'none', ' on'])('refuses %j', (value) => {
      expect(refusal({ controls: value })).toBe(message('controls', value, expected.controls));
    });
  });

  describe('max-pixel-ratio', () => {
    it.each([
      ['0.25', 0.25],
      ['1', 1],
      ['1.5', 1.5],
      ['2.', 2],
      ['.5', 0.5],
      ['8', 8],
      ['8.0', 8],
      ['2e0', 2],
    ])('reads %j as %d', (value, maxPixelRatio) => {
      expect(parseGameAttributes({ 'max-pixel-ratio': value })).toEqual({ maxPixelRatio });
    });

    it.each(['0', '0.2', '8.01', '9', '-1', '', 'two', ' 2', '2px', 'Infinity', 'NaN', '0x2', '1/2'])('refuses %j', (value) => {
      expect(refusal({ 'max-pixel-ratio': value })).toBe(message('max-pixel-ratio', value, expected.maxPixelRatio));
    });
  });

  describe('fixed-step', () => {
    it.each([
      ['0.02', 0.02],
      ['1', 1],
      ['0.016666666666666666', 1 / 60],
      ['1/60', 1 / 60],
      ['1/30', 1 / 30],
      ['2/3', 2 / 3],
      ['1e-3', 0.001],
    ])('reads %j as %d seconds', (value, fixedStep) => {
      expect(parseGameAttributes({ 'fixed-step': value })).toEqual({ fixedStep });
    });

    it.each(['0', '0/60', '1/0', '0/0', '1.5', '2', '3/2', '-0.02', '', 'fast', '1 / 60', '1/60s', '1/-60', '.02s'])('refuses %j', (value) => {
      expect(refusal({ 'fixed-step': value })).toBe(message('fixed-step', value, expected.fixedStep));
    });
  });

  describe('size', () => {
    it.each([
      ['480x320', 480, 320],
      ['1x1', 1, 1],
      ['8192x8192', 8192, 8192],
      ['160x120', 160, 120],
    ])('reads %j', (value, width, height) => {
      expect(parseGameAttributes({ size: value })).toEqual({ size: { width, height } });
    });

    it.each(['480', '480x', 'x320', '0x320', '480x0', '8193x100', '480X320', '480 x 320', '480×320', '48.5x320', '-480x320', ''])('refuses %j', (value) => {
      expect(refusal({ size: value })).toBe(message('size', value, expected.size));
    });
  });
});

describe('the element module in Node', () => {
  it('imports without a DOM: the class exists, nothing is defined', () => {
    expect(typeof GhostlightGameElement).toBe('function');
    expect(GhostlightGameElement.observedAttributes).toEqual([...GAME_ATTRIBUTES]);
  });

  it('says where to call defineGhostlightGame when there is no registry', () => {
    expect(() => defineGhostlightGame()).toThrow(
      new GhostlightInputError('defineGhostlightGame: there is no customElements registry here; call it in a browser page'),
    );
  });
});
