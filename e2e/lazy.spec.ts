// loading="lazy": ten elements below the fold make no WebGL context and compile no program until
// scrolled to; each shows a still title card meanwhile. Scrolled to, the first near the viewport
// is built and fires `ready`; the ones still far away stay unbuilt.

import { expect, test } from '@playwright/test';

declare global {
  interface Window {
    glCounts?: { contexts: number; programs: number };
    readyGames?: string[];
  }
}

test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => {
    const counts = { contexts: 0, programs: 0 };
    window.glCounts = counts;
    // The games' context is an OffscreenCanvas's, where the browser has them.
    for (const prototype of [HTMLCanvasElement.prototype, OffscreenCanvas.prototype] as { getContext: (...args: unknown[]) => unknown }[]) {
      const getContext = prototype.getContext;
      prototype.getContext = function (this: unknown, type: unknown, ...rest: unknown[]) {
        if (type === 'webgl2') counts.contexts++;
        return getContext.call(this, type, ...rest);
      };
    }
    const createProgram = WebGL2RenderingContext.prototype.createProgram;
    WebGL2RenderingContext.prototype.createProgram = function (this: WebGL2RenderingContext) {
      counts.programs++;
      return createProgram.call(this);
    };
  });
});

test('ten lazy elements below the fold: no context and no program until scrolled to, a title card meanwhile', async ({ page }) => {
  await page.goto('/e2e/pages/embed.html');
  await page.waitForFunction(() => document.body.dataset.embed === 'loaded');
  await page.evaluate(() => {
    window.readyGames = [];
    const spacer = document.createElement('div');
    spacer.style.height = '2000px';
    document.body.append(spacer);
    for (let index = 0; index < 10; index++) {
      const element = document.createElement('ghostlight-game');
      element.id = `lazy-${index}`;
      element.setAttribute('loading', 'lazy');
      element.setAttribute('deterministic', '');
      element.setAttribute('size', '80x60');
      element.setAttribute('level', 'level1');
      // Far apart: scrolling to one brings no other within the 200 px margin.
      element.style.cssText = 'display: block; width: 160px; height: 120px; margin-bottom: 1500px';
      element.addEventListener('ready', () => window.readyGames!.push(element.id));
      document.body.append(element);
    }
    window.GhostlightEmbed!.defineGhostlightGame();
  });
  // Each shows its card; give the page a moment in which an eager game would have been built.
  await expect(page.locator('.ghostlight-poster')).toHaveCount(10);
  await expect(page.locator('#lazy-0 .ghostlight-poster')).toContainText('Ghostlight');
  await page.evaluate(() => new Promise((resolve) => setTimeout(resolve, 1000)));
  expect(await page.evaluate(() => window.glCounts)).toEqual({ contexts: 0, programs: 0 });
  await expect(page.locator('ghostlight-game canvas')).toHaveCount(0);

  await page.locator('#lazy-0').scrollIntoViewIfNeeded();
  await expect.poll(() => page.evaluate(() => window.readyGames)).toEqual(['lazy-0']);
  const built = await page.evaluate(() => window.glCounts!);
  console.log(`scrolled to the first of ten lazy elements: ${built.contexts} context, ${built.programs} programs`);
  expect(built.contexts).toBe(1);
  expect(built.programs).toBeGreaterThan(0);
  await expect(page.locator('#lazy-0 canvas')).toHaveCount(1);
  await expect(page.locator('#lazy-0 .ghostlight-poster')).toHaveCount(0);
  // The other nine still wait, with their cards.
  await expect(page.locator('.ghostlight-poster')).toHaveCount(9);

  // A lazy game removed before it was built leaves nothing behind and never fires ready.
  await page.evaluate(() => document.getElementById('lazy-5')!.remove());
  await page.locator('#lazy-6').scrollIntoViewIfNeeded();
  await expect.poll(() => page.evaluate(() => window.readyGames)).toEqual(['lazy-0', 'lazy-6']);
  // The second game draws through the first one's context.
  expect(await page.evaluate(() => window.glCounts!.contexts)).toBe(1);
});

test('mount(container, { loading: "lazy" }) waits the same way, and destroy() before it is built settles ready', async ({ page }) => {
  await page.goto('/e2e/pages/embed.html');
  await page.waitForFunction(() => document.body.dataset.embed === 'loaded');
  const outcome = await page.evaluate(async () => {
    const box = document.getElementById('two')!;
    box.style.marginTop = '3000px';
    const game = window.GhostlightEmbed!.mount(box, { loading: 'lazy', deterministic: true, size: { width: 80, height: 60 }, level: 'level1' });
    await new Promise((resolve) => setTimeout(resolve, 500));
    const waiting = { posters: box.querySelectorAll('.ghostlight-poster').length, contexts: window.glCounts!.contexts };
    game.destroy();
    const settled = await game.ready.then(() => 'resolved', (error: Error) => error.message);
    return { waiting, settled, children: box.childElementCount, contexts: window.glCounts!.contexts };
  });
  expect(outcome).toEqual({
    waiting: { posters: 1, contexts: 0 },
    settled: 'mount: the game was destroyed before it was ready',
    children: 0,
    contexts: 0,
  });
});
