// Shader variants derived from the scene: with materials of zero specular and lights at attenuation
// (0, 0, 1), the room is drawn by programs without the specular code or the attenuation maths,
// built when the scene loads, and still matches the float64 reference; objects that need the terms
// keep the full programs; switching its lights on and off while it plays links nothing.

import { expect, test, type Page } from '@playwright/test';
import { roomScene } from '../src/scene/room';
import type { SceneDescription } from '../src/scene/description';
import { openGhostlight } from './support/ghostlightPage';
import { compareToReference, describeComparison } from './support/referenceComparison';

test.beforeEach(async ({ page }) => {
  // Counts program links, and records the name of every program a draw call used.
  await page.addInitScript(() => {
    const state = window as unknown as { links: number; used: Set<WebGLProgram | null>; current: WebGLProgram | null };
    state.links = 0;
    state.used = new Set();
    const proto = WebGL2RenderingContext.prototype;
    const { linkProgram, useProgram, drawElements } = proto;
    proto.linkProgram = function (program) {
      state.links++;
      return linkProgram.call(this, program);
    };
    proto.useProgram = function (program) {
      state.current = program;
      return useProgram.call(this, program);
    };
    proto.drawElements = function (...args) {
      state.used.add(state.current);
      return drawElements.apply(this, args);
    };
  });
});

/** The room with its boxes' specular zeroed, and every light unattenuated (dimmed to stay in range). */
function plainRoom(): SceneDescription {
  const room = roomScene();
  return {
    ...room,
    entities: room.entities.map((entity) => ({
      ...entity,
      ...(entity.material && entity.mesh === 'box' ? { material: { ...entity.material, specular: [0, 0, 0] as [number, number, number] } } : {}),
      ...(entity.light ? { light: { ...entity.light, color: entity.light.color.map((c) => c * 0.2) as [number, number, number], attenuation: [0, 0, 1] as [number, number, number] } } : {}),
    })),
  };
}

async function programsUsed(page: Page, frames: () => Promise<void>): Promise<string[]> {
  await page.evaluate(() => (window as unknown as { used: Set<unknown> }).used.clear());
  await frames();
  return page.evaluate(() => {
    const state = window as unknown as { used: Set<WebGLProgram | null> };
    const { programs, litPrograms } = window.ghostlight!.world.renderer!;
    return [...Object.values(programs), ...litPrograms].filter((linked) => linked && state.used.has(linked.program)).map((linked) => linked!.name).sort();
  });
}

const links = (page: Page) => page.evaluate(() => (window as unknown as { links: number }).links);

test('a scene of plain materials and unattenuated lights is drawn by the variants without that code, and matches the reference', async ({ page }) => {
  const ghostlight = await openGhostlight(page, { width: 160, height: 120 });
  await ghostlight.loadScene(plainRoom());
  // The scene's first frame draws once with every program built for it (render/warmUp.ts): counted from the next.
  await ghostlight.step(1);
  const used = await programsUsed(page, () => ghostlight.step(3));
  console.log(`programs drawn with: ${used.join(', ')}`);
  // The boxes: neither specular nor attenuation; the spheres (specular kept): attenuation dropped only.
  expect(used.some((name) => /^litPerFragment\.\d+\.diffuse\.unattenuated$/.test(name))).toBe(true);
  expect(used.some((name) => /^litPerFragment\.\d+\.unattenuated$/.test(name))).toBe(true);
  expect(used.filter((name) => /^litPerFragment\.\d+$/.test(name))).toEqual([]);
  const comparison = compareToReference(await ghostlight.readFrame(), await ghostlight.probeSurface(), await ghostlight.shadingInputs());
  console.log(describeComparison('plain room', comparison));
  expect(comparison.compared).toBeGreaterThan(10_000);
  expect(comparison.worst, describeComparison('plain room', comparison)).toBeLessThanOrEqual(1);

  // Lights switched off and on while it plays: different light sets, the same built programs.
  const before = await links(page);
  for (let round = 0; round < 4; round++) {
    await page.evaluate((on) => {
      const world = window.ghostlight!.world;
      for (const eid of world.queries.lights()) world.components.Light.enabled[eid] = on || eid % 2 === 0;
    }, round % 2 === 1);
    await ghostlight.step(2);
  }
  expect(await links(page)).toBe(before);
  await ghostlight.expectClean();
});

test('the room as it is (attenuated lights, mostly specular materials) keeps the full programs where it needs them', async ({ page }) => {
  const ghostlight = await openGhostlight(page, { width: 160, height: 120 });
  const plain = await page.evaluate(() => {
    const world = window.ghostlight!.world;
    const { ObjectMaterial, Name } = world.components;
    return world.queries.litDrawables().filter((eid) => Array.from(ObjectMaterial.specular[eid]!).every((c) => c === 0)).map((eid) => Name[eid]);
  });
  await ghostlight.step(1);
  const used = await programsUsed(page, () => ghostlight.step(3));
  console.log(`programs drawn with: ${used.join(', ')}; zero specular: ${plain.join(', ') || 'none'}`);
  const lit = used.filter((name) => name.startsWith('litPerFragment'));
  // Every light is attenuated: no .unattenuated program draws; specular objects take the full one.
  expect(lit.some((name) => /^litPerFragment\.\d+$/.test(name))).toBe(true);
  expect(lit.filter((name) => name.includes('.unattenuated'))).toEqual([]);
  // A .diffuse program draws exactly when some object has no specular.
  expect(lit.some((name) => name.endsWith('.diffuse'))).toBe(plain.length > 0);
  await ghostlight.expectClean();
});
