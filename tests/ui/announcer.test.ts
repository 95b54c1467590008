// The live region's wording and pacing: lives and level said at once, a changed score alone at most
// once every SCORE_EVERY_UPDATES updates, nothing written when nothing is to be said.

import { describe, expect, it } from 'vitest';
import { announcement, createAnnouncer, SCORE_EVERY_UPDATES } from '../../src/ui/announcer';
import type { HudValues } from '../../src/ui/hud';

/** Just enough of a document for the region: an element that records its text and attributes. */
function standInDocument() {
  const element = { className: '', textContent: '', style: {}, attributes: {} as Record<string, string>, writes: 0 };
  const recorded = new Proxy(element, {
    set(target, key, value) {
      if (key === 'textContent') target.writes++;
      (target as Record<string | symbol, unknown>)[key] = value;
      return true;
    },
  });
  const setAttribute = (name: string, value: string): void => {
    element.attributes[name] = value;
  };
  Object.assign(element, { setAttribute });
  return { doc: { createElement: () => recorded as unknown as HTMLElement } as unknown as Pick<Document, 'createElement'>, element };
}

const START: HudValues = { score: 0, lives: 3, level: 1, levelCount: 3, levelName: 'First Light', pelletsLeft: 100 };

describe('the announcer', () => {
  it('is a polite status region and says the state at once', () => {
    const { doc, element } = standInDocument();
    const announcer = createAnnouncer(doc);
    expect(element.attributes).toEqual({ role: 'status', 'aria-live': 'polite' });
    announcer.update(START);
    expect(element.textContent).toBe('Score 0. 3 lives. Level 1 of 3, First Light.');
    expect(announcement({ ...START, lives: 1, levelName: '' })).toBe('Score 0. 1 life. Level 1 of 3.');
  });

  it('says a lost life or a new level at once, and a changed score alone only every SCORE_EVERY_UPDATES updates', () => {
    const { doc, element } = standInDocument();
    const announcer = createAnnouncer(doc);
    announcer.update(START);
    expect(element.writes).toBe(1);
    // A pellet every frame: not one announcement each.
    for (let frame = 1; frame < SCORE_EVERY_UPDATES; frame++) announcer.update({ ...START, score: frame * 10 });
    expect(element.writes).toBe(1);
    announcer.update({ ...START, score: SCORE_EVERY_UPDATES * 10 });
    expect(element.writes).toBe(2);
    expect(element.textContent).toBe(`Score ${SCORE_EVERY_UPDATES * 10}. 3 lives. Level 1 of 3, First Light.`);
    announcer.update({ ...START, score: SCORE_EVERY_UPDATES * 10, lives: 2 });
    expect(element.writes).toBe(3);
    expect(element.textContent).toContain('2 lives');
    announcer.update({ ...START, score: SCORE_EVERY_UPDATES * 10, lives: 2, level: 2, levelName: 'Second' });
    expect(element.textContent).toBe(`Score ${SCORE_EVERY_UPDATES * 10}. 2 lives. Level 2 of 3, Second.`);
    // Nothing new: nothing written, however long.
    const writes = element.writes;
    for (let frame = 0; frame < 3 * SCORE_EVERY_UPDATES; frame++) announcer.update({ ...START, score: SCORE_EVERY_UPDATES * 10, lives: 2, level: 2, levelName: 'Second' });
    expect(element.writes).toBe(writes);
  });
});
