// The menu screens: a centred panel over the dimmed canvas. Each button names what it asks for in
// `data-action`; the menu only calls the game's actions and never changes screen by itself (the
// game answers with show()). Text is set with textContent only and listeners with
// addEventListener only, so the page can run under a strict Content Security Policy.

import type { Settings } from '../settings/playerSettings.js';
import { QUALITY_NAMES, QUALITY_PRESETS, type QualityName } from '../settings/quality.js';
import { formatCount } from './hud.js';

export type MenuScreen =
  | { kind: 'title'; levelCount: number }
  | { kind: 'paused' }
  | { kind: 'settings'; returnTo: 'title' | 'paused' }
  | { kind: 'levelComplete'; level: number; levelName: string; score: number }
  | { kind: 'gameOver'; score: number; level: number }
  | { kind: 'won'; score: number }
  | { kind: 'loading'; what: string }
  /** The WebGL context is gone until the browser restores it: nothing to press, the game waits. */
  | { kind: 'graphicsLost' };

export interface GameUiActions {
  start(): void;
  resume(): void;
  restart(): void;
  openSettings(returnTo: 'title' | 'paused'): void;
  closeSettings(): void;
  changeSettings(settings: Settings): void;
}

export type MenuAction = 'start' | 'resume' | 'restart' | 'settings' | 'back';

/** "Low", "Medium", "High". */
export function qualityTitle(name: QualityName): string {
  return name.charAt(0).toUpperCase() + name.slice(1);
}

/** One line from the preset itself, so the words can never disagree with what the renderer does. */
export function describeQuality(name: QualityName): string {
  const preset = QUALITY_PRESETS[name];
  const lighting = preset.lighting === 'vertex' ? 'per-vertex' : 'per-pixel';
  return `${Math.round(preset.resolutionScale * 100)}% resolution, ${lighting} lighting, up to ${preset.lightBudget} lights`;
}

// Keys a menu keeps to itself: the game listens on window and would move the orb or the camera.
// Escape and P are not among them: the game toggles pause with those.
const MENU_KEYS = new Set(['Enter', 'NumpadEnter', ' ', 'Spacebar', 'Space', 'Tab', 'ArrowUp', 'ArrowDown', 'ArrowLeft', 'ArrowRight']);

const FOCUSABLE = 'button:not([disabled]), input:not([disabled]), select:not([disabled]), [tabindex]:not([tabindex="-1"])';

export interface Menu {
  readonly element: HTMLElement;
  /** Focuses the first button (or, with none, the menu itself). */
  focusFirst(): void;
  /** What the settings controls show; ignored by other screens. */
  setSettings(settings: Settings): void;
  destroy(): void;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, className?: string, text?: string): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (className) node.className = className;
  if (text !== undefined) node.textContent = text;
  return node;
}

function button(action: MenuAction, label: string): HTMLButtonElement {
  const node = el('button', 'ghostlight-menu-button', label);
  node.type = 'button';
  node.setAttribute('data-action', action);
  return node;
}

function scoreLine(score: number): HTMLElement {
  const line = el('p', 'ghostlight-menu-text ghostlight-menu-score', 'Score ');
  const value = el('span', undefined, formatCount(score));
  value.setAttribute('data-menu', 'score');
  line.append(value);
  return line;
}

const CONTROLS: readonly (readonly [string, string])[] = [
  ['Arrows / WASD', 'move'],
  ['P or Esc', 'pause'],
  ['C', 'free camera'],
  ['Touch', 'swipe, or use the pad'],
  ['Gamepad', 'stick or d-pad; Start pauses'],
];

interface SettingsControls {
  volume: HTMLInputElement;
  volumeValue: HTMLElement;
  muted: HTMLInputElement;
  reduceFlashing: HTMLInputElement;
  quality: HTMLSelectElement;
  qualityNote: HTMLElement;
}

function settingRow(name: string, control: HTMLElement, value?: HTMLElement): HTMLLabelElement {
  // The control sits inside its label: associated without ids, so several games fit one page.
  const row = el('label', 'ghostlight-setting');
  row.append(el('span', 'ghostlight-setting-name', name), control);
  if (value) row.append(value);
  return row;
}

function buildSettings(body: HTMLElement): SettingsControls {
  const volume = el('input');
  volume.type = 'range';
  volume.min = '0';
  volume.max = '100';
  volume.step = '1';
  volume.setAttribute('data-setting', 'volume');
  const volumeValue = el('output', 'ghostlight-setting-value');
  volumeValue.setAttribute('aria-hidden', 'true');

  const muted = el('input');
  muted.type = 'checkbox';
  muted.setAttribute('data-setting', 'muted');

  const reduceFlashing = el('input');
  reduceFlashing.type = 'checkbox';
  reduceFlashing.setAttribute('data-setting', 'reduceFlashing');

  const quality = el('select');
  quality.setAttribute('data-setting', 'quality');
  for (const name of QUALITY_NAMES) {
    const option = el('option', undefined, qualityTitle(name));
    option.value = name;
    option.title = describeQuality(name);
    quality.append(option);
  }
  const qualityNote = el('p', 'ghostlight-setting-note');
  qualityNote.setAttribute('data-setting-note', 'quality');

  const list = el('div', 'ghostlight-settings');
  list.append(
    settingRow('Volume', volume, volumeValue),
    settingRow('Mute', muted),
    settingRow('Reduce flashing', reduceFlashing),
    settingRow('Quality', quality),
    qualityNote,
  );
  body.append(list);
  return { volume, volumeValue, muted, reduceFlashing, quality, qualityNote };
}

