// Depth that holds at any range: reversed-Z, into a 32-bit float depth buffer where the camera's clip
// range needs it. The near plane maps to depth 1 and the far plane (or infinity) to 0, so float32's
// exponent spends its precision where perspective squeezes distances together (docs/precision.md).
// A clip range that the canvas's own 24-bit buffer resolves to DEPTH_RESOLUTION draws straight into
// the canvas: the float buffer must be copied into it, which SwiftShader pays dearly for
// (docs/precision.md, "Speed").
//
// Reversed-Z needs clip-space depth in [0, 1], which WebGL2 gives only through EXT_clip_control.
// Where the browser lacks it the renderer falls back to a standard projection (clip depth [-1, 1]),
// which in a float buffer is no better than a 24-bit one: documented, not hidden.

/** How the renderer tests depth; the camera system builds its projection to match (cameras.ts). */
export interface DepthMode {
  /** Reversed-Z with clip depth [0, 1] (EXT_clip_control present), or the standard fallback. */
  readonly reversed: boolean;
  /** What the depth buffer is cleared to: the far end (0 reversed, 1 standard). */
  readonly clearDepth: number;
}

/** Bits of the canvas's own depth buffer (WebGL's default framebuffer). */
const CANVAS_DEPTH_BITS = 24;

/**
 * The coarsest depth resolution accepted, as a share of the distance, at every distance up to the
 * far plane: 2^-10, about 1/1000. In the float buffer reversed-Z resolves about 2^-23.
 */
export const DEPTH_RESOLUTION = 2 ** -10;

/**
 * Whether a camera's clip range needs the float buffer: in a 24-bit one, one step of depth at
 * distance d spans d² (far − near) / (near · far · 2^24), so the share of d is largest at the far
 * plane, (far − near) / (near · 2^24); past DEPTH_RESOLUTION (or with no far plane) it does.
 */
export function needsFloatDepth(near: number, far: number): boolean {
  return !((far - near) / (near * 2 ** CANVAS_DEPTH_BITS) <= DEPTH_RESOLUTION);
}

/** The depth format of a target that must test depth as the canvas's frame for this clip range does. */
export function depthFormatFor(gl: WebGL2RenderingContext, near: number, far: number): number {
  return needsFloatDepth(near, far) ? gl.DEPTH_COMPONENT32F : gl.DEPTH_COMPONENT24;
}

/** The WebGL extension's interface, which TypeScript's DOM types do not declare. */
interface ClipControl {
  readonly LOWER_LEFT_EXT: number;
  readonly ZERO_TO_ONE_EXT: number;
  clipControlEXT(origin: number, depth: number): void;
}

/** The depth state for a new context: clip control where the browser has it, then the test and clear. */
export function setUpDepth(gl: WebGL2RenderingContext): DepthMode {
  const clip = gl.getExtension('EXT_clip_control') as ClipControl | null;
  if (clip) clip.clipControlEXT(clip.LOWER_LEFT_EXT, clip.ZERO_TO_ONE_EXT);
  const mode: DepthMode = clip ? { reversed: true, clearDepth: 0 } : { reversed: false, clearDepth: 1 };
  gl.enable(gl.DEPTH_TEST);
  // Or-equal: a surface exactly at the far plane (depth 0 under an infinite far plane) still draws.
  gl.depthFunc(mode.reversed ? gl.GEQUAL : gl.LEQUAL);
  gl.clearDepth(mode.clearDepth);
  return mode;
}
