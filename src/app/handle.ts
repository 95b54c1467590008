// The one handle of a game on a page: what the site's page, mount() and <ghostlight-game> all give
// their callers. It comes back at once (so listeners can be added before anything happens); the
// game is built behind `ready`. Whatever goes wrong (a bad option, a bad level, a failed frame)
// rejects `ready` or fires `error`, with the panel in the container saying why; the host page is
// never thrown at from a callback and keeps working. Two games share only their turn to be built
// (buildTurns.ts) and, below, the page's WebGL context.

import { describeThrown, describeValue } from '../core/describe.js';
import { GhostlightInputError } from '../core/errors.js';
import type { Level } from '../maze/level.js';
import type { Settings } from '../settings/playerSettings.js';
import { claimContainer } from '../ui/containerClaim.js';
import { showErrorPanel, showPoster } from './errorPanel.js';
import { EVENT_TYPES, type GhostlightEventMap, type GhostlightEventType } from './events.js';
import { takeBuildTurn } from './buildTurns.js';
import { buildGame, type GameOptions, type GameSession } from './game.js';
import type { GhostlightGame } from './gameApi.js';
import { whenNearViewport } from './visibility.js';
import type { GhostlightInstance } from './mount.js';

/**
 * The handle with what the site's own page and the tests reach besides: the renderer instance (and
 * its world), the levels and the settings in force. Null-safe only once `ready` has resolved.
 */
export interface GameHandle extends GhostlightGame {
  readonly instance: GhostlightInstance;
  readonly levels: readonly Level[];
  readonly deterministic: boolean;
  /** The settings in force: the player's, with the page's quality where it set one. */
  readonly settings: Settings;
  /** Leaves the title screen for play (Enter does the same). */
  start(): void;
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

/**
 * Starts a game in `container` and returns its handle at once. `prepare` runs after one turn of the
 * event loop (so listeners added right after this call hear everything) and gives the game's
 * options; what it throws rejects `ready` and fires `error`, like any other failure to start.
 */
/** What a handle starts a game with: the game's options, and whether to wait until it nears the viewport. */
export type StartOptions = Omit<GameOptions, 'onEvent' | 'onError'> & {
  /** Build the game only once its container is within LAZY_MARGIN of the viewport, a poster shown until then. */
  lazy?: boolean;
};

/** How near the viewport a lazy game's container comes before the game is built. */
export const LAZY_MARGIN = '200px';

export function startGame(container: HTMLElement, prepare: () => StartOptions): GameHandle {
  const listeners = new Map<GhostlightEventType, Set<Listener>>();
  let game: GameSession | null = null;
  let destroyed = false;
  // The game positions a static container while it runs (its canvas, HUD and panels cover it).
  // This handle claims it too, from now until destroy() or a failure, so that the container is
  // put back exactly as it is found here (ui/containerClaim.ts) once every part has let it go.
  // (No HTMLElement at all outside a browser: the handle still comes back, and `ready` says why.)
  const isElement = typeof HTMLElement !== 'undefined' && container instanceof HTMLElement;
  const releaseContainer = isElement ? claimContainer(container) : () => {};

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

  const live = (call: string): GameSession => {
    if (destroyed) throw new Error(`${call}: this Ghostlight game was destroyed; mount a new one`);
    if (!game) throw new Error(`${call}: the game is not ready yet; await game.ready first`);
    return game;
  };

  let panel: HTMLElement | null = null;
  let stopWaiting = (): void => {};
  const handle: GameHandle = {
    ready: undefined as unknown as Promise<GhostlightGame>,
    get canvas() {
      return destroyed || !game ? null : game.instance.canvas;
    },
    get destroyed() {
      return destroyed;
    },
    get instance() {
      return live('instance').instance;
    },
    get levels() {
      return live('levels').levels;
    },
    get deterministic() {
      return live('deterministic').deterministic;
    },
    get settings() {
      return live('settings').settings;
    },
    start: () => live('start').start(),
    pause: () => live('pause').pause(),
    resume: () => live('resume').resume(),
    restart: () => live('restart').restart(),
    setQuality: (quality) => live('setQuality').setQuality(quality),
    setMuted: (muted) => live('setMuted').setMuted(muted),
    destroy() {
      if (destroyed) return;
      destroyed = true;
      stopWaiting();
      game?.destroy();
      game = null;
      panel?.remove();
      releaseContainer();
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
    // One turn of the event loop first: listeners added right after this call hear everything.
    await Promise.resolve();
    if (!isElement) {
      throw new GhostlightInputError(`mount: container is ${describeContainer(container)}; expected an HTML element to draw into`);
    }
    const { lazy, ...options } = prepare();
    if (lazy) {
      const poster = showPoster(container);
      const wait = whenNearViewport(container, LAZY_MARGIN);
      stopWaiting = wait.cancel;
      await wait.reached;
      poster.remove();
      if (destroyed) throw new Error('mount: the game was destroyed before it was ready');
    }
    // One game built at a time, each in its own task (buildTurns.ts).
    const endTurn = await takeBuildTurn();
    if (destroyed) {
      endTurn();
      throw new Error('mount: the game was destroyed before it was ready');
    }
    let started: GameSession;
    try {
      started = await buildGame(container, { ...options, onEvent: emit, onError: (error) => fail(error) });
    } finally {
      endTurn();
    }
    if (destroyed) {
      started.destroy();
      throw new Error('mount: the game was destroyed before it was ready');
    }
    // A panel an earlier game in this container left (it failed and was never destroyed) would
    // cover this game: it is about a game that is not running.
    container.querySelectorAll(':scope > .ghostlight-error').forEach((stale) => stale.remove());
    game = started;
    if (started.deterministic) started.step(1); // a first frame, so the canvas is never blank
    emit('ready', {});
    return handle;
  };
  const ready = start().catch((error: unknown) => {
    // This game's own panel, taken away by destroy(), which leaves the container as it found it.
    if (isElement && !destroyed) {
      releaseContainer();
      panel = showFailure(container, error);
    }
    throw fail(error);
  });
  // Handled here (by `error`), so a page that only listens for events sees no unhandled rejection.
  ready.catch(() => {});
  (handle as { ready: Promise<GhostlightGame> }).ready = ready;
  return handle;
}
