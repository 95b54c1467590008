// The seed's Start3DDrawSystem: once per frame, bind where the frame goes, clear it, and upload the
// scene's uniforms: view/projection, camera_position, the LightSetup, global_ambient.

import { litProgram, syncMeshes, targetHeight, targetWidth } from '../../render/renderer';
import { uploadSceneUniforms } from '../../render/drawUniforms';
import type { GhostlightWorld } from '../world';

export function start3DDrawSystem(world: GhostlightWorld): void {
  const renderer = world.renderer;
  if (!renderer) return;
  const { gl } = renderer;
  syncMeshes(renderer, world.meshes);
  gl.bindFramebuffer(gl.FRAMEBUFFER, renderer.target ? renderer.target.framebuffer : null);
  gl.viewport(0, 0, targetWidth(renderer), targetHeight(renderer));
  const clear = world.clearColor;
  gl.clearColor(clear[0]!, clear[1]!, clear[2]!, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);

  // The lit program (of the renderer's lighting mode) is left in use: the render system draws lit
  // objects first. The emissive program's view_projection is set by the render system, only when
  // there are emitters.
  const lit = litProgram(renderer);
  gl.useProgram(lit.program);
  uploadSceneUniforms(gl, lit, world);
}
