// The seed's Stop3DDraw: release the frame's vertex array, copy a frame drawn with float depth into
// the shared drawing buffer, hand that to the game's canvas, and in checked mode make any GL error
// of the frame an exception instead of a silently wrong picture.

import { drainGlErrors } from '../../render/context.js';
import { presentFrameTarget } from '../../render/frameTarget.js';
import { showFrame } from '../../render/renderer.js';
import type { GhostlightWorld } from '../world.js';

export class GlFrameError extends Error {
  override name = 'GlFrameError';
}

export function stop3DDrawSystem(world: GhostlightWorld): void {
  const renderer = world.renderer;
  if (!renderer) return;
  const { gl } = renderer;
  // Unbound, so that later buffer work (uploads, the instruments) cannot change a mesh's VAO.
  gl.bindVertexArray(null);
  if (renderer.floatDepth) presentFrameTarget(gl, renderer.frame!, renderer.programs.present);
  if (!renderer.target && !renderer.holdFrame) showFrame(renderer);
  if (!renderer.checkErrors) return;
  const errors = drainGlErrors(gl);
  if (errors.length > 0) {
    throw new GlFrameError(`frame ${world.time.frame}: WebGL reported ${errors.join(', ')} while drawing`);
  }
}
