// Where a frame for the canvas is drawn: an off-screen RGBA8 colour buffer with a 32-bit float depth
// buffer (depth.ts: the canvas's own depth buffer is 24-bit fixed point), multisampled when the
// renderer antialiases, copied (and resolved) into the canvas at the end of the frame. Sized to the
// canvas's drawing buffer, and reallocated only when that changes.

export interface FrameTarget {
  readonly framebuffer: WebGLFramebuffer;
  readonly color: WebGLRenderbuffer;
  readonly depth: WebGLRenderbuffer;
  /** Samples per pixel: 0 draws one sample, exactly what the reference shades. */
  readonly samples: number;
  width: number;
  height: number;
}

/** The most samples the target asks for when antialiasing (what browsers give a canvas by default). */
const ANTIALIAS_SAMPLES = 4;

export function createFrameTarget(gl: WebGL2RenderingContext, antialias: boolean): FrameTarget {
  const framebuffer = gl.createFramebuffer();
  const color = gl.createRenderbuffer();
  const depth = gl.createRenderbuffer();
  if (!framebuffer || !color || !depth) {
    if (framebuffer) gl.deleteFramebuffer(framebuffer);
    if (color) gl.deleteRenderbuffer(color);
    if (depth) gl.deleteRenderbuffer(depth);
    throw new Error('the GL context could not create the frame buffer (context lost?)');
  }
  const samples = antialias ? Math.min(ANTIALIAS_SAMPLES, Number(gl.getParameter(gl.MAX_SAMPLES))) : 0;
  const target: FrameTarget = { framebuffer, color, depth, samples, width: 0, height: 0 };
  sizeFrameTarget(gl, target, gl.drawingBufferWidth, gl.drawingBufferHeight);
  return target;
}

/** Gives the target this size (a no-op when it has it), leaving it bound as the framebuffer. */
export function sizeFrameTarget(gl: WebGL2RenderingContext, target: FrameTarget, width: number, height: number): void {
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  if (target.width === width && target.height === height) return;
  const storage = (renderbuffer: WebGLRenderbuffer, format: number): void => {
    gl.bindRenderbuffer(gl.RENDERBUFFER, renderbuffer);
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, target.samples, format, Math.max(width, 1), Math.max(height, 1));
  };
  storage(target.color, gl.RGBA8);
  storage(target.depth, gl.DEPTH_COMPONENT32F);
  gl.bindRenderbuffer(gl.RENDERBUFFER, null);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, target.color);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, target.depth);
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost()) {
    throw new Error(`the ${width}×${height} frame buffer (RGBA8, 32-bit float depth, ${target.samples} samples) is incomplete (status 0x${status.toString(16)})`);
  }
  target.width = width;
  target.height = height;
}

/** The drawn frame into the canvas (resolving its samples), left bound for reading like a canvas. */
export function presentFrameTarget(gl: WebGL2RenderingContext, target: FrameTarget): void {
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, target.framebuffer);
  gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
  gl.blitFramebuffer(0, 0, target.width, target.height, 0, 0, target.width, target.height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
}

export function deleteFrameTarget(gl: WebGL2RenderingContext, target: FrameTarget): void {
  gl.deleteFramebuffer(target.framebuffer);
  gl.deleteRenderbuffer(target.color);
  gl.deleteRenderbuffer(target.depth);
}
