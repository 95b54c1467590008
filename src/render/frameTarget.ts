// Where a frame for the canvas is drawn when its camera's clip range needs float depth (depth.ts):
// an off-screen RGBA8 colour texture with a 32-bit float depth buffer, copied into the canvas at the
// end of the frame by one full-screen triangle (the present program: cheaper than a blit on
// SwiftShader, and it also draws into a multisampled canvas, which a blit cannot).
// When the renderer antialiases, the frame is drawn into multisampled buffers and resolved into the
// texture first. Sized to the canvas's drawing buffer, and reallocated only when that changes.

import type { LinkedProgram } from './program.js';

export interface FrameTarget {
  /** What the frame is drawn into: the texture's, or with samples the multisampled buffers'. */
  readonly framebuffer: WebGLFramebuffer;
  /** With samples: the framebuffer of the texture the multisampled colour resolves into. */
  readonly resolve: WebGLFramebuffer | null;
  readonly texture: WebGLTexture;
  readonly color: WebGLRenderbuffer | null;
  readonly depth: WebGLRenderbuffer;
  /** Samples per pixel: 0 draws one sample, exactly what the reference shades. */
  readonly samples: number;
  width: number;
  height: number;
}

/** The most samples the target asks for when antialiasing (what browsers give a canvas by default). */
const ANTIALIAS_SAMPLES = 4;

export function createFrameTarget(gl: WebGL2RenderingContext, antialias: boolean): FrameTarget {
  const samples = antialias ? Math.min(ANTIALIAS_SAMPLES, Number(gl.getParameter(gl.MAX_SAMPLES))) : 0;
  const framebuffer = gl.createFramebuffer();
  const resolve = samples > 0 ? gl.createFramebuffer() : null;
  const texture = gl.createTexture();
  const color = samples > 0 ? gl.createRenderbuffer() : null;
  const depth = gl.createRenderbuffer();
  const target = { framebuffer, resolve, texture, color, depth, samples, width: 0, height: 0 } as FrameTarget;
  if (!framebuffer || !texture || !depth || (samples > 0 && (!resolve || !color))) {
    deleteFrameTarget(gl, target);
    throw new Error('the GL context could not create the frame buffer (context lost?)');
  }
  return target;
}

/** Gives the target this size (a no-op when it has it), leaving it bound as the framebuffer. */
export function sizeFrameTarget(gl: WebGL2RenderingContext, target: FrameTarget, width: number, height: number): void {
  if (target.width !== width || target.height !== height) allocate(gl, target, Math.max(width, 1), Math.max(height, 1));
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
}

function allocate(gl: WebGL2RenderingContext, target: FrameTarget, width: number, height: number): void {
  // A texture's storage is immutable: a new size takes a new texture.
  gl.deleteTexture(target.texture);
  const texture = gl.createTexture()!;
  (target as { texture: WebGLTexture }).texture = texture;
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, width, height);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.bindTexture(gl.TEXTURE_2D, null);
  const storage = (renderbuffer: WebGLRenderbuffer, format: number): void => {
    gl.bindRenderbuffer(gl.RENDERBUFFER, renderbuffer);
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, target.samples, format, width, height);
  };
  storage(target.depth, gl.DEPTH_COMPONENT32F);
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  if (target.color) {
    storage(target.color, gl.RGBA8);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, target.color);
  } else {
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  }
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, target.depth);
  gl.bindRenderbuffer(gl.RENDERBUFFER, null);
  check(gl, `the ${width}×${height} frame buffer (RGBA8, 32-bit float depth, ${target.samples} samples)`);
  if (target.resolve) {
    gl.bindFramebuffer(gl.FRAMEBUFFER, target.resolve);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
    check(gl, `the ${width}×${height} frame buffer's resolve texture`);
  }
  target.width = width;
  target.height = height;
}

function check(gl: WebGL2RenderingContext, what: string): void {
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost()) throw new Error(`${what} is incomplete (status 0x${status.toString(16)})`);
}

/** The drawn frame into the canvas (its samples resolved first), leaving the canvas bound. */
export function presentFrameTarget(gl: WebGL2RenderingContext, target: FrameTarget, present: LinkedProgram): void {
  const { width, height } = target;
  if (target.resolve) {
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, target.framebuffer);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, target.resolve);
    gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
  }
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.viewport(0, 0, width, height);
  gl.disable(gl.DEPTH_TEST);
  gl.useProgram(present.program);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, target.texture);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.enable(gl.DEPTH_TEST);
}

export function deleteFrameTarget(gl: WebGL2RenderingContext, target: FrameTarget): void {
  gl.deleteFramebuffer(target.framebuffer);
  if (target.resolve) gl.deleteFramebuffer(target.resolve);
  gl.deleteTexture(target.texture);
  if (target.color) gl.deleteRenderbuffer(target.color);
  gl.deleteRenderbuffer(target.depth);
}
