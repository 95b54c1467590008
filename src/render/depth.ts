// Depth that holds at any range: reversed-Z into a 32-bit float depth buffer. The near plane maps
// to depth 1 and the far plane (or infinity) to 0, so float32's exponent spends its precision where
// perspective squeezes distances together; a fixed-point 24-bit buffer under a standard projection
// loses a 1e-3 gap behind a plane from a few hundred units on (docs/precision.md).
//
// Reversed-Z needs clip-space depth in [0, 1], which WebGL2 gives only through EXT_clip_control.
// Where the browser lacks it the renderer falls back to a standard projection into the same float
// buffer (clip depth [-1, 1]), which is as precise as a 24-bit buffer: documented, not hidden.

/** How the renderer tests depth; the camera system builds its projection to match (cameras.ts). */
export interface DepthMode {
  /** Reversed-Z with clip depth [0, 1] (EXT_clip_control present), or the standard fallback. */
  readonly reversed: boolean;
  /** What the depth buffer is cleared to: the far end (0 reversed, 1 standard). */
  readonly clearDepth: number;
}

/** The WebGL extension's interface, which TypeScript's DOM types do not declare. */
interface ClipControl {
  readonly LOWER_LEFT_EXT: number;
  readonly ZERO_TO_ONE_EXT: number;
  clipControlEXT(origin: number, depth: number): void;
}

/** The depth state for a new context: clip control where the browser has it, then the test and clear. */
export function setUpDepth(gl: WebGL2RenderingContext, options: { allowReversed: boolean }): DepthMode {
  const clip = options.allowReversed ? (gl.getExtension('EXT_clip_control') as ClipControl | null) : null;
  if (clip) clip.clipControlEXT(clip.LOWER_LEFT_EXT, clip.ZERO_TO_ONE_EXT);
  const mode: DepthMode = clip ? { reversed: true, clearDepth: 0 } : { reversed: false, clearDepth: 1 };
  gl.enable(gl.DEPTH_TEST);
  // Or-equal: a surface exactly at the far plane (depth 0 under an infinite far plane) still draws.
  gl.depthFunc(mode.reversed ? gl.GEQUAL : gl.LEQUAL);
  gl.clearDepth(mode.clearDepth);
  return mode;
}
