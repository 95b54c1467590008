// The game played through scripted key presses in deterministic mode, asserting what a player
// sees: the HUD's score, lives and pellets, the menus, level completion and game over.

import { expect, test } from '@playwright/test';
import { openGame, type GamePage } from './support/gamePage';

/** Frames in one second of deterministic play (1/60 s each). */
const SECOND = 60;

async function startFromTitle(game: GamePage): Promise<void> {
  expect(await game.menu()).toBe('title');
  // The Start button has focus on the title screen: Enter is how a keyboard player begins.
  await game.press('Enter');
  await game.step(1);
  expect(await game.menu()).toBeNull();
}

test('the score rises as the player eats pellets on the first level', async ({ page }) => {
  const game = await openGame(page, { level: 'level1' });
  await startFromTitle(game);
  expect(await game.hud('score')).toBe('0');
  const pelletsAtStart = Number(await game.hud('pellets'));
  expect(pelletsAtStart).toBe((await game.state()).pelletsLeft);
  // From the start, right along the corridor under the ghost house; the buffered Up is taken at
  // the first opening (column 12), then Right at the row of the house's side exits, into the
  // pellets of the east column.
  await game.press('ArrowRight');
  await game.step(2);
  await game.press('ArrowUp');
  await game.step(SECOND);
  await game.press('ArrowRight');
  await game.step(SECOND);
  await game.press('ArrowDown');
  await game.step(SECOND / 2);
  const state = await game.state();
  expect(state.phase).toBe('playing');
  const score = Number(await game.hud('score'));
  expect(score).toBeGreaterThanOrEqual(30);
  expect(score % 10).toBe(0);
  expect(Number(await game.hud('pellets'))).toBe(pelletsAtStart - score / 10);
  expect(state.soundsPlayed).toBe(0); // deterministic mode is muted
  await game.expectClean();
});

test('touching a ghost costs a life and the player respawns at the start', async ({ page }) => {
  const game = await openGame(page, { level: 'ghost-corridor', play: true });
  const start = (await game.state()).player;
  expect(await game.page.getAttribute('[data-hud="lives"]', 'data-value')).toBe('3');
  await game.press('ArrowRight');
  await game.step(2 * SECOND);
  let state = await game.state();
  expect(state.lives).toBe(2);
  expect(state.phase).toBe('dying');
  expect(await game.page.getAttribute('[data-hud="lives"]', 'data-value')).toBe('2');
  expect(await game.page.getAttribute('[data-hud="lives"]', 'aria-label')).toBe('2 lives');
  await game.step(2 * SECOND);
  state = await game.state();
  expect(state.phase).toBe('playing');
  expect(state.player).toEqual(start);
  await game.expectClean();
});

test('losing the last life shows game over with the score, and Restart starts again', async ({ page }) => {
  const game = await openGame(page, { level: 'ghost-corridor', play: true });
  // Eat the pellet behind the player first, so the game-over screen has a score to show.
  await game.press('ArrowLeft');
  await game.step(SECOND / 2);
  expect(await game.hud('score')).toBe('10');
  for (let life = 3; life > 0; life--) {
    await game.press('ArrowRight');
    await game.step(4 * SECOND);
  }
  expect(await game.menu()).toBe('gameOver');
  expect(await game.page.textContent('[data-menu="score"]')).toBe('10');
  const state = await game.state();
  expect(state).toMatchObject({ screen: 'gameOver', phase: 'over', lives: 0, score: 10 });
  await game.page.click('[data-action="restart"]');
  await game.step(1);
  expect(await game.state()).toMatchObject({ screen: 'playing', phase: 'playing', lives: 3, score: 0 });
  expect(await game.hud('score')).toBe('0');
  await game.expectClean();
});

test('eating every pellet completes the level; after the last level the game is won', async ({ page }) => {
  const game = await openGame(page, { level: 'tiny', play: true });
  expect(await game.hud('pellets')).toBe('3');
  await game.press('ArrowLeft');
  await game.step(SECOND / 2);
  expect(await game.hud('pellets')).toBe('0');
  expect(await game.menu()).toBe('levelComplete');
  expect(await game.hud('score')).toBe('30');
  await game.step(3 * SECOND);
  expect(await game.menu()).toBe('won');
  expect(await game.page.textContent('[data-menu="score"]')).toBe('30');
  await game.expectClean();
});

test('Esc pauses and resumes; while paused the world stands still; P pauses too', async ({ page }) => {
  const game = await openGame(page, { level: 'level1', play: true });
  await game.press('ArrowLeft');
  await game.step(10);
  await game.press('Escape');
  await game.step(1);
  expect(await game.menu()).toBe('paused');
  const frozen = await game.state();
  await game.step(SECOND);
  const later = await game.state();
  expect(later.player).toEqual(frozen.player);
  expect(later.ghosts).toEqual(frozen.ghosts);
  await game.press('Escape');
  await game.step(SECOND / 2);
  expect(await game.menu()).toBeNull();
  expect((await game.state()).ghosts).not.toEqual(frozen.ghosts);
  await game.press('KeyP');
  await game.step(1);
  expect(await game.menu()).toBe('paused');
  await game.page.click('[data-action="resume"]');
  await game.step(1);
  expect(await game.menu()).toBeNull();
  await game.expectClean();
});

