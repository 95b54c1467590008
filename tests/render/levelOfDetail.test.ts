// Level of detail: a sphere small on screen is drawn with the coarsest of its levels whose facets
// fall no more than lodPixelError pixels inside the true sphere there; close up, with its own mesh.

import fc from 'fast-check';
import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import type { GhostlightWorld } from '../../src/ecs/world';
import { addSphereLevels, createMeshLibrary, sphereGeometry } from '../../src/render/geometry';
import { drawnMesh, pixelRadius } from '../../src/render/levelOfDetail';
import type { Renderer } from '../../src/render/renderer';
import { sphereMeshError } from '../../src/render/sphereMeshError';

const HEIGHT = 128;
const FOV_Y = Math.PI / 3;

/** One sphere entity (eid 0) of radius `scale` at distance `distance` down -z from a camera at the origin. */
function sceneOf(distance: number, scale: number, lodPixelError: number) {
  const meshes = createMeshLibrary();
  const sphere = addSphereLevels(meshes, 16, 24);
  const model = mat4.fromTranslation(mat4.create(), [0, 0, -distance]);
  const world = {
    meshes,
    components: { MeshRef: { mesh: [sphere] }, TransformationMatrix: { model: [model] }, Transformation: { scale: [new Float32Array([scale, scale, scale])] } },
    view: { projection: mat4.perspective(mat4.create(), FOV_Y, 1, 0.1, 1000), cameraPosition: new Float32Array(3) },
  } as unknown as GhostlightWorld;
  const renderer = { lodPixelError, target: null, canvas: { height: HEIGHT } } as unknown as Renderer;
  return { world, renderer, meshes, sphere };
}

describe('sphere levels', () => {
  it('link the sphere to ever coarser meshes, each with its exact facet depth', () => {
    const meshes = createMeshLibrary();
    const sphere = addSphereLevels(meshes, 16, 24);
    const chain: number[] = [];
    for (let mesh = sphere; mesh >= 0; mesh = meshes.coarser[mesh]!) chain.push(mesh);
    expect(chain.map((mesh) => meshes.geometries[mesh]!.name)).toEqual(['sphere-16x24', 'sphere-12x18', 'sphere-8x12', 'sphere-6x9', 'sphere-4x6', 'sphere-3x4', 'sphere-2x4']);
    const depths = chain.map((mesh) => meshes.facetDepth[mesh]!);
    depths.slice(1).forEach((depth, i) => expect(depth).toBeGreaterThan(depths[i]!));
    expect(depths[0]).toBeCloseTo(sphereMeshError(sphereGeometry(16, 24)), 12);
  });
});

describe('drawnMesh', () => {
  it('picks the coarsest level within the tolerance on screen, and the sphere itself when none is', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.5, max: 2000, noNaN: true }), fc.double({ min: 0.01, max: 10, noNaN: true }), fc.double({ min: 0.05, max: 4, noNaN: true }),
        (distance, scale, tolerance) => {
          const { world, renderer, meshes, sphere } = sceneOf(distance, scale, tolerance);
          const chosen = drawnMesh(world, renderer, 0);
          const pixels = pixelRadius(world, renderer, distance, scale);
          if (chosen !== sphere) expect(meshes.facetDepth[chosen]! * pixels).toBeLessThanOrEqual(tolerance);
          const next = meshes.coarser[chosen]!;
          if (next >= 0) expect(meshes.facetDepth[next]! * pixels).toBeGreaterThan(tolerance);
        }),
      { numRuns: 500 },
    );
  });

  it('bounds the radius on screen from above (the perspective scale at the nearest point)', () => {
    const { world, renderer } = sceneOf(10, 1, 0.5);
    // The exact projected radius of a sphere of 1 at 10: tan of its half angle over tan(fovY / 2), in half-heights.
    const exact = (Math.tan(Math.asin(1 / 10)) / Math.tan(FOV_Y / 2)) * (HEIGHT / 2);
    const bound = pixelRadius(world, renderer, 10, 1);
    expect(bound).toBeGreaterThanOrEqual(exact);
    expect(bound).toBeLessThan(exact * 1.12);
  });

  it('keeps the sphere as it is with a tolerance of 0, and a sphere filling the screen at its own mesh', () => {
    expect(drawnMesh(sceneOf(1000, 0.01, 0).world, sceneOf(1000, 0.01, 0).renderer, 0)).toBe(sceneOf(1, 1, 0).sphere);
    const close = sceneOf(3, 1, 0.5);
    expect(drawnMesh(close.world, close.renderer, 0)).toBe(close.sphere);
    const far = sceneOf(2000, 1, 0.5);
    expect(far.meshes.geometries[drawnMesh(far.world, far.renderer, 0)]!.name).toBe('sphere-2x4');
  });
});
