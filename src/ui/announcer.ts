// The game's polite live region: what a screen reader says as the game goes on. Lives and the
// level are said when they change; the score, which changes with every pellet, at most once every
// SCORE_EVERY_UPDATES updates (about two seconds of play), and with any other change.

import { formatCount, livesLabel, type HudValues } from './hud.js';

/** Updates between two announcements of a changed score alone: 120 frames, about 2 s at 60 Hz. */
export const SCORE_EVERY_UPDATES = 120;

export interface Announcer {
  readonly element: HTMLElement;
  /** Called with the HUD's values each frame; writes to the region only when something is to be said. */
  update(values: HudValues): void;
}

export function announcement(values: HudValues): string {
  const level = `Level ${formatCount(values.level)} of ${formatCount(values.levelCount)}${values.levelName ? `, ${values.levelName}` : ''}`;
  return `Score ${formatCount(values.score)}. ${livesLabel(values.lives)}. ${level}.`;
}

/** `doc`: where the region is made (tests pass a stand-in). */
export function createAnnouncer(doc: Pick<Document, 'createElement'> = document): Announcer {
  const element = doc.createElement('div');
  element.className = 'ghostlight-announcer';
  element.setAttribute('role', 'status');
  element.setAttribute('aria-live', 'polite');
  // Visually hidden, still read.
  Object.assign(element.style, {
    position: 'absolute', width: '1px', height: '1px', overflow: 'hidden', clipPath: 'inset(50%)', whiteSpace: 'nowrap',
  });
  let said: HudValues | null = null;
  let sinceScore = 0;
  return {
    element,
    update(values) {
      sinceScore++;
      const changedMore = !said || values.lives !== said.lives || values.level !== said.level || values.levelName !== said.levelName;
      const scoreDue = said !== null && values.score !== said.score && sinceScore >= SCORE_EVERY_UPDATES;
      if (!changedMore && !scoreDue) return;
      element.textContent = announcement(values);
      said = { ...values };
      sinceScore = 0;
    },
  };
}
