// mount(): Ghostlight in someone else's page. The handle comes back at once (so listeners can be
// added before anything happens); the options are checked and the levels loaded behind `ready`.
// Whatever goes wrong (a bad option, a bad level, a failed frame) rejects `ready` or fires
// `error`, with the panel in the container saying why; the host page is never thrown at from a
// callback and keeps working. Nothing here is shared between two mounts.

import { showErrorPanel } from '../app/errorPanel';
import { mountGame, type GameHandle } from '../app/game';
import type { LevelSource } from '../app/levelLoader';
import { QUALITY_NAMES, type QualityName } from '../settings/quality';
import { BUNDLED_LEVELS } from '../maze/bundledLevels';
import { BUNDLED_LEVEL_TEXTS } from '../maze/bundledLevelTexts';
import { describeThrown, describeValue, quoteText } from '../core/describe';
import { UINT32_MAX } from '../lighting/limits';
import { GhostlightInputError } from '../core/errors';
import type { GhostlightEventMap, GhostlightEventType, GhostlightGame, GhostlightMountOptions } from './api';

const OPTION_NAMES = [
  'level', 'seed', 'quality', 'muted', 'controls', 'maxPixelRatio', 'deterministic', 'fixedStep', 'size', 'skipTitle', 'storage',
] as const satisfies readonly (keyof GhostlightMountOptions)[];
type OptionName = (typeof OPTION_NAMES)[number];

/**
 * Every event a game fires: for on() and off() to refuse a misspelt one, and for the element to
 * re-dispatch. `satisfies` plus the check below keep it complete as events are added to the API.
 */
export const EVENT_TYPES = [
  'score', 'life-lost', 'level-complete', 'game-over', 'context-lost', 'context-restored', 'entity-isolated', 'error',
] as const satisfies readonly GhostlightEventType[];
type MissingEvents = Exclude<GhostlightEventType, (typeof EVENT_TYPES)[number]>;
const everyEventListed: MissingEvents extends never ? true : never = true;
void everyEventListed;

/** Longest level URL: the fetch error names it (twice), so its length bounds the message's. */
export const MAX_LEVEL_URL_LENGTH = 2048;
/** Widest and highest fixed drawing buffer, as the renderer's mount takes it. */
const MAX_SIZE = 8192;

const bundledName = (file: string): string => file.replace(/^levels\/|\.txt$/g, '');

function optionError(field: string, value: unknown, expected: string): GhostlightInputError {
  return new GhostlightInputError(`mount options: ${field} is ${describeValue(value)}; expected ${expected}`);
}

/**
 * Runs code of the page's (a getter, a Proxy trap) that reads `what`; anything it throws becomes a
 * GhostlightInputError naming what was being read.
 */
function readSafely<T>(what: string, read: () => T): T {
  try {
    return read();
  } catch (error) {
    throw new GhostlightInputError(`mount options: reading ${what} threw (${describeThrown(error)}); expected plain values`);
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
    throw new GhostlightInputError(`mount options: ${where} is inherited from the object's prototype; expected it as the object's own property`);
  }
  return found.value;
}

/** An object that is not an array; `what` names it if asking throws (a revoked Proxy does). */
function isObjectNotArray(value: unknown, what: string): value is object {
  return typeof value === 'object' && value !== null && !readSafely(what, () => Array.isArray(value));
}

