// The embedding API's options, once: each with its name, its attribute on <ghostlight-game>, what
// it takes (the limits are app/optionLimits.ts'), how an attribute's text reads as it, how a
// property writes it back, and whether a running game takes a change live. From this one table come
// mount()'s checks (checkMountOptions), the element's attribute parsing (parseGameAttributes), its
// observed attributes and its properties.

import { describeThrown, describeValue, quoteText } from '../core/describe.js';
import { GhostlightInputError } from '../core/errors.js';
import type { LevelSource } from '../app/levelLoader.js';
import { EXPECTED, isCanvasSide, isFixedStep, isLabel, isPixelRatioCap, isSeed, MAX_CANVAS_SIDE, MAX_FIXED_STEP, MAX_PIXEL_RATIO_CAP, MAX_SEED, MIN_PIXEL_RATIO_CAP } from '../app/optionLimits.js';
import { BUNDLED_LEVELS } from '../maze/bundledLevels.js';
import { BUNDLED_LEVEL_TEXTS } from '../maze/bundledLevelTexts.js';
import { parseLevel } from '../maze/level.js';
import { QUALITY_NAMES, type QualityName } from '../settings/quality.js';
import type { GhostlightGame, GhostlightMountOptions } from './api.js';

type Options = Required<GhostlightMountOptions>;
type OptionName = keyof Options;

/** What an element's property reads: a flag true or false, anything else null when not set. */
type PropertyValue<K extends OptionName> = Options[K] extends boolean ? boolean : Options[K] | null;

export interface OptionSpec<K extends OptionName = OptionName> {
  readonly name: K;
  /** The element's attribute, or null for an option that has none (storage: an object). */
  readonly attribute: string | null;
  /** A value passed to mount(), read once: the option as the game takes it; throws optionError. */
  readonly check: (value: unknown) => Options[K];
  /** An attribute's text: the option, or undefined where the text means no attribute; throws attributeError. */
  readonly parse: (text: string) => Options[K] | undefined;
  /** A property's value as the attribute's text; null removes the attribute. */
  readonly format: (value: never) => string | null;
  /** What the property reads with the attribute absent or refused. */
  readonly unset: PropertyValue<K>;
  /** The property reads the attribute's own text, judged or not (the level: mount tells its kinds apart). */
  readonly readsText?: boolean;
  /** How a running game takes a new value without a new mount; absent: a change mounts anew. */
  readonly live?: (game: GhostlightGame, value: Options[K]) => void;
}

/** One option's entry, its name and attribute kept as literal types (GameAttributeName is made of them). */
const spec = <K extends OptionName, A extends string | null>(option: OptionSpec<K> & { readonly attribute: A }): OptionSpec<K> & { readonly attribute: A } => option;

export const MOUNT_WHERE = 'mount options';
const ELEMENT_WHERE = 'ghostlight-game';

export function optionError(field: string, value: unknown, expected: string): GhostlightInputError {
  return new GhostlightInputError(`${MOUNT_WHERE}: ${field} is ${describeValue(value)}; expected ${expected}`);
}

function attributeError(name: string, value: string, expected: string): GhostlightInputError {
  // quoteText: a megabyte attribute is named by its start and its length, not echoed whole.
  return new GhostlightInputError(`${ELEMENT_WHERE}: attribute ${name} is ${quoteText(value)}; expected ${expected}`);
}

/**
 * Runs code of the page's (a getter, a Proxy trap) that reads `what`; anything it throws becomes a
 * GhostlightInputError naming what was being read.
 */
function readSafely<T>(what: string, read: () => T): T {
  try {
    return read();
  } catch (error) {
    throw new GhostlightInputError(`${MOUNT_WHERE}: reading ${what} threw (${describeThrown(error)}); expected plain values`);
  }
}

/**
 * An option's value, read once: an own property (enumerable or not). An inherited one is refused,
 * except from Object.prototype itself, where it is another script's pollution and not this page's
 * options: it is never read.
 */
