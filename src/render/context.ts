// Getting a WebGL2 context, and naming GL error codes; a missing WebGL2 is an error that says why.

export class WebGLUnavailableError extends Error {
  override name = 'WebGLUnavailableError';
}

/**
 * A context for the page's games (sharedContext.ts), with its own 24-bit depth buffer (enough for
 * most clip ranges, depth.ts), multisampled or not.
 */
export function createContext(canvas: OffscreenCanvas | HTMLCanvasElement, antialias: boolean): WebGL2RenderingContext {
  if (typeof WebGL2RenderingContext === 'undefined') {
    throw new WebGLUnavailableError(
      'This browser has no WebGL2, which Ghostlight needs. Use a current Chrome, Edge, Firefox or Safari.',
    );
  }
  const gl = (canvas as HTMLCanvasElement).getContext('webgl2', {
    antialias,
    alpha: false,
    depth: true,
    stencil: false,
    premultipliedAlpha: false,
    preserveDrawingBuffer: false,
    powerPreference: 'high-performance',
  });
  if (!gl) {
    throw new WebGLUnavailableError(
      'The browser has WebGL2 but would not create a context (it may be disabled, blocklisted for this ' +
        'GPU, or out of contexts). Enable hardware acceleration, or try another browser.',
    );
  }
  return gl;
}

const GL_ERROR_NAMES: Record<number, string> = {
  0x0500: 'INVALID_ENUM',
  0x0501: 'INVALID_VALUE',
  0x0502: 'INVALID_OPERATION',
  0x0505: 'OUT_OF_MEMORY',
  0x0506: 'INVALID_FRAMEBUFFER_OPERATION',
  0x9242: 'CONTEXT_LOST_WEBGL',
};

export function glErrorName(code: number): string {
  return GL_ERROR_NAMES[code] ?? `0x${code.toString(16)}`;
}

/** Every error GL has queued (getError returns one per call), by name; empty when clean. */
export function drainGlErrors(gl: WebGL2RenderingContext): string[] {
  const errors: string[] = [];
  for (let code = gl.getError(); code !== gl.NO_ERROR && errors.length < 16; code = gl.getError()) {
    errors.push(glErrorName(code));
    if (code === gl.CONTEXT_LOST_WEBGL) break;
  }
  return errors;
}
