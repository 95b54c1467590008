// Render: every lit object with its model matrix, ObjectMaterial and the lights it evaluates, then
// every emitter unlit.

import { drawMesh } from '../../render/gpuMesh';
import { uploadLightSelection, uploadObjectMaterial, uploadObjectTransform } from '../../render/drawUniforms';
import { allLightsMask, createLightSelection, selectLights } from '../../render/lightSelection';
import { litProgram } from '../../render/renderer';
import type { GhostlightWorld } from '../world';

// Scratch, so a frame allocates nothing for the selection.
const selection = createLightSelection();
const centre = new Float64Array(3);

export function renderSystem(world: GhostlightWorld): void {
  const renderer = world.renderer;
  if (!renderer) return;
  const { gl, programs, meshes } = renderer;
  const { MeshRef, Emissive } = world.components;

  // The same program start3DDraw left in use with the scene's uniforms (every light selected).
  const lit = litProgram(renderer);
  const { lightSetup } = world;
  const { TransformationMatrix, Transformation } = world.components;
  let uploadedMask = allLightsMask(lightSetup.count);
  for (const eid of world.queries.litDrawables()) {
    const mesh = MeshRef.mesh[eid]!;
    const model = TransformationMatrix.model[eid]!;
    const scale = Transformation.scale[eid]!;
    // The bounding sphere: the mesh's, moved and scaled like the object (rotation keeps it).
    centre[0] = model[12]!;
    centre[1] = model[13]!;
    centre[2] = model[14]!;
    const radius = world.meshes.radius[mesh]! * Math.max(Math.abs(scale[0]!), Math.abs(scale[1]!), Math.abs(scale[2]!));
    selectLights(lightSetup, centre, radius, renderer.lightBudget, renderer.lightCutoff, selection);
    // Uploaded only when it differs from what the program holds: with a full budget, never.
    if (selection.mask !== uploadedMask) {
      uploadLightSelection(gl, lit, selection);
      uploadedMask = selection.mask;
    }
    uploadObjectTransform(gl, lit, world, eid);
    uploadObjectMaterial(gl, lit, world, eid);
    drawMesh(gl, meshes[mesh]!);
  }

  const emitters = world.queries.emissiveDrawables();
  if (emitters.length === 0) return;
  const emissive = programs.emissive;
  gl.useProgram(emissive.program);
  gl.uniformMatrix4fv(emissive.uniforms.view_projection, false, world.view.viewProjection);
  for (const eid of emitters) {
    gl.uniformMatrix4fv(emissive.uniforms.model, false, world.components.TransformationMatrix.model[eid]!);
    gl.uniform3fv(emissive.uniforms.emission, Emissive.color[eid]!);
    drawMesh(gl, meshes[MeshRef.mesh[eid]!]!);
  }
}
