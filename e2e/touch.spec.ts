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
