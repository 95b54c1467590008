// Ghostlight's per-object light selection for the same-picture row, read from its loaded page (the
// instruments' shadingInputs, which run src/render/lightSelection.ts selectLights with the
// renderer's LightSetup, bounding spheres, budget and cut-off, as the draw does), turned into
// indices into the BenchScene's lights; and the ray cast restricted to the same lights per shape.

import type { Page } from '@playwright/test';
import { rayCast, rayCastSceneFromDescription, type RayCastImage } from '../e2e/support/rayCastReference';
import type { BenchSize } from './pages/threeDriver';
import { toSceneDescription, type BenchScene, type Vec3 } from './scenes/benchScene';

const key = (position: readonly number[]): string => position.join(',');

/** Per object (BenchScene order), the scene's lights Ghostlight lights it with, ascending. */
export async function ghostlightObjectLights(page: Page, scene: BenchScene): Promise<number[][]> {
  const inputs = await page.evaluate(() => {
    const { lights, names, selections } = window.ghostlightInstruments!.shadingInputs();
    return { positions: lights.map((light) => light.position), names, selections };
  });
  const benchIndex = new Map(scene.lights.map((light, i) => [key(light.position), i]));
  const slotToLight = inputs.positions.map((position: Vec3, slot: number) => {
    const index = benchIndex.get(key(position));
    if (index === undefined) throw new Error(`Ghostlight's light slot ${slot} at ${key(position)} is none of the scene's lights`);
    return index;
  });
  const perObject: (number[] | undefined)[] = scene.objects.map(() => undefined);
  for (const [eid, name] of Object.entries(inputs.names)) {
    const match = /^object-(\d+)$/.exec(name);
    if (!match) continue;
    const slots = inputs.selections[Number(eid)];
    if (!slots) throw new Error(`no light selection for ${name}`);
    perObject[Number(match[1])] = slots.map((slot) => slotToLight[slot]!).sort((a, b) => a - b);
  }
  const missing = perObject.findIndex((lights) => lights === undefined);
  if (missing >= 0) throw new Error(`Ghostlight's page has no selection for object-${missing}`);
  return perObject as number[][];
}

/** The ray cast with each object shaded by its `objectLights` alone (RayCastShape.lights), as Ghostlight shades it. */
export function rayCastWithObjectLights(scene: BenchScene, size: BenchSize, objectLights: readonly (readonly number[])[]): RayCastImage {
  const cast = rayCastSceneFromDescription(toSceneDescription(scene), size.width, size.height);
  const castIndex = new Map(cast.lights.map((light, i) => [key(light.position), i]));
  for (const shape of cast.shapes) {
    const match = /^object-(\d+)$/.exec(shape.name ?? '');
    if (!match) continue;
    shape.lights = objectLights[Number(match[1])]!.map((light) => {
      const index = castIndex.get(key(scene.lights[light]!.position));
      if (index === undefined) throw new Error(`light ${light} is not among the ray cast's lights`);
      return index;
    });
  }
  return rayCast(cast);
}
