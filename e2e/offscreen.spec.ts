// A game draws only while it can be seen. Scrolled 3,000 px away or in a hidden tab, a real-time
// game being played pauses, requests no animation frame and draws nothing, and its state stands
// still. Behind a menu (the title, the pause screen) it runs no loop either. The page's
// requestAnimationFrame and WebGL draw calls are counted from before anything loads.

import { expect, test, type Page } from '@playwright/test';
import type { GhostlightState } from '../src/app/gameApi';
import { countAnimationFrames } from './support/animationFrames';

declare global {
  interface Window {
    drawCalls?: { count: number };
    visibilityEvents?: boolean[];
  }
}

test.beforeEach(async ({ page }) => {
  await countAnimationFrames(page);
  await page.addInitScript(() => {
    const draws = { count: 0 };
    window.drawCalls = draws;
    const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...args: unknown[]) => unknown>;
    for (const name of ['drawElements', 'drawArrays', 'drawElementsInstanced', 'drawArraysInstanced']) {
      const original = proto[name]!;
      proto[name] = function (this: unknown, ...args: unknown[]) {
        draws.count++;
        return original.apply(this, args);
      };
    }
  });
});

/** A real-time game in the test page's first box, with room below to scroll it away. */
async function openRealTimeGame(page: Page, skipTitle: boolean): Promise<void> {
  await page.goto('/e2e/pages/embed.html');
  await page.waitForFunction(() => document.body.dataset.embed === 'loaded');
  await page.evaluate(async (skip) => {
    const spacer = document.createElement('div');
    spacer.style.height = '6000px';
    document.body.append(spacer);
    window.visibilityEvents = [];
    const game = window.GhostlightEmbed!.mount(document.getElementById('one')!, { level: 'level1', seed: 3, skipTitle: skip, storage: null });
    game.on('visibility', ({ visible }) => window.visibilityEvents!.push(visible));
    (window as unknown as { game: typeof game }).game = game;
    await game.ready;
  }, skipTitle);
}

const gameState = (page: Page): Promise<GhostlightState> =>
  page.evaluate(() => (window as unknown as { game: { state(): GhostlightState } }).game.state());

/**
 * Animation-frame callbacks and draw calls over one second of the page's own time, counted from
 * zero, and the animation frames still requested at its end.
 */
async function countsOverASecond(page: Page): Promise<{ callbacks: number; draws: number; pending: number }> {
  return page.evaluate(async () => {
    window.animationFrames!.callbacks = 0;
    window.drawCalls!.count = 0;
    await new Promise((resolve) => setTimeout(resolve, 1000));
    return { callbacks: window.animationFrames!.callbacks, draws: window.drawCalls!.count, pending: window.animationFrames!.pending };
  });
}

/** Waits until the game has drawn again since now: it is running its loop. */
async function expectDrawing(page: Page, label: string): Promise<void> {
  await page.evaluate(() => {
    window.animationFrames!.callbacks = 0;
    window.drawCalls!.count = 0;
  });
  await expect.poll(() => page.evaluate(() => Math.min(window.animationFrames!.callbacks, window.drawCalls!.count)), { message: label }).toBeGreaterThan(3);
}

const lastVisibility = (page: Page) => page.evaluate(() => window.visibilityEvents!.at(-1));

/** What must not change while a game is away: the screen, the score, lives and where everyone is. */
const standing = (state: GhostlightState) => ({
  screen: state.screen, score: state.score, lives: state.lives, pelletsLeft: state.pelletsLeft,
  playerPosition: state.playerPosition, ghostPositions: state.ghostPositions,
});

test('scrolled 3,000 px away, a game being played pauses, draws nothing and requests no frame; back in view it stays paused with no loop', async ({ page }) => {
  await openRealTimeGame(page, true);
  await expectDrawing(page, 'while played in view, the loop runs and draws');

  await page.evaluate(() => window.scrollTo(0, 3000));
  await expect.poll(() => lastVisibility(page), { message: 'a visibility event says it left the view' }).toBe(false);
  const away = await gameState(page);
  expect(away.screen).toBe('paused');
  const counts = await countsOverASecond(page);
  console.log(`scrolled away: ${counts.callbacks} animation-frame callbacks/s, ${counts.draws} draws/s, ${counts.pending} frames requested`);
  expect(counts).toEqual({ callbacks: 0, draws: 0, pending: 0 });
  expect(standing(await gameState(page))).toEqual(standing(away));

  await page.evaluate(() => window.scrollTo(0, 0));
  await expect.poll(() => lastVisibility(page), { message: 'a visibility event says it is back' }).toBe(true);
  // The still pause screen may be drawn once on return; after that nothing runs.
  await page.evaluate(() => new Promise((resolve) => setTimeout(resolve, 500)));
  const paused = await countsOverASecond(page);
  console.log(`back in view, paused: ${paused.callbacks} animation-frame callbacks/s, ${paused.draws} draws/s, ${paused.pending} frames requested`);
  expect(paused).toEqual({ callbacks: 0, draws: 0, pending: 0 });
  expect(standing(await gameState(page))).toEqual(standing(away));

  await page.evaluate(() => (window as unknown as { game: { resume(): void } }).game.resume());
  await expectDrawing(page, 'resumed, it plays again');
});

test('in a hidden tab a game being played pauses, draws nothing and requests no frame', async ({ page }) => {
  await openRealTimeGame(page, true);
  await expectDrawing(page, 'while played in a shown tab, the loop runs and draws');
  await page.evaluate(() => {
    Object.defineProperty(document, 'hidden', { configurable: true, get: () => true });
    Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => 'hidden' });
    document.dispatchEvent(new Event('visibilitychange'));
  });
  await expect.poll(() => lastVisibility(page)).toBe(false);
  const hidden = await gameState(page);
  expect(hidden.screen).toBe('paused');
  const counts = await countsOverASecond(page);
  console.log(`hidden tab: ${counts.callbacks} animation-frame callbacks/s, ${counts.draws} draws/s, ${counts.pending} frames requested`);
  expect(counts).toEqual({ callbacks: 0, draws: 0, pending: 0 });
  expect(standing(await gameState(page))).toEqual(standing(hidden));
});

test('the title screen is drawn and then stands still: no loop behind it', async ({ page }) => {
  await openRealTimeGame(page, false);
  expect((await gameState(page)).screen).toBe('title');
  // Its one drawing.
  await expect.poll(() => page.evaluate(() => window.drawCalls!.count)).toBeGreaterThan(0);
  await page.evaluate(() => new Promise((resolve) => setTimeout(resolve, 500)));
  const counts = await countsOverASecond(page);
  console.log(`title screen: ${counts.callbacks} animation-frame callbacks/s, ${counts.draws} draws/s, ${counts.pending} frames requested`);
  expect(counts).toEqual({ callbacks: 0, draws: 0, pending: 0 });
});
