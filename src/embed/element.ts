// <ghostlight-game>: the embedding API (mount.ts) as a custom element, for pages that would rather
// write HTML than script. The game lives in the element's shadow root (an open one, its `stage`),
// where the host page's CSS cannot reach its menus and HUD, and the inherited properties are set
// back to their initial values at the stage; its attributes are the mount
// options, parsed strictly here so that a typo is an `error` event naming the attribute instead of
// a game quietly started with a default. Nothing runs at import time: a page (or a Node test that
// only wants parseGameAttributes) opts in with defineGhostlightGame().
//
// Its attributes and properties are the mount options' (options.ts, OPTION_SPECS, which says how each
// reads and writes): level, seed, quality, muted, controls, max-pixel-ratio, deterministic,
// fixed-step, size, skip-title. A property reflects its attribute.
//
// A change of any attribute but a live one (quality, muted) destroys the game and mounts a new one,
// once per microtask however many attributes changed. Removing a live one also mounts anew:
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

import { GhostlightInputError } from '../core/errors.js';
import { EVENT_TYPES } from '../app/events.js';
import type { GhostlightEventMap, GhostlightEventType, GhostlightGame, GhostlightMountOptions, GhostlightState } from './api.js';
import { mount } from './mount.js';
import { ATTRIBUTE_SPECS, GAME_ATTRIBUTES, parseGameAttributes, readProperty, type GameElementProperties } from './options.js';

export const DEFAULT_TAG_NAME = 'ghostlight-game';

/** The min-height given to an element that has no height of its own (and no `size`). */
export const DEFAULT_MIN_HEIGHT = '240px';

const WHERE = 'ghostlight-game';

/** The DOM events the element fires: each game event as a CustomEvent carrying the game's detail. */
export type GhostlightGameElementEventMap = Omit<HTMLElementEventMap, GhostlightEventType> & {
  [K in GhostlightEventType]: CustomEvent<GhostlightEventMap[K]>;
};

// In Node (the unit tests import the parsers) there is no HTMLElement; the class must still be
// declarable there, and is never constructed.
const ElementBase: typeof HTMLElement = typeof HTMLElement === 'undefined' ? (class {} as unknown as typeof HTMLElement) : HTMLElement;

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
  /** The game's container, in the shadow root, made on first connect. */
  #stage: HTMLElement | null = null;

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
    this.#stage ??= this.#makeStage();
    this.#schedule();
  }

  /**
   * The box the game is mounted into, filling the element inside its shadow root. Styled through
   * CSSOM, which no style-src policy blocks; `all: initial` first, so that nothing the page sets on
   * the element (letter-spacing, text-transform, a font) is inherited by the game's text.
   */
  #makeStage(): HTMLElement {
    const root = this.shadowRoot ?? this.attachShadow({ mode: 'open' });
    const stage = document.createElement('div');
    stage.className = 'ghostlight-stage';
    stage.setAttribute('part', 'stage');
    stage.style.setProperty('all', 'initial');
    // min-height too: the element's default one (or the page's) must reach the game, as 100 % of an auto height is auto.
    Object.assign(stage.style, { display: 'block', position: 'relative', width: '100%', height: '100%', minHeight: 'inherit' });
    root.append(stage);
    return stage;
  }

  disconnectedCallback(): void {
    // Destroyed at the next microtask, not now: an element moved within one task (removed and
    // appended again) keeps its game and canvas instead of starting over.
    this.#schedule();
  }

  attributeChangedCallback(name: string, oldValue: string | null, newValue: string | null): void {
    if (oldValue === newValue) return;
    const game = this.#game;
    const option = ATTRIBUTE_SPECS.find((candidate) => candidate.attribute === name);
    const live = option?.live as ((game: GhostlightGame, value: unknown) => void) | undefined;
    if (game && this.#ready && !this.#stale && newValue !== null && live) {
      try {
        live(game, option!.parse(newValue));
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
    for (const { name: property } of ATTRIBUTE_SPECS) {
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
    const hasSize = this.size !== null;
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

  #attributeValues(): Record<string, string | null> {
    const values: Record<string, string | null> = {};
    for (const name of GAME_ATTRIBUTES) values[name] = this.getAttribute(name);
    return values;
  }

  #start(options: GhostlightMountOptions): void {
    let game: GhostlightGame;
    try {
      game = mount(this.#stage!, options);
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

// Each option's property reflects its attribute (OPTION_SPECS says how it reads and writes).
for (const option of ATTRIBUTE_SPECS) {
  Object.defineProperty(GhostlightGameElement.prototype, option.name, {
    configurable: true,
    enumerable: true,
    get(this: GhostlightGameElement) {
      return readProperty(this, option);
    },
    set(this: GhostlightGameElement, value: unknown) {
      const text = value === undefined ? null : (option.format as (value: unknown) => string | null)(value);
      if (text === null) this.removeAttribute(option.attribute!);
      else this.setAttribute(option.attribute!, text);
    },
  });
}

// Typed listeners: element.addEventListener('score', (event) => event.detail.points); and the
// options' properties (element.quality = 'low').
export interface GhostlightGameElement extends GameElementProperties {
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
