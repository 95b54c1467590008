// The fixed sizes the shaders are compiled with; the one place they are written down.

/** The seed's MAX_LIGHT_COUNT: the static loop end of both shader stages (emitted as a #define). */
export const MAX_LIGHT_COUNT = 8;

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
