// Every game on a page draws through one WebGL context (src/render/sharedContext.ts). Forty
// elements make one context, compile their programs once, all draw their titles and lose none;
// twenty of them playing leave the host page's buttons working. A lost context comes back for
// every game, and one the browser takes for good (evicted by too many others) is replaced.

import { expect, test, type Page } from '@playwright/test';
import { decodePng } from './support/png';
import { openGhostlight } from './support/ghostlightPage';

interface PageCounts {
  contexts: number;
  links: number;
  longTasks: { start: number; duration: number }[];
}

declare global {
  interface Window {
    pageCounts?: PageCounts;
  }
}

/** Counts, from before the page loads: WebGL2 contexts made, programs linked, and long tasks. */
async function countFromTheStart(page: Page): Promise<void> {
  await page.addInitScript(() => {
    // Once, however many times a test asks.
    if (window.pageCounts) return;
    const counts: PageCounts = { contexts: 0, links: 0, longTasks: [] };
    window.pageCounts = counts;
    const seen = new WeakSet<object>();
    for (const prototype of [HTMLCanvasElement.prototype, OffscreenCanvas.prototype] as { getContext: (...args: unknown[]) => unknown }[]) {
      const getContext = prototype.getContext;
      prototype.getContext = function (this: unknown, type: unknown, ...rest: unknown[]) {
        const context = getContext.call(this, type, ...rest);
        if (type === 'webgl2' && context && !seen.has(context)) {
          seen.add(context);
          counts.contexts++;
        }
        return context;
      };
    }
    const link = WebGL2RenderingContext.prototype.linkProgram;
    WebGL2RenderingContext.prototype.linkProgram = function (this: WebGL2RenderingContext, program: WebGLProgram) {
      counts.links++;
      return link.call(this, program);
    };
    new PerformanceObserver((list) => {
      for (const entry of list.getEntries()) counts.longTasks.push({ start: entry.startTime, duration: entry.duration });
    }).observe({ type: 'longtask', buffered: true });
  });
}

/**
 * Waits until every game shows a picture (pixels lit in a screenshot of the page, its menus hidden,
 * decoded here in Node: neither WebGL nor the page's canvases are read, and the page does no work
 * for it) and returns when each was first seen so, in page time.
 */
async function whenEachGameIsDrawn(page: Page, timeoutMs: number): Promise<number[]> {
  // The page's CSS cannot reach into a game's shadow root: the test's own rule goes into each.
  const showMenus = (shown: boolean) => page.evaluate((show) => {
    for (const element of window.manyPage!.elements) {
      const root = element.shadowRoot!;
      if (show) {
        root.querySelector('style[data-test-hides-menus]')?.remove();
      } else {
        const style = Object.assign(document.createElement('style'), { textContent: '.ghostlight-stage > :not(canvas) { visibility: hidden !important; }' });
        style.setAttribute('data-test-hides-menus', '');
        root.append(style);
      }
    }
  }, shown);
  await showMenus(false);
  const boxes = await page.evaluate(() => window.manyPage!.elements.map((element) => {
    const { x, y, width, height } = element.getBoundingClientRect();
    return { x, y, width, height };
  }));
  const drawnAt: number[] = boxes.map(() => Number.NaN);
  const giveUpAt = Date.now() + timeoutMs;
  while (drawnAt.some(Number.isNaN) && Date.now() < giveUpAt) {
    const now = await page.evaluate(() => performance.now());
    const shot = decodePng(await page.screenshot());
    boxes.forEach((box, i) => {
      if (!Number.isNaN(drawnAt[i]!)) return;
      let lit = 0;
      for (let y = Math.ceil(box.y); y < Math.floor(box.y + box.height) && y < shot.height; y++) {
        for (let x = Math.ceil(box.x); x < Math.floor(box.x + box.width) && x < shot.width; x++) {
          const at = (y * shot.width + x) * 4;
          if (shot.rgba[at]! + shot.rgba[at + 1]! + shot.rgba[at + 2]! > 60) lit++;
        }
      }
      // The maze's lit walls and pellets; a blank canvas is black.
      if (lit > 100) drawnAt[i] = now;
    });
    await page.waitForTimeout(100);
  }
  await showMenus(true);
  return drawnAt;
}

/** The many-games page with `count` games, every one in view (a game out of view draws nothing). */
async function openMany(page: Page, count: number): Promise<void> {
  await page.setViewportSize({ width: 1280, height: 720 });
  await countFromTheStart(page);
  await page.goto(`/e2e/pages/many.html?count=${count}`);
  await page.waitForFunction((n) => window.manyPage?.log.ready.length === n, count, { timeout: 240_000 });
}

