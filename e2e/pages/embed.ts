// The embedding tests' host page: the library's public entry, put where page.evaluate can reach it.

import * as Ghostlight from '../../src/embed/index';
import { startGame } from '../../src/app/handle';

declare global {
  interface Window {
    GhostlightEmbed?: typeof Ghostlight;
    /** The layer under mount(), whose handle reaches the world: for tests that must write into it. */
    GhostlightGameLayer?: { startGame: typeof startGame };
  }
}

window.GhostlightEmbed = Ghostlight;
window.GhostlightGameLayer = { startGame };
document.body.dataset.embed = 'loaded';
