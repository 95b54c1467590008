// Golden screenshots of deterministic frames (fixed step, seed 7, 160×120, no multisampling).
// A golden image is only as good as the frame it froze, so each frame is first checked whole:
// every lit pixel within 2/255 of the float64 reference, every emitter pixel its emission colour,
// every background pixel the clear colour; only then is it compared with, or written as, a golden.
// The tolerance is in playwright.config.ts, with its justification.

import { expect, test, type Page } from '@playwright/test';
import { openGhostlight, type GhostlightPage } from './support/ghostlightPage';
import { expectWholeFrameMatches } from './support/referenceComparison';

async function expectFrameMatchesReference(ghostlight: GhostlightPage, label: string): Promise<void> {
  const inputs = await ghostlight.shadingInputs();
  const probe = await ghostlight.probeSurface();
  const frame = await ghostlight.readFrame();
  expectWholeFrameMatches({ frame, probe, inputs }, label, 10_000);
}

const canvas = (page: Page) => page.locator('canvas.ghostlight-canvas');

test('the room: first frame, and two seconds later', async ({ page }) => {
  const ghostlight = await openGhostlight(page, { width: 160, height: 120, seed: 7 });
  await expectFrameMatchesReference(ghostlight, 'frame 1');
  await expect(canvas(page)).toHaveScreenshot('room-frame-1.png');
  await ghostlight.step(120);
  await expectFrameMatchesReference(ghostlight, 'frame 121');
  await expect(canvas(page)).toHaveScreenshot('room-frame-121.png');
  await ghostlight.expectClean();
});

test('the room from the free camera, switched to with C and flown forward', async ({ page }) => {
  const ghostlight = await openGhostlight(page, { width: 160, height: 120, seed: 7 });
  await page.keyboard.press('KeyC');
  await page.keyboard.down('ArrowUp');
  await ghostlight.step(40);
  await page.keyboard.up('ArrowUp');
  await ghostlight.step(1);
  await expectFrameMatchesReference(ghostlight, 'free camera');
  await expect(canvas(page)).toHaveScreenshot('room-free-camera.png');
  await ghostlight.expectClean();
});