function ownValue(object: object, name: string, where: string): unknown {
  const found = readSafely(where, () => {
    if (Object.prototype.hasOwnProperty.call(object, name)) return { value: (object as Record<string, unknown>)[name] };
    const inherited = name in object && !Object.prototype.hasOwnProperty.call(Object.prototype, name);
    return { value: undefined, inherited };
  });
  if ('inherited' in found && found.inherited) {
    throw new GhostlightInputError(`${MOUNT_WHERE}: ${where} is inherited from the object's prototype; expected it as the object's own property`);
  }
  return found.value;
}

/** An object that is not an array; `what` names it if asking throws (a revoked Proxy does). */
function isObjectNotArray(value: unknown, what: string): value is object {
  return typeof value === 'object' && value !== null && !readSafely(what, () => Array.isArray(value));
}

// ---- the level ----

/** Longest level URL: the fetch error names it (twice), so its length bounds the message's. */
export const MAX_LEVEL_URL_LENGTH = 2048;

const LEVEL_EXPECTED = 'a bundled level\'s name (level1, level2, level3), a URL of a level file, or a level\'s text';

const bundledName = (file: string): string => file.replace(/^levels\/|\.txt$/g, '');

/** The levels an option names, and which of them to start at. */
export function resolveLevels(
  level: string | undefined,
  refuse: (value: unknown, expected: string) => Error = (value, expected) => optionError('level', value, expected),
): { levels: LevelSource[]; startLevel: number } {
  const bundled = BUNDLED_LEVELS.map(({ file }) => ({ file, text: BUNDLED_LEVEL_TEXTS[file]! }));
  if (level === undefined) return { levels: bundled, startLevel: 0 };
  if (typeof level !== 'string' || level.trim() === '') throw refuse(level, LEVEL_EXPECTED);
  // A level's own text has several lines; a name or a URL has one.
  if (/[\r\n]/.test(level)) return { levels: [{ file: 'inline level', text: level }], startLevel: 0 };
  const index = bundled.findIndex(({ file }) => bundledName(file) === level);
  if (index >= 0) return { levels: bundled, startLevel: index };
  if (/^level\d+$/.test(level)) {
    throw refuse(level, `a bundled level's name: ${bundled.map(({ file }) => bundledName(file)).join(', ')}`);
  }
  if (level.length > MAX_LEVEL_URL_LENGTH) {
    throw refuse(level, `a URL of at most ${MAX_LEVEL_URL_LENGTH} characters, or a level's text (which has a line break)`);
  }
  return { levels: [{ file: level, url: level }], startLevel: 0 };
}

/** How a LevelError names a level given as the level attribute's own text. */
export const LEVEL_ATTRIBUTE_FILE = `${ELEMENT_WHERE} attribute level`;

function parseLevelAttribute(value: string): string {
  if (value.trim() === '') throw attributeError('level', value, LEVEL_EXPECTED);
  // Whatever can be judged without fetching is judged here, before a running game would be
  // replaced by one that cannot start: a bundled level's name, a URL's length, and a level's own
  // text (parsed now, and again by mount: a few milliseconds at most, for at most 64 KiB).
  resolveLevels(value, (_, expected) => attributeError('level', value, expected));
  // The same test as resolveLevels': a line break makes it a level's text.
  if (/[\r\n]/.test(value)) parseLevel(value, LEVEL_ATTRIBUTE_FILE);
  // Passed on as written: mount tells a name, a URL and a level's text apart.
  return value;
}

// ---- attribute text ----

