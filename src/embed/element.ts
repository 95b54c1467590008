// <ghostlight-game>: the embedding API (mount.ts) as a custom element, for pages that would rather
// write HTML than script. The element is the game's container; its attributes are the mount
// options, parsed strictly here so that a typo is an `error` event naming the attribute instead of
// a game quietly started with a default. Nothing runs at import time: a page (or a Node test that
// only wants parseGameAttributes) opts in with defineGhostlightGame().
//
// Attributes and their properties (`controls` and the boolean ones are matched ASCII
// case-insensitively, like HTML's own keywords; numbers are matched exactly):
//
//   level            level         a bundled level's name, a level file's URL, or a level's text
//   seed             seed          a whole number from 0 to 4294967295
//   quality          quality       low, medium or high (applied live: no new game)
//   muted            muted         present (or "true"): muted; "false": sound on; absent: the
//                                  game's default (the player's saved setting; muted in
//                                  deterministic mode). Applied live.
//   controls         controls      "on" (or "true", or present without a value) / "off" (or
//                                  "false"); absent: on
//   max-pixel-ratio  maxPixelRatio a number from 0.25 to 8
//   deterministic    deterministic boolean attribute ("", its own name, "true"; "false" is off)
//   fixed-step       fixedStep     seconds per deterministic frame in (0, 1]: 0.02, or 1/60
//   size             size          WIDTHxHEIGHT in pixels, 1 to 8192 each: 480x320
//   skip-title       skipTitle     boolean attribute, as deterministic
//
// A change of any other attribute than quality and muted destroys the game and mounts a new one,
// once per microtask however many attributes changed. Removing quality or muted also mounts anew:
// the default they fall back to (the saved setting) is only worked out by mount.
//
// A bad attribute fires `error` and is otherwise ignored: the game mounted with the last good
// attributes goes on (or, if there never were good ones, the element stays empty). A level named
// or given as its text is judged before the game is replaced (a bad one is a bad attribute); a
// level URL can be judged only by fetching it, which the new game does, so a URL that fails to
// load leaves the element with the new game's error panel instead of the old game.
//
// Error messages quote at most the start of a value (quoteText): a megabyte attribute is named by
// its first characters and its length.

import { QUALITY_NAMES, type QualityName } from '../settings/quality';
import { parseLevel } from '../maze/level';
import { quoteText } from '../core/describe';
import { UINT32_MAX } from '../lighting/limits';
import { GhostlightInputError } from '../core/errors';
import type { GhostlightEventMap, GhostlightEventType, GhostlightGame, GhostlightMountOptions, GhostlightState } from './api';
import { EVENT_TYPES, mount, resolveLevels } from './mount';

export const DEFAULT_TAG_NAME = 'ghostlight-game';

/** The element's attributes, in the order errors are reported. */
export const GAME_ATTRIBUTES = [
  'level', 'seed', 'quality', 'muted', 'controls', 'max-pixel-ratio', 'deterministic', 'fixed-step', 'size', 'skip-title',
] as const;

export type GameAttributeName = (typeof GAME_ATTRIBUTES)[number];


/** The min-height given to an element that has no height of its own (and no `size`). */
export const DEFAULT_MIN_HEIGHT = '240px';

const WHERE = 'ghostlight-game';

function attributeError(name: GameAttributeName, value: string, expected: string): GhostlightInputError {
  // quoteText: a megabyte attribute is named by its start and its length, not echoed whole.
  return new GhostlightInputError(`${WHERE}: attribute ${name} is ${quoteText(value)}; expected ${expected}`);
}

/** How a LevelError names a level given as the level attribute's own text. */
export const LEVEL_ATTRIBUTE_FILE = `${WHERE} attribute level`;

