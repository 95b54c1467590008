// A lost WebGL context, forced with WEBGL_lose_context 20 times in one game: each time the game
// pauses behind a screen that says why, rebuilds every GL resource when the context comes back, and
// goes on with the same score, lives, positions and lights. A second page plays the same inputs,
// with the same pauses, and never loses its context: the two must end in the same state and the
// same frame, byte for byte, so nothing the losses touched can hide.

import { expect, test, type Page } from '@playwright/test';
import { openGame, type GamePage } from './support/gamePage';

const LOSSES = 20;
/** Frames of play between two losses: enough to move a few tiles. */
const PLAY_FRAMES = 30;

/** Counts the page's shared context's events, and keeps the extension that forces them. */
async function watchContext(page: Page): Promise<void> {
  await page.evaluate(() => {
    const gl = window.ghostlightGame!.instance.world.renderer!.gl;
    const counts = { lost: 0, restored: 0 };
    gl.canvas.addEventListener('webglcontextlost', () => counts.lost++);
    gl.canvas.addEventListener('webglcontextrestored', () => counts.restored++);
    Object.assign(window, { contextCounts: counts, loseContext: gl.getExtension('WEBGL_lose_context')! });
  });
}

type ContextWindow = Window & { contextCounts: { lost: number; restored: number }; loseContext: WEBGL_lose_context };

async function frameBytes(game: GamePage): Promise<string> {
  return game.page.evaluate(async () => {
    const bytes = await window.ghostlightGame!.capture();
    return Array.from(bytes, (byte) => byte.toString(16).padStart(2, '0')).join('');
  });
}

/** The game's state but for the screen on top (a loss changes that, and only that). */
async function worldState(game: GamePage): Promise<Omit<Awaited<ReturnType<GamePage['state']>>, 'screen'>> {
  const { screen: _screen, ...rest } = await game.state();
  return rest;
}

/** Level 1's opening of e2e/game.spec.ts: along the corridor under the ghost house into the pellets of the east column. */
async function openingRoute(game: GamePage): Promise<void> {
  for (const [key, frames] of [['ArrowRight', 2], ['ArrowUp', 60], ['ArrowRight', 60], ['ArrowDown', 30]] as const) {
    await game.press(key);
    await game.step(frames);
  }
}

async function playStretch(game: GamePage, turn: number): Promise<void> {
  // A quarter turn each stretch (buffered until an opening), so the player keeps finding new corridors.
  await game.press(['ArrowLeft', 'ArrowUp', 'ArrowRight', 'ArrowDown'][turn % 4]!);
  await game.step(PLAY_FRAMES);
}

test(`${LOSSES} lost and restored contexts in one game lose nothing`, async ({ browser }) => {
  // The longest test of the suite: its timeout leaves room for a machine shared with another suite.
  test.setTimeout(600_000);
  // A small canvas: every frame is still compared byte for byte, at a fraction of the drawing.
  const lossy = await openGame(await browser.newPage(), { play: true, width: 160, height: 120 });
  const steady = await openGame(await browser.newPage(), { play: true, width: 160, height: 120 });
  await watchContext(lossy.page);
  for (const game of [lossy, steady]) await openingRoute(game);
  const openingScore = (await lossy.state()).score;
  expect(openingScore).toBeGreaterThan(0);

  for (let loss = 1; loss <= LOSSES; loss++) {
    await playStretch(lossy, loss);
    await playStretch(steady, loss);
    const before = await worldState(lossy);
    const frameBefore = await frameBytes(lossy);

    await lossy.page.evaluate(() => (window as unknown as ContextWindow).loseContext.loseContext());
    await lossy.page.waitForFunction((n) => (window as unknown as ContextWindow).contextCounts.lost === n, loss);
    expect(await lossy.menu()).toBe('graphicsLost');
    await expect(lossy.page.locator('.ghostlight-menu [role="status"]')).toContainText('score, lives and place are kept');
    // Frames asked for while it is lost stand still, and nothing is thrown.
    await lossy.step(30);
    expect(await worldState(lossy)).toEqual(before);

    await lossy.page.evaluate(() => (window as unknown as ContextWindow).loseContext.restoreContext());
    await lossy.page.waitForFunction((n) => (window as unknown as ContextWindow).contextCounts.restored === n, loss);
    expect(await lossy.menu()).toBe('paused');
    expect(await worldState(lossy)).toEqual(before);
    // The pause screen's frame is drawn again in the new context: the same picture as before the loss.
    await lossy.step(1);
    expect(await frameBytes(lossy)).toBe(frameBefore);

    // The steady page pauses at the same moment (a menu releases held keys; the loss's did too).
    await steady.page.evaluate(() => window.ghostlightGame!.pause());
    await steady.step(31);
    for (const game of [lossy, steady]) await game.page.evaluate(() => window.ghostlightGame!.resume());
  }
  await playStretch(lossy, 0);
  await playStretch(steady, 0);

  const end = await lossy.state();
  expect(end).toEqual(await steady.state());
  expect(await frameBytes(lossy)).toBe(await frameBytes(steady));
  // The game went on between the losses, and still plays: time passed, and it runs on from here.
  expect(end.score).toBeGreaterThanOrEqual(openingScore);
  const framesRun = (game: GamePage) => game.page.evaluate(() => window.ghostlightGame!.instance.world.time.frame);
  expect(await framesRun(lossy)).toBe(await framesRun(steady));
  expect(await framesRun(lossy)).toBeGreaterThan(LOSSES * PLAY_FRAMES);
  expect(await lossy.page.evaluate(() => (window as unknown as ContextWindow).contextCounts)).toEqual({ lost: LOSSES, restored: LOSSES });
  await lossy.expectClean();
  await steady.expectClean();
});

