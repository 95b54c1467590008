// The custom element tests' host page. The levels are set as properties before the element is
// defined, as a page whose script runs early might: the element must still pick them up.

import { defineGhostlightGame } from '../../src/embed/element';

/** Three pellets to the player's left, so ArrowLeft scores within a few frames; one slow ghost far right. */
const TINY_LEVEL = ['name: Element Tiny', 'player-speed: 8', 'ghost-speed: 1', '---', '###########', '#...P    G#', '###########', ''].join('\n');

declare global {
  interface Window {
    elementPage?: { define: typeof defineGhostlightGame; level: string };
  }
}

for (const element of document.querySelectorAll('ghostlight-game')) {
  // Not yet upgraded: this is a plain own property until defineGhostlightGame() runs.
  (element as unknown as { level: string }).level = TINY_LEVEL;
}
defineGhostlightGame();
window.elementPage = { define: defineGhostlightGame, level: TINY_LEVEL };
document.body.dataset.elementPage = 'loaded';
