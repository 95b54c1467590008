// The Frame uniform block (frame.glsl): the camera's view-projection and position and the global
// ambient, in one uniform buffer uploaded once per frame and bound for every instanced program.
// The frame is drawn relative to the camera, so its camera_position is the origin.

import type { FrameInputs } from './frameInputs.js';
import { UNIFORM_BLOCK_BINDINGS } from './bindings.js';

/** std140 byte offsets of frame.glsl's members (e2e/program.spec.ts checks them against the driver's). */
export const FRAME_BLOCK_OFFSETS = { view_projection: 0, camera_position: 64, global_ambient: 80 } as const;
const FRAME_BLOCK_BYTES = 96;

export interface FrameBlock {
  readonly buffer: WebGLBuffer;
  readonly data: Float32Array;
}

export function createFrameBlock(gl: WebGL2RenderingContext): FrameBlock {
  const buffer = gl.createBuffer();
  if (!buffer) throw new Error('could not create the frame uniform buffer (context lost?)');
  const data = new Float32Array(FRAME_BLOCK_BYTES / 4);
  gl.bindBuffer(gl.UNIFORM_BUFFER, buffer);
  gl.bufferData(gl.UNIFORM_BUFFER, data.byteLength, gl.DYNAMIC_DRAW);
  return { buffer, data };
}

export function uploadFrameBlock(gl: WebGL2RenderingContext, block: FrameBlock, frame: FrameInputs): void {
  const { data } = block;
  data.set(frame.view.viewProjection, FRAME_BLOCK_OFFSETS.view_projection / 4);
  data.fill(0, FRAME_BLOCK_OFFSETS.camera_position / 4, FRAME_BLOCK_OFFSETS.camera_position / 4 + 3);
  data.set(frame.globalAmbient, FRAME_BLOCK_OFFSETS.global_ambient / 4);
  sendFrameBlock(gl, block);
}

/** The block's data as it stands to the GPU, bound as the Frame block. */
export function sendFrameBlock(gl: WebGL2RenderingContext, block: FrameBlock): void {
  gl.bindBuffer(gl.UNIFORM_BUFFER, block.buffer);
  gl.bufferSubData(gl.UNIFORM_BUFFER, 0, block.data);
  gl.bindBufferBase(gl.UNIFORM_BUFFER, UNIFORM_BLOCK_BINDINGS.Frame, block.buffer);
}

export function deleteFrameBlock(gl: WebGL2RenderingContext, block: FrameBlock): void {
  gl.deleteBuffer(block.buffer);
}
