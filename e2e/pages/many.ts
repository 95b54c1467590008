// The many-games test page: `?count=` elements of level 1 (40 by default), each with its own seed,
// and a log of what they told the page.

import { defineGhostlightGame } from '../../src/embed/element';

interface ManyPageLog {
  /** performance.now() at each element's `ready`. */
  ready: number[];
  lost: number;
  restored: number;
  errors: string[];
}

declare global {
  interface Window {
    manyPage?: { log: ManyPageLog; elements: HTMLElement[] };
  }
}

const count = Number(new URLSearchParams(location.search).get('count') ?? 40);
const log: ManyPageLog = { ready: [], lost: 0, restored: 0, errors: [] };
const grid = document.getElementById('grid')!;
const elements: HTMLElement[] = [];
for (let i = 0; i < count; i++) {
  const element = document.createElement('ghostlight-game');
  element.setAttribute('level', 'level1');
  element.setAttribute('seed', String(i + 1));
  element.setAttribute('muted', '');
  element.setAttribute('label', `Game ${i + 1}`);
  element.addEventListener('ready', () => log.ready.push(performance.now()));
  element.addEventListener('context-lost', () => log.lost++);
  element.addEventListener('context-restored', () => log.restored++);
  element.addEventListener('error', (event) => log.errors.push((event as CustomEvent<{ message: string }>).detail.message));
  grid.append(element);
  elements.push(element);
}
defineGhostlightGame();
window.manyPage = { log, elements };
document.body.dataset.manyPage = 'loaded';