/** The levels an option names, and which of them to start at. */
export function resolveLevels(
  level: string | undefined,
  refuse: (value: unknown, expected: string) => Error = (value, expected) => optionError('level', value, expected),
): { levels: LevelSource[]; startLevel: number } {
  const bundled = BUNDLED_LEVELS.map(({ file }) => ({ file, text: BUNDLED_LEVEL_TEXTS[file]! }));
  if (level === undefined) return { levels: bundled, startLevel: 0 };
  if (typeof level !== 'string' || level.trim() === '') {
    throw refuse(level, 'a bundled level\'s name (level1, level2, level3), a URL of a level file, or a level\'s text');
  }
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

/**
 * The mount options as checked: a new object holding each option given, read once (a getter or a
 * Proxy cannot show one value to the check and another to the game), or a GhostlightInputError
 * naming the first bad option and what it takes. Whatever the page passes (cyclic objects,
 * BigInts, symbols, Proxies, getters that throw, megabyte strings), nothing else is thrown.
 */
export function checkMountOptions(options: unknown): GhostlightMountOptions {
  if (options === undefined) return {};
  if (!isObjectNotArray(options, 'the options')) {
    throw new GhostlightInputError(`mount options: is ${describeValue(options)}; expected an object such as { level: 'level1' }`);
  }
  const keys = readSafely('the option names', () => Object.keys(options));
  for (const key of keys) {
    if (!(OPTION_NAMES as readonly string[]).includes(key)) {
      throw new GhostlightInputError(`mount options: unknown option ${quoteText(key)}; expected one of ${OPTION_NAMES.join(', ')}`);
    }
  }
  const given = {} as Record<OptionName, unknown>;
  for (const name of OPTION_NAMES) given[name] = ownValue(options, name, name);
  const checked: GhostlightMountOptions = {};

  const { level, seed, quality, maxPixelRatio, fixedStep, size, storage } = given;
  if (level !== undefined) {
    if (typeof level !== 'string') throw optionError('level', level, 'a bundled level\'s name (level1, level2, level3), a URL of a level file, or a level\'s text');
    checked.level = level;
  }
  if (seed !== undefined) {
    if (!(typeof seed === 'number' && Number.isInteger(seed) && seed >= 0 && seed <= UINT32_MAX)) throw optionError('seed', seed, `a whole number from 0 to ${UINT32_MAX}`);
    checked.seed = seed;
  }
  if (quality !== undefined) {
    if (!QUALITY_NAMES.includes(quality as QualityName)) throw optionError('quality', quality, `one of ${QUALITY_NAMES.join(', ')}`);
    checked.quality = quality as QualityName;
  }
  for (const flag of ['muted', 'controls', 'deterministic', 'skipTitle'] as const) {
    const value = given[flag];
    if (value === undefined) continue;
    if (typeof value !== 'boolean') throw optionError(flag, value, 'true or false');
    checked[flag] = value;
  }
  // The renderer's mount checks these too, but only after the levels have loaded, and it would
  // take a string for a number ("2" >= 0.25): here they must be numbers, with its wording.
  if (maxPixelRatio !== undefined) {
    if (!(typeof maxPixelRatio === 'number' && maxPixelRatio >= 0.25 && maxPixelRatio <= 8)) throw optionError('maxPixelRatio', maxPixelRatio, 'a number from 0.25 to 8');
    checked.maxPixelRatio = maxPixelRatio;
  }
  if (fixedStep !== undefined) {
    if (!(typeof fixedStep === 'number' && fixedStep > 0 && fixedStep <= 1)) throw optionError('fixedStep', fixedStep, 'seconds in (0, 1]');
    checked.fixedStep = fixedStep;
  }
  if (size !== undefined) checked.size = checkSize(size);
  if (storage !== undefined) {
    const usable = storage === null || (isObjectNotArray(storage, 'storage') && ['getItem', 'setItem'].every((method) => typeof readSafely(`storage.${method}`, () => (storage as Record<string, unknown>)[method]) === 'function'));
    if (!usable) throw optionError('storage', storage, 'a Storage such as localStorage (getItem and setItem), or null for nowhere');
    checked.storage = storage as Storage | null;
  }
  return checked;
}

function checkSize(size: unknown): { width: number; height: number } {
  const expected = `{ width, height } in whole pixels from 1 to ${MAX_SIZE}`;
  if (!isObjectNotArray(size, 'size')) throw optionError('size', size, expected);
  for (const key of readSafely('the names in size', () => Object.keys(size))) {
    if (key !== 'width' && key !== 'height') throw new GhostlightInputError(`mount options: size has unknown key ${quoteText(key)}; expected only width and height`);
  }
  const sides = { width: ownValue(size, 'width', 'size.width'), height: ownValue(size, 'height', 'size.height') };
  for (const side of ['width', 'height'] as const) {
    const value = sides[side];
    if (!(typeof value === 'number' && Number.isInteger(value) && value >= 1 && value <= MAX_SIZE)) throw optionError(`size.${side}`, value, `whole pixels from 1 to ${MAX_SIZE}`);
  }
  return sides as { width: number; height: number };
}

type Listener = (detail: never) => void;

function checkListener(call: string, type: unknown, listener: unknown): void {
  if (!(EVENT_TYPES as readonly unknown[]).includes(type)) {
    throw new GhostlightInputError(`${call}: event type ${describeValue(type)} is not one a game fires; expected one of ${EVENT_TYPES.join(', ')}`);
  }
  if (typeof listener !== 'function') throw new GhostlightInputError(`${call}: listener is ${describeValue(listener)}; expected a function`);
}

/** "[object Text]", "null": what was passed instead of an element, without calling its code. */
function describeContainer(container: unknown): string {
  if (typeof container !== 'object' || container === null) return describeValue(container);
  try {
    return Object.prototype.toString.call(container);
  } catch {
    return describeValue(container);
  }
}

/**
 * Shows why the game does not run, inside the container and nowhere else. It replaces any panel
 * there (the game's own for a bad level says the same; an earlier failed mount's is out of date).
 * The panel covers a positioned container's box; in a static one it would cover the nearest
 * positioned ancestor, perhaps the whole host page, so there it is laid out in the container's
 * flow instead, and the container's own style stays as the page set it.
 */
function showFailure(container: HTMLElement, error: unknown): HTMLElement {
  const panel = showErrorPanel(container, error);
  if (getComputedStyle(container).position === 'static') {
    // Its height is the container's (scrolling inside, as the covering panel does), or its own
    // content's when the container has no height of its own.
    Object.assign(panel.style, { position: 'relative', inset: 'auto', height: '100%', boxSizing: 'border-box' });
  }
  return panel;
}

export function mount(container: HTMLElement, options?: GhostlightMountOptions): GhostlightGame {
  const listeners = new Map<GhostlightEventType, Set<Listener>>();
  let game: GameHandle | null = null;
  let destroyed = false;
  // The game positions a static container while it runs (its canvas, HUD and panels cover it),
  // and its parts put the position back as they stop, but not quite as found: the renderer's
  // mount, stopped after the UI, puts back the UI's "relative", and an emptied style leaves
  // style="" on a container that had no style attribute. Both are undone here, so that a
  // container is left exactly as it was found (a position the page set meanwhile is left alone).
  // (No HTMLElement at all outside a browser: mount() still returns, and `ready` says why.)
  const isElement = typeof HTMLElement !== 'undefined' && container instanceof HTMLElement;
  const hadStyleAttribute = isElement && container.hasAttribute('style');
  const positionBefore = isElement ? container.style.position : '';
  const restoreContainerStyle = (): void => {
    if (!isElement) return;
    if (container.style.position === 'relative' && positionBefore !== 'relative') container.style.position = positionBefore;
    if (!hadStyleAttribute && container.getAttribute('style') === '') container.removeAttribute('style');
  };

  function emit<K extends GhostlightEventType>(type: K, detail: GhostlightEventMap[K]): void {
    for (const listener of [...(listeners.get(type) ?? [])]) {
      // A listener's own error is the host page's: report it, and let the game and the others go on.
      try {
        (listener as (detail: GhostlightEventMap[K]) => void)(detail);
      } catch (error) {
        console.error(error);
      }
    }
  }
  const fail = (error: unknown): Error => {
    const failure = error instanceof Error ? error : new Error(describeThrown(error));
    emit('error', { error: failure, message: failure.message });
    return failure;
  };

  const live = (call: string): GameHandle => {
    if (destroyed) throw new Error(`${call}: this Ghostlight game was destroyed; mount a new one`);
    if (!game) throw new Error(`${call}: the game is not ready yet; await game.ready first`);
    return game;
  };

  const handle: GhostlightGame = {
    ready: undefined as unknown as Promise<GhostlightGame>,
    get canvas() {
      return destroyed || !game ? null : game.instance.canvas;
    },
    get destroyed() {
      return destroyed;
    },
    pause: () => live('pause').pause(),
    resume: () => live('resume').resume(),
    restart: () => live('restart').restart(),
    setQuality: (quality) => live('setQuality').setQuality(quality),
    setMuted: (muted) => live('setMuted').setMuted(muted),
    destroy() {
      if (destroyed) return;
      destroyed = true;
      game?.destroy();
      game = null;
      panel?.remove();
      restoreContainerStyle();
      listeners.clear();
    },
    on(type, listener) {
      checkListener('on', type, listener);
      if (!listeners.has(type)) listeners.set(type, new Set());
      listeners.get(type)!.add(listener as Listener);
      return () => handle.off(type, listener);
    },
    off(type, listener) {
      checkListener('off', type, listener);
      listeners.get(type)?.delete(listener as Listener);
    },
    step: (frames) => live('step').step(frames),
    press: (code) => live('press').press(code),
    hold: (code) => live('hold').hold(code),
    release: (code) => live('release').release(code),
    capture: () => live('capture').capture(),
    state: () => live('state').state(),
  };

  const start = async (): Promise<GhostlightGame> => {
    // One turn of the event loop first: listeners added right after mount() hear everything.
    await Promise.resolve();
    if (!isElement) {
      throw new GhostlightInputError(`mount: container is ${describeContainer(container)}; expected an HTML element to draw into`);
    }
    const checked = checkMountOptions(options);
    const { levels, startLevel } = resolveLevels(checked.level);
    const started = await mountGame(container, {
      levels,
      startLevel,
      baseUrl: document.baseURI,
      keyboardTarget: container,
      seed: checked.seed,
      deterministic: checked.deterministic,
      fixedStep: checked.fixedStep,
      size: checked.size,
      maxPixelRatio: checked.maxPixelRatio,
      muted: checked.muted,
      controls: checked.controls,
      quality: checked.quality,
      skipTitle: checked.skipTitle,
      storage: checked.storage,
      onEvent: emit,
      onError: (error) => fail(error),
    });
    if (destroyed) {
      started.destroy();
      throw new Error('mount: the game was destroyed before it was ready');
    }
    // A panel an earlier mount into this container left (it failed and was never destroyed) would
    // cover this game: it is about a game that is not running.
    container.querySelectorAll(':scope > .ghostlight-error').forEach((stale) => stale.remove());
    game = started;
    if (started.deterministic) started.step(1); // a first frame, so the canvas is never blank
    return handle;
  };
  let panel: HTMLElement | null = null;
  const ready = start().catch((error: unknown) => {
    // This mount's own panel, taken away by destroy(), which leaves the container as it found it.
    if (isElement && !destroyed) {
      restoreContainerStyle();
      panel = showFailure(container, error);
    }
    throw fail(error);
  });
  // Handled here (by `error`), so a page that only listens for events sees no unhandled rejection.
  ready.catch(() => {});
  (handle as { ready: Promise<GhostlightGame> }).ready = ready;
  return handle;
}
