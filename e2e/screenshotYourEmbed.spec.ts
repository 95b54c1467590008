// A screenshot test of a page that embeds Ghostlight, as a page author would write it (docs/embedding.md:
// "Screenshot-testing your embed"). Copy it into your own Playwright tests and point goto() at
// your page: it works with any page that has a <ghostlight-game> element.
import { expect, test } from '@playwright/test';
import type { GhostlightGameElement } from '../src/embed/element'; // from 'ghostlight' in your project

// Wide enough that the game's box (half the example page) shows no on-screen touch pad.
test.use({ viewport: { width: 1100, height: 800 } });

test('the embedded game looks the same after the same moves', async ({ page }) => {
  await page.goto('/examples/');
  const game = page.locator('ghostlight-game');

  // Deterministic mode: a fixed time step, frames only when the test steps them, randomness only
  // from the seed, sound off. With the viewport fixed (above) the game's size is fixed too.
  await game.evaluate(async (element: GhostlightGameElement) => {
    element.seed = 7;
    element.skipTitle = true;
    element.deterministic = true;
    await element.ready;
  });

  // Play: left, then up at the first opening, for two seconds of game time (60 frames a second).
  const { before, after } = await game.evaluate((element: GhostlightGameElement) => {
    const start = element.state();
    element.press('ArrowLeft');
    element.step(2);
    element.press('ArrowUp');
    element.step(118);
    return { before: start, after: element.state() };
  });
  // What the picture should show, checked before it is compared: still playing, all lives, moved.
  expect(after).toMatchObject({ screen: 'playing', lives: 3, level: 2 });
  expect(after.playerPosition).not.toEqual(before.playerPosition);

  // The whole element: the lit maze and the HUD over it.
  await expect(game).toHaveScreenshot('embedded-game.png');
});
