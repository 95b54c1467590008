// The game on a page: the levels in order, the title, pause, level-complete, game-over and win
// screens, the HUD, the settings (kept in localStorage), sound, and every input device. The maze
// itself plays inside the world (maze/); this file decides which screen is up, when the world
// runs, and what the page shows and plays about it. Its handle is handle.ts.

import { redraw, runFrame } from '../ecs/pipeline.js';
import { MAZE_SIMULATION } from '../maze/pipeline.js';
import { pressAction, releaseAction, type Action } from '../ecs/input.js';
import type { GhostlightEventMap, GhostlightEventType } from './events.js';
import { captureFrame } from './capture.js';
import { KEY_BINDINGS } from './keyboard.js';
import { attachMaze } from '../maze/attach.js';
import type { Level } from '../maze/level.js';
import { mazeOf, STARTING_LIVES, type GameEventKind, type GameProgress } from '../maze/state.js';
import { readMaze } from '../maze/readout.js';
import { mazeScene } from '../maze/scene.js';
import { checkMazeOrigin, createMazeGrid, type MazeOrigin } from '../maze/grid.js';
import { createSoundBoard, type SoundBoard, type SoundName } from '../audio/sounds.js';
import { createGameUi, type HudValues, type MenuScreen } from '../ui/gameUi.js';
import type { GhostlightState } from './gameApi.js';
import { createGamepadPoller, type GamepadPoller } from './gamepad.js';
import { loadLevels, type LevelSource } from './levelLoader.js';
import { mountGhostlight, type GhostlightInstance, type GhostlightOptions } from './mount.js';
import { QUALITY_PRESETS, type QualityName } from '../settings/quality.js';
import { browserStorage, checkSettings, loadSettings, saveSettings, type Settings } from '../settings/playerSettings.js';
import { attachTouchControls, type TouchpadMode } from './touch.js';
import { drawSteppedWorld } from './frameLoop.js';
import { showErrorPanel } from './errorPanel.js';
import { isSeen, watchVisibility } from './visibility.js';
import { GhostlightInputError } from '../core/errors.js';

/** How long the level-complete banner stays before the next level starts. */
export const LEVEL_BANNER_SECONDS = 2.5;

export interface GameOptions extends Pick<GhostlightOptions, 'seed' | 'deterministic' | 'fixedStep' | 'size' | 'maxPixelRatio' | 'keyboardTarget'> {
  /** The levels in play order: site paths relative to `baseUrl`, or sources with their text or URL. */
  levels: readonly (string | LevelSource)[];
  /** Index of the level to begin with (a restart goes back to the first); default 0. */
  startLevel?: number;
  /** Where level paths are resolved from; default the page's address. */
  baseUrl?: string;
  /** Sound off regardless of the settings; default on in deterministic mode. */
  muted?: boolean;
  /** Start on the title screen (default) or straight in play. */
  skipTitle?: boolean;
  /** The on-screen d-pad: shown on touch screens and small containers by default. */
  touchpad?: TouchpadMode;
  /** Where settings are kept; default localStorage (null: nowhere). */
  storage?: Storage | null;
  /** This game's quality preset, instead of the player's saved one. */
  quality?: QualityName;
  /** Keyboard, touch and gamepad; default on. Off, only the API (press, hold, release) steers. */
  controls?: boolean;
  /** The game is the page (the site's own): modal menus that take focus (ui/gameUi.ts). Default false. */
  modal?: boolean;
  /** Menus take focus when they open, even when the game does not have it; default false. */
  autofocus?: boolean;
  /** The game's accessible name, on its canvas; default DEFAULT_GAME_LABEL. */
  label?: string;
  /** Ghost lights fade instead of flashing, for this game, instead of the player's setting (which follows the browser's preference). */
  reduceFlashing?: boolean;
  /** Told what happens in the game, as the embedding API's events. */
  onEvent?: <K extends GhostlightEventType>(type: K, detail: GhostlightEventMap[K]) => void;
  /** Told when a frame fails (the panel says so in the page too); a lost GL context is an event, not an error. */
  onError?: (error: Error) => void;
  /**
   * Where the maze's centre lies on the xz plane, in world units; default the origin. Anywhere
   * within MAX_COORDINATE plays and draws the same (docs/precision.md).
   */
  mazeOrigin?: MazeOrigin;
}

