// Level of detail: a sphere small on screen is drawn with the coarsest of its levels whose facets
// fall no more than lodPixelError pixels inside the true sphere there; close up, with its own mesh.

import fc from 'fast-check';
import { mat4, quat, vec3, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import type { GhostlightWorld } from '../../src/ecs/world';
import { addSphereLevels, createMeshLibrary, sphereGeometry } from '../../src/render/geometry';
import { drawnMesh, pixelRadius } from '../../src/render/levelOfDetail';
import type { Renderer } from '../../src/render/renderer';
import { sphereMeshError } from '../../src/render/sphereMeshError';

const HEIGHT = 128;
const FOV_Y = Math.PI / 3;
const NEAR = 0.1;

/**
 * One sphere entity (eid 0) of radius `scale` at distance `distance` from a camera at the origin
 * looking down -z, in the direction (tanX, tanY, -1) (on the axis by default), turned by `rotation`.
 */
function sceneOf(distance: number, scale: number, lodPixelError: number, tanX = 0, tanY = 0, rotation = quat.create()) {
  const meshes = createMeshLibrary();
  const sphere = addSphereLevels(meshes, 16, 24);
  const direction = vec3.normalize(vec3.create(), [tanX, tanY, -1]);
  const centre = vec3.scale(vec3.create(), direction, distance);
  const model = mat4.fromRotationTranslationScale(mat4.create(), rotation, centre, [scale, scale, scale]);
  const projection = mat4.perspective(mat4.create(), FOV_Y, 1, NEAR, 1000);
  const world = {
    meshes,
    components: { MeshRef: { mesh: [sphere] }, TransformationMatrix: { model: [model] }, Transformation: { scale: [new Float32Array([scale, scale, scale])] } },
    view: { view: mat4.create(), projection, viewProjection: projection, near: NEAR, cameraPosition: new Float32Array(3) },
  } as unknown as GhostlightWorld;
  const renderer = { lodPixelError, target: null, canvas: { height: HEIGHT } } as unknown as Renderer;
  return { world, renderer, meshes, sphere };
}

/** Where a point in front of the camera lands, in pixels. */
function toPixels(projection: mat4, point: ArrayLike<number>): [number, number] {
  const clip = vec4.transformMat4(vec4.create(), [point[0]!, point[1]!, point[2]!, 1], projection);
  return [((clip[0]! / clip[3]!) * 0.5 + 0.5) * HEIGHT, ((clip[1]! / clip[3]!) * 0.5 + 0.5) * HEIGHT];
}

/** The convex hull of points, counter-clockwise (Andrew's monotone chain). */
function convexHull(points: [number, number][]): [number, number][] {
  const sorted = [...points].sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  const cross = (o: [number, number], a: [number, number], b: [number, number]): number => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const half = (list: [number, number][]): [number, number][] => {
    const chain: [number, number][] = [];
    for (const p of list) {
      while (chain.length >= 2 && cross(chain[chain.length - 2]!, chain[chain.length - 1]!, p) <= 0) chain.pop();
      chain.push(p);
    }
    return chain.slice(0, -1);
  };
  return [...half(sorted), ...half([...sorted].reverse())];
}

/** How far a point lies outside a counter-clockwise convex polygon (0 inside). */
function distanceOutside(point: [number, number], hull: [number, number][]): number {
  let outside = false;
  let nearest = Infinity;
  for (let i = 0; i < hull.length; i++) {
    const a = hull[i]!;
    const b = hull[(i + 1) % hull.length]!;
    const ex = b[0] - a[0];
    const ey = b[1] - a[1];
    const px = point[0] - a[0];
    const py = point[1] - a[1];
    if (ex * py - ey * px < 0) outside = true;
    const t = Math.min(Math.max((px * ex + py * ey) / (ex * ex + ey * ey), 0), 1);
    nearest = Math.min(nearest, Math.hypot(px - t * ex, py - t * ey));
  }
  return outside ? nearest : 0;
}

/**
 * How far inside the true sphere's outline on screen the drawn mesh's outline falls, in pixels,
 * found by projection alone: the true outline is the projected circle where the camera's rays touch
 * the sphere; the mesh's is the hull of its projected vertices (a convex mesh, the camera outside).
 */
function silhouetteInset(world: GhostlightWorld, mesh: number): number {
  const model = world.components.TransformationMatrix.model[0]!;
  const projection = world.view.projection;
  const centre = vec3.fromValues(model[12]!, model[13]!, model[14]!);
  const radius = world.components.Transformation.scale[0]![0]!;
  const d = vec3.length(centre);
  const touch = vec3.scale(vec3.create(), centre, 1 - (radius * radius) / (d * d));
  const touchRadius = (radius * Math.sqrt(d * d - radius * radius)) / d;
  const e1 = vec3.normalize(vec3.create(), vec3.cross(vec3.create(), centre, Math.abs(centre[0]!) < 0.9 * d ? [1, 0, 0] : [0, 1, 0]));
  const e2 = vec3.normalize(vec3.create(), vec3.cross(vec3.create(), centre, e1));
  const positions = world.meshes.geometries[mesh]!.positions;
  const projected: [number, number][] = [];
  for (let i = 0; i < positions.length; i += 3) {
    projected.push(toPixels(projection, vec3.transformMat4(vec3.create(), [positions[i]!, positions[i + 1]!, positions[i + 2]!], model)));
  }
  const hull = convexHull(projected);
  let worst = 0;
  for (let k = 0; k < 720; k++) {
    const angle = (k / 720) * 2 * Math.PI;
    const point = vec3.scaleAndAdd(vec3.create(), vec3.scaleAndAdd(vec3.create(), touch, e1, touchRadius * Math.cos(angle)), e2, touchRadius * Math.sin(angle));
    worst = Math.max(worst, distanceOutside(toPixels(projection, point), hull));
  }
  return worst;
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
          const pixels = pixelRadius(world, renderer, 0, 0, -distance, scale);
          if (chosen !== sphere) expect(meshes.facetDepth[chosen]! * pixels).toBeLessThanOrEqual(tolerance);
          const next = meshes.coarser[chosen]!;
          if (next >= 0) expect(meshes.facetDepth[next]! * pixels).toBeGreaterThan(tolerance);
        }),
      { numRuns: 500 },
    );
  });

  it('keeps the drawn outline within the tolerance of the true sphere\'s anywhere in view, the corners included', () => {
    const edge = Math.tan(FOV_Y / 2);
    fc.assert(
      fc.property(
        fc.double({ min: -0.95, max: 0.95, noNaN: true }), fc.double({ min: -0.95, max: 0.95, noNaN: true }),
        fc.double({ min: 2, max: 400, noNaN: true }), fc.double({ min: 0.1, max: 2, noNaN: true }),
        fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })),
        (u, v, distance, tolerance, [qx, qy, qz, qw]) => {
          const length = Math.hypot(qx, qy, qz, qw);
          const rotation = length > 1e-3 ? quat.fromValues(qx / length, qy / length, qz / length, qw / length) : quat.create();
          const { world, renderer, sphere } = sceneOf(distance, 1, tolerance, u * edge, v * edge, rotation);
          const chosen = drawnMesh(world, renderer, 0);
          // A coarser level is taken only within the tolerance; the sphere's own mesh is as fine as it gets.
          if (chosen !== sphere) expect(silhouetteInset(world, chosen)).toBeLessThanOrEqual(tolerance);
        }),
      { numRuns: 300 },
    );
  });

  it('bounds the radius on screen from above (the perspective scale at the nearest point)', () => {
    const { world, renderer } = sceneOf(10, 1, 0.5);
    // The exact projected radius of a sphere of 1 at 10: tan of its half angle over tan(fovY / 2), in half-heights.
    const exact = (Math.tan(Math.asin(1 / 10)) / Math.tan(FOV_Y / 2)) * (HEIGHT / 2);
    const bound = pixelRadius(world, renderer, 0, 0, -10, 1);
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