const DECIMAL = /^(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;
const FRACTION = /^(\d+)\/(\d+)$/;

function parseFlag(name: GameAttributeName, value: string): boolean {
  const keyword = value.toLowerCase();
  if (keyword === '' || keyword === name || keyword === 'true') return true;
  if (keyword === 'false') return false;
  throw attributeError(name, value, `no value, "${name}" or "true" to turn it on, "false" (or no attribute) for off`);
}

function parseControls(value: string): boolean {
  const keyword = value.toLowerCase();
  if (keyword === '' || keyword === 'on' || keyword === 'true' || keyword === 'controls') return true;
  if (keyword === 'off' || keyword === 'false') return false;
  throw attributeError('controls', value, '"on" (the default) or "off"');
}

function parseSeed(value: string): number {
  if (!/^\d+$/.test(value) || Number(value) > UINT32_MAX) throw attributeError('seed', value, `a whole number from 0 to ${UINT32_MAX}`);
  return Number(value);
}

function parseQuality(value: string): QualityName {
  const keyword = value.toLowerCase();
  if (!(QUALITY_NAMES as readonly string[]).includes(keyword)) throw attributeError('quality', value, QUALITY_NAMES.join(', ').replace(/, (?=[^,]*$)/, ' or '));
  return keyword as QualityName;
}

function parseMaxPixelRatio(value: string): number {
  const ratio = DECIMAL.test(value) ? Number(value) : NaN;
  if (!(ratio >= 0.25 && ratio <= 8)) throw attributeError('max-pixel-ratio', value, 'a number from 0.25 to 8, like 2');
  return ratio;
}

function parseFixedStep(value: string): number {
  const fraction = FRACTION.exec(value);
  const seconds = fraction ? Number(fraction[1]) / Number(fraction[2]) : DECIMAL.test(value) ? Number(value) : NaN;
  if (!(seconds > 0 && seconds <= 1)) throw attributeError('fixed-step', value, 'seconds per frame in (0, 1], like 0.02 or 1/60');
  return seconds;
}

function parseSize(value: string): { width: number; height: number } {
  const match = /^(\d+)x(\d+)$/.exec(value);
  const side = (digits: string | undefined): number => (digits !== undefined && Number(digits) >= 1 && Number(digits) <= 8192 ? Number(digits) : NaN);
  const width = side(match?.[1]);
  const height = side(match?.[2]);
  if (Number.isNaN(width) || Number.isNaN(height)) throw attributeError('size', value, 'WIDTHxHEIGHT in pixels (1 to 8192 each), like 480x320');
  return { width, height };
}

function parseLevelAttribute(value: string): string {
  if (value.trim() === '') {
    throw attributeError('level', value, 'a bundled level\'s name (level1, level2, level3), a URL of a level file, or a level\'s text');
  }
  // Whatever can be judged without fetching is judged here, before a running game would be
  // replaced by one that cannot start: a bundled level's name, a URL's length, and a level's own
  // text (parsed now, and again by mount: a few milliseconds at most, for at most 64 KiB).
  resolveLevels(value, (_, expected) => attributeError('level', value, expected));
  // The same test as resolveLevels': a line break makes it a level's text.
  if (/[\r\n]/.test(value)) parseLevel(value, LEVEL_ATTRIBUTE_FILE);
  // Passed on as written: mount tells a name, a URL and a level's text apart.
  return value;
}

/**
 * The mount options the element's attributes describe. `attributes` maps attribute names to their
 * values (null or missing: absent); names that are not the element's (id, class, ...) are ignored.
 * Throws a GhostlightInputError for the first bad attribute, in GAME_ATTRIBUTES order.
 */
export function parseGameAttributes(attributes: Readonly<Record<string, string | null | undefined>>): GhostlightMountOptions {
  const options: GhostlightMountOptions = {};
  const get = (name: GameAttributeName): string | null => {
    const value = Object.prototype.hasOwnProperty.call(attributes, name) ? attributes[name] : null;
    return value ?? null;
  };
  const level = get('level');
  if (level !== null) options.level = parseLevelAttribute(level);
  const seed = get('seed');
  if (seed !== null) options.seed = parseSeed(seed);
  const quality = get('quality');
  if (quality !== null) options.quality = parseQuality(quality);
  const muted = get('muted');
  if (muted !== null) options.muted = parseFlag('muted', muted);
  const controls = get('controls');
  if (controls !== null) options.controls = parseControls(controls);
  const maxPixelRatio = get('max-pixel-ratio');
  if (maxPixelRatio !== null) options.maxPixelRatio = parseMaxPixelRatio(maxPixelRatio);
  // Absent and "false" mean the same for these two, so only an on value is passed.
  const deterministic = get('deterministic');
  if (deterministic !== null && parseFlag('deterministic', deterministic)) options.deterministic = true;
  const fixedStep = get('fixed-step');
  if (fixedStep !== null) options.fixedStep = parseFixedStep(fixedStep);
  const size = get('size');
  if (size !== null) options.size = parseSize(size);
  const skipTitle = get('skip-title');
  if (skipTitle !== null && parseFlag('skip-title', skipTitle)) options.skipTitle = true;
  return options;
}

/** One attribute's value, or undefined when it is absent or bad (the property getters' reading). */
function readAttribute<T>(element: Element, name: GameAttributeName, parse: (value: string) => T): T | undefined {
  const value = element.getAttribute(name);
  if (value === null) return undefined;
  try {
    return parse(value);
  } catch {
    return undefined;
  }
}

/** The DOM events the element fires: each game event as a CustomEvent carrying the game's detail. */
export type GhostlightGameElementEventMap = Omit<HTMLElementEventMap, GhostlightEventType> & {
  [K in GhostlightEventType]: CustomEvent<GhostlightEventMap[K]>;
};

// In Node (the unit tests import the parsers) there is no HTMLElement; the class must still be
// declarable there, and is never constructed.
const ElementBase: typeof HTMLElement = typeof HTMLElement === 'undefined' ? (class {} as unknown as typeof HTMLElement) : HTMLElement;

const PROPERTY_NAMES = [
  'level', 'seed', 'quality', 'muted', 'controls', 'maxPixelRatio', 'deterministic', 'fixedStep', 'size', 'skipTitle',
] as const;

export class GhostlightGameElement extends ElementBase {
  static readonly observedAttributes: readonly string[] = GAME_ATTRIBUTES;

  #game: GhostlightGame | null = null;
  #ready = false;
  #unsubscribe: (() => void)[] = [];
  /** A mount (or destroy) is due at the next microtask. */
  #queued = false;
  /** The attributes changed since the game was mounted. */
  #stale = false;
  /** Why there is no game, for `ready` and the methods to say. */
  #failure: Error | null = null;

  // ---- properties (each reflects its attribute) ----

  get level(): string | null {
    return this.getAttribute('level');
  }
  set level(value: string | null | undefined) {
    this.#reflect('level', value ?? null);
  }

  get seed(): number | null {
    return readAttribute(this, 'seed', parseSeed) ?? null;
  }
  set seed(value: number | null | undefined) {
    this.#reflect('seed', value === null || value === undefined ? null : String(value));
  }

  get quality(): QualityName | null {
    return readAttribute(this, 'quality', parseQuality) ?? null;
  }
  set quality(value: QualityName | null | undefined) {
    this.#reflect('quality', value ?? null);
  }

  /** True when the attribute says muted; false when it says "false" or is absent (the game's default). */
  get muted(): boolean {
    return readAttribute(this, 'muted', (value) => parseFlag('muted', value)) ?? false;
  }
  /** false writes muted="false" (sound on even in deterministic mode); null removes the attribute. */
  set muted(value: boolean | null | undefined) {
    this.#reflect('muted', value === null || value === undefined ? null : value ? '' : 'false');
  }

  get controls(): boolean {
    return readAttribute(this, 'controls', parseControls) ?? true;
  }
  set controls(value: boolean | null | undefined) {
    this.#reflect('controls', value === null || value === undefined ? null : value ? 'on' : 'off');
  }

  get maxPixelRatio(): number | null {
    return readAttribute(this, 'max-pixel-ratio', parseMaxPixelRatio) ?? null;
  }
  set maxPixelRatio(value: number | null | undefined) {
    this.#reflect('max-pixel-ratio', value === null || value === undefined ? null : String(value));
  }

  get deterministic(): boolean {
    return readAttribute(this, 'deterministic', (value) => parseFlag('deterministic', value)) ?? false;
  }
  set deterministic(value: boolean | null | undefined) {
    this.#reflect('deterministic', value ? '' : null);
  }

  get fixedStep(): number | null {
    return readAttribute(this, 'fixed-step', parseFixedStep) ?? null;
  }
  set fixedStep(value: number | null | undefined) {
    this.#reflect('fixed-step', value === null || value === undefined ? null : String(value));
  }

  get size(): { width: number; height: number } | null {
    return readAttribute(this, 'size', parseSize) ?? null;
  }
  /** "480x320" or { width: 480, height: 320 }; null removes the attribute. */
  set size(value: { width: number; height: number } | string | null | undefined) {
    this.#reflect('size', value === null || value === undefined ? null : typeof value === 'string' ? value : `${value.width}x${value.height}`);
  }

  get skipTitle(): boolean {
    return readAttribute(this, 'skip-title', (value) => parseFlag('skip-title', value)) ?? false;
  }
  set skipTitle(value: boolean | null | undefined) {
    this.#reflect('skip-title', value ? '' : null);
  }

  #reflect(name: GameAttributeName, value: string | null): void {
    if (value === null) this.removeAttribute(name);
    else this.setAttribute(name, value);
  }

  // ---- the game ----

  /** The game the element's attributes describe now, or null (not in the document, or a bad attribute). */
  get game(): GhostlightGame | null {
    this.#flush();
    return this.#game;
  }

  /** The current game's ready promise; rejects when there is no game, saying why. */
  get ready(): Promise<GhostlightGame> {
    this.#flush();
    if (this.#game) return this.#game.ready;
    return Promise.reject(this.#noGame('ready'));
  }

  pause(): void {
    this.#live('pause').pause();
  }
  resume(): void {
    this.#live('resume').resume();
  }
  restart(): void {
    this.#live('restart').restart();
  }
  step(frames?: number): void {
    this.#live('step').step(frames);
  }
  press(code: string): void {
    this.#live('press').press(code);
  }
  hold(code: string): void {
    this.#live('hold').hold(code);
  }
  release(code: string): void {
    this.#live('release').release(code);
  }
  capture(): Promise<Uint8Array> {
    return this.#live('capture').capture();
  }
  state(): GhostlightState {
    return this.#live('state').state();
  }

  #live(call: string): GhostlightGame {
    this.#flush();
    if (!this.#game) throw this.#noGame(call);
    return this.#game;
  }

  #noGame(call: string): Error {
    if (!this.isConnected) return new GhostlightInputError(`${WHERE}: ${call}: no game, as the element is not in the document; append it first`);
    return new GhostlightInputError(
      `${WHERE}: ${call}: no game, as its attributes were refused (${this.#failure?.message ?? 'see the element\'s error event'}); fix the attribute`,
    );
  }

  // ---- custom element callbacks (none of them throws: a host page's script goes on) ----

  connectedCallback(): void {
    this.#upgradeProperties();
    this.#applyDefaultStyle();
    this.#schedule();
  }

  disconnectedCallback(): void {
    // Destroyed at the next microtask, not now: an element moved within one task (removed and
    // appended again) keeps its game and canvas instead of starting over.
    this.#schedule();
  }

  attributeChangedCallback(name: string, oldValue: string | null, newValue: string | null): void {
    if (oldValue === newValue) return;
    const game = this.#game;
    if (game && this.#ready && !this.#stale && newValue !== null && (name === 'quality' || name === 'muted')) {
      try {
        if (name === 'quality') game.setQuality(parseQuality(newValue));
        else game.setMuted(parseFlag('muted', newValue));
      } catch (error) {
        this.#fail(error);
      }
      return;
    }
    this.#stale = true;
    this.#schedule();
  }

  /**
   * Properties set on the element before defineGhostlightGame() upgraded it are own properties
   * that hide the accessors; pass them through the accessors so they become attributes.
   */
  #upgradeProperties(): void {
    for (const property of PROPERTY_NAMES) {
      if (Object.prototype.hasOwnProperty.call(this, property)) {
        const value = (this as Record<string, unknown>)[property];
        delete (this as Record<string, unknown>)[property];
        (this as Record<string, unknown>)[property] = value;
      }
    }
  }

  /**
   * An unknown element is display: inline with no height, where a canvas of 100 % height would be
   * 0 pixels tall. The page's own CSS wins: only the browser's defaults are replaced.
   */
  #applyDefaultStyle(): void {
    const computed = getComputedStyle(this);
    if (!this.style.display && computed.display === 'inline') this.style.display = 'block';
    // A fixed size gives the canvas (and so the element) its own height.
    const hasSize = readAttribute(this, 'size', parseSize) !== undefined;
    if (!hasSize && !this.style.minHeight && this.getBoundingClientRect().height === 0) this.style.minHeight = DEFAULT_MIN_HEIGHT;
  }

  #schedule(): void {
    if (this.#queued) return;
    this.#queued = true;
    queueMicrotask(() => this.#flush());
  }

  /** Brings the game in line with the element: destroyed out of the document, mounted anew when stale. */
  #flush(): void {
    if (!this.#queued) return;
    this.#queued = false;
    if (!this.isConnected) {
      this.#teardown();
      // The attributes as they are now are what the next connect mounts.
      this.#stale = false;
      return;
    }
    if (this.#game && !this.#stale) return;
    this.#stale = false;
    let options: GhostlightMountOptions;
    try {
      options = parseGameAttributes(this.#attributeValues());
    } catch (error) {
      // The last good game goes on; a bad value never stops a running game.
      this.#fail(error);
      return;
    }
    this.#teardown();
    this.#failure = null;
    this.#start(options);
  }

  #attributeValues(): Record<GameAttributeName, string | null> {
    const values = {} as Record<GameAttributeName, string | null>;
    for (const name of GAME_ATTRIBUTES) values[name] = this.getAttribute(name);
    return values;
  }

  #start(options: GhostlightMountOptions): void {
    let game: GhostlightGame;
    try {
      game = mount(this, options);
    } catch (error) {
      this.#fail(error);
      return;
    }
    this.#game = game;
    this.#ready = false;
    // mount() returns before it fires anything, so these hear every event of this game.
    this.#unsubscribe = EVENT_TYPES.map((type) =>
      game.on(type, (detail: GhostlightEventMap[typeof type]) => {
        if (this.#game === game) this.#dispatch(type, detail);
      }),
    );
    game.ready.then(
      () => {
        if (this.#game === game) this.#ready = true;
      },
      // Reported through the game's own `error` event (forwarded above); handled here so that a
      // page that never reads `ready` sees no unhandled rejection.
      () => {},
    );
  }

  #teardown(): void {
    for (const off of this.#unsubscribe) off();
    this.#unsubscribe = [];
    const game = this.#game;
    this.#game = null;
    this.#ready = false;
    if (game) {
      try {
        game.destroy();
      } catch (error) {
        this.#fail(error);
      }
    }
  }

  #fail(error: unknown): void {
    const failure = error instanceof Error ? error : new Error(String(error));
    if (!this.#game) this.#failure = failure;
    this.#dispatch('error', { error: failure, message: failure.message });
  }

  #dispatch<K extends GhostlightEventType>(type: K, detail: GhostlightEventMap[K]): void {
    // A listener's exception is reported by the browser and does not come back to here.
    this.dispatchEvent(new CustomEvent(type, { detail, bubbles: true, composed: true }));
  }
}

