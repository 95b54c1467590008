// The page entry: mounts the maze game (or, with ?scene=room, the lit demo room the renderer's tests
// use) into #app with the options the URL asks for. The game is exposed as window.ghostlightGame,
// the room's bare instance as window.ghostlight (tests drive them; players can poke at them from
// the console). Two names, so that nobody steps the game's world past its screens by mistake. In
// deterministic mode the test instruments (src/testing/) are loaded too, as window.ghostlightInstruments.

import { startGame, type GameHandle } from './app/handle.js';
import { mountGhostlight, type GhostlightInstance } from './app/mount.js';
import { optionsFromUrl, pageFlagsFromUrl } from './app/urlOptions.js';
import { showErrorPanel } from './app/errorPanel.js';
import { BUNDLED_LEVELS } from './maze/bundledLevels.js';
import type { GhostlightWorld } from './ecs/world.js';
import type { Instruments } from './testing/instruments.js';

declare global {
  interface Window {
    ghostlight?: GhostlightInstance;
    ghostlightGame?: GameHandle;
    ghostlightInstruments?: Instruments;
  }
}

/** Loaded on demand, so that a page played for real never downloads the tests' code. */
async function exposeInstruments(currentWorld: () => GhostlightWorld): Promise<void> {
  const { createInstruments } = await import('./testing/instruments.js');
  window.ghostlightInstruments = createInstruments(currentWorld);
}

const container = document.getElementById('app');
if (!container) throw new Error('index.html has no #app element to mount Ghostlight into');

async function main(app: HTMLElement): Promise<void> {
  const options = { ...optionsFromUrl(location.search), keyboardTarget: window };
  const flags = pageFlagsFromUrl(location.search, BUNDLED_LEVELS.map((level) => level.file));
  if (flags.scene === 'room') {
    const instance = mountGhostlight(app, options);
    window.ghostlight = instance;
    if (instance.deterministic) {
      await exposeInstruments(() => instance.world);
      // Tests step frames themselves; draw the first one so the page is never blank.
      instance.step(1);
    } else {
      instance.start();
      instance.canvas.focus();
    }
    return;
  }
  const { seed, deterministic, fixedStep, size } = options;
  const game = startGame(app, () => ({ modal: true, seed, deterministic, fixedStep, size, keyboardTarget: window, levels: flags.levels, startLevel: flags.startLevel, skipTitle: flags.skipTitle, mazeOrigin: flags.mazeOrigin, ...(flags.sound ? { muted: false } : {}), baseUrl: new URL(import.meta.env.BASE_URL, location.href).href }));
  // The game draws its first frame when ready, so the page is never blank; deterministic tests
  // step the rest themselves. (Focus stays where the title screen put it: on its Start button.)
  await game.ready;
  window.ghostlightGame = game;
  if (game.deterministic) await exposeInstruments(() => game.instance.world);
}

main(container).then(
  () => {
    document.body.dataset.ghostlight = 'ready';
  },
  (error: unknown) => {
    // The mounts show their own panel; errors before them (bad URL flags) need one too.
    if (!container.querySelector('.ghostlight-error')) showErrorPanel(container, error);
    document.body.dataset.ghostlight = 'error';
    console.error(error);
  },
);
