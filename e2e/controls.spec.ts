// Keyboard play in the browser: the arrow keys and WASD steer the player's orb (and its light),
// walls stop it, and the follow camera keeps it in view.

import { expect, test } from '@playwright/test';
import { openGhostlight } from './support/ghostlightPage';

async function playerState(page: import('@playwright/test').Page) {
  return page.evaluate(() => {
    const world = window.ghostlight!.world;
    const c = world.components;
    const player = world.queries.players()[0]!;
    const position = Array.from(c.Transformation.position[player]!);
    const slot = Array.from(world.lightSetup.source).indexOf(player);
    const light = slot >= 0 ? Array.from(world.lightSetup.position.slice(slot * 3, slot * 3 + 3)) : null;
    return { position, light, camera: Array.from(world.view.cameraPosition) };
  });
}

test('arrows and WASD move the player, its light with it, and the camera follows', async ({ page }) => {
  const ghostlight = await openGhostlight(page);
  const start = await playerState(page);
  await page.keyboard.down('ArrowUp');
  await ghostlight.step(30);
  await page.keyboard.up('ArrowUp');
  const forward = await playerState(page);
  expect(forward.position[2]!, 'forward is toward -z for the follow camera at yaw 0').toBeLessThan(start.position[2]! - 0.5);
  expect(forward.light, 'the seed: the player carries its light (both float64)').toEqual(forward.position);
  expect(forward.camera[2]!).toBeLessThan(start.camera[2]!);

  await page.keyboard.down('KeyD');
  await ghostlight.step(30);
  await page.keyboard.up('KeyD');
  const right = await playerState(page);
  expect(right.position[0]!).toBeGreaterThan(forward.position[0]! + 0.5);
  await ghostlight.expectClean();
});

test('a wall stops the player', async ({ page }) => {
  const ghostlight = await openGhostlight(page);
  await page.keyboard.down('KeyA');
  await ghostlight.step(300); // five seconds at 3 units/s: far more than the 6 units to the wall
  await page.keyboard.up('KeyA');
  const { position } = await playerState(page);
  // The west wall's inner face is at x = -6; the orb's radius is 0.22.
  expect(position[0]!).toBeGreaterThanOrEqual(-6 + 0.22 - 1e-3);
  expect(position[0]!).toBeLessThan(-5.5);
  await ghostlight.expectClean();
});
