// The game's HUD and menus as one DOM overlay over the canvas, with no game logic: the game tells it
// what to show (setHud, show, setSettings) and it tells the game what the player asked for (the
// actions). It lives inside the game's container, never assumes it is the whole page, and takes
// away everything it added on destroy.
//
// DOM hooks for tests and embedders:
//   .ghostlight-ui                       the overlay root (one per createGameUi)
//   .ghostlight-hud                      the top bar; [data-hud="score"|"pellets"] hold digits only,
//                                        [data-hud="lives"] hearts with aria-label "3 lives" and
//                                        data-value="3", [data-hud="level"] "2 / 3 · Name"
//   .ghostlight-menu[data-screen=kind]   the open menu (absent while playing)
//   button[data-action=start|resume|restart|settings|back]
//   [data-setting=volume|muted|quality]  the settings controls; [data-menu="score"] digits only

import { checkSettings, type Settings } from '../settings/playerSettings.js';
import { GhostlightInputError } from '../core/errors.js';
import { createAnnouncer } from './announcer.js';
import { createHud, type HudValues } from './hud.js';
import { createMenu, type GameUiActions, type Menu, type MenuScreen } from './menus.js';
import { injectStyles } from './styles.js';
import { claimContainer } from './containerClaim.js';

export type { HudValues } from './hud.js';
export type { GameUiActions, MenuScreen } from './menus.js';
export { describeQuality } from './menus.js';

export interface GameUi {
  /** Called every frame: touches the DOM only for values that changed. */
  setHud(values: HudValues): void;
  /** null hides every menu (playing); the HUD stays visible except on title and loading. */
  show(screen: MenuScreen | null): void;
  readonly screen: MenuScreen | null;
  /** What the settings panel shows. */
  setSettings(settings: Settings): void;
  /** Removes every element and listener it added; later calls do nothing. */
  destroy(): void;
}

const ACTION_NAMES: readonly (keyof GameUiActions)[] = ['start', 'resume', 'restart', 'openSettings', 'closeSettings', 'changeSettings'];

function sameScreen(a: MenuScreen | null, b: MenuScreen | null): boolean {
  if (a === b) return true;
  if (a === null || b === null || a.kind !== b.kind) return false;
  const fieldsA = a as unknown as Record<string, unknown>;
  const fieldsB = b as unknown as Record<string, unknown>;
  const keys = new Set([...Object.keys(fieldsA), ...Object.keys(fieldsB)]);
  for (const key of keys) if (!Object.is(fieldsA[key], fieldsB[key])) return false;
  return true;
}

function hidesHud(screen: MenuScreen | null): boolean {
  return screen !== null && (screen.kind === 'title' || screen.kind === 'loading');
}

export interface GameUiOptions {
  /**
   * The game is the page (the site's own): its menus are modal, take focus when they open and
   * keep Tab inside. Otherwise (an embed) a menu is an ordinary part of the host page: Tab goes
   * through it and out, and it takes focus only where the game already has it.
   */
  modal?: boolean;
  /** Menus take focus when they open even when the game does not have it (not modal). */
  autofocus?: boolean;
}

export function createGameUi(container: HTMLElement, actions: GameUiActions, settings: Settings, options: GameUiOptions = {}): GameUi {
  if (!(container instanceof HTMLElement)) {
    throw new GhostlightInputError(`createGameUi: container is ${String(container)}; expected an HTML element to draw into`);
  }
  for (const name of ACTION_NAMES) {
    if (typeof (actions as Partial<GameUiActions> | null)?.[name] !== 'function') {
      throw new GhostlightInputError(`createGameUi: actions.${name} is not a function`);
    }
  }
  let currentSettings = checkSettings('createGameUi', settings);

  // The overlay covers the container, which needs a positioned box for that; put back on destroy.
  const releaseContainer = claimContainer(container);
  const releaseStyles = injectStyles(container);

  const root = document.createElement('div');
  root.className = 'ghostlight-ui';
  const hud = createHud();
  hud.element.hidden = true; // until the first setHud: no empty labels for a frame
  const announcer = createAnnouncer();
  root.append(hud.element, announcer.element);
  container.append(root);

  let hudSet = false;
  let screen: MenuScreen | null = null;
  let menu: Menu | null = null;
  // What had focus before the first menu opened (usually the canvas), given back when play resumes.
  let focusBefore: Element | null = null;
  let destroyed = false;

  const updateHudVisibility = (): void => {
    const hidden = !hudSet || hidesHud(screen);
    if (hud.element.hidden !== hidden) hud.element.hidden = hidden;
  };

  /** What has focus in the game's own tree (its document, or its shadow root), or null. */
  const focusedInTree = (): Element | null => {
    const active = (container.getRootNode() as Document | ShadowRoot).activeElement;
    return active && active !== container.ownerDocument.body ? active : null;
  };

  const giveFocusBack = (): void => {
    const canvas = container.querySelector('canvas');
    const target = focusBefore instanceof HTMLElement && focusBefore.isConnected && !root.contains(focusBefore)
      ? focusBefore
      : canvas && canvas.tabIndex >= 0 ? canvas : null;
    target?.focus({ preventScroll: true });
  };

  const ui: GameUi = {
    setHud(values) {
      if (destroyed) return;
      hud.set(values);
      announcer.update(values);
      if (!hudSet) {
        hudSet = true;
        updateHudVisibility();
      }
    },
    show(next) {
      if (destroyed) return;
      if (sameScreen(screen, next)) {
        screen = next;
        return;
      }
      const wasOpen = menu !== null;
      if (!wasOpen && next !== null) focusBefore = focusedInTree();
      // Focus goes back into the game only from a menu that held it: a player who clicked elsewhere
      // on the page keeps that, and a game that starts with no menu takes none.
      const menuHadFocus = menu !== null && menu.element.contains(focusedInTree());
      menu?.destroy();
      menu = null;
      screen = next;
      updateHudVisibility();
      if (next === null) {
        if (menuHadFocus) giveFocusBack();
        focusBefore = null;
        return;
      }
      const focusInGame = container.contains(focusedInTree());
      menu = createMenu(next, actions, currentSettings, options.modal === true);
      root.append(menu.element);
      // Never from under a page the player is reading: only where the game has focus, or asked to.
      if (options.modal || options.autofocus || focusInGame) menu.focusFirst();
    },
    get screen() {
      return screen;
    },
    setSettings(next) {
      if (destroyed) return;
      currentSettings = checkSettings('setSettings', next);
      menu?.setSettings(currentSettings);
    },
    destroy() {
      if (destroyed) return;
      destroyed = true;
      menu?.destroy();
      menu = null;
      root.remove();
      releaseStyles();
      releaseContainer();
    },
  };
  return ui;
}