test('the bare engine shows a notice while its context is lost, and draws again when it returns', async ({ page }) => {
  const problems: string[] = [];
  page.on('pageerror', (error) => problems.push(error.message));
  await page.goto('/?scene=room&deterministic&size=96x64');
  await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
  const read = () => page.evaluate(() => window.ghostlightInstruments!.readFrame());
  const before = await read();
  await page.evaluate(() => {
    const gl = window.ghostlight!.world.renderer!.gl;
    Object.assign(window, { restored: false });
    gl.canvas.addEventListener('webglcontextrestored', () => Object.assign(window, { restored: true }));
    const ext = gl.getExtension('WEBGL_lose_context')!;
    Object.assign(window, { loseContext: ext });
    ext.loseContext();
  });
  await expect(page.locator('.ghostlight-notice')).toContainText('The graphics were lost');
  const refused = await page.evaluate(() => {
    try {
      window.ghostlight!.step(1);
      return 'stepped';
    } catch (error) {
      return (error as Error).message;
    }
  });
  expect(refused).toContain('the WebGL context is lost');
  await page.evaluate(() => (window as unknown as ContextWindow).loseContext.restoreContext());
  await page.waitForFunction(() => (window as unknown as { restored: boolean }).restored);
  await expect(page.locator('.ghostlight-notice')).toHaveCount(0);
  expect(await read()).toEqual(before);
  expect(problems).toEqual([]);
});

test('the real-time loop stands still while the context is lost and runs again when it is back', async ({ page }) => {
  await page.goto('/?scene=room&size=96x64');
  await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
  const frame = () => page.evaluate(() => window.ghostlight!.world.time.frame);
  // Whether the world's clock moves over 20 animation frames (counted by a chain of the test's
  // own: headless Chromium here stops delivering frames to a page that merely waits).
  const advances = async (): Promise<boolean> => {
    const before = await frame();
    await page.evaluate(() => new Promise<void>((done) => {
      let frames = 0;
      const next = (): void => {
        if (++frames >= 20) done();
        else requestAnimationFrame(next);
      };
      requestAnimationFrame(next);
    }));
    return (await frame()) > before;
  };
  expect(await advances()).toBe(true);
  await page.evaluate(() => {
    const gl = window.ghostlight!.world.renderer!.gl;
    const ext = gl.getExtension('WEBGL_lose_context')!;
    Object.assign(window, { loseContext: ext, restored: false });
    gl.canvas.addEventListener('webglcontextrestored', () => Object.assign(window, { restored: true }));
    ext.loseContext();
  });
  await expect(page.locator('.ghostlight-notice')).toBeVisible();
  expect(await advances()).toBe(false);
  // A start() asked for meanwhile waits for the context too.
  await page.evaluate(() => window.ghostlight!.start());
  expect(await advances()).toBe(false);
  await page.evaluate(() => (window as unknown as ContextWindow).loseContext.restoreContext());
  await page.waitForFunction(() => (window as unknown as { restored: boolean }).restored);
  expect(await advances()).toBe(true);
});