test('the game pauses by itself when the tab is hidden', async ({ page }) => {
  const game = await openGame(page, { level: 'level1', play: true });
  await game.step(5);
  await page.evaluate(() => {
    Object.defineProperty(document, 'hidden', { configurable: true, get: () => true });
    document.dispatchEvent(new Event('visibilitychange'));
  });
  await game.step(1);
  expect(await game.menu()).toBe('paused');
  await game.expectClean();
});

test('Restart in the pause menu starts the first level over with a fresh score', async ({ page }) => {
  const game = await openGame(page, { level: 'tiny', play: true });
  await game.press('ArrowLeft');
  await game.step(6);
  expect(Number(await game.hud('score'))).toBeGreaterThan(0);
  await game.press('Escape');
  await game.step(1);
  await game.page.click('[data-action="restart"]');
  await game.step(1);
  expect(await game.state()).toMatchObject({ screen: 'playing', score: 0, lives: 3, pelletsLeft: 3 });
  await game.expectClean();
});

test('settings: the quality preset is applied at once and kept across a reload', async ({ page }) => {
  const game = await openGame(page, { level: 'level1' });
  await game.page.click('[data-action="settings"]');
  expect(await game.menu()).toBe('settings');
  await game.page.selectOption('[data-setting="quality"]', 'low');
  await game.step(1);
  expect(await page.evaluate(() => window.ghostlightGame!.instance.quality)).toMatchObject({ lighting: 'fragment', lightBudget: 8, resolutionScale: 0.5 });
  expect(JSON.parse((await page.evaluate(() => localStorage.getItem('ghostlight.settings')))!)).toMatchObject({ quality: 'low' });
  await page.reload();
  await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
  expect(await page.evaluate(() => window.ghostlightGame!.settings.quality)).toBe('low');
  expect(await page.evaluate(() => window.ghostlightGame!.instance.quality.resolutionScale)).toBe(0.5);
  await game.expectClean();
});

test('a bad level file is shown in the page with its file, line and column', async ({ page }) => {
  await page.route('**/levels/test/broken.txt', (route) => route.fulfill({ body: '#####\n#P.x#\n#G..#\n#####\n', contentType: 'text/plain' }));
  await page.goto('/?deterministic&size=320x240&level=levels/test/broken.txt');
  await page.waitForFunction(() => document.body.dataset.ghostlight !== undefined);
  expect(await page.evaluate(() => document.body.dataset.ghostlight)).toBe('error');
  const text = await page.evaluate(() => document.querySelector('.ghostlight-error')?.textContent ?? '');
  expect(text).toContain('levels/test/broken.txt:2:4: unknown character "x"');
});

test('a standard gamepad steers with the d-pad and pauses with Start', async ({ page }) => {
  // A fake pad behind navigator.getGamepads, set button by button from the test.
  await page.addInitScript(() => {
    const buttons = Array.from({ length: 17 }, () => ({ pressed: false, touched: false, value: 0 }));
    const pad = { id: 'test pad', index: 0, connected: true, mapping: 'standard', axes: [0, 0, 0, 0], buttons, timestamp: 0 };
    (window as unknown as { setPadButton: (index: number, down: boolean) => void }).setPadButton = (index, down) => {
      buttons[index] = { pressed: down, touched: down, value: down ? 1 : 0 };
    };
    navigator.getGamepads = () => [pad as unknown as Gamepad];
  });
  const game = await openGame(page, { level: 'level1', play: true });
  const setButton = (index: number, down: boolean) =>
    page.evaluate(([i, d]) => (window as unknown as { setPadButton: (i: number, d: boolean) => void }).setPadButton(i as number, d as boolean), [index, down]);
  const start = (await game.state()).player;
  await setButton(14, true); // d-pad left
  await game.step(20);
  await setButton(14, false);
  expect((await game.state()).player.column).toBeLessThan(start.column);
  await setButton(9, true); // Start
  await game.step(1);
  await setButton(9, false);
  await game.step(1);
  expect(await game.menu()).toBe('paused');
  await game.expectClean();
});

