// The embedding lifecycle: a refused scene leaves the running one untouched, a good one replaces
// it, and a destroyed instance gives its canvas and context back and says so when used again.

import { expect, test } from '@playwright/test';
import { openGhostlight } from './support/ghostlightPage';

test('loadScene refuses a bad scene with the entity and field named, and the old scene runs on', async ({ page }) => {
  const ghostlight = await openGhostlight(page);
  const before = await page.evaluate(() => window.ghostlight!.world.time.frame);
  const message = await page.evaluate(() => {
    try {
      window.ghostlight!.loadScene({
        camera: { position: [0, 2, 4], lookAt: [0, 0, 0] },
        entities: [{ name: 'lamp', position: [0, 1, 0], light: { color: [1, -0.5, 1] } }],
      });
      return 'accepted';
    } catch (error) {
      return (error as Error).message;
    }
  });
  expect(message).toMatch(/^Light of entity \d+ \("lamp"\): color\[1\] is -0.5; a colour must be >= 0$/);
  await ghostlight.step(5);
  const after = await page.evaluate(() => ({
    frame: window.ghostlight!.world.time.frame,
    names: window.ghostlight!.world.components.Name.filter(Boolean).length,
  }));
  expect(after.frame).toBe(before + 5);
  expect(after.names, 'still the room, not an empty scene').toBeGreaterThan(10);
  await ghostlight.expectClean();
});

test('destroy removes the canvas, releases the WebGL context, and refuses later calls', async ({ page }) => {
  await openGhostlight(page);
  const result = await page.evaluate(() => {
    const game = window.ghostlight!;
    const gl = game.world.renderer!.gl;
    game.destroy();
    let later = '';
    try {
      game.step(1);
    } catch (error) {
      later = (error as Error).message;
    }
    return { contextLost: gl.isContextLost(), canvases: document.querySelectorAll('canvas').length, later };
  });
  expect(result).toEqual({
    contextLost: true,
    canvases: 0,
    later: 'step: this Ghostlight instance was destroyed; mount a new one',
  });
});
