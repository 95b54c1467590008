// Two independent games on one page: A through mount(), B as <ghostlight-game>, both reporting into
// one event log. Values reach the page only through textContent: a level's name or an error message
// is text from outside the page and must never be parsed as HTML.
import {
  defineGhostlightGame,
  mount,
  type GhostlightEventMap,
  type GhostlightEventType,
  type GhostlightGame,
  type GhostlightGameElement,
} from '../src/embed/index';

const EVENT_TYPES: readonly GhostlightEventType[] = ['score', 'life-lost', 'level-complete', 'game-over', 'error'];

/** A game eats a pellet every few frames: old lines go so that the log does not grow without end. */
const MAX_LOG_LINES = 200;

function required<T extends Element>(selector: string): T {
  const element = document.querySelector<T>(selector);
  if (!element) throw new Error(`examples/index.html has no ${selector}`);
  return element;
}

const log = required<HTMLOListElement>('#event-log');

function describe<K extends GhostlightEventType>(type: K, detail: GhostlightEventMap[K]): string {
  // An Error does not survive JSON.stringify (it becomes {}); its message is what a reader wants.
  if (type === 'error') return (detail as GhostlightEventMap['error']).message;
  return JSON.stringify(detail);
}

function record<K extends GhostlightEventType>(source: string, type: K, detail: GhostlightEventMap[K]): void {
  const line = document.createElement('li');
  if (type === 'error') line.className = 'error';
  const from = document.createElement('span');
  from.className = 'source';
  from.textContent = `${new Date().toLocaleTimeString()} ${source}`;
  line.append(from, document.createTextNode(` ${type} ${describe(type, detail)}`));
  log.append(line);
  while (log.childElementCount > MAX_LOG_LINES) log.firstElementChild?.remove();
  log.scrollTop = log.scrollHeight;
}

// A: the function API. Listeners added right after mount() hear everything, the failure to start
// included, so `ready` needs no handler of its own here.
const gameA: GhostlightGame = mount(required<HTMLDivElement>('#game-a'), { level: 'level1', seed: 1 });
for (const type of EVENT_TYPES) {
  gameA.on(type, (detail) => record('A', type, detail));
}

// B: the element, whose attributes in the HTML are its options; its events are DOM CustomEvents.
defineGhostlightGame();
const gameB = required<GhostlightGameElement>('ghostlight-game');
for (const type of EVENT_TYPES) {
  gameB.addEventListener(type, (event) => record('B', type, event.detail));
}

// Before a game is ready (or after it failed) pause/resume throw; the log says so instead.
function each(action: 'pause' | 'resume'): void {
  const games: [string, () => void][] = [
    ['A', () => gameA[action]()],
    ['B', () => gameB[action]()],
  ];
  for (const [source, call] of games) {
    try {
      call();
    } catch (error) {
      record(source, 'error', { error: error as Error, message: (error as Error).message });
    }
  }
}

required<HTMLButtonElement>('#pause-all').addEventListener('click', () => each('pause'));
required<HTMLButtonElement>('#resume-all').addEventListener('click', () => each('resume'));
required<HTMLButtonElement>('#clear-log').addEventListener('click', () => log.replaceChildren());