const DECIMAL = /^(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;
const FRACTION = /^(\d+)\/(\d+)$/;

/** A boolean attribute: present (empty, its own name or "true") is on, "false" is off. */
function parseFlag(name: string, value: string): boolean {
  const keyword = value.toLowerCase();
  if (keyword === '' || keyword === name || keyword === 'true') return true;
  if (keyword === 'false') return false;
  throw attributeError(name, value, `no value, "${name}" or "true" to turn it on, "false" (or no attribute) for off`);
}

function checkBoolean(name: string) {
  return (value: unknown): boolean => {
    if (typeof value !== 'boolean') throw optionError(name, value, 'true or false');
    return value;
  };
}

function checkSize(size: unknown): { width: number; height: number } {
  const expected = `{ width, height } in ${EXPECTED.canvasSide}`;
  if (!isObjectNotArray(size, 'size')) throw optionError('size', size, expected);
  for (const key of readSafely('the names in size', () => Object.keys(size))) {
    if (key !== 'width' && key !== 'height') throw new GhostlightInputError(`${MOUNT_WHERE}: size has unknown key ${quoteText(key)}; expected only width and height`);
  }
  const sides = { width: ownValue(size, 'width', 'size.width'), height: ownValue(size, 'height', 'size.height') };
  for (const side of ['width', 'height'] as const) {
    if (!isCanvasSide(sides[side])) throw optionError(`size.${side}`, sides[side], EXPECTED.canvasSide);
  }
  return sides as { width: number; height: number };
}

const numberText = (value: number | null): string | null => (value === null ? null : String(value));

const LOADING_EXPECTED = '"eager" (the default: built at once) or "lazy" (built when it nears the viewport)';

/**
 * Every option, in the order errors are reported. Attribute keywords (`controls`, the flags,
 * `quality`) are matched ASCII case-insensitively, like HTML's own; numbers are matched exactly.
 */
export const OPTION_SPECS = [
  spec({
    name: 'level',
    attribute: 'level',
    check: (value) => {
      if (typeof value !== 'string') throw optionError('level', value, LEVEL_EXPECTED);
      return value;
    },
    parse: parseLevelAttribute,
    format: (value: string | null) => value,
    unset: null,
    readsText: true,
  }),
  spec({
    name: 'seed',
    attribute: 'seed',
    check: (value) => {
      if (!isSeed(value)) throw optionError('seed', value, EXPECTED.seed);
      return value;
    },
    parse: (text) => {
      if (!/^\d+$/.test(text) || Number(text) > MAX_SEED) throw attributeError('seed', text, EXPECTED.seed);
      return Number(text);
    },
    format: numberText,
    unset: null,
  }),
  spec({
    name: 'quality',
    attribute: 'quality',
    check: (value) => {
      if (!QUALITY_NAMES.includes(value as QualityName)) throw optionError('quality', value, `one of ${QUALITY_NAMES.join(', ')}`);
      return value as QualityName;
    },
    parse: (text) => {
      const keyword = text.toLowerCase();
      if (!(QUALITY_NAMES as readonly string[]).includes(keyword)) throw attributeError('quality', text, QUALITY_NAMES.join(', ').replace(/, (?=[^,]*$)/, ' or '));
      return keyword as QualityName;
    },
    format: (value: QualityName | null) => value,
    unset: null,
    live: (game, value) => game.setQuality(value),
  }),
  spec({
    name: 'muted',
    attribute: 'muted',
    check: checkBoolean('muted'),
    // Present (or "true"): muted; "false": sound on, even in deterministic mode; absent: the game's default.
    parse: (text) => parseFlag('muted', text),
    format: (value: boolean | null) => (value === null ? null : value ? '' : 'false'),
    unset: false,
    live: (game, value) => game.setMuted(value),
  }),
  spec({
    name: 'controls',
    attribute: 'controls',
    check: checkBoolean('controls'),
    parse: (text) => {
      const keyword = text.toLowerCase();
      if (keyword === '' || keyword === 'on' || keyword === 'true' || keyword === 'controls') return true;
      if (keyword === 'off' || keyword === 'false') return false;
      throw attributeError('controls', text, '"on" (the default) or "off"');
    },
    format: (value: boolean | null) => (value === null ? null : value ? 'on' : 'off'),
    unset: true,
  }),
  spec({
    name: 'maxPixelRatio',
    attribute: 'max-pixel-ratio',
    // A string is refused, though the renderer's own check would compare "2" >= 0.25 as a number.
    check: (value) => {
      if (!isPixelRatioCap(value)) throw optionError('maxPixelRatio', value, EXPECTED.pixelRatioCap);
      return value;
    },
    parse: (text) => {
      const ratio = DECIMAL.test(text) ? Number(text) : NaN;
      if (!isPixelRatioCap(ratio)) throw attributeError('max-pixel-ratio', text, `a number from ${MIN_PIXEL_RATIO_CAP} to ${MAX_PIXEL_RATIO_CAP}, like 2`);
      return ratio;
    },
    format: numberText,
    unset: null,
  }),
  spec({
    name: 'deterministic',
    attribute: 'deterministic',
    check: checkBoolean('deterministic'),
    // "false" is the same as absent: only an on value is passed.
    parse: (text) => parseFlag('deterministic', text) || undefined,
    format: (value: boolean | null) => (value ? '' : null),
    unset: false,
  }),
  spec({
    name: 'fixedStep',
    attribute: 'fixed-step',
    check: (value) => {
      if (!isFixedStep(value)) throw optionError('fixedStep', value, EXPECTED.fixedStep);
      return value;
    },
    parse: (text) => {
      const fraction = FRACTION.exec(text);
      const seconds = fraction ? Number(fraction[1]) / Number(fraction[2]) : DECIMAL.test(text) ? Number(text) : NaN;
      if (!isFixedStep(seconds)) throw attributeError('fixed-step', text, `seconds per frame in (0, ${MAX_FIXED_STEP}], like 0.02 or 1/60`);
      return seconds;
    },
    format: numberText,
    unset: null,
  }),
  spec({
    name: 'size',
    attribute: 'size',
    check: checkSize,
    parse: (text) => {
      const match = /^(\d+)x(\d+)$/.exec(text);
      const width = Number(match?.[1] ?? NaN);
      const height = Number(match?.[2] ?? NaN);
      if (!isCanvasSide(width) || !isCanvasSide(height)) throw attributeError('size', text, `${EXPECTED.canvasSize}, like 480x320`);
      return { width, height };
    },
    /** "480x320" or { width: 480, height: 320 }. */
    format: (value: { width: number; height: number } | string | null) =>
      value === null ? null : typeof value === 'string' ? value : `${value.width}x${value.height}`,
    unset: null,
  }),
  spec({
    name: 'skipTitle',
    attribute: 'skip-title',
    check: checkBoolean('skipTitle'),
    parse: (text) => parseFlag('skip-title', text) || undefined,
    format: (value: boolean | null) => (value ? '' : null),
    unset: false,
  }),
  spec({
    name: 'reduceFlashing',
    attribute: 'reduce-flashing',
    check: checkBoolean('reduceFlashing'),
    // Present (or "true"): on; "false": off, even where the browser prefers reduced motion; absent: the browser's preference.
    parse: (text) => parseFlag('reduce-flashing', text),
    format: (value: boolean | null) => (value === null ? null : value ? '' : 'false'),
    unset: false,
  }),
  spec({
    name: 'autofocus',
    attribute: 'autofocus',
    check: checkBoolean('autofocus'),
    parse: (text) => parseFlag('autofocus', text) || undefined,
    format: (value: boolean | null) => (value ? '' : null),
    unset: false,
  }),
  spec({
    name: 'label',
    attribute: 'label',
    check: (value) => {
      if (!isLabel(value)) throw optionError('label', value, EXPECTED.label);
      return value;
    },
    parse: (text) => {
      if (!isLabel(text)) throw attributeError('label', text, EXPECTED.label);
      return text;
    },
    format: (value: string | null) => value,
    unset: null,
  }),
  spec({
    name: 'loading',
    attribute: 'loading',
    check: (value) => {
      if (value !== 'eager' && value !== 'lazy') throw optionError('loading', value, LOADING_EXPECTED);
      return value;
    },
    parse: (text) => {
      const keyword = text.toLowerCase();
      if (keyword !== 'eager' && keyword !== 'lazy') throw attributeError('loading', text, LOADING_EXPECTED);
      return keyword;
    },
    format: (value: 'eager' | 'lazy' | null) => value,
    unset: null,
  }),
  spec({
    name: 'storage',
    attribute: null,
    check: (storage) => {
      const usable = storage === null || (isObjectNotArray(storage, 'storage') && ['getItem', 'setItem'].every((method) => typeof readSafely(`storage.${method}`, () => (storage as Record<string, unknown>)[method]) === 'function'));
      if (!usable) throw optionError('storage', storage, 'a Storage such as localStorage (getItem and setItem), or null for nowhere');
      return storage as Storage | null;
    },
    parse: () => undefined,
    format: () => null,
    unset: null,
  }),
] as const;

type ListedName = (typeof OPTION_SPECS)[number]['name'];
// Every option of the API is in the table: adding one to GhostlightMountOptions alone fails here.
const everyOptionListed: Exclude<OptionName, ListedName> extends never ? true : never = true;
void everyOptionListed;

export const OPTION_NAMES: readonly OptionName[] = OPTION_SPECS.map((option) => option.name);

/** The element's attributes, in the order errors are reported. */
export const GAME_ATTRIBUTES: readonly GameAttributeName[] = OPTION_SPECS.flatMap((option) => (option.attribute === null ? [] : [option.attribute]));

/** The options the element has attributes (and properties) for. */
export type AttributeOptionName = Exclude<ListedName, 'storage'>;
export type GameAttributeName = Exclude<(typeof OPTION_SPECS)[number]['attribute'], null>;

/** What the element's properties read (and, for all but size's text form, take). */
export type GameElementProperties = { [K in AttributeOptionName]: PropertyValue<K> };

export const ATTRIBUTE_SPECS: readonly OptionSpec[] = (OPTION_SPECS as readonly OptionSpec[]).filter((option) => option.attribute !== null);

/**
 * The mount options as checked: a new object holding each option given, read once (a getter or a
 * Proxy cannot show one value to the check and another to the game), or a GhostlightInputError
 * naming the first bad option and what it takes. Whatever the page passes (cyclic objects,
 * BigInts, symbols, Proxies, getters that throw, megabyte strings), nothing else is thrown.
 */
export function checkMountOptions(options: unknown): GhostlightMountOptions {
  if (options === undefined) return {};
  if (!isObjectNotArray(options, 'the options')) {
    throw new GhostlightInputError(`${MOUNT_WHERE}: is ${describeValue(options)}; expected an object such as { level: 'level1' }`);
  }
  const keys = readSafely('the option names', () => Object.keys(options));
  for (const key of keys) {
    if (!(OPTION_NAMES as readonly string[]).includes(key)) {
      throw new GhostlightInputError(`${MOUNT_WHERE}: unknown option ${quoteText(key)}; expected one of ${OPTION_NAMES.join(', ')}`);
    }
  }
  // Every option read once before any is judged: a getter cannot see what the checks made of the others.
  const given = OPTION_SPECS.map((option) => ownValue(options, option.name, option.name));
  const checked: Record<string, unknown> = {};
  OPTION_SPECS.forEach((option, index) => {
    if (given[index] !== undefined) checked[option.name] = option.check(given[index]);
  });
  return checked as GhostlightMountOptions;
}

/**
 * The mount options the element's attributes describe. `attributes` maps attribute names to their
 * values (null or missing: absent); names that are not the element's (id, class, ...) are ignored.
 * Throws a GhostlightInputError for the first bad attribute, in GAME_ATTRIBUTES order.
 */
export function parseGameAttributes(attributes: Readonly<Record<string, string | null | undefined>>): GhostlightMountOptions {
  const options: Record<string, unknown> = {};
  for (const option of ATTRIBUTE_SPECS) {
    const text = Object.prototype.hasOwnProperty.call(attributes, option.attribute!) ? attributes[option.attribute!] : null;
    if (text === null || text === undefined) continue;
    const value = option.parse(text);
    if (value !== undefined) options[option.name] = value;
  }
  return options as GhostlightMountOptions;
}

/** One attribute's value as its property reads it: the unset value when it is absent or refused. */
export function readProperty(element: Element, option: OptionSpec): unknown {
  const text = element.getAttribute(option.attribute!);
  if (option.readsText) return text;
  if (text === null) return option.unset;
  try {
    return option.parse(text) ?? option.unset;
  } catch {
    return option.unset;
  }
}