/** The game as built, behind the one handle (handle.ts), which forwards to it once it is ready. */
export interface GameSession {
  readonly instance: GhostlightInstance;
  readonly levels: readonly Level[];
  readonly deterministic: boolean;
  /** Deterministic mode: runs `frames` fixed steps of the game (screens included). */
  step(frames?: number): void;
  state(): GhostlightState;
  start(): void;
  pause(): void;
  resume(): void;
  restart(): void;
  /** This game's quality preset from now on; the player's saved setting stays as it is. */
  setQuality(quality: QualityName): void;
  setMuted(muted: boolean): void;
  /** The settings in force: the player's, with the page's quality where it set one. */
  readonly settings: Settings;
  /** Scripted input between frames, by KeyboardEvent.code (the test API; works with controls off). */
  press(code: string): void;
  hold(code: string): void;
  release(code: string): void;
  /** The current frame, drawn again and read from the GL drawing buffer, as PNG bytes. */
  capture(): Promise<Uint8Array>;
  destroy(): void;
}

/** The game's accessible name where the page gives none. */
export const DEFAULT_GAME_LABEL = 'Ghostlight, a maze game: arrow keys or WASD move, Escape pauses';

/** How often a connected gamepad is polled behind a menu, where no loop runs: 10 times a second. */
const MENU_GAMEPAD_POLL_MS = 100;

/** Keys the game itself handles (menus), beside the movement bindings. */
const MENU_KEYS = ['Enter', 'Escape', 'KeyP'];

function asError(error: unknown): Error {
  return error instanceof Error ? error : new Error(String(error));
}

const EVENT_SOUNDS: Partial<Record<GameEventKind, SoundName>> = {
  pellet: 'pellet',
  power: 'power',
  ghostEaten: 'ghostEaten',
  death: 'death',
  levelComplete: 'levelComplete',
};

