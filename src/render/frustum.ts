// Frustum culling: the six planes of what the camera sees, taken from the view-projection matrix
// (Gribb and Hartmann's method), and a test whether a bounding sphere lies wholly outside them.
// An object outside costs no vertex work, no uniform uploads and no draw.

import type { mat4 } from 'gl-matrix';

/** Six planes (a, b, c, d), normalised, with a·x + b·y + c·z + d >= 0 inside. */
export type FrustumPlanes = Float64Array;

export function createFrustumPlanes(): FrustumPlanes {
  return new Float64Array(24);
}

/**
 * The planes of a view-projection whose clip depth is [-1, 1] (OpenGL's), or with `zeroToOne`
 * [0, 1] (reversed-Z, render/depth.ts), where the z >= 0 plane is row 2 alone. An infinite far
 * plane gives that plane no normal: it then holds every point, as it should.
 */
export function setFrustumPlanes(planes: FrustumPlanes, viewProjection: mat4, zeroToOne = false): FrustumPlanes {
  const m = viewProjection;
  // gl-matrix is column-major: element (row, column) is m[column * 4 + row].
  for (let plane = 0; plane < 6; plane++) {
    const row = plane >> 1; // x, x, y, y, z, z
    const sign = plane % 2 === 0 ? 1 : -1; // left/bottom/near add the row, right/top/far subtract it
    const w = plane === 4 && zeroToOne ? 0 : 1;
    let length = 0;
    for (let column = 0; column < 4; column++) {
      const value = w * m[column * 4 + 3]! + sign * m[column * 4 + row]!;
      planes[plane * 4 + column] = value;
      if (column < 3) length += value * value;
    }
    length = Math.sqrt(length);
    if (length > 0) for (let k = 0; k < 4; k++) planes[plane * 4 + k]! /= length;
  }
  return planes;
}

/** True when the sphere is wholly on the outer side of some plane: nothing of it can be seen. */
export function sphereOutsideFrustum(planes: FrustumPlanes, x: number, y: number, z: number, radius: number): boolean {
  for (let plane = 0; plane < 6; plane++) {
    const p = plane * 4;
    if (planes[p]! * x + planes[p + 1]! * y + planes[p + 2]! * z + planes[p + 3]! < -radius) return true;
  }
  return false;
}
