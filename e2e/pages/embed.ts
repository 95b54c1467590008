// The embedding tests' host page: the library's public entry, put where page.evaluate can reach it.

import * as Ghostlight from '../../src/embed/index';
import { mountGame } from '../../src/app/game';

declare global {
  interface Window {
    GhostlightEmbed?: typeof Ghostlight;
    /** The layer under mount(), whose handle reaches the world: for tests that must write into it. */
    GhostlightGameLayer?: { mountGame: typeof mountGame };
  }
}

window.GhostlightEmbed = Ghostlight;
window.GhostlightGameLayer = { mountGame };
document.body.dataset.embed = 'loaded';
