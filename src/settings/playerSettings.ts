// The player's settings (volume, mute, quality preset, reduced flashing), kept in localStorage
// between visits.
// Loading is forgiving: whatever is stored may have been written by an older or newer build, edited
// by hand, or be unreadable because storage is blocked, and none of that may stop the game. Saving
// and checking are strict, because a bad value there is a bug in this build.

import { describeValue, quoteText } from '../core/describe.js';
import { GhostlightInputError } from '../core/errors.js';
import { DEFAULT_QUALITY, QUALITY_NAMES, type QualityName } from './quality.js';

export interface Settings {
  /** Master volume, 0 (silent) to 1 (full). */
  volume: number;
  muted: boolean;
  quality: QualityName;
  /** Ghost lights fade instead of flashing (ecs/systems/ghostSystem.ts). */
  reduceFlashing: boolean;
}

/** The defaults; reduceFlashing follows the browser's preference where nothing is stored (defaults()). */
export const DEFAULT_SETTINGS: Readonly<Settings> = Object.freeze({
  volume: 0.6,
  muted: false,
  quality: DEFAULT_QUALITY,
  reduceFlashing: false,
});

/** Whether the browser asks for reduced motion (prefers-reduced-motion: reduce). */
export function prefersReducedMotion(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}

export const SETTINGS_STORAGE_KEY = 'ghostlight.settings';

const SETTINGS_FIELDS: readonly (keyof Settings)[] = ['volume', 'muted', 'quality', 'reduceFlashing'];

/** A field absent from stored settings is named as missing, not as undefined. */
function describeField(value: unknown): string {
  return value === undefined ? 'missing' : describeValue(value);
}

function fail(where: string, field: string, message: string): never {
  throw new GhostlightInputError(`${where}: ${field} ${message}`);
}

/**
 * A complete, valid Settings object, or a GhostlightInputError naming the field, what it was and
 * what it may be. Unknown fields are refused so a typo ("volum") cannot silently do nothing.
 */
export function checkSettings(where: string, value: unknown): Settings {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    throw new GhostlightInputError(
      `${where}: settings are ${describeValue(value)}; expected an object { volume, muted, quality, reduceFlashing }`,
    );
  }
  const record = value as Record<string, unknown>;
  for (const field of Object.keys(record)) {
    if (!(SETTINGS_FIELDS as readonly string[]).includes(field)) {
      fail(where, quoteText(field), `is not a setting; expected only ${SETTINGS_FIELDS.join(', ')}`);
    }
  }
  const { volume, muted, quality, reduceFlashing } = record;
  if (typeof volume !== 'number' || !Number.isFinite(volume) || volume < 0 || volume > 1) {
    fail(where, 'volume', `is ${describeField(volume)}; expected a number from 0 to 1`);
  }
  if (typeof muted !== 'boolean') {
    fail(where, 'muted', `is ${describeField(muted)}; expected true or false`);
  }
  if (typeof quality !== 'string' || !(QUALITY_NAMES as readonly string[]).includes(quality)) {
    fail(where, 'quality', `is ${describeField(quality)}; expected one of ${QUALITY_NAMES.map((name) => `"${name}"`).join(', ')}`);
  }
  if (typeof reduceFlashing !== 'boolean') {
    fail(where, 'reduceFlashing', `is ${describeField(reduceFlashing)}; expected true or false`);
  }
  return { volume, muted, quality: quality as QualityName, reduceFlashing };
}

function defaults(): Settings {
  return { ...DEFAULT_SETTINGS, reduceFlashing: prefersReducedMotion() };
}

/** Settings an older build stored have no reduceFlashing: they keep their values, and take the default for it. */
function withNewerFields(parsed: unknown): unknown {
  if (typeof parsed !== 'object' || parsed === null || Array.isArray(parsed) || 'reduceFlashing' in parsed) return parsed;
  return { ...parsed, reduceFlashing: defaults().reduceFlashing };
}

function errorMessage(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

/**
 * The stored settings, or the defaults. Never throws.
 *
 * All or nothing: a stored value that fails any check (corrupt JSON, a foreign shape, one field out
 * of range) is ignored whole, with one warning, rather than merged field by field. A half-trusted
 * value is more surprising than a reset, and the next save overwrites it anyway.
 */
export function loadSettings(storage: Pick<Storage, 'getItem'> | null, warn: (message: string) => void): Settings {
  // null is what browserStorage() gives when storage is blocked: worth one warning, since the
  // player's choices will not survive a reload.
  if (storage === null) {
    warn(`Settings: no storage available for "${SETTINGS_STORAGE_KEY}"; using the defaults, and changes will last only until the page closes`);
    return defaults();
  }
  let text: string | null;
  try {
    text = storage.getItem(SETTINGS_STORAGE_KEY);
  } catch (error) {
    warn(`Settings: could not read "${SETTINGS_STORAGE_KEY}" from storage (${errorMessage(error)}); using the defaults`);
    return defaults();
  }
  if (text === null) return defaults();
  let parsed: unknown;
  try {
    parsed = JSON.parse(text);
  } catch (error) {
    warn(`Settings: "${SETTINGS_STORAGE_KEY}" is not valid JSON (${quoteText(errorMessage(error))}); ignoring it and using the defaults`);
    return defaults();
  }
  try {
    return checkSettings(`stored "${SETTINGS_STORAGE_KEY}"`, withNewerFields(parsed));
  } catch (error) {
    warn(`Settings: ${errorMessage(error)}; ignoring the stored settings and using the defaults`);
    return defaults();
  }
}

/**
 * Writes the settings. Bad settings throw (a bug in the caller); a storage that refuses the write
 * (quota, blocked, private mode) only warns, as losing a preference must not stop the game.
 */
export function saveSettings(
  storage: Pick<Storage, 'setItem'> | null,
  settings: Settings,
  warn: (message: string) => void,
): void {
  const checked = checkSettings('saveSettings', settings);
  // loadSettings has already warned about a missing storage; once is enough.
  if (storage === null) return;
  try {
    storage.setItem(SETTINGS_STORAGE_KEY, JSON.stringify(checked));
  } catch (error) {
    warn(`Settings: could not write "${SETTINGS_STORAGE_KEY}" to storage (${errorMessage(error)}); the settings last only until the page closes`);
  }
}

/** The page's localStorage, or null where merely touching it throws (blocked cookies, sandboxed frames). */
export function browserStorage(): Storage | null {
  try {
    if (typeof window === 'undefined') return null;
    return window.localStorage ?? null;
  } catch {
    return null;
  }
}
