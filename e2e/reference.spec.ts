// The GPU frame of the lit room, held pixel by pixel to the float64 reference: every pixel a lit
// object covers is shaded again by src/lighting/model.ts from the exact inputs the shader got.

import { expect, test } from '@playwright/test';
import { openGhostlight } from './support/ghostlightPage';
import { compareToReference, describeComparison } from './support/referenceComparison';
import { checkSurfaceGeometry } from './support/surfaceGeometry';
import { roomScene } from '../src/scene/room';

/** The bound: the GPU may differ from the reference by at most 2/255 per channel. */
const WORST_ALLOWED = 2;
/** float32 keeps ~6e-8 of each number; a few roundings in the subtraction and interpolation. */
const VERTEX_STAGE_BOUND = 1e-5;

test('the lit room matches the float64 reference within 2/255 on every covered pixel', async ({ page }) => {
  const ghostlight = await openGhostlight(page, { width: 160, height: 120, seed: 7 });
  let total = 0;
  let worst = 0;
  // Several frames, so the ghosts have moved and the flicker has lit different ones.
  for (const frames of [0, 45, 120]) {
    await ghostlight.step(frames);
    const inputs = await ghostlight.shadingInputs();
    const probe = await ghostlight.probeSurface();
    const frame = await ghostlight.readFrame();
    const result = compareToReference(frame, probe, inputs);
    console.log(describeComparison(`room after ${frames} more frames (${inputs.lights.length} lights uploaded)`, result));
    expect(inputs.lights.length).toBeGreaterThanOrEqual(2);
    expect(result.compared).toBeGreaterThan(10_000);
    expect(result.worst, describeComparison('room', result)).toBeLessThanOrEqual(WORST_ALLOWED);
    // The rest of the frame: emitters show their own colour, the background the clear colour.
    expect(result.unlitCompared + result.compared).toBe(frame.width * frame.height);
    expect(result.unlitWorst, 'emitter and background pixels').toBeLessThanOrEqual(WORST_ALLOWED);
    expect(result.vertexStageError, 'interpolated to_light against light − P, relative').toBeLessThan(VERTEX_STAGE_BOUND);
    // The vertex stage against the scene description: the right surfaces, facing the right way.
    const geometry = checkSurfaceGeometry(probe, inputs, roomScene());
    console.log(
      `  surfaces: ${geometry.checked} pixels on the described boxes, spheres and floor; worst ${geometry.worstOffSurface.toExponential(1)} ` +
        `off the surface in the entity's size (${geometry.worstOffSurfaceAt}), normal within ${geometry.worstNormalAngle.toFixed(2)}° (${geometry.worstNormalAngleAt})`,
    );
    expect(geometry.checked).toBeGreaterThan(10_000);
    // Float32 interpolation is good to ~1e-5 of the room's size; a wrong matrix is off by far more.
    expect(geometry.worstOffSurface, geometry.worstOffSurfaceAt).toBeLessThan(1e-3);
    expect(geometry.worstNormalAngle, geometry.worstNormalAngleAt).toBeLessThan(0.5);
    total += result.compared;
    worst = Math.max(worst, result.worst);
  }
  console.log(`GPU vs float64 reference over the room: ${total} pixels compared, worst error ${worst}/255`);
  await ghostlight.expectClean();
});
