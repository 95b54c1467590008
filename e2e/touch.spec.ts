// Touch play on a phone-sized viewport: the on-screen pad appears by itself, a tap on Start
// begins, the pad's buttons and a swipe steer the player, and nothing else on the page moves.

import { expect, test } from '@playwright/test';
import { openGame } from './support/gamePage';

test.use({ hasTouch: true, isMobile: true });

test('on a phone the pad shows, and tapping it or swiping steers the player', async ({ page }) => {
  const game = await openGame(page, { level: 'level1', width: 390, height: 640 });
  await expect(page.locator('.ghostlight-touchpad')).toBeVisible();
  await page.tap('[data-action="start"]');
  await game.step(1);
  expect(await game.menu()).toBeNull();

  const start = (await game.state()).player;
  await page.tap('.ghostlight-touchpad [data-direction="left"]');
  await game.step(30);
  const afterTap = (await game.state()).player;
  expect(afterTap.row).toBe(start.row);
  expect(afterTap.column).toBeLessThan(start.column);

  // A swipe to the right, as touch pointer events on the canvas: the player turns back.
  await page.evaluate(() => {
    const canvas = document.querySelector('canvas.ghostlight-canvas')!;
    const at = (type: string, x: number) =>
      canvas.dispatchEvent(new PointerEvent(type, { pointerId: 7, pointerType: 'touch', clientX: x, clientY: 200, bubbles: true, isPrimary: true }));
    at('pointerdown', 100);
    at('pointermove', 120);
    at('pointermove', 160);
    at('pointerup', 160);
  });
  await game.step(30);
  const afterSwipe = (await game.state()).player;
  expect(afterSwipe.column).toBeGreaterThan(afterTap.column);
  await game.expectClean();
});

test('the pad always fits inside its game, from 160×120 up, and keeps its full size where there is room', async ({ page }) => {
  await page.goto('/e2e/pages/embed.html');
  await page.waitForFunction(() => document.body.dataset.embed === 'loaded');
  const sizes = [[160, 120], [192, 192], [200, 150], [320, 240], [390, 640]] as const;
  const fits = await page.evaluate(async (list) => {
    const box = document.getElementById('one')!;
    const results = [];
    for (const [width, height] of list) {
      Object.assign(box.style, { width: `${width}px`, height: `${height}px` });
      const game = window.GhostlightEmbed!.mount(box, { deterministic: true, skipTitle: true, level: 'level1', storage: null });
      await game.ready;
      const outer = box.getBoundingClientRect();
      const pad = box.querySelector('.ghostlight-touchpad')!.getBoundingClientRect();
      const button = box.querySelector('.ghostlight-touchpad-button')!.getBoundingClientRect();
      results.push({
        size: `${width}x${height}`,
        inside: pad.left >= outer.left && pad.top >= outer.top && pad.right <= outer.right && pad.bottom <= outer.bottom,
        pad: Math.round(pad.width), button: Math.round(button.width),
      });
      game.destroy();
    }
    return results;
  }, sizes);
  console.log(fits.map((fit) => `${fit.size}: pad ${fit.pad} px, buttons ${fit.button} px${fit.inside ? '' : ', OUTSIDE'}`).join('; '));
  for (const fit of fits) expect(fit.inside, fit.size).toBe(true);
  // Where it has room, the pad is as it always was: three 56 px buttons and two 4 px gaps.
  expect(fits.filter((fit) => fit.size === '320x240' || fit.size === '390x640').map((fit) => [fit.pad, fit.button])).toEqual([[176, 56], [176, 56]]);
  // Where it has not, it shrinks: the smallest still has buttons a finger can hit.
  expect(fits[0]!.button).toBeGreaterThanOrEqual(30);
});
