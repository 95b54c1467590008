// Frustum culling's planes and sphere test, against a camera whose view is worked out by hand.

import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { createFrustumPlanes, setFrustumPlanes, sphereOutsideFrustum } from '../../src/render/frustum';

// At the origin looking down -z, a 90° vertical field of view, square, near 1, far 10: a point
// (x, y, -z) is inside when |x| <= z, |y| <= z and 1 <= z <= 10.
// The same lens three ways: OpenGL's clip depth, and reversed-Z's [0, 1] (cameras.ts) with a far
// plane at 10 or at infinity. The view is the identity, so the projection is the view-projection.
type Depth = 'standard' | 'reversed' | 'reversed, infinite';
function planes(depth: Depth) {
  const projection = mat4.perspective(mat4.create(), Math.PI / 2, 1, 1, 10);
  if (depth !== 'standard') {
    const [near, far] = [1, depth === 'reversed' ? 10 : Infinity];
    projection[10] = far === Infinity ? 0 : near / (far - near);
    projection[14] = far === Infinity ? near : (far * near) / (far - near);
  }
  return setFrustumPlanes(createFrustumPlanes(), projection, depth !== 'standard');
}

describe.each(['standard', 'reversed', 'reversed, infinite'] as const)('sphereOutsideFrustum, %s depth', (depth) => {
  const frustum = planes(depth);

  it('keeps spheres in view, or partly in view', () => {
    expect(sphereOutsideFrustum(frustum, 0, 0, -5, 0.1)).toBe(false);
    // Centre outside the right plane (x = z), but its radius reaches back in: distance to the plane is (6 - 5)/√2.
    expect(sphereOutsideFrustum(frustum, 6, 0, -5, 0.8)).toBe(false);
    // Straddling the near and far planes.
    expect(sphereOutsideFrustum(frustum, 0, 0, -0.5, 0.6)).toBe(false);
    expect(sphereOutsideFrustum(frustum, 0, 0, -10.5, 0.6)).toBe(false);
  });

  it('culls spheres wholly outside any of the six planes', () => {
    expect(sphereOutsideFrustum(frustum, 6, 0, -5, 0.6)).toBe(true); // right: 0.707 from the plane
    expect(sphereOutsideFrustum(frustum, -6, 0, -5, 0.6)).toBe(true); // left
    expect(sphereOutsideFrustum(frustum, 0, 6, -5, 0.6)).toBe(true); // top
    expect(sphereOutsideFrustum(frustum, 0, -6, -5, 0.6)).toBe(true); // bottom
    expect(sphereOutsideFrustum(frustum, 0, 0, 2, 1)).toBe(true); // behind the camera
    // Past the far plane, or, with none, kept however far.
    expect(sphereOutsideFrustum(frustum, 0, 0, -12, 1)).toBe(depth !== 'reversed, infinite');
    expect(sphereOutsideFrustum(frustum, 0, 0, -1e12, 1)).toBe(depth !== 'reversed, infinite');
  });
});
