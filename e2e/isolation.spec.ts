// A NaN written into an entity of the running room, in the browser: the entity is isolated and
// reported once, and the canvas still renders everything else with no GL error (deterministic
// mode checks for one after every frame) and no console error.

import { expect, test } from '@playwright/test';
import type { PixelReadback } from '../src/testing/instruments';
import { openGhostlight } from './support/ghostlightPage';

/** The room's clear colour (0.01, 0.01, 0.02) as RGBA8 bytes. */
const BACKGROUND = [3, 3, 5];

function drawnPixels(frame: PixelReadback): number {
  let count = 0;
  for (let i = 0; i < frame.rgba.length; i += 4) {
    if (Math.abs(frame.rgba[i]! - BACKGROUND[0]!) + Math.abs(frame.rgba[i + 1]! - BACKGROUND[1]!) + Math.abs(frame.rgba[i + 2]! - BACKGROUND[2]!) > 3) count++;
  }
  return count;
}

test('a NaN written into the pillar and the lamp isolates those two: the rest of the room is still drawn, with no GL error', async ({ page }) => {
  const warnings: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'warning') warnings.push(message.text());
  });
  const ghostlight = await openGhostlight(page, { width: 160, height: 120 });
  await ghostlight.step(3);
  const before = await ghostlight.readFrame();
  const drawnBefore = await page.evaluate(() => window.ghostlight!.world.renderer!.frameStats.objectsDrawn);

  const written = await page.evaluate(() => {
    const world = window.ghostlight!.world;
    const names = world.components.Name;
    world.components.Transformation.position[names.indexOf('pillar')]![1] = Number.NaN;
    world.components.Light.color[names.indexOf('lamp')]![0] = Number.NaN;
    return world.time.frame;
  });
  await ghostlight.step(3);
  const after = await ghostlight.readFrame();
  const state = await page.evaluate(() => {
    const world = window.ghostlight!.world;
    return {
      isolated: world.isolated.map((report) => ({ name: report.name, field: report.field, frame: report.frame })),
      failure: world.failure?.message ?? null,
      frame: world.time.frame,
      drawn: world.renderer!.frameStats.objectsDrawn,
      lights: world.lightSetup.count,
    };
  });

  expect(state.isolated).toEqual([
    { name: 'pillar', field: 'position[1]', frame: written },
    { name: 'lamp', field: 'color[0]', frame: written },
  ]);
  expect(state.failure).toBeNull();
  expect(state.frame).toBe(written + 3);
  // Both are in view in this deterministic frame (17 objects drawn before, measured): exactly
  // those two went missing.
  expect(state.drawn).toBe(drawnBefore - 2);
  expect(state.lights, 'the player’s light and the flickering ghosts’ still shine').toBeGreaterThan(0);

  // Not blank: the floor, walls, crates and spheres are still drawn where they were.
  const pixels = before.width * before.height;
  expect(drawnPixels(before)).toBeGreaterThan(0.5 * pixels);
  expect(drawnPixels(after)).toBeGreaterThan(0.9 * drawnPixels(before));
  // Reported once each, through the default console warning.
  expect(warnings.filter((text) => text.includes('is isolated'))).toHaveLength(2);
  await ghostlight.step(5);
  expect(warnings.filter((text) => text.includes('is isolated'))).toHaveLength(2);
  await ghostlight.expectClean();
});

test('an embedder hears of an isolated entity once, as an entity-isolated event, and the game plays on', async ({ page }) => {
  await page.goto('/e2e/pages/embed.html');
  await page.waitForFunction(() => document.body.dataset.embed === 'loaded');
  const result = await page.evaluate(async () => {
    const level = ['player-speed: 8', 'ghost-speed: 1', '---', '###########', '#...P    G#', '###########'].join('\n');
    const events: { type: string; detail: unknown }[] = [];
    const game = window.GhostlightGameLayer!.startGame(document.getElementById('one')!, () => ({
      deterministic: true, skipTitle: true, size: { width: 96, height: 64 }, storage: null,
      levels: [{ file: 'inline level', text: level }],
    }));
    game.on('entity-isolated', (detail) => events.push({ type: 'entity-isolated', detail }));
    await game.ready;
    game.step(1);
    const world = game.instance.world;
    const pellet = world.queries.litDrawables().find((eid) => world.components.Name[eid]?.startsWith('pickup-'))!;
    world.components.Transformation.position[pellet]![1] = Number.NaN;
    game.step(5);
    world.components.Transformation.position[pellet]![1] = Number.NaN;
    game.step(5);
    const state = game.state();
    game.destroy();
    return { events: events.filter((event) => event.type === 'entity-isolated'), pellet: world.components.Name[pellet], phase: state.phase, frame: world.time.frame };
  });
  expect(result.events).toEqual([{
    type: 'entity-isolated',
    detail: { name: result.pellet, component: 'Transformation', field: 'position[1]', frame: expect.any(Number), message: expect.stringContaining('is isolated') },
  }]);
  expect(result.phase).toBe('playing');
  expect(result.frame).toBeGreaterThanOrEqual(12);
});