/** How many pixels of a screenshot differ at all from a frame GL read back (bottom row first), or why they cannot be compared. */
function pixelsDifferingFrom(frame: { width: number; height: number; rgba: number[] }, shot: Buffer): number | string {
  const shown = decodePng(shot);
  if (shown.width !== frame.width || shown.height !== frame.height) return `shown ${shown.width}×${shown.height}, drawn ${frame.width}×${frame.height}`;
  let differing = 0;
  for (let y = 0; y < frame.height; y++) {
    for (let x = 0; x < frame.width; x++) {
      const at = (y * frame.width + x) * 4;
      const drawn = ((frame.height - 1 - y) * frame.width + x) * 4;
      if ([0, 1, 2].some((channel) => shown.rgba[at + channel] !== frame.rgba[drawn + channel])) differing++;
    }
  }
  return differing;
}

const SHOT = { animations: 'disabled', caret: 'hide' } as const;

// Frames are handed to the page as bitmaps from an OffscreenCanvas; a browser without one has them copied from a detached canvas.
for (const handover of ['bitmap', 'copy'] as const) {
  test(`the page shows the frame GL drew, byte for byte, beside a game of another size (${handover})`, async ({ page }) => {
    if (handover === 'copy') await page.addInitScript(() => delete (window as { OffscreenCanvas?: unknown }).OffscreenCanvas);
    const ghostlight = await openGhostlight(page, { width: 160, height: 120, seed: 7 });
    // A second, larger game on the page, drawn between the room's frames: the shared buffer changes size each time.
    const other = await page.evaluate(async () => {
      const { mountGhostlight } = await import(/* @vite-ignore */ '/src/app/mount.ts' as string) as typeof import('../src/app/mount');
      const box = document.createElement('div');
      Object.assign(box.style, { width: '320px', height: '240px' });
      document.body.append(box);
      const second = mountGhostlight(box, { deterministic: true, size: { width: 320, height: 240 }, seed: 3 });
      second.step(1);
      Object.assign(window, { second });
      const gl = window.ghostlight!.world.renderer!.gl;
      return { sameContext: second.world.renderer!.gl === gl, offscreen: typeof OffscreenCanvas !== 'undefined' && gl.canvas instanceof OffscreenCanvas };
    });
    expect(other).toEqual({ sameContext: true, offscreen: handover === 'bitmap' });
    const canvas = page.locator('canvas.ghostlight-canvas').first();
    // readFrame draws the frame again and reads it back from GL, before it is shown.
    const first = await ghostlight.readFrame();
    expect(pixelsDifferingFrom(first, await canvas.screenshot(SHOT))).toBe(0);
    await page.evaluate(() => (window as unknown as { second: { step(n: number): void } }).second.step(1));
    await ghostlight.step(120);
    const later = await ghostlight.readFrame();
    const shownLater = await canvas.screenshot(SHOT);
    expect(pixelsDifferingFrom(later, shownLater)).toBe(0);
    // Tried failing: the page's picture against the other frame differs.
    expect(pixelsDifferingFrom(first, shownLater)).toBeGreaterThan(1000);
    await ghostlight.expectClean();
  });
}

const median = (values: readonly number[]): number => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;

test('40 games on one page draw through one context, built once, none lost; 20 playing leave the host page usable', async ({ page }) => {
  test.setTimeout(600_000);
  // The programs one game links, for comparison: forty must link no more.
  await openMany(page, 1);
  const oneGame = await page.evaluate(() => window.pageCounts!.links);

  await openMany(page, 40);
  const drawnAt = await whenEachGameIsDrawn(page, 120_000);
  const { log, counts } = await page.evaluate(() => ({ log: window.manyPage!.log, counts: window.pageCounts! }));
  expect(drawnAt.filter(Number.isNaN)).toEqual([]);
  expect(counts.contexts).toBe(1);
  expect(counts.links).toBe(oneGame);
  expect({ lost: log.lost, errors: log.errors }).toEqual({ lost: 0, errors: [] });
  await expect(page.locator('.ghostlight-error, .ghostlight-notice')).toHaveCount(0);
  const firstReady = Math.min(...log.ready);
  const afterFirst = counts.longTasks.filter((task) => task.start >= firstReady);
  const longest = Math.max(0, ...afterFirst.map((task) => task.duration));
  console.log(
    `40 games: ${counts.contexts} context, ${counts.links} programs linked (one game: ${oneGame}); first ready at ${firstReady.toFixed(0)} ms, ` +
      `last at ${Math.max(...log.ready).toFixed(0)} ms, every title drawn by ${Math.max(...drawnAt).toFixed(0)} ms; ` +
      `long tasks before the first ready: ${counts.longTasks.length - afterFirst.length} (longest ${Math.max(0, ...counts.longTasks.filter((task) => task.start < firstReady).map((task) => task.duration)).toFixed(0)} ms), ` +
      `after it: ${afterFirst.length} (longest ${longest.toFixed(0)} ms)`,
  );

  // Twenty of them playing, and the host page's button clicked.
  const frameOf = () => page.evaluate(() => window.manyPage!.elements.slice(0, 20).map((element) => (element as unknown as { game: { state(): { time?: number } } }).game.state()));
  await page.evaluate(() => {
    for (const element of window.manyPage!.elements.slice(0, 20)) (element as unknown as { game: { restart(): void } }).game.restart();
    const latencies: number[] = [];
    document.getElementById('last')!.addEventListener('click', (event) => latencies.push(performance.now() - event.timeStamp));
    Object.assign(window, { latencies });
  });
  const before = JSON.stringify(await frameOf());
  const clicks = 5;
  for (let i = 0; i < clicks; i++) {
    await page.click('#last');
    await page.waitForTimeout(300);
  }
  const hostFrames = await page.evaluate(() => new Promise<number>((done) => {
    let frames = 0;
    const start = performance.now();
    const count = (): void => {
      frames++;
      if (performance.now() - start < 2000) requestAnimationFrame(count);
      else done(frames / ((performance.now() - start) / 1000));
    };
    requestAnimationFrame(count);
  }));
  const latencies = await page.evaluate(() => (window as unknown as { latencies: number[] }).latencies);
  expect(latencies).toHaveLength(clicks);
  const playing = await frameOf();
  expect(playing.every((state) => (state as unknown as { screen: string }).screen === 'playing')).toBe(true);
  // They play: the games' states moved on while the host page was clicked.
  expect(JSON.stringify(playing)).not.toBe(before);
  expect((await page.evaluate(() => window.pageCounts!)).contexts).toBe(1);
  console.log(`20 of 40 playing: host button latency median ${median(latencies).toFixed(0)} ms, worst ${Math.max(...latencies).toFixed(0)} ms (${clicks} clicks); host page ${hostFrames.toFixed(1)} animation frames/s`);
});

