// The embedding tests' host page: the library's public entry, put where page.evaluate can reach it.

import * as Ghostlight from '../../src/embed/index';

declare global {
  interface Window {
    GhostlightEmbed?: typeof Ghostlight;
  }
}

window.GhostlightEmbed = Ghostlight;
document.body.dataset.embed = 'loaded';