// Typed listeners: element.addEventListener('score', (event) => event.detail.points).
export interface GhostlightGameElement {
  addEventListener<K extends keyof GhostlightGameElementEventMap>(
    type: K,
    listener: (this: GhostlightGameElement, event: GhostlightGameElementEventMap[K]) => unknown,
    options?: boolean | AddEventListenerOptions,
  ): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;
  removeEventListener<K extends keyof GhostlightGameElementEventMap>(
    type: K,
    listener: (this: GhostlightGameElement, event: GhostlightGameElementEventMap[K]) => unknown,
    options?: boolean | EventListenerOptions,
  ): void;
  removeEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | EventListenerOptions): void;
}

declare global {
  interface HTMLElementTagNameMap {
    'ghostlight-game': GhostlightGameElement;
  }
}

/**
 * Registers the element under `tagName` and returns its class. Calling it again, or for a tag
 * already defined with this class, does nothing more. A second tag name gets a subclass, since the
 * registry takes each class once.
 */
export function defineGhostlightGame(tagName: string = DEFAULT_TAG_NAME): typeof GhostlightGameElement {
  if (typeof customElements === 'undefined') {
    throw new GhostlightInputError(`defineGhostlightGame: there is no customElements registry here; call it in a browser page`);
  }
  const existing = customElements.get(tagName);
  if (existing) {
    if (existing === GhostlightGameElement || existing.prototype instanceof GhostlightGameElement) return existing as typeof GhostlightGameElement;
    throw new GhostlightInputError(
      `defineGhostlightGame: <${tagName}> is already defined by another class (${existing.name || 'an anonymous class'}); pass another tag name, like defineGhostlightGame('my-ghostlight-game')`,
    );
  }
  const taken = typeof customElements.getName === 'function' && customElements.getName(GhostlightGameElement) !== null;
  const elementClass = taken ? class extends GhostlightGameElement {} : GhostlightGameElement;
  try {
    customElements.define(tagName, elementClass);
  } catch (error) {
    if (error instanceof DOMException && error.name === 'SyntaxError') {
      throw new GhostlightInputError(
        `defineGhostlightGame: tag name ${JSON.stringify(tagName)} is not a valid custom element name; expected lowercase letters with a hyphen, like "ghostlight-game"`,
      );
    }
    throw error;
  }
  return elementClass;
}
