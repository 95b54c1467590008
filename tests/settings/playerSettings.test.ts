// Checks the settings store: strict checking names the field and what is allowed, loading falls
// back to the defaults with exactly one warning on anything unusable, and no storage failure throws.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DEFAULT_QUALITY, QUALITY_NAMES } from '../../src/settings/quality';
import {
  DEFAULT_SETTINGS, SETTINGS_STORAGE_KEY, browserStorage, checkSettings, loadSettings, saveSettings, type Settings,
} from '../../src/settings/playerSettings';
import { GhostlightInputError } from '../../src/core/errors';

/** A Storage stand-in backed by a Map, optionally failing every call with `error`. */
function fakeStorage(initial: Record<string, string> = {}, error?: Error) {
  const items = new Map(Object.entries(initial));
  return {
    items,
    getItem(key: string): string | null {
      if (error) throw error;
      return items.get(key) ?? null;
    },
    setItem(key: string, value: string): void {
      if (error) throw error;
      items.set(key, value);
    },
  };
}

function collectWarnings(): { warn: (message: string) => void; warnings: string[] } {
  const warnings: string[] = [];
  return { warn: (message) => warnings.push(message), warnings };
}

const VALID: Settings = { volume: 0.25, muted: true, quality: 'high', reduceFlashing: true };

describe('DEFAULT_SETTINGS', () => {
  it('is volume 0.6, not muted, the default quality, flashing as the seed does', () => {
    expect(DEFAULT_SETTINGS).toEqual({ volume: 0.6, muted: false, quality: DEFAULT_QUALITY, reduceFlashing: false });
    expect(SETTINGS_STORAGE_KEY).toBe('ghostlight.settings');
  });

  it('passes its own check', () => {
    expect(checkSettings('defaults', DEFAULT_SETTINGS)).toEqual(DEFAULT_SETTINGS);
  });
});

describe('checkSettings', () => {
  it('returns a copy of valid settings', () => {
    const input = { ...VALID };
    const checked = checkSettings('test', input);
    expect(checked).toEqual(VALID);
    expect(checked).not.toBe(input);
  });

  it('accepts the ends of the volume range and every quality name', () => {
    for (const volume of [0, 1]) expect(checkSettings('test', { ...VALID, volume }).volume).toBe(volume);
    for (const quality of QUALITY_NAMES) expect(checkSettings('test', { ...VALID, quality }).quality).toBe(quality);
  });

  it.each([
    ['volume', -0.01, /volume is -0\.01; expected a number from 0 to 1/],
    ['volume', 1.5, /volume is 1\.5; expected a number from 0 to 1/],
    ['volume', Number.NaN, /volume is NaN; expected a number from 0 to 1/],
    ['volume', Number.POSITIVE_INFINITY, /volume is Infinity/],
    ['volume', '0.5', /volume is "0\.5"; expected a number from 0 to 1/],
    ['muted', 'yes', /muted is "yes"; expected true or false/],
    ['muted', 0, /muted is 0; expected true or false/],
    ['quality', 'ultra', /quality is "ultra"; expected one of "low", "medium", "high"/],
    ['quality', 2, /quality is 2; expected one of/],
    ['reduceFlashing', 'on', /reduceFlashing is "on"; expected true or false/],
  ])('refuses %s = %s', (field, value, message) => {
    const call = () => checkSettings('where', { ...VALID, [field]: value });
    expect(call).toThrow(GhostlightInputError);
    expect(call).toThrow(message);
    expect(call).toThrow(/^where: /);
  });

  it.each(['volume', 'muted', 'quality', 'reduceFlashing'] as const)('refuses settings without %s', (field) => {
    const incomplete: Record<string, unknown> = { ...VALID };
    delete incomplete[field];
    expect(() => checkSettings('where', incomplete)).toThrow(new RegExp(`where: ${field} is missing`));
  });

  it('refuses unknown fields, naming them and the known ones', () => {
    expect(() => checkSettings('where', { ...VALID, volum: 0.5 })).toThrow(
      /where: "volum" is not a setting; expected only volume, muted, quality, reduceFlashing/,
    );
  });

  it.each([null, undefined, 42, 'settings', [0.5, false, 'low']])('refuses %j as a whole', (value) => {
    expect(() => checkSettings('where', value)).toThrow(GhostlightInputError);
    expect(() => checkSettings('where', value)).toThrow(/expected an object \{ volume, muted, quality, reduceFlashing \}/);
  });
});