/** The page's one context, reached through a game's renderer (the page itself sees 2D canvases only). */
const sharedGl = `(window.manyPage.elements[0].game.instance.world.renderer.gl)`;

/** Blanks every game's canvas (its bitmap taken away), so that a picture there afterwards was drawn afterwards. */
async function blankCanvases(page: Page): Promise<void> {
  await page.evaluate(() => {
    for (const element of window.manyPage!.elements) element.shadowRoot!.querySelector('canvas')!.getContext('bitmaprenderer')!.transferFromImageBitmap(null);
  });
}

test('a lost shared context comes back for every game on the page', async ({ page }) => {
  await openMany(page, 3);
  expect((await whenEachGameIsDrawn(page, 60_000)).filter(Number.isNaN)).toEqual([]);
  const lose = await page.evaluateHandle(`${sharedGl}.getExtension('WEBGL_lose_context')`);
  await lose.evaluate((ext) => (ext as WEBGL_lose_context).loseContext());
  await page.waitForFunction(() => window.manyPage!.log.lost === 3);
  await expect(page.getByText('score, lives and place are kept')).toHaveCount(3);
  await blankCanvases(page);
  await lose.evaluate((ext) => (ext as WEBGL_lose_context).restoreContext());
  await page.waitForFunction(() => window.manyPage!.log.restored === 3);
  // Each game draws its screen again, in the restored context.
  const drawn = await whenEachGameIsDrawn(page, 60_000);
  expect(drawn.filter(Number.isNaN)).toEqual([]);
  expect(await page.evaluate(() => ({ contexts: window.pageCounts!.contexts, errors: window.manyPage!.log.errors }))).toEqual({ contexts: 1, errors: [] });
});

test('a context the browser evicts for good is replaced, and the game draws again', async ({ page }) => {
  test.setTimeout(300_000);
  await openMany(page, 1);
  expect((await whenEachGameIsDrawn(page, 60_000)).filter(Number.isNaN)).toEqual([]);
  // Chromium keeps 16 contexts: sixteen more of the host page's own evict the oldest, the game's.
  await page.evaluate(() => {
    const others = Array.from({ length: 16 }, () => document.createElement('canvas').getContext('webgl2')!);
    Object.assign(window, { others });
  });
  await page.waitForFunction(() => window.manyPage!.log.lost === 1, undefined, { timeout: 60_000 });
  await blankCanvases(page);
  // The host page lets its contexts go; the evicted one is never given back, so a new one is made.
  await page.evaluate(() => {
    for (const gl of (window as unknown as { others: WebGL2RenderingContext[] }).others) gl.getExtension('WEBGL_lose_context')!.loseContext();
  });
  await page.waitForFunction(() => window.manyPage!.log.restored === 1, undefined, { timeout: 120_000 });
  const drawn = await whenEachGameIsDrawn(page, 60_000);
  expect(drawn.filter(Number.isNaN)).toEqual([]);
  const counts = await page.evaluate(() => ({ contexts: window.pageCounts!.contexts, errors: window.manyPage!.log.errors }));
  // The game's first context, the host's sixteen, and the game's new one.
  expect(counts).toEqual({ contexts: 18, errors: [] });
});
