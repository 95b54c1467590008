// Render: every lit object the camera can see, nearest first, with its model matrix, its
// ObjectMaterial and the lights it evaluates; then every visible emitter unlit. Objects wholly
// outside the view frustum are skipped; drawing near to far lets the depth test reject hidden
// fragments before they are shaded.

import { drawMesh } from '../../render/gpuMesh';
import { createMaterialCache, uploadLightSelection, uploadObjectMaterial, uploadObjectTransform } from '../../render/drawUniforms';
import { createFrustumPlanes, setFrustumPlanes, sphereOutsideFrustum } from '../../render/frustum';
import { allLightsMask, createLightSelection, selectLights } from '../../render/lightSelection';
import { litProgram } from '../../render/renderer';
import type { GhostlightWorld } from '../world';

// Scratch, grown as needed and reused, so a frame allocates nothing but a sort's view.
const selection = createLightSelection();
const material = createMaterialCache();
const centre = new Float64Array(3);
const planes = createFrustumPlanes();
let visible = new Int32Array(64);
let depthOf = new Float64Array(64);
let radiusOf = new Float64Array(64);

/** The entity's bounding sphere: its mesh's, moved and scaled like it (rotation keeps a sphere). */
function boundingSphere(world: GhostlightWorld, eid: number): number {
  const model = world.components.TransformationMatrix.model[eid]!;
  const scale = world.components.Transformation.scale[eid]!;
  centre[0] = model[12]!;
  centre[1] = model[13]!;
  centre[2] = model[14]!;
  return world.meshes.radius[world.components.MeshRef.mesh[eid]!]! * Math.max(Math.abs(scale[0]!), Math.abs(scale[1]!), Math.abs(scale[2]!));
}

/** The drawables the camera can see, nearest first; their count (the entities are in `visible`). */
function visibleNearestFirst(world: GhostlightWorld, drawables: readonly number[]): number {
  const camera = world.view.cameraPosition;
  let count = 0;
  for (const eid of drawables) {
    const radius = boundingSphere(world, eid);
    if (sphereOutsideFrustum(planes, centre[0]!, centre[1]!, centre[2]!, radius)) continue;
    if (count === visible.length) visible = grow(visible, new Int32Array(count * 2));
    if (eid >= depthOf.length) {
      depthOf = grow(depthOf, new Float64Array(Math.max(eid + 1, depthOf.length * 2)));
      radiusOf = grow(radiusOf, new Float64Array(depthOf.length));
    }
    visible[count++] = eid;
    depthOf[eid] = (centre[0]! - camera[0]!) ** 2 + (centre[1]! - camera[1]!) ** 2 + (centre[2]! - camera[2]!) ** 2;
    radiusOf[eid] = radius;
  }
  visible.subarray(0, count).sort(byDepth);
  return count;
}

const byDepth = (a: number, b: number): number => depthOf[a]! - depthOf[b]! || a - b;

function grow<T extends Int32Array | Float64Array>(from: T, to: T): T {
  to.set(from);
  return to;
}

export function renderSystem(world: GhostlightWorld): void {
  const renderer = world.renderer;
  if (!renderer) return;
  const { gl, programs, meshes } = renderer;
  const { MeshRef, Emissive, TransformationMatrix } = world.components;
  setFrustumPlanes(planes, world.view.viewProjection);

  // The same program start3DDraw left in use with the scene's uniforms (every light selected).
  const lit = litProgram(renderer);
  const { lightSetup } = world;
  let uploadedMask = allLightsMask(lightSetup.count);
  // Another lit variant may be in use this frame, holding another material: start afresh.
  material.valid = false;
  const litCount = visibleNearestFirst(world, world.queries.litDrawables());
  for (let i = 0; i < litCount; i++) {
    const eid = visible[i]!;
    const model = TransformationMatrix.model[eid]!;
    centre[0] = model[12]!;
    centre[1] = model[13]!;
    centre[2] = model[14]!;
    selectLights(lightSetup, centre, radiusOf[eid]!, renderer.lightBudget, renderer.lightCutoff, selection);
    // Uploaded only when it differs from what the program holds: with a full budget, never.
    if (selection.mask !== uploadedMask) {
      uploadLightSelection(gl, lit, selection);
      uploadedMask = selection.mask;
    }
    uploadObjectTransform(gl, lit, world, eid);
    uploadObjectMaterial(gl, lit, world, eid, material);
    drawMesh(gl, meshes[MeshRef.mesh[eid]!]!);
  }

  const emitterCount = visibleNearestFirst(world, world.queries.emissiveDrawables());
  if (emitterCount === 0) return;
  const emissive = programs.emissive;
  gl.useProgram(emissive.program);
  gl.uniformMatrix4fv(emissive.uniforms.view_projection, false, world.view.viewProjection);
  for (let i = 0; i < emitterCount; i++) {
    const eid = visible[i]!;
    gl.uniformMatrix4fv(emissive.uniforms.model, false, TransformationMatrix.model[eid]!);
    gl.uniform3fv(emissive.uniforms.emission, Emissive.color[eid]!);
    drawMesh(gl, meshes[MeshRef.mesh[eid]!]!);
  }
}
