// A screenshot test of a page that embeds Ghostlight, as a page author would write it (docs/embedding.md:
// "Screenshot-testing your embed"). Copy it into your own Playwright tests and point goto() at
// your page: it works with any page that has a <ghostlight-game> element, whatever its level and
// whatever other games the page runs, under Playwright's default configuration.
import { expect, test } from '@playwright/test';
import type { GhostlightGameElement } from '../src/embed/element'; // from 'ghostlight' in your project

// A fixed viewport fixes the game's size, and so the picture.
test.use({ viewport: { width: 1100, height: 800 } });

test('the embedded game looks the same after the same moves', async ({ page }) => {
  // SwiftShader (the CPU) draws a headless browser's frames: 120 of them take seconds.
  test.setTimeout(90_000);

  // Every clock on the page stands still: no game plays in real time (their frames would starve
  // this one's), and nothing the page animates moves between here and the screenshot.
  await page.clock.install();
  await page.goto('./'); // your page
  await page.clock.pauseAt(Date.now() + 60_000);
  const game = page.locator('ghostlight-game').first();

  // Deterministic mode: a fixed time step, frames only when the test steps them, randomness only
  // from the seed, sound off. Setting it builds the game anew.
  await game.evaluate(async (element: GhostlightGameElement) => {
    element.seed = 7;
    element.skipTitle = true;
    element.deterministic = true;
    await element.ready;
  });

  // Play: half a second in each direction, two seconds of game time (60 frames a second).
  const { before, after } = await game.evaluate((element: GhostlightGameElement) => {
    const start = element.state();
    for (const key of ['ArrowLeft', 'ArrowUp', 'ArrowRight', 'ArrowDown']) {
      element.press(key);
      element.step(30);
    }
    return { before: start, after: element.state() };
  });
  // What the picture should show, checked before it is compared: still playing, all lives, moved.
  expect(after).toMatchObject({ screen: 'playing', lives: 3 });
  expect(after.playerPosition).not.toEqual(before.playerPosition);

  // The whole element: the lit maze and the HUD over it.
  await expect(game).toHaveScreenshot('embedded-game.png', { timeout: 30_000 });
});
