// The fixed sizes the shaders are compiled with, and the ranges inputs are held to so that no
// product in the shaders can overflow float32; the one place they are written down.

/**
 * The seed's MAX_LIGHT_COUNT: the most lights one draw evaluates (the static loop end of the
 * seed's shader stages, emitted as a #define, and the largest light-count variant).
 */
export const MAX_LIGHT_COUNT = 8;

/**
 * The most lights a scene holds at once (the LightSetup's size): each object evaluates at most
 * MAX_LIGHT_COUNT of them, those that reach it most strongly (render/lightSelection.ts).
 */
export const SCENE_LIGHT_LIMIT = 256;

/** Largest finite float32; a value rounds to Infinity once uploaded when Math.fround(value) does. */
export const FLOAT32_MAX = 3.4028234663852886e38;

/** Smallest normal float32: GPUs may flush anything smaller to zero. */
export const FLOAT32_MIN_NORMAL = 2 ** -126;

/** Largest value of a GLSL `uint` (the seed types shininess and light_count as uint). */
export const UINT32_MAX = 0xffffffff;

/**
 * How fast the specular term fades in as the light rises above the surface's horizon: it is
 * scaled by min(lambert · SPECULAR_FADE_SLOPE, 1), so it is full once the light stands more than
 * asin(1/8) ≈ 7.2° above the surface and 0 below it. A hard cut at lambert = 0 would make the
 * colour jump when rounding moves a grazing light across the surface's plane.
 */
export const SPECULAR_FADE_SLOPE = 8;

/**
 * The largest colour channel (light colours, material diffuse/specular/ambient, emission). With
 * attFactor >= MIN_ATT_FACTOR, one light adds at most MAX_COLOR² / MIN_ATT_FACTOR = 1e18 per
 * channel, and eight of them stay far inside float32, so no product becomes Infinity (and no
 * Infinity · 0 becomes NaN).
 */
export const MAX_COLOR = 1e6;

/** The smallest attFactor any attenuation may reach for d >= 0 (a light at most 1e6× its colour). */
export const MIN_ATT_FACTOR = 1e-6;

/**
 * Largest |coordinate| of a position: the farthest from the origin a scene still draws within 1/255
 * of the same scene at the origin, found by e2e/translation.spec.ts at this limit (docs/precision.md).
 */
export const MAX_COORDINATE = 1e12;

/** Scale per axis, so that the normal matrix (the inverse scale) stays well inside float32. */
export const MIN_SCALE = 1e-6;
export const MAX_SCALE = 1e6;

/**
 * The nearest a camera's near plane may be. Reversed-Z depth is near / distance (render/depth.ts),
 * which must stay a normal float32 out to the farthest geometry (2e12 from the camera at most):
 * 1e-6 keeps it above 1e-19, far from float32's 1.2e-38. e2e/depth.spec.ts draws at this limit.
 */
export const MIN_NEAR = 1e-6;

/** A camera's vertical field of view, in degrees: past these the projection degenerates. */
export const MIN_FOV_Y_DEGREES = 1;
export const MAX_FOV_Y_DEGREES = 179;