test('a completed level leads to the next, with the score and lives carried over', async ({ page }) => {
  const game = await openGame(page, { level: 'tiny,tiny-east', play: true });
  expect(await game.hud('level')).toBe('1 / 2 · Tiny');
  await game.press('ArrowLeft');
  await game.step(SECOND / 2);
  expect(await game.menu()).toBe('levelComplete');
  expect(await game.page.textContent('.ghostlight-menu')).toContain('Level 1');
  await game.step(3 * SECOND);
  expect(await game.menu()).toBeNull();
  expect(await game.hud('level')).toBe('2 / 2 · Tiny East');
  expect(await game.state()).toMatchObject({ level: 2, score: 30, lives: 3, pelletsLeft: 3 });
  await game.press('ArrowRight');
  await game.step(SECOND / 2);
  await game.step(3 * SECOND);
  expect(await game.menu()).toBe('won');
  expect(await game.page.textContent('[data-menu="score"]')).toBe('60');
  await game.expectClean();
});

test('in real time (no flags) the game runs on its own once started', async ({ page }) => {
  const problems: string[] = [];
  page.on('pageerror', (error) => problems.push(error.message));
  await page.setViewportSize({ width: 480, height: 320 });
  await page.goto('/');
  await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
  expect(await page.evaluate(() => window.ghostlightGame!.state().screen)).toBe('title');
  await page.keyboard.press('Enter');
  // Ghosts leave the house within a few seconds of real play; no test steps this page.
  await page.waitForFunction(() => window.ghostlightGame!.state().ghosts.some((ghost) => ghost.mode !== 0));
  expect(await page.evaluate(() => window.ghostlightGame!.state().screen)).toBe('playing');
  expect(problems).toEqual([]);
});

test('with sound on, eating and clearing a level play sounds through Web Audio', async ({ page }) => {
  const game = await openGame(page, { level: 'tiny', play: true, sound: true });
  // The key press is the user gesture that lets the page start its AudioContext.
  await game.press('ArrowLeft');
  await game.step(SECOND / 2);
  const state = await game.state();
  expect(state.screen).toBe('levelComplete');
  // Three pellets and the level's end.
  expect(state.soundsPlayed).toBe(4);
  expect(await page.evaluate(() => typeof AudioContext)).toBe('function');
  await game.expectClean();
});

test('C switches to the free camera: the keys fly it, the player keeps its course', async ({ page }) => {
  const game = await openGame(page, { level: 'level1', play: true });
  await game.press('ArrowLeft');
  await game.step(5);
  const camera = () => page.evaluate(() => Array.from(window.ghostlightGame!.instance.world.view.cameraPosition));
  const before = await camera();
  await game.press('KeyC');
  await page.keyboard.down('ArrowUp');
  await game.step(30);
  await page.keyboard.up('ArrowUp');
  const flown = await camera();
  // Flown forward (toward -z, where the scene camera looked) and the player still runs west.
  expect(flown[2]!).toBeLessThan(before[2]! - 0.5);
  const state = await game.state();
  expect(state.player.row).toBe(12);
  expect(state.player.column).toBeLessThan(8);
  await game.press('KeyC');
  await game.step(1);
  expect(await page.evaluate(() => window.ghostlightGame!.instance.world.cameras.active === window.ghostlightGame!.instance.world.cameras.follow)).toBe(true);
  await game.expectClean();
});

test('the step flag sets the game\'s time step: 9 frames of 0.05 s carry the player 1.8 tiles', async ({ page }) => {
  const game = await openGame(page, { level: 'level1', play: true, fixedStep: 0.05 });
  const start = (await game.state()).player;
  await game.press('ArrowLeft');
  // Level 1's player runs 4 tiles a second: 0.45 s is 1.8 tiles, past the first cell's centre and
  // heading for the second (at the default 1/60 s, 9 frames would not reach the first).
  await game.step(9);
  expect((await game.state()).player).toEqual({ column: start.column - 2, row: start.row });
  await game.expectClean();
});

test('the canvas fills the page and follows its size, at the device pixel ratio capped at 2', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 400, height: 300 }, deviceScaleFactor: 3 });
  const page = await context.newPage();
  await page.goto('/?deterministic&play');
  await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
  const canvasSize = () => page.evaluate(() => {
    const canvas = window.ghostlightGame!.instance.canvas;
    return { width: canvas.width, height: canvas.height, cssWidth: canvas.clientWidth, cssHeight: canvas.clientHeight };
  });
  // CSS size × min(3, 2) × the default preset's (high) 100 % resolution scale.
  expect(await canvasSize()).toEqual({ width: 800, height: 600, cssWidth: 400, cssHeight: 300 });
  await page.setViewportSize({ width: 500, height: 260 });
  await page.waitForFunction(() => window.ghostlightGame!.instance.canvas.width === 1000);
  expect(await canvasSize()).toEqual({ width: 1000, height: 520, cssWidth: 500, cssHeight: 260 });
  await page.evaluate(() => window.ghostlightGame!.step(1));
  expect(await page.evaluate(() => window.ghostlightGame!.instance.world.view.aspect)).toBeCloseTo(1000 / 520, 6);
  await context.close();
});
