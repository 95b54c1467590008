// mount(): Ghostlight in someone else's page. The handle comes back at once (so listeners can be
// added before anything happens); the options are checked and the levels loaded behind `ready`.
// Whatever goes wrong (a bad option, a bad level, a failed frame) rejects `ready` or fires
// `error`, with the panel in the container saying why; the host page is never thrown at from a
// callback and keeps working. Nothing here is shared between two mounts.

import { showErrorPanel } from '../app/errorPanel';
import { mountGame, type GameHandle } from '../app/game';
import type { LevelSource } from '../app/levelLoader';
import { QUALITY_NAMES, type QualityName } from '../app/quality';
import { BUNDLED_LEVELS } from '../game/bundledLevels';
import { BUNDLED_LEVEL_TEXTS } from '../game/bundledLevelTexts';
import { GhostlightInputError } from '../lighting/validate';
import type { GhostlightEventMap, GhostlightEventType, GhostlightGame, GhostlightMountOptions } from './api';

const OPTION_NAMES = [
  'level', 'seed', 'quality', 'muted', 'controls', 'maxPixelRatio', 'deterministic', 'fixedStep', 'size', 'skipTitle', 'storage',
] as const satisfies readonly (keyof GhostlightMountOptions)[];

const bundledName = (file: string): string => file.replace(/^levels\/|\.txt$/g, '');

function optionError(field: string, value: unknown, expected: string): GhostlightInputError {
  const shown = typeof value === 'string' ? JSON.stringify(value) : String(value);
  return new GhostlightInputError(`mount options: ${field} is ${shown}; expected ${expected}`);
}

/** The levels an option names, and which of them to start at. */
export function resolveLevels(level: string | undefined): { levels: LevelSource[]; startLevel: number } {
  const bundled = BUNDLED_LEVELS.map(({ file }) => ({ file, text: BUNDLED_LEVEL_TEXTS[file]! }));
  if (level === undefined) return { levels: bundled, startLevel: 0 };
  if (typeof level !== 'string' || level.trim() === '') {
    throw optionError('level', level, 'a bundled level\'s name (level1, level2, level3), a URL of a level file, or a level\'s text');
  }
  // A level's own text has several lines; a name or a URL has one.
  if (/[\r\n]/.test(level)) return { levels: [{ file: 'inline level', text: level }], startLevel: 0 };
  const index = bundled.findIndex(({ file }) => bundledName(file) === level);
  if (index >= 0) return { levels: bundled, startLevel: index };
  if (/^level\d+$/.test(level)) {
    throw optionError('level', level, `a bundled level's name: ${bundled.map(({ file }) => bundledName(file)).join(', ')}`);
  }
  return { levels: [{ file: level, url: level }], startLevel: 0 };
}

export function checkMountOptions(options: unknown): GhostlightMountOptions {
  if (options === undefined) return {};
  if (!options || typeof options !== 'object' || Array.isArray(options)) {
    throw new GhostlightInputError(`mount options: is ${JSON.stringify(options)}; expected an object such as { level: 'level1' }`);
  }
  const given = options as Record<string, unknown>;
  for (const key of Object.keys(given)) {
    if (!(OPTION_NAMES as readonly string[]).includes(key)) {
      throw new GhostlightInputError(`mount options: unknown option "${key}"; expected one of ${OPTION_NAMES.join(', ')}`);
    }
  }
  const seed = given.seed;
  if (seed !== undefined && !(typeof seed === 'number' && Number.isInteger(seed) && seed >= 0 && seed <= 0xffffffff)) {
    throw optionError('seed', seed, 'a whole number from 0 to 4294967295');
  }
  if (given.quality !== undefined && !QUALITY_NAMES.includes(given.quality as QualityName)) {
    throw optionError('quality', given.quality, `one of ${QUALITY_NAMES.join(', ')}`);
  }
  for (const flag of ['muted', 'controls', 'deterministic', 'skipTitle'] as const) {
    if (given[flag] !== undefined && typeof given[flag] !== 'boolean') throw optionError(flag, given[flag], 'true or false');
  }
  // fixedStep, size and maxPixelRatio are checked by the renderer's mount, with the same wording.
  return given as GhostlightMountOptions;
}

type Listener = (detail: never) => void;

export function mount(container: HTMLElement, options?: GhostlightMountOptions): GhostlightGame {
  const listeners = new Map<GhostlightEventType, Set<Listener>>();
  let game: GameHandle | null = null;
  let destroyed = false;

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
    const failure = error instanceof Error ? error : new Error(String(error));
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
      listeners.clear();
    },
    on(type, listener) {
      if (!listeners.has(type)) listeners.set(type, new Set());
      listeners.get(type)!.add(listener as Listener);
      return () => handle.off(type, listener);
    },
    off(type, listener) {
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
    if (!(container instanceof HTMLElement)) {
      throw new GhostlightInputError(`mount: container is ${String(container)}; expected an HTML element to draw into`);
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
    game = started;
    if (started.deterministic) started.step(1); // a first frame, so the canvas is never blank
    return handle;
  };
  let panel: HTMLElement | null = null;
  const ready = start().catch((error: unknown) => {
    // The game shows its own panel for a level that fails; options refused before it get one here.
    // Either is taken away by destroy(), which leaves the container as it found it.
    if (container instanceof HTMLElement && !destroyed) {
      panel = container.querySelector<HTMLElement>('.ghostlight-error') ?? showErrorPanel(container, error);
    }
    throw fail(error);
  });
  // Handled here (by `error`), so a page that only listens for events sees no unhandled rejection.
  ready.catch(() => {});
  (handle as { ready: Promise<GhostlightGame> }).ready = ready;
  return handle;
}
