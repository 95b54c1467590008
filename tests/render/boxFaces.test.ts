// A box is drawn with only the faces that face the camera: every face left out must be a back face
// from where the camera is (culling would drop it anyway), so the pixels are the whole box's.

import fc from 'fast-check';
import { mat3, mat4, quat, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import type { GhostlightWorld } from '../../src/ecs/world';
import { addBoxWithFaceSets, BOX_REGIONS, createMeshLibrary, facesFacing } from '../../src/render/geometry';
import { drawnMesh } from '../../src/render/levelOfDetail';
import type { Renderer } from '../../src/render/renderer';

const renderer = { lodPixelError: 0.5 } as unknown as Renderer;

/** The faces of the unit box as [outward normal, a point on it], in the box's own frame. */
const FACES: [vec3, vec3][] = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]].map((n) => [vec3.fromValues(n[0]!, n[1]!, n[2]!), vec3.fromValues(n[0]! / 2, n[1]! / 2, n[2]! / 2)]);

const coordinate = fc.double({ min: -20, max: 20, noNaN: true });
const scaleArbitrary = fc.double({ min: 0.05, max: 10, noNaN: true });

describe('box face sets', () => {
  it('a region facing no face (inside the box) keeps the whole box; every other region some faces', () => {
    for (let region = 0; region < BOX_REGIONS; region++) expect(facesFacing(region) === 0).toBe(region === 13);
  });

  it('leave out only faces the camera sees from behind, for any box and camera', () => {
    fc.assert(
      fc.property(fc.tuple(coordinate, coordinate, coordinate), fc.tuple(coordinate, coordinate, coordinate), fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })),
        fc.tuple(scaleArbitrary, scaleArbitrary, scaleArbitrary), (position, camera, rotation, scale) => {
          const q = quat.normalize(quat.create(), rotation);
          if (!Number.isFinite(q[0]!)) return;
          const meshes = createMeshLibrary();
          const box = addBoxWithFaceSets(meshes);
          const world = {
            meshes,
            components: { MeshRef: { mesh: [box] }, Transformation: { position: [vec3.fromValues(...position)], rotation: [q], scale: [vec3.fromValues(...scale)] } },
            view: { cameraPosition: vec3.fromValues(...camera) },
          } as unknown as GhostlightWorld;
          const drawn = meshes.geometries[drawnMesh(world, renderer, 0)]!;
          const model = mat4.fromRotationTranslationScale(mat4.create(), q, position, scale);
          const normalMatrix = mat3.normalFromMat4(mat3.create(), model);
          FACES.forEach(([normal, point], face) => {
            const worldPoint = vec3.transformMat4(vec3.create(), point, model);
            const worldNormal = vec3.transformMat3(vec3.create(), normal, normalMatrix);
            const toCamera = vec3.subtract(vec3.create(), world.view.cameraPosition, worldPoint);
            // How far in front of the face's plane the camera is, in world units.
            const front = vec3.dot(toCamera, vec3.normalize(worldNormal, worldNormal));
            const kept = drawn.name === 'box' || (Number.parseInt(drawn.name.slice('box-faces-'.length), 2) & (1 << face)) !== 0;
            if (!kept) expect(front, `face ${face} of ${drawn.name}`).toBeLessThanOrEqual(1e-9);
            // A face the camera is clearly in front of is always drawn.
            if (front > 1e-4) expect(kept, `face ${face} of ${drawn.name}`).toBe(true);
          });
        }),
      { numRuns: 2000 },
    );
  });
});