export async function buildGame(container: HTMLElement, options: GameOptions): Promise<GameSession> {
  const deterministic = options.deterministic ?? false;
  const startLevel = options.startLevel ?? 0;
  const storage = options.storage === undefined ? browserStorage() : options.storage;
  // The player's settings, as kept in storage; a page's quality (the option, setQuality) and its
  // reduceFlashing are this game's alone and never written there, until the player picks one in
  // the menu.
  let playerSettings = loadSettings(storage, (message) => console.warn(message));
  const pageChoices: Partial<Settings> = {
    ...(options.quality !== undefined ? { quality: options.quality } : {}),
    ...(options.reduceFlashing !== undefined ? { reduceFlashing: options.reduceFlashing } : {}),
  };
  const effectiveSettings = (): Settings => ({ ...playerSettings, ...pageChoices });
  let settings: Settings = effectiveSettings();
  const controls = options.controls ?? true;
  let muted = options.muted ?? deterministic;
  // The loop's state (see updateLoop); here, before the instance, whose first resize asks for a redraw.
  let destroyed = false;
  let looping = false;
  let seen = true;
  let menuPoll: ReturnType<typeof setInterval> | null = null;
  const ui = createGameUi(container, uiActions(), settings, { modal: options.modal ?? false, autofocus: options.autofocus ?? false });
  ui.show({ kind: 'loading', what: 'levels' });

  let levels: Level[];
  let instance: GhostlightInstance;
  let origin: MazeOrigin;
  try {
    origin = checkMazeOrigin('startGame: mazeOrigin', options.mazeOrigin);
    levels = await loadLevels(options.levels, options.baseUrl ?? location.href);
    if (levels.length === 0) throw new GhostlightInputError('startGame: no levels to play; expected at least one level file');
    if (!(Number.isInteger(startLevel) && startLevel >= 0 && startLevel < levels.length)) {
      throw new GhostlightInputError(`startGame: startLevel is ${startLevel}; expected a whole number from 0 to ${levels.length - 1}`);
    }
    const first = levels[startLevel]!;
    const firstGrid = createMazeGrid(first, origin);
    const progress0: GameProgress = { score: 0, lives: STARTING_LIVES };
    const { seed, fixedStep, size, maxPixelRatio, keyboardTarget } = options;
    instance = mountGhostlight(container, {
      seed, deterministic, fixedStep, size, maxPixelRatio, keyboardTarget, keyboard: controls,
      reduceFlashing: settings.reduceFlashing,
      onError: (error) => options.onError?.(asError(error)),
      onContextLost: () => onContextLost(),
      onContextRestored: () => onContextRestored(),
      onResize: () => requestRedraw(),
      onIsolated: ({ name, entity, component, field, frame, message }) =>
        options.onEvent?.('entity-isolated', { name: name ?? `entity ${entity}`, component, field, frame, message }),
      quality: QUALITY_PRESETS[settings.quality],
      scene: mazeScene(first, firstGrid),
      setupWorld: (world, names) => attachMaze(world, names, first, progress0, firstGrid),
      // The game's frame, run by the instance's one loop (and its step() in deterministic mode).
      frame: { step: simulate, draw },
    });
  } catch (error) {
    ui.destroy();
    if (!container.querySelector('.ghostlight-error')) showErrorPanel(container, error);
    throw error;
  }
  // A name for assistive technology, and keys passed to the game (role application) while it has focus.
  instance.canvas.setAttribute('role', 'application');
  instance.canvas.setAttribute('aria-roledescription', 'game');
  instance.canvas.setAttribute('aria-label', options.label ?? DEFAULT_GAME_LABEL);
  const sounds: SoundBoard = createSoundBoard({ volume: settings.volume, muted: settings.muted || muted });

  let levelIndex = startLevel;
  let screen: MenuScreen | null = null;
  /** Seconds the level-complete banner has been up. */
  let bannerTime = 0;
  let drawnSize = '';

  const maze = () => mazeOf(instance.world)!;
  const show = (next: MenuScreen | null): void => {
    screen = next;
    ui.show(next);
    drawnSize = ''; // the frame behind a new screen is drawn once more
    // Keys held when a menu opens would otherwise still be held when play resumes.
    for (const action of [...instance.world.input.held]) releaseAction(instance.world.input, action);
    updateLoop();
    requestRedraw();
  };

  // Drawn only when seen (visibility.ts). The loop runs while the game plays, in view, in a shown
  // tab. Behind a menu, with the context lost, offscreen or in a hidden tab it runs none, and a
  // still screen is drawn once, when it changes.
  const plays = (): boolean => screen === null || screen.kind === 'levelComplete';
  const visibility = watchVisibility(container, (now) => {
    const visible = isSeen(now);
    if (visible === seen) return;
    seen = visible;
    // Play does not go on unseen. A deterministic game runs only by step(): a hidden tab pauses it,
    // as any game, but being scrolled away does not.
    if (!visible && screen === null && (!deterministic || !now.tabShown)) handle.pause();
    options.onEvent?.('visibility', { visible });
    updateLoop();
    requestRedraw();
  });
  function updateLoop(): void {
    if (deterministic || destroyed) return;
    const run = plays() && seen;
    if (run !== looping) {
      looping = run;
      if (run) instance.start();
      else instance.stop();
    }
    updateMenuPolling();
  }
  /** A still screen drawn once by the instance (it does nothing while the loop runs, which draws anyway). */
  function requestRedraw(): void {
    // Not yet built during mountGhostlight's first resize: the first screen's show() asks again.
    const built = instance as GhostlightInstance | undefined;
    if (!destroyed && seen) built?.requestDraw();
  }
  // The Gamepad API has no events for buttons: behind a menu, with no loop to poll it, a connected
  // pad is polled a few times a second, so that Start and A still work there.
  const gamepadConnected = (): boolean => typeof navigator.getGamepads === 'function' && navigator.getGamepads().some((pad) => pad !== null);
  function updateMenuPolling(): void {
    const wanted = controls && !deterministic && !destroyed && !looping && seen && gamepadConnected();
    if (wanted && menuPoll === null) {
      menuPoll = setInterval(() => {
        devices.gamepad.poll();
        if (!plays()) instance.world.input.pressed.clear();
      }, MENU_GAMEPAD_POLL_MS);
    } else if (!wanted && menuPoll !== null) {
      clearInterval(menuPoll);
      menuPoll = null;
    }
  }

  let devices = attachDevices();
  function attachDevices(): { gamepad: GamepadPoller; detach: () => void } {
    if (!controls) return { gamepad: { poll() {} }, detach() {} };
    const input = instance.world.input;
    const detachTouch = attachTouchControls(container, input, { pad: options.touchpad ?? 'auto' });
    const gamepad = createGamepadPoller(input, { onPause: togglePause, onConfirm: confirm });
    return { gamepad, detach: detachTouch };
  }

  function loadLevel(index: number, progress: GameProgress): void {
    const level = levels[index]!;
    const grid = createMazeGrid(level, origin);
    instance.loadScene(mazeScene(level, grid), (world, names) => attachMaze(world, names, level, progress, grid));
    levelIndex = index;
    devices.detach();
    devices = attachDevices();
  }

  function uiActions() {
    return {
      start: () => handle.start(),
      resume: () => handle.resume(),
      restart: () => handle.restart(),
      openSettings: (returnTo: 'title' | 'paused') => show({ kind: 'settings', returnTo }),
      closeSettings: () => show(screen?.kind === 'settings' && screen.returnTo === 'title' ? titleScreen() : { kind: 'paused' }),
      changeSettings: (next: Settings) => changedByPlayer(next),
    };
  }

  // A lost context pauses the game behind a screen that says why; when it is back, the player finds
  // the screen they left (play and the level-complete banner come back as the pause screen).
  let screenBeforeLoss: MenuScreen | null = null;
  function onContextLost(): void {
    if (screen?.kind === 'graphicsLost') return;
    screenBeforeLoss = screen === null || screen.kind === 'levelComplete' ? { kind: 'paused' } : screen;
    show({ kind: 'graphicsLost' });
    options.onEvent?.('context-lost', {});
  }
  function onContextRestored(): void {
    show(screenBeforeLoss ?? { kind: 'paused' });
    screenBeforeLoss = null;
    options.onEvent?.('context-restored', {});
  }

  function titleScreen(): MenuScreen {
    return { kind: 'title', levelCount: levels.length };
  }

  /** A change in the settings menu: the player's, kept in storage. */
  function changedByPlayer(next: Settings): void {
    // What the player picks replaces the page's from now on; the page's other choices stay, and
    // are not saved as the player's.
    const kept: Partial<Settings> = {};
    for (const field of Object.keys(pageChoices) as (keyof Settings)[]) {
      if (next[field] !== settings[field]) delete pageChoices[field];
      else Object.assign(kept, { [field]: playerSettings[field] });
    }
    playerSettings = { ...next, ...kept };
    saveSettings(storage, playerSettings, (message) => console.warn(message));
    applySettings(effectiveSettings());
  }

  function applySettings(next: Settings): void {
    settings = next;
    sounds.setVolume(settings.volume);
    sounds.setMuted(settings.muted || muted);
    instance.setQuality(QUALITY_PRESETS[settings.quality]);
    instance.setReduceFlashing(settings.reduceFlashing);
    ui.setSettings(settings);
    drawnSize = '';
  }

  function togglePause(): void {
    if (screen === null) handle.pause();
    else if (screen.kind === 'paused') handle.resume();
    else if (screen.kind === 'settings' && screen.returnTo === 'paused') show({ kind: 'paused' });
  }

  function confirm(): void {
    if (screen?.kind === 'title') handle.start();
    else if (screen?.kind === 'paused') handle.resume();
    else if (screen?.kind === 'gameOver' || screen?.kind === 'won') handle.restart();
  }

  function playEvents(): void {
    const current = maze();
    for (const event of current.events) {
      const sound = EVENT_SOUNDS[event.kind];
      if (sound) sounds.play(sound);
      const notify = options.onEvent;
      if (!notify) continue;
      if (event.points > 0) notify('score', { score: current.progress.score, points: event.points });
      if (event.kind === 'death') notify('life-lost', { lives: current.progress.lives });
      if (event.kind === 'levelComplete') notify('level-complete', { level: levelIndex + 1, levelName: current.level.name, score: current.progress.score });
      if (event.kind === 'gameOver') notify('game-over', { score: current.progress.score, level: levelIndex + 1 });
    }
  }

  function afterFrame(delta: number): void {
    const current = maze();
    if (current.phase === 'over' && screen === null) {
      show({ kind: 'gameOver', score: current.progress.score, level: levelIndex + 1 });
    } else if (current.phase === 'cleared') {
      if (screen === null) {
        show({ kind: 'levelComplete', level: levelIndex + 1, levelName: current.level.name, score: current.progress.score });
        bannerTime = 0;
      } else if (screen.kind === 'levelComplete') {
        bannerTime += delta;
        if (bannerTime >= LEVEL_BANNER_SECONDS) {
          if (levelIndex + 1 < levels.length) {
            loadLevel(levelIndex + 1, current.progress);
            show(null);
          } else {
            show({ kind: 'won', score: current.progress.score });
          }
        }
      }
    }
  }

  const hud: HudValues = { score: 0, lives: 0, level: 0, levelCount: levels.length, levelName: '', pelletsLeft: 0 };
  /** One fixed step of the game: the world runs in play and under the level-complete banner. */
  function simulate(delta: number): void {
    devices.gamepad.poll();
    const world = instance.world;
    if (screen === null || screen.kind === 'levelComplete') {
      runFrame(world, delta, MAZE_SIMULATION);
      playEvents();
      afterFrame(delta);
    } else {
      world.input.pressed.clear();
    }
  }
  /** Once per animation frame, after its steps: the world as they left it, and the HUD. */
  function draw(): void {
    const world = instance.world;
    if (screen === null || screen.kind === 'levelComplete') {
      drawSteppedWorld(world);
    } else {
      // Behind a menu the world stands still; it is drawn again only when the picture could have
      // changed (a new screen, a resize, another quality), not every frame.
      const size = `${instance.canvas.width}x${instance.canvas.height}`;
      if (size !== drawnSize) {
        redraw(world);
        drawnSize = size;
      }
    }
    const current = maze();
    // One object, refilled each frame; the HUD writes to the page only what changed.
    hud.score = current.progress.score;
    hud.lives = current.progress.lives;
    hud.level = levelIndex + 1;
    hud.levelName = current.level.name;
    hud.pelletsLeft = current.pelletsLeft;
    ui.setHud(hud);
  }

  const onKeyDown = (event: Event): void => {
    const key = event as KeyboardEvent;
    sounds.unlock();
    if (key.ctrlKey || key.metaKey || key.altKey) return;
    if (key.code === 'Escape' || key.code === 'KeyP') {
      event.preventDefault();
      togglePause();
    }
  };
  const onPointerDown = (): void => sounds.unlock();
  const keyTarget = options.keyboardTarget ?? window;
  if (controls) keyTarget.addEventListener('keydown', onKeyDown);
  container.addEventListener('pointerdown', onPointerDown);
  window.addEventListener('gamepadconnected', updateMenuPolling);
  window.addEventListener('gamepaddisconnected', updateMenuPolling);

  function scriptedAction(code: string, where: string): Action | null {
    const action = KEY_BINDINGS[code];
    if (action) return action;
    if (!MENU_KEYS.includes(code)) {
      throw new GhostlightInputError(
        `${where}: key "${code}" does nothing in the game; expected a KeyboardEvent.code of ${[...Object.keys(KEY_BINDINGS), ...MENU_KEYS].join(', ')}`,
      );
    }
    return null;
  }

  const handle: GameSession = {
    get instance() {
      return instance;
    },
    levels,
    deterministic,
    get settings() {
      return settings;
    },
    step(frames = 1) {
      if (!deterministic) throw new Error('step: only in deterministic mode; the real-time loop runs the game otherwise');
      if (!(Number.isInteger(frames) && frames >= 0)) throw new GhostlightInputError(`step: frames is ${frames}; expected a whole number >= 0`);
      instance.step(frames);
    },
    state() {
      return {
        screen: screen ? screen.kind : 'playing',
        level: levelIndex + 1,
        levelCount: levels.length,
        ...readMaze(instance.world, maze()),
        soundsPlayed: sounds.played,
      };
    },
    press(code) {
      const action = scriptedAction(code, 'press');
      if (action) {
        // Down and up between two frames: the next frame still sees it as pressed.
        pressAction(instance.world.input, action);
        releaseAction(instance.world.input, action);
      } else if (code === 'Enter') {
        confirm();
      } else {
        togglePause();
      }
    },
    hold(code) {
      const action = scriptedAction(code, 'hold');
      if (!action) throw new GhostlightInputError(`hold: key "${code}" opens or closes menus; press it instead`);
      pressAction(instance.world.input, action);
    },
    release(code) {
      const action = scriptedAction(code, 'release');
      if (action) releaseAction(instance.world.input, action);
    },
    capture() {
      return captureFrame(instance.world);
    },
    setQuality(name) {
      pageChoices.quality = checkSettings('setQuality', { ...settings, quality: name }).quality;
      applySettings(effectiveSettings());
    },
    setMuted(value) {
      if (typeof value !== 'boolean') throw new GhostlightInputError(`setMuted: muted is ${JSON.stringify(value)}; expected true or false`);
      muted = value;
      sounds.setMuted(settings.muted || muted);
    },
    start() {
      if (screen?.kind !== 'title') return;
      show(null);
      instance.canvas.focus();
    },
    pause() {
      if (screen === null) show({ kind: 'paused' });
    },
    resume() {
      if (screen?.kind === 'paused') {
        show(null);
        instance.canvas.focus();
      }
    },
    restart() {
      // Not while the graphics are lost: play would go on unseen.
      if (screen?.kind === 'graphicsLost') return;
      loadLevel(0, { score: 0, lives: STARTING_LIVES });
      show(null);
      instance.canvas.focus();
    },
    destroy() {
      if (destroyed) return;
      destroyed = true;
      instance.stop();
      if (controls) keyTarget.removeEventListener('keydown', onKeyDown);
      container.removeEventListener('pointerdown', onPointerDown);
      visibility.stop();
      window.removeEventListener('gamepadconnected', updateMenuPolling);
      window.removeEventListener('gamepaddisconnected', updateMenuPolling);
      if (menuPoll !== null) clearInterval(menuPoll);
      devices.detach();
      sounds.destroy();
      ui.destroy();
      instance.destroy();
    },
  };

  show(options.skipTitle ? null : titleScreen());
  return handle;
}
