// mount(): Ghostlight in someone else's page. The handle comes back at once (so listeners can be
// added before anything happens); the options are checked and the levels loaded behind `ready`.
// Whatever goes wrong (a bad option, a bad level, a failed frame) rejects `ready` or fires
// `error`, with the panel in the container saying why; the host page is never thrown at from a
// callback and keeps working. Nothing here is shared between two mounts.

import { showErrorPanel } from '../app/errorPanel';
import { mountGame, type GameHandle } from '../app/game';
import { describeThrown, describeValue } from '../core/describe';
import { GhostlightInputError } from '../core/errors';
import type { GhostlightEventMap, GhostlightEventType, GhostlightGame, GhostlightMountOptions } from './api';
import { checkMountOptions, resolveLevels } from './options';
import { EVENT_TYPES } from '../app/events';
import { claimContainer } from '../ui/containerClaim';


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
  // The game positions a static container while it runs (its canvas, HUD and panels cover it).
  // This handle claims it too, from now until destroy() or a failure, so that the container is
  // put back exactly as it is found here (ui/containerClaim.ts) once every part has let it go.
  // (No HTMLElement at all outside a browser: mount() still returns, and `ready` says why.)
  const isElement = typeof HTMLElement !== 'undefined' && container instanceof HTMLElement;
  const restoreContainerStyle = isElement ? claimContainer(container) : () => {};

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
