// The seed's Start3DDrawSystem: once per frame, bind where the frame goes and clear it. The scene's
// uniforms (view/projection, camera_position, the LightSetup, global_ambient) go up to each lit
// program with its first draw of the frame (render.ts), since a frame may draw with several.

import { syncMeshes, targetHeight, targetWidth } from '../../render/renderer';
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
}
