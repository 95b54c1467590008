// Golden screenshots of the game's screens (title, play with the HUD, pause, game over) at 320×240
// in deterministic mode. Each is first checked independently: the menu on screen and the numbers
// it shows, and, where the maze is in view, every pixel of the 3D frame against the float64
// reference (as in screenshots.spec.ts), so a golden never freezes a wrong picture.

import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { parseLevel, type Level } from '../src/maze/level';
import { expectWholeFrameMatches } from './support/referenceComparison';
import { compareToRayCast, describeRayCastComparison, rayCast } from './support/rayCastReference';
import { mirrorErrorByReflected } from './support/mirrorErrors';
import { liveMazeRayCast } from './support/liveMazeRayCast';
import { openGame, type GamePage } from './support/gamePage';

/** The bound for the default preset: 2/255 from the reference, the mirror's interior included. */
const WORST_ALLOWED = 2;

/** Reflected pellets, apart: their facets against the ray cast's exact spheres, scaled by the floor's reflectance. */
const PELLET_ALLOWED = 6;

const LEVEL1 = parseLevel(readFileSync(new URL('../public/levels/level1.txt', import.meta.url), 'utf8'), 'level1.txt');

/**
 * Every pixel of the 3D frame but the reflective floor against the float64 reference at the point
 * the GPU shaded, and the floor (which mirrors the maze) against the ray cast of the maze as it
 * stands, with one mirror bounce: its interior within 2/255, pellets' reflections and edges apart.
 */
async function expectMazeMatchesReference(game: GamePage, label: string, level: Level): Promise<void> {
  const readbacks = await game.page.evaluate(() => {
    const instruments = window.ghostlightInstruments!;
    return { inputs: instruments.shadingInputs(), probe: instruments.probeSurface(), frame: instruments.readFrame() };
  });
  const probed = expectWholeFrameMatches(readbacks, label, 5_000, { reflectiveApart: true });
  expect(probed.reflective, 'the floor is reflective').toBeGreaterThan(1_000);
  const { frame, inputs } = readbacks;
  const scene = liveMazeRayCast(level, inputs, frame.width, frame.height);
  const image = rayCast(scene);
  const result = compareToRayCast(frame, image);
  console.log(describeRayCastComparison(`${label}, the maze's ray cast with its mirror floor`, result));
  const byReflected = mirrorErrorByReflected(frame, image, result.mask, (eid) =>
    eid < 0 ? 'nothing' : scene.pelletEntities.has(eid) ? 'pellets' : (inputs.names[eid] ?? String(eid)).replace(/-\d+(-\d+)?$/, ''));
  console.log(`  the mirror's interior by what it shows: ${[...byReflected].map(([name, { pixels, worst }]) => `${name} ${pixels} px, worst ${worst}/255`).join('; ')}`);
  for (const [name, { worst }] of byReflected) {
    // A pellet is a 6×8 facet mesh (a tenth of a sphere's vertices), the ray cast's an exact sphere.
    expect(worst, `the mirror's interior where it shows ${name}`).toBeLessThanOrEqual(name === 'pellets' ? PELLET_ALLOWED : WORST_ALLOWED);
  }
  expect(result.mirror.pixels, 'mirror pixels away from every edge').toBeGreaterThan(1_000);
}

const screen = (page: Page) => page.locator('#app');

test('title screen', async ({ page }) => {
  const game = await openGame(page, { level: 'level1' });
  expect(await game.menu()).toBe('title');
  expect(await page.textContent('.ghostlight-menu h1, .ghostlight-menu [class*="title"]')).toContain('Ghostlight');
  await expectMazeMatchesReference(game, 'title', LEVEL1);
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
  await expectMazeMatchesReference(game, 'gameplay', LEVEL1);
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
