// The seed's Start3DDrawSystem: once per frame, bind where the frame goes and clear it, the depth to
// its far end. That is the shared context's drawing buffer, sized to the game, or the game's
// off-screen frame buffer where the clip range needs float depth (render/depth.ts). The scene's
// uniforms (view/projection, camera_position, the LightSetup, global_ambient) go up to each lit
// program with its first draw of the frame (render.ts), since a frame may draw with several.

import { needsFloatDepth } from '../../render/depth.js';
import { sizeFrameTarget } from '../../render/frameTarget.js';
import { frameTargetOf, syncMeshes, targetHeight, targetWidth } from '../../render/renderer.js';
import { sizeDrawingBuffer } from '../../render/sharedContext.js';
import type { GhostlightWorld } from '../world.js';

export function start3DDrawSystem(world: GhostlightWorld): void {
  const renderer = world.renderer;
  if (!renderer) return;
  const { gl } = renderer;
  syncMeshes(renderer, world.meshes);
  const width = targetWidth(renderer);
  const height = targetHeight(renderer);
  renderer.floatDepth = !renderer.target && needsFloatDepth(world.view.near, world.view.far);
  if (!renderer.target) sizeDrawingBuffer(renderer.shared, width, height);
  if (renderer.target) gl.bindFramebuffer(gl.FRAMEBUFFER, renderer.target.framebuffer);
  else if (renderer.floatDepth) sizeFrameTarget(gl, frameTargetOf(renderer), width, height);
  else gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.viewport(0, 0, width, height);
  const clear = world.clearColor;
  gl.clearColor(clear[0]!, clear[1]!, clear[2]!, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
}