function showSettings(controls: SettingsControls, settings: Settings): void {
  const percent = String(Math.round(Math.min(1, Math.max(0, settings.volume)) * 100));
  // Only what differs: rewriting the slider's value while it is dragged would fight the pointer.
  if (controls.volume.value !== percent) controls.volume.value = percent;
  controls.volume.setAttribute('aria-valuetext', `${percent}%`);
  controls.volumeValue.textContent = `${percent}%`;
  if (controls.muted.checked !== settings.muted) controls.muted.checked = settings.muted;
  if (controls.reduceFlashing.checked !== settings.reduceFlashing) controls.reduceFlashing.checked = settings.reduceFlashing;
  if (controls.quality.value !== settings.quality) controls.quality.value = settings.quality;
  controls.qualityNote.textContent = `${qualityTitle(settings.quality)}: ${describeQuality(settings.quality)}.`;
}

/** Fills the panel for one screen; returns the settings controls where the screen has them. */
function buildScreen(panel: HTMLElement, screen: MenuScreen): SettingsControls | null {
  const heading = (text: string): HTMLElement => {
    const node = el('h2', 'ghostlight-menu-title', text);
    panel.append(node);
    return node;
  };
  const text = (value: string, extra = ''): HTMLElement => {
    const node = el('p', `ghostlight-menu-text${extra ? ` ${extra}` : ''}`, value);
    panel.append(node);
    return node;
  };
  const buttons = (...nodes: HTMLButtonElement[]): void => {
    const row = el('div', 'ghostlight-menu-buttons');
    row.append(...nodes);
    panel.append(row);
  };

  switch (screen.kind) {
    case 'title': {
      heading('Ghostlight');
      const levels = formatCount(screen.levelCount);
      text(`A lone light in a dark maze: gather every pellet across ${levels} ${levels === '1' ? 'level' : 'levels'}, and keep away from the ghosts.`, 'ghostlight-menu-story');
      const controls = el('dl', 'ghostlight-menu-controls');
      controls.setAttribute('aria-label', 'Controls');
      for (const [keys, what] of CONTROLS) controls.append(el('dt', undefined, keys), el('dd', undefined, what));
      panel.append(controls);
      buttons(button('start', 'Start'), button('settings', 'Settings'));
      return null;
    }
    case 'paused':
      heading('Paused');
      buttons(button('resume', 'Resume'), button('restart', 'Restart'), button('settings', 'Settings'));
      return null;
    case 'settings': {
      heading('Settings');
      const controls = buildSettings(panel);
      buttons(button('back', 'Back'));
      return controls;
    }
    case 'levelComplete':
      heading(`Level ${formatCount(screen.level)} cleared`);
      if (screen.levelName) text(screen.levelName);
      panel.append(scoreLine(screen.score));
      return null;
    case 'gameOver':
      heading('Game over');
      panel.append(scoreLine(screen.score));
      text(`Reached level ${formatCount(screen.level)}`);
      buttons(button('restart', 'Restart'));
      return null;
    case 'won':
      heading('The maze is lit');
      text('Every level cleared.');
      panel.append(scoreLine(screen.score));
      buttons(button('restart', 'Play again'));
      return null;
    case 'loading': {
      const line = text(`Loading ${screen.what}…`);
      line.setAttribute('role', 'status');
      return null;
    }
    case 'graphicsLost': {
      heading('Graphics lost');
      const line = text('The browser took the graphics away (the GPU was reset, or it needed the context). The game waits here until they come back; your score, lives and place are kept.');
      line.setAttribute('role', 'status');
      return null;
    }
  }
}

function screenLabel(screen: MenuScreen): string {
  switch (screen.kind) {
    case 'title': return 'Ghostlight';
    case 'paused': return 'Paused';
    case 'settings': return 'Settings';
    case 'levelComplete': return `Level ${formatCount(screen.level)} cleared`;
    case 'gameOver': return 'Game over';
    case 'won': return 'You won';
    case 'loading': return 'Loading';
    case 'graphicsLost': return 'Graphics lost';
  }
}

