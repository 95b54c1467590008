// Golden screenshots of the game's screens (title, play with the HUD, pause, game over) at 320×240
// in deterministic mode. Each is first checked independently: the menu on screen and the numbers
// it shows, and, where the maze is in view, every pixel of the 3D frame against the float64
// reference (as in screenshots.spec.ts), so a golden never freezes a wrong picture.

import { expect, test, type Page } from '@playwright/test';
import { expectWholeFrameMatches } from './support/referenceComparison';
import { openGame, type GamePage } from './support/gamePage';

async function expectMazeMatchesReference(game: GamePage, label: string): Promise<void> {
  const readbacks = await game.page.evaluate(() => {
    const instruments = window.ghostlightInstruments!;
    return { inputs: instruments.shadingInputs(), probe: instruments.probeSurface(), frame: instruments.readFrame() };
  });
  expectWholeFrameMatches(readbacks, label, 5_000);
}

const screen = (page: Page) => page.locator('#app');

test('title screen', async ({ page }) => {
  const game = await openGame(page, { level: 'level1' });
  expect(await game.menu()).toBe('title');
  expect(await page.textContent('.ghostlight-menu h1, .ghostlight-menu [class*="title"]')).toContain('Ghostlight');
  await expectMazeMatchesReference(game, 'title');
  await expect(screen(page)).toHaveScreenshot('game-title.png');
  await game.expectClean();
});

test('gameplay with the HUD', async ({ page }) => {
  const game = await openGame(page, { level: 'level1', play: true });
  await game.press('ArrowRight');
  await game.step(2);
  await game.press('ArrowUp');
  await game.step(60);
  await game.press('ArrowRight');
  await game.step(60);
  const state = await game.state();
  expect(state.screen).toBe('playing');
  expect(await game.hud('score')).toBe(String(state.score));
  expect(state.score).toBeGreaterThan(0);
  expect(await game.hud('pellets')).toBe(String(state.pelletsLeft));
  expect(await game.hud('level')).toBe('1 / 3 · First Light');
  await expectMazeMatchesReference(game, 'gameplay');
  await expect(screen(page)).toHaveScreenshot('game-play.png');
  await game.expectClean();
});

test('pause menu', async ({ page }) => {
  const game = await openGame(page, { level: 'level1', play: true });
  await game.press('ArrowLeft');
  await game.step(30);
  await game.press('Escape');
  await game.step(1);
  expect(await game.menu()).toBe('paused');
  const buttons = await page.$$eval('.ghostlight-menu button', (list) => list.map((button) => button.getAttribute('data-action')));
  expect(buttons).toEqual(['resume', 'restart', 'settings']);
  await expect(screen(page)).toHaveScreenshot('game-paused.png');
  await game.expectClean();
});

test('game over', async ({ page }) => {
  const game = await openGame(page, { level: 'ghost-corridor', play: true });
  for (let life = 3; life > 0; life--) {
    await game.press('ArrowRight');
    await game.step(240);
  }
  expect(await game.menu()).toBe('gameOver');
  expect(await page.textContent('[data-menu="score"]')).toBe('0');
  await expect(screen(page)).toHaveScreenshot('game-over.png');
  await game.expectClean();
});
