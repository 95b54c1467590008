// The renderer's speed-for-accuracy options: how the seed's formula is evaluated, at what
// precision, with how many lights per object, and how finely spheres and surfaces are drawn. The
// quality presets (settings/quality.ts) are sets of them.

/**
 * Where the seed's lighting formula is evaluated: per vertex (Gouraud), the seed's split
 * (to_light per vertex, lambert and phong per fragment), or fully per fragment (the world position
 * interpolated, to_light formed in the fragment stage).
 */
export type LightingMode = 'vertex' | 'split' | 'fragment';
export const LIGHTING_MODES: readonly LightingMode[] = ['vertex', 'split', 'fragment'];

/** The fragment stage's float precision. SwiftShader runs both as 32-bit; phones run mediump as 16-bit. */
export type FragmentPrecision = 'highp' | 'mediump';
export const FRAGMENT_PRECISIONS: readonly FragmentPrecision[] = ['highp', 'mediump'];

export const MAX_LOD_PIXEL_ERROR = 4;
export const MIN_TRIANGLE_PIXELS = 8;
export const MAX_TRIANGLE_PIXELS = 4096;

/**
 * Planar reflections (lighting/model.ts, the reflection blend): whether a scene with a reflective
 * material draws the scene mirrored in its plane, and at what share of the frame's resolution the
 * mirror image is drawn (it is upscaled where smaller). 'off' draws reflective planes as if r were 0.
 */
export type ReflectionResolution = 'off' | 'full' | 'half' | 'quarter';
export const REFLECTION_RESOLUTIONS: readonly ReflectionResolution[] = ['off', 'full', 'half', 'quarter'];
/** The mirror image's pixels per frame pixel, along each axis. */
export const REFLECTION_SCALES: Readonly<Record<ReflectionResolution, number>> = { off: 0, full: 1, half: 0.5, quarter: 0.25 };

/** What the mirrored pass draws: everything, or only what gives light (emitters, and lit objects that carry a Light, such as ghosts). */
export type ReflectedObjects = 'all' | 'light-sources';
export const REFLECTED_OBJECTS: readonly ReflectedObjects[] = ['all', 'light-sources'];

export interface RenderOptions {
  lighting: LightingMode;
  /** How many lights each object evaluates at most: those that reach it most strongly (1 to MAX_LIGHT_COUNT). */
  lightBudget: number;
  /**
   * A light whose largest possible contribution at an object (its brightest channel over attFactor
   * at the object's nearest point) is below this is skipped there; 0 skips nothing. 0 to 1.
   */
  lightCutoff: number;
  precision: FragmentPrecision;
  /**
   * Level of detail: a sphere small on screen is drawn with a coarser mesh whose facets fall at
   * most this many pixels inside the true sphere (render/levelOfDetail.ts); 0 keeps every sphere at
   * its tessellation. 0 to MAX_LOD_PIXEL_ERROR.
   */
  lodPixelError: number;
  /**
   * Built-in planes and box faces larger on screen than this many pixels are drawn with triangles
   * no longer than this (render/surfaceTessellation.ts); 0 draws each face as two triangles.
   * 0, or MIN_TRIANGLE_PIXELS to MAX_TRIANGLE_PIXELS.
   */
  maxTrianglePixels: number;
  reflection: ReflectionResolution;
  reflectedObjects: ReflectedObjects;
  /**
   * Objects farther than this from the camera mirrored in the plane (the length of the reflected
   * path to their nearest point) are left out of the mirror image; Infinity leaves none out. > 0.
   */
  reflectionDistance: number;
}