/** `modal`: the game is the page, so the menu is a modal dialog that keeps Tab inside (gameUi.ts). */
export function createMenu(screen: MenuScreen, actions: GameUiActions, initialSettings: Settings, modal = false): Menu {
  const element = el('div', 'ghostlight-menu');
  element.tabIndex = -1;
  element.setAttribute('data-screen', screen.kind);
  element.setAttribute('role', 'dialog');
  if (modal) element.setAttribute('aria-modal', 'true');
  element.setAttribute('aria-label', screenLabel(screen));
  const panel = el('div', 'ghostlight-menu-panel');
  element.append(panel);
  const controls = buildScreen(panel, screen);

  let settings: Settings = { ...initialSettings };
  if (controls) showSettings(controls, settings);

  const change = (next: Settings): void => {
    settings = next;
    if (controls) showSettings(controls, settings);
    actions.changeSettings({ ...next });
  };
  const onVolume = (): void => {
    if (!controls) return;
    const volume = Math.min(100, Math.max(0, Number(controls.volume.value) || 0)) / 100;
    if (volume !== settings.volume) change({ ...settings, volume });
  };
  const onMuted = (): void => {
    if (controls && controls.muted.checked !== settings.muted) change({ ...settings, muted: controls.muted.checked });
  };
  const onReduceFlashing = (): void => {
    if (controls && controls.reduceFlashing.checked !== settings.reduceFlashing) change({ ...settings, reduceFlashing: controls.reduceFlashing.checked });
  };
  const onQuality = (): void => {
    if (!controls) return;
    const quality = QUALITY_NAMES.find((name) => name === controls.quality.value);
    if (quality && quality !== settings.quality) change({ ...settings, quality });
  };

  const onClick = (event: MouseEvent): void => {
    const target = event.target instanceof Element ? event.target.closest('button[data-action]') : null;
    if (!target || !element.contains(target)) return;
    switch (target.getAttribute('data-action') as MenuAction) {
      case 'start': actions.start(); break;
      case 'resume': actions.resume(); break;
      case 'restart': actions.restart(); break;
      case 'settings': actions.openSettings(screen.kind === 'paused' ? 'paused' : 'title'); break;
      case 'back': actions.closeSettings(); break;
    }
  };

  const focusables = (): HTMLElement[] =>
    Array.from(panel.querySelectorAll<HTMLElement>(FOCUSABLE)).filter((node) => !node.closest('[hidden]'));

  const onKeyDown = (event: KeyboardEvent): void => {
    if (!MENU_KEYS.has(event.key) && !MENU_KEYS.has(event.code)) return;
    if (event.key === 'Tab') {
      // In an embed Tab goes on through the host page (no keyboard trap, WCAG 2.1.2).
      if (!modal) return;
    }
    event.stopPropagation();
    if (event.key !== 'Tab') return;
    // Modal: Tab and Shift-Tab go round the menu's own controls and never leave it.
    event.preventDefault();
    const nodes = focusables();
    if (nodes.length === 0) return;
    const active = (element.getRootNode() as Document | ShadowRoot).activeElement;
    const index = nodes.findIndex((node) => node === active);
    const step = event.shiftKey ? -1 : 1;
    const next = index < 0 ? (event.shiftKey ? nodes.length - 1 : 0) : (index + step + nodes.length) % nodes.length;
    nodes[next]?.focus();
  };

  // A press on the dimmed backdrop would take focus off the menu (to the page body), after which
  // Enter and Tab no longer reach it: keep focus where it is.
  const onPointerDown = (event: MouseEvent): void => {
    if (event.target === element || event.target === panel) event.preventDefault();
  };

  element.addEventListener('click', onClick);
  element.addEventListener('keydown', onKeyDown);
  element.addEventListener('mousedown', onPointerDown);
  controls?.volume.addEventListener('input', onVolume);
  controls?.volume.addEventListener('change', onVolume);
  controls?.muted.addEventListener('change', onMuted);
  controls?.reduceFlashing.addEventListener('change', onReduceFlashing);
  controls?.quality.addEventListener('change', onQuality);

  return {
    element,
    focusFirst() {
      // With no button (loading, level cleared) the menu itself takes focus, so keys pressed
      // meanwhile still stop here rather than steer the orb behind it.
      const first = panel.querySelector<HTMLButtonElement>('button:not([disabled])') ?? element;
      first.focus({ preventScroll: true });
    },
    setSettings(next) {
      settings = { ...next };
      if (controls) showSettings(controls, settings);
    },
    destroy() {
      element.removeEventListener('click', onClick);
      element.removeEventListener('keydown', onKeyDown);
      element.removeEventListener('mousedown', onPointerDown);
      controls?.volume.removeEventListener('input', onVolume);
      controls?.volume.removeEventListener('change', onVolume);
      controls?.muted.removeEventListener('change', onMuted);
      controls?.reduceFlashing.removeEventListener('change', onReduceFlashing);
      controls?.quality.removeEventListener('change', onQuality);
      element.remove();
    },
  };
}
