// Render: every lit object with its model matrix and ObjectMaterial, then every emitter unlit.

import { drawMesh } from '../../render/gpuMesh';
import { uploadObjectMaterial, uploadObjectTransform } from '../../render/drawUniforms';
import { litProgram } from '../../render/renderer';
import type { GhostlightWorld } from '../world';

export function renderSystem(world: GhostlightWorld): void {
  const renderer = world.renderer;
  if (!renderer) return;
  const { gl, programs, meshes } = renderer;
  const { MeshRef, Emissive } = world.components;

  // The same program start3DDraw left in use with the scene's uniforms.
  const lit = litProgram(renderer);
  for (const eid of world.queries.litDrawables()) {
    uploadObjectTransform(gl, lit, world, eid);
    uploadObjectMaterial(gl, lit, world, eid);
    drawMesh(gl, meshes[MeshRef.mesh[eid]!]!);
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
