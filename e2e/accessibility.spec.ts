// An embedded game is a good citizen of its host page's keyboard: nothing in it takes focus by
// itself, Tab passes through its controls and out the other side (no keyboard trap, WCAG 2.1.2),
// Escape leaves its pause menu, and assistive technology finds its name, its controls and a polite
// live region with the score, lives and level.

import { expect, test, type Page } from '@playwright/test';

/** The embed test page with a button before the game's box and one after it. */
async function openHostPage(page: Page, options: Record<string, unknown>): Promise<void> {
  await page.goto('/e2e/pages/embed.html');
  await page.waitForFunction(() => document.body.dataset.embed === 'loaded');
  await page.evaluate(async (mountOptions) => {
    const first = document.createElement('button');
    first.id = 'first';
    first.textContent = 'host first';
    const last = document.createElement('button');
    last.id = 'last';
    last.textContent = 'host last';
    document.body.prepend(first);
    document.body.append(last);
    const game = window.GhostlightEmbed!.mount(document.getElementById('one')!, { deterministic: true, size: { width: 160, height: 120 }, level: 'level1', storage: null, ...mountOptions });
    (window as unknown as { game: typeof game }).game = game;
    await game.ready;
  }, options);
}

/** What has focus, as a test can name it. */
const focused = (page: Page) => page.evaluate(() => {
  const active = document.activeElement;
  if (!active || active === document.body) return 'body';
  if (active.id) return `#${active.id}`;
  if (active instanceof HTMLCanvasElement) return 'canvas';
  return `${active.tagName.toLowerCase()}:${active.textContent?.trim() ?? ''}`;
});

test('nothing takes focus by itself; Tab goes from the host\'s first button through the game to its last', async ({ page }) => {
  await openHostPage(page, {});
  expect(await focused(page), 'after the game is ready').toBe('body');
  await page.focus('#first');
  const visited: string[] = [];
  for (let press = 0; press < 12 && visited.at(-1) !== '#last'; press++) {
    await page.keyboard.press('Tab');
    visited.push(await focused(page));
  }
  console.log(`Tab order: #first → ${visited.join(' → ')}`);
  // The menu's controls, the canvas (where the keys play), then out; the touch pad is for fingers.
  expect(visited).toEqual(['button:Start', 'button:Settings', 'canvas', '#last']);
  // And back with Shift+Tab, where the game shows its focus ring.
  await page.keyboard.press('Shift+Tab');
  expect(await focused(page)).toBe('canvas');
  expect(await focusRing(page)).toBe('solid');
});

/** The outline drawn over the game (the canvas's focus ring), or "none". */
const focusRing = (page: Page) => page.evaluate(() => getComputedStyle(document.querySelector('#one .ghostlight-ui')!).outlineStyle);

test('the game shows a focus ring when reached by keyboard, and none when clicked', async ({ page }) => {
  await openHostPage(page, { skipTitle: true });
  // A game that starts in play takes no focus by itself either.
  expect(await focused(page)).toBe('body');
  expect(await focusRing(page)).toBe('none');
  // A corner under the HUD, which lets clicks through, away from the touch pad.
  await page.locator('#one canvas').click({ position: { x: 4, y: 4 } });
  expect(await focused(page)).toBe('canvas');
  expect(await focusRing(page)).toBe('none');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Shift+Tab');
  expect(await focused(page)).toBe('canvas');
  expect(await focusRing(page)).toBe('solid');
});

test('Escape opens the pause menu from play and leaves it again, focus staying in the game', async ({ page }) => {
  await openHostPage(page, { skipTitle: true });
  await page.focus('#one canvas');
  await page.keyboard.press('Escape');
  await expect(page.locator('#one .ghostlight-menu[data-screen="paused"]')).toHaveCount(1);
  expect(await focused(page)).toBe('button:Resume');
  await page.keyboard.press('Escape');
  await expect(page.locator('#one .ghostlight-menu')).toHaveCount(0);
  expect(await focused(page)).toBe('canvas');
});

test('the accessibility tree names the game, its controls and a polite live region; no aria-modal in an embed', async ({ page }) => {
  await openHostPage(page, {});
  const tree = await page.locator('#one').ariaSnapshot();
  console.log(tree);
  expect(tree).toContain('application "Ghostlight, a maze game: arrow keys or WASD move, Escape pauses"');
  expect(tree).toMatch(/dialog "Ghostlight"/);
  expect(tree).toContain('button "Start"');
  expect(tree).toContain('button "Settings"');
  expect(tree).toMatch(/status: Score 0\. 3 lives\. Level 1 of 3, First Light\./);
  expect(await page.locator('#one [aria-modal]').count()).toBe(0);
  expect(await page.locator('#one [aria-live="polite"]').count()).toBe(1);

  // The page's own name for it.
  await page.evaluate(() => (window as unknown as { game: { destroy(): void } }).game.destroy());
  await page.evaluate(async () => {
    const game = window.GhostlightEmbed!.mount(document.getElementById('one')!, { deterministic: true, size: { width: 160, height: 120 }, storage: null, label: 'The office maze' });
    await game.ready;
  });
  expect(await page.locator('#one canvas').getAttribute('aria-label')).toBe('The office maze');
});

test('with autofocus the title menu takes focus, as the page asked', async ({ page }) => {
  await openHostPage(page, { autofocus: true });
  expect(await focused(page)).toBe('button:Start');
});

test('under prefers-reduced-motion the ghost lights fade instead of flashing, unless the page says reduce-flashing="false"', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.goto('/e2e/pages/embed.html');
  await page.waitForFunction(() => document.body.dataset.embed === 'loaded');
  const reduced = await page.evaluate(async () => {
    const mountOne = async (options: Record<string, unknown>): Promise<boolean> => {
      const game = window.GhostlightEmbed!.mount(document.getElementById('one')!, { deterministic: true, size: { width: 80, height: 60 }, storage: null, ...options });
      await game.ready;
      // The handle is the game's one (app/handle.ts): its engine instance holds the world.
      const flag = (game as unknown as { instance: { world: { ghostFlicker: { reduced: boolean } } } }).instance.world.ghostFlicker.reduced;
      game.destroy();
      return flag;
    };
    return { byDefault: await mountOne({}), refused: await mountOne({ reduceFlashing: false }) };
  });
  expect(reduced).toEqual({ byDefault: true, refused: false });
  await page.emulateMedia({ reducedMotion: 'no-preference' });
  expect(await page.evaluate(async () => {
    const game = window.GhostlightEmbed!.mount(document.getElementById('one')!, { deterministic: true, size: { width: 80, height: 60 }, storage: null });
    await game.ready;
    return (game as unknown as { instance: { world: { ghostFlicker: { reduced: boolean } } } }).instance.world.ghostFlicker.reduced;
  })).toBe(false);
});