describe('loadSettings', () => {
  it('reads valid stored settings without warning', () => {
    const storage = fakeStorage({ [SETTINGS_STORAGE_KEY]: JSON.stringify(VALID) });
    const { warn, warnings } = collectWarnings();
    expect(loadSettings(storage, warn)).toEqual(VALID);
    expect(warnings).toEqual([]);
  });

  it("keeps an older build's settings, which have no reduceFlashing, taking the default for it", () => {
    const older = { volume: 0.3, muted: true, quality: 'low' };
    const { warn, warnings } = collectWarnings();
    expect(loadSettings(fakeStorage({ [SETTINGS_STORAGE_KEY]: JSON.stringify(older) }), warn)).toEqual({ ...older, reduceFlashing: false });
    expect(warnings).toEqual([]);
  });

  it('takes reduceFlashing from the browser where nothing is stored: on under prefers-reduced-motion', () => {
    const original = globalThis.matchMedia;
    globalThis.matchMedia = ((query: string) => ({ matches: query === '(prefers-reduced-motion: reduce)' })) as unknown as typeof matchMedia;
    try {
      const { warn } = collectWarnings();
      expect(loadSettings(fakeStorage(), warn).reduceFlashing).toBe(true);
      expect(loadSettings(fakeStorage({ [SETTINGS_STORAGE_KEY]: JSON.stringify({ volume: 0.3, muted: true, quality: 'low' }) }), warn).reduceFlashing).toBe(true);
      // A stored choice is the player's, whatever the browser says.
      expect(loadSettings(fakeStorage({ [SETTINGS_STORAGE_KEY]: JSON.stringify({ ...VALID, reduceFlashing: false }) }), warn).reduceFlashing).toBe(false);
    } finally {
      globalThis.matchMedia = original;
    }
  });

  it('gives the defaults silently when nothing is stored', () => {
    const { warn, warnings } = collectWarnings();
    expect(loadSettings(fakeStorage(), warn)).toEqual(DEFAULT_SETTINGS);
    expect(warnings).toEqual([]);
  });

  it('gives a fresh copy of the defaults each time', () => {
    const { warn } = collectWarnings();
    const first = loadSettings(fakeStorage(), warn);
    first.volume = 0.1;
    expect(loadSettings(fakeStorage(), warn).volume).toBe(0.6);
  });

  it.each([
    ['corrupt JSON', '{"volume": 0.5,', /not valid JSON/],
    ['an empty string', '', /not valid JSON/],
    ['a foreign shape', JSON.stringify({ theme: 'dark' }), /"theme" is not a setting/],
    ['an array', '[1,2,3]', /expected an object/],
    ['null', 'null', /expected an object/],
    ['volume out of range', JSON.stringify({ ...VALID, volume: 7 }), /volume is 7; expected a number from 0 to 1/],
    ['an unknown quality', JSON.stringify({ ...VALID, quality: 'ultra' }), /quality is "ultra"/],
    ['partly valid settings', JSON.stringify({ volume: 0.3, muted: 'no', quality: 'low' }), /muted is "no"/],
  ])('ignores %s with one warning naming the key and the problem', (_, stored, problem) => {
    const storage = fakeStorage({ [SETTINGS_STORAGE_KEY]: stored });
    const { warn, warnings } = collectWarnings();
    expect(loadSettings(storage, warn)).toEqual(DEFAULT_SETTINGS);
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toContain(SETTINGS_STORAGE_KEY);
    expect(warnings[0]).toMatch(problem);
  });

  it('never throws on whatever is stored: valid settings silently, anything else the defaults with one short warning', () => {
    const settingsLike = fc.record(
      {
        volume: fc.oneof(fc.double(), fc.string()), muted: fc.oneof(fc.boolean(), fc.string()),
        quality: fc.oneof(fc.constantFrom(...QUALITY_NAMES), fc.string({ maxLength: 5000 })), reduceFlashing: fc.oneof(fc.boolean(), fc.string()),
      },
      { requiredKeys: [] },
    );
    const stored = fc.oneof(
      fc.string({ unit: 'binary' }),
      fc.json(),
      settingsLike.map((value) => JSON.stringify(value)),
      fc.tuple(settingsLike, fc.string({ minLength: 1 }), fc.jsonValue()).map(([value, key, extra]) => JSON.stringify({ ...value, [key]: extra })),
    );
    fc.assert(
      fc.property(stored, (text) => {
        const { warn, warnings } = collectWarnings();
        const loaded = loadSettings(fakeStorage({ [SETTINGS_STORAGE_KEY]: text }), warn);
        let valid: Settings | null = null;
        try {
          // An object without reduceFlashing is an older build's: it takes the default (false here, with no browser preference).
          const parsed: unknown = JSON.parse(text);
          const older = typeof parsed === 'object' && parsed !== null && !Array.isArray(parsed) && !('reduceFlashing' in parsed);
          valid = checkSettings('test', older ? { ...parsed, reduceFlashing: false } : parsed);
        } catch {
          valid = null;
        }
        if (valid) {
          expect(loaded).toEqual(valid);
          expect(warnings).toEqual([]);
        } else {
          expect(loaded).toEqual(DEFAULT_SETTINGS);
          expect(warnings).toHaveLength(1);
          // A stored megabyte is not echoed into the console whole.
          expect(warnings[0]!.length).toBeLessThan(400);
        }
      }),
      { numRuns: 500 },
    );
  });

  it('gives the defaults with one warning when the storage throws (blocked, private mode)', () => {
    const storage = fakeStorage({}, new DOMException('The operation is insecure.', 'SecurityError'));
    const { warn, warnings } = collectWarnings();
    expect(loadSettings(storage, warn)).toEqual(DEFAULT_SETTINGS);
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toMatch(/could not read "ghostlight\.settings".*insecure/);
  });

  it('gives the defaults with one warning when there is no storage at all', () => {
    const { warn, warnings } = collectWarnings();
    expect(loadSettings(null, warn)).toEqual(DEFAULT_SETTINGS);
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toContain(SETTINGS_STORAGE_KEY);
  });
});

