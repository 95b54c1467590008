// Off-screen float framebuffers, for reading back what a shader really wrote (unclamped, NaN and
// all) instead of what an RGBA8 canvas keeps of it. Used by the test instruments.

export interface RenderTarget {
  readonly framebuffer: WebGLFramebuffer;
  readonly width: number;
  readonly height: number;
  readonly colors: readonly WebGLTexture[];
  readonly depth: WebGLRenderbuffer;
}

/** `depthFormat`: the depth the canvas's frame of the same view is tested with (depth.ts, depthFormatFor). */
export function createFloatTarget(gl: WebGL2RenderingContext, width: number, height: number, colorCount: number, depthFormat: number): RenderTarget {
  if (!gl.getExtension('EXT_color_buffer_float')) {
    throw new Error('reading float frames needs the WebGL2 extension EXT_color_buffer_float, which this context lacks');
  }
  const framebuffer = gl.createFramebuffer();
  const depth = gl.createRenderbuffer();
  const colors: WebGLTexture[] = [];
  const target = { framebuffer: framebuffer!, width, height, colors, depth: depth! };
  try {
    if (!framebuffer || !depth) throw new Error('the GL context could not create a framebuffer (context lost?)');
    gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
    const drawBuffers: number[] = [];
    for (let i = 0; i < colorCount; i++) {
      const texture = gl.createTexture();
      if (!texture) throw new Error('the GL context could not create a texture (context lost?)');
      colors.push(texture);
      gl.bindTexture(gl.TEXTURE_2D, texture);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, texture, 0);
      drawBuffers.push(gl.COLOR_ATTACHMENT0 + i);
    }
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, depthFormat, width, height);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    gl.drawBuffers(drawBuffers);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE) {
      throw new Error(`float framebuffer ${width}×${height} with ${colorCount} colour attachments is incomplete (status 0x${status.toString(16)})`);
    }
    return target;
  } catch (error) {
    deleteTarget(gl, target);
    throw error;
  } finally {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.bindRenderbuffer(gl.RENDERBUFFER, null);
  }
}

/** The RGBA floats of one colour attachment, bottom row first (GL's order). */
export function readFloatAttachment(gl: WebGL2RenderingContext, target: RenderTarget, index: number): Float32Array {
  const pixels = new Float32Array(target.width * target.height * 4);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, target.framebuffer);
  gl.readBuffer(gl.COLOR_ATTACHMENT0 + index);
  gl.readPixels(0, 0, target.width, target.height, gl.RGBA, gl.FLOAT, pixels);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
  return pixels;
}

export function deleteTarget(gl: WebGL2RenderingContext, target: RenderTarget): void {
  gl.deleteFramebuffer(target.framebuffer);
  gl.deleteRenderbuffer(target.depth);
  for (const texture of target.colors) gl.deleteTexture(texture);
}
