// The page entry: mounts the game into #app with the options the URL asks for, and exposes the
// instance as window.ghostlight (tests drive it; players can poke at it from the console).

import { mountGhostlight, type GhostlightInstance } from './app/mount';
import { optionsFromUrl } from './app/urlOptions';
import { showErrorPanel } from './app/errorPanel';

declare global {
  interface Window {
    ghostlight?: GhostlightInstance;
  }
}

const container = document.getElementById('app');
if (!container) throw new Error('index.html has no #app element to mount Ghostlight into');

try {
  const options = optionsFromUrl(location.search);
  const instance = mountGhostlight(container, { ...options, keyboardTarget: window });
  window.ghostlight = instance;
  if (instance.deterministic) {
    // Tests step frames themselves; draw the first one so the page is never blank.
    instance.step(1);
  } else {
    instance.start();
    instance.canvas.focus();
  }
  document.body.dataset.ghostlight = 'ready';
} catch (error) {
  // mountGhostlight shows its own panel; errors before it (bad URL flags) need one too.
  if (!container.querySelector('.ghostlight-error')) showErrorPanel(container, error);
  document.body.dataset.ghostlight = 'error';
  console.error(error);
}
