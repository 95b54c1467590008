// Embedding through mount(): several games on one page, each with its own state and events; bad
// options refused with a clear error that leaves the host page working; the deterministic test
// API (step, press, hold, release, capture, state); and the same seed and inputs giving the same
// frames, byte for byte, in two fresh pages.

import { expect, test, type Page } from '@playwright/test';

/** A level where three pellets lie left of the player and a slow ghost waits far to the right. */
const TINY = ['player-speed: 8', 'ghost-speed: 1', '---', '###########', '#...P    G#', '###########'].join('\n');
/** The player between a pellet and a slow ghost, with a pellet past the ghost. */
const CORRIDOR = ['player-speed: 4', 'ghost-speed: 1', '---', '##########', '#.P    G.#', '##########'].join('\n');

async function openHost(page: Page): Promise<string[]> {
  const problems: string[] = [];
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console.error: ${message.text()}`);
  });
  await page.goto('/e2e/pages/embed.html');
  await page.waitForFunction(() => document.body.dataset.embed === 'loaded');
  return problems;
}

test('two games on one page run on their own and fire their own events', async ({ page }) => {
  const problems = await openHost(page);
  const result = await page.evaluate(async ({ tiny }) => {
    const { mount } = window.GhostlightEmbed!;
    const log: string[] = [];
    const options = { deterministic: true, skipTitle: true, size: { width: 160, height: 120 }, storage: null };
    const one = mount(document.getElementById('one')!, { ...options, level: tiny, seed: 1 });
    const two = mount(document.getElementById('two')!, { ...options, level: 'level1', seed: 2 });
    one.on('score', ({ score, points }) => log.push(`one score ${score} (+${points})`));
    one.on('level-complete', ({ level, score }) => log.push(`one level ${level} complete at ${score}`));
    two.on('score', ({ score }) => log.push(`two score ${score}`));
    await Promise.all([one.ready, two.ready]);
    const twoBefore = two.state();
    one.press('ArrowLeft');
    one.step(30);
    return { log, one: one.state(), twoBefore, twoAfter: two.state(), canvases: document.querySelectorAll('canvas').length };
  }, { tiny: TINY });
  expect(result.log).toEqual(['one score 10 (+10)', 'one score 20 (+10)', 'one score 30 (+10)', 'one level 1 complete at 30']);
  expect(result.one).toMatchObject({ score: 30, phase: 'cleared', screen: 'levelComplete' });
  // The other game was not stepped: nothing in it moved.
  expect(result.twoAfter).toEqual(result.twoBefore);
  expect(result.canvases).toBe(2);
  expect(problems).toEqual([]);
});

test('life-lost and game-over arrive with the lives and the score', async ({ page }) => {
  const problems = await openHost(page);
  const log = await page.evaluate(async ({ corridor }) => {
    const { mount } = window.GhostlightEmbed!;
    const lines: string[] = [];
    const game = mount(document.getElementById('one')!, { deterministic: true, skipTitle: true, size: { width: 160, height: 120 }, level: corridor, storage: null });
    game.on('life-lost', ({ lives }) => lines.push(`life lost, ${lives} left`));
    game.on('game-over', ({ score, level }) => lines.push(`game over at level ${level} with ${score}`));
    await game.ready;
    for (let life = 0; life < 3; life++) {
      game.press('ArrowRight');
      game.step(240);
    }
    return lines;
  }, { corridor: CORRIDOR });
  expect(log).toEqual(['life lost, 2 left', 'life lost, 1 left', 'life lost, 0 left', 'game over at level 1 with 0']);
  expect(problems).toEqual([]);
});

test('bad options are refused with a clear error and an error event; the host page keeps working', async ({ page }) => {
  await openHost(page);
  const cases = await page.evaluate(async () => {
    const { mount } = window.GhostlightEmbed!;
    const bad: unknown[] = [{ level: 'level9' }, { seed: 'abc' }, { quality: 'ultra' }, { muted: 'yes' }, { colour: 'red' }, { level: '###\n#P#\n###' }];
    const results: { rejected: string; event: string; panel: string }[] = [];
    for (const options of bad) {
      const box = document.getElementById('one')!;
      const game = mount(box, options as Parameters<typeof mount>[1]);
      let event = '';
      game.on('error', ({ message }) => (event = message));
      const rejected = await game.ready.then(() => 'resolved', (error: Error) => `${error.name}: ${error.message}`);
      const panel = box.querySelector('.ghostlight-error')?.textContent ?? '';
      game.destroy();
      results.push({ rejected, event, panel });
    }
    return results;
  });
  expect(cases.map((c) => c.rejected)).toEqual([
    'GhostlightInputError: mount options: level is "level9"; expected a bundled level\'s name: level1, level2, level3',
    'GhostlightInputError: mount options: seed is "abc"; expected a whole number from 0 to 4294967295',
    'GhostlightInputError: mount options: quality is "ultra"; expected one of low, medium, high',
    'GhostlightInputError: mount options: muted is "yes"; expected true or false',
    'GhostlightInputError: mount options: unknown option "colour"; expected one of level, seed, quality, muted, controls, maxPixelRatio, deterministic, fixedStep, size, skipTitle, reduceFlashing, autofocus, label, loading, storage',
    expect.stringMatching(/^LevelError: inline level:\d+:\d+: /),
  ]);
  for (const c of cases) {
    expect(c.event).toBe(c.rejected.replace(/^\w+: /, ''));
    expect(c.panel).toContain(c.event);
  }
  // Every refused game was destroyed and took its panel with it; the page is as it was and mounts a good game.
  const after = await page.evaluate(async () => {
    const box = document.getElementById('one')!;
    const leftOver = box.childElementCount;
    const game = window.GhostlightEmbed!.mount(box, { deterministic: true, skipTitle: true, size: { width: 160, height: 120 }, storage: null });
    await game.ready;
    return { leftOver, host: document.getElementById('host')!.textContent, score: game.state().score };
  });
  expect(after).toEqual({ leftOver: 0, host: "the host page's own content", score: 0 });
});

test('the test API: hold and release, a PNG capture of the GL frame, and the state read-out', async ({ page }) => {
  const problems = await openHost(page);
  const result = await page.evaluate(async () => {
    const game = window.GhostlightEmbed!.mount(document.getElementById('one')!, {
      deterministic: true, skipTitle: true, size: { width: 160, height: 120 }, level: 'level1', seed: 3, controls: false, storage: null,
    });
    await game.ready;
    const start = game.state();
    game.hold('ArrowLeft');
    game.step(20);
    game.release('ArrowLeft');
    game.step(10);
    const moved = game.state();
    const png = await game.capture();
    let refused = '';
    try {
      game.press('KeyZ');
    } catch (error) {
      refused = (error as Error).message;
    }
    return { start, moved, signature: Array.from(png.slice(0, 8)), size: png.length, refused };
  });
  expect(result.moved.playerPosition.x).toBeLessThan(result.start.playerPosition.x - 1);
  expect(result.moved.playerPosition.z).toBe(result.start.playerPosition.z);
  expect(result.moved.ghostPositions).toHaveLength(4);
  expect(result.moved.lights.find((light) => light.name === 'player')).toEqual({ name: 'player', on: true });
  expect(result.moved.lights.filter((light) => light.name.startsWith('lamp-'))).toEqual([
    { name: 'lamp-1', on: true },
    { name: 'lamp-2', on: true },
  ]);
  expect(result.moved.lights.filter((light) => light.name.startsWith('ghost-') && light.on).length).toBeLessThanOrEqual(2);
  expect(result.signature).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  expect(result.size).toBeGreaterThan(1000);
  expect(result.refused).toMatch(/^press: key "KeyZ" does nothing in the game; expected a KeyboardEvent.code of ArrowUp, KeyW, /);
  expect(problems).toEqual([]);
});

test('the same seed and inputs give the same frames, byte for byte, in two fresh pages', async ({ browser }) => {
  const run = async (): Promise<string[]> => {
    const context = await browser.newContext();
    const page = await context.newPage();
    await openHost(page);
    const frames = await page.evaluate(async () => {
      const game = window.GhostlightEmbed!.mount(document.getElementById('one')!, {
        deterministic: true, skipTitle: true, size: { width: 160, height: 120 }, level: 'level1', seed: 11, storage: null,
      });
      await game.ready;
      const captures: string[] = [];
      for (const key of ['ArrowRight', 'ArrowUp', 'ArrowRight', 'ArrowDown']) {
        game.press(key);
        game.step(45);
        const png = await game.capture();
        captures.push(btoa(String.fromCharCode(...png)));
      }
      return captures;
    });
    await context.close();
    return frames;
  };
  const first = await run();
  const second = await run();
  expect(new Set(first).size).toBe(4); // the frames do change as the game goes on
  expect(second).toEqual(first);
});