describe('saveSettings', () => {
  it('writes JSON that loads back the same', () => {
    const storage = fakeStorage();
    const { warn, warnings } = collectWarnings();
    saveSettings(storage, VALID, warn);
    expect(JSON.parse(storage.items.get(SETTINGS_STORAGE_KEY) ?? 'null')).toEqual(VALID);
    expect(loadSettings(storage, warn)).toEqual(VALID);
    expect(warnings).toEqual([]);
  });

  it('refuses invalid settings before writing anything', () => {
    const storage = fakeStorage();
    const { warn } = collectWarnings();
    expect(() => saveSettings(storage, { ...VALID, volume: 2 }, warn)).toThrow(GhostlightInputError);
    expect(() => saveSettings(storage, { ...VALID, volume: 2 }, warn)).toThrow(/saveSettings: volume is 2/);
    expect(storage.items.size).toBe(0);
  });

  it('warns and does not throw when the storage refuses the write (quota)', () => {
    const storage = fakeStorage({}, new DOMException('Quota exceeded', 'QuotaExceededError'));
    const { warn, warnings } = collectWarnings();
    expect(() => saveSettings(storage, VALID, warn)).not.toThrow();
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toMatch(/could not write "ghostlight\.settings".*Quota exceeded/);
  });

  it('does nothing without storage', () => {
    const { warn, warnings } = collectWarnings();
    expect(() => saveSettings(null, VALID, warn)).not.toThrow();
    expect(warnings).toEqual([]);
  });
});

describe('browserStorage', () => {
  it('is null where there is no window (Node)', () => {
    expect(browserStorage()).toBeNull();
  });

  it('is null where touching localStorage throws', () => {
    const window = {};
    Object.defineProperty(window, 'localStorage', {
      get() {
        throw new DOMException('blocked', 'SecurityError');
      },
    });
    (globalThis as { window?: unknown }).window = window;
    try {
      expect(browserStorage()).toBeNull();
    } finally {
      delete (globalThis as { window?: unknown }).window;
    }
  });

  it('is window.localStorage where it works', () => {
    const storage = fakeStorage();
    (globalThis as { window?: unknown }).window = { localStorage: storage };
    try {
      expect(browserStorage()).toBe(storage);
    } finally {
      delete (globalThis as { window?: unknown }).window;
    }
  });
});
