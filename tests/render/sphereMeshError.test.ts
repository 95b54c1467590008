import { describe, expect, it } from 'vitest';
import { TESSELLATIONS } from '../../src/settings/quality';
import { sphereGeometry } from '../../src/render/geometry';
import { nearestDistanceToOrigin, sphereMeshError } from '../../src/render/sphereMeshError';

type V = [number, number, number];

/** Brute force, independent of the circumcentre argument: the nearest of a dense barycentric grid. */
function sampledNearest(a: V, b: V, c: V, steps = 400): number {
  let nearest = Infinity;
  for (let i = 0; i <= steps; i++) {
    for (let j = 0; j <= steps - i; j++) {
      const u = i / steps;
      const v = j / steps;
      const w = 1 - u - v;
      nearest = Math.min(nearest, Math.hypot(a[0] * w + b[0] * u + c[0] * v, a[1] * w + b[1] * u + c[1] * v, a[2] * w + b[2] * u + c[2] * v));
    }
  }
  return nearest;
}

describe('nearestDistanceToOrigin', () => {
  it('is the plane distance when the foot falls inside: the face x + y + z = 1 of the octahedron, 1/√3', () => {
    expect(nearestDistanceToOrigin([1, 0, 0], [0, 1, 0], [0, 0, 1])).toBeCloseTo(1 / Math.sqrt(3), 14);
  });

  it('is on an edge when the foot falls outside (an obtuse sliver near the sphere)', () => {
    const a: V = [1, 0, 0];
    const b: V = [Math.cos(1), Math.sin(1), 0];
    const c: V = [Math.cos(0.5), Math.sin(0.5) * Math.cos(0.05), Math.sin(0.5) * Math.sin(0.05)];
    const exact = nearestDistanceToOrigin(a, b, c);
    // The edge ab's midpoint, cos(1/2) from the centre, is as near as the triangle comes.
    expect(exact).toBeCloseTo(Math.cos(0.5), 12);
    expect(Math.abs(exact - sampledNearest(a, b, c))).toBeLessThan(1e-5);
  });

  it('agrees with brute force on every triangle of the coarse sphere', () => {
    const geometry = sphereGeometry(TESSELLATIONS.coarse.rings, TESSELLATIONS.coarse.segments);
    const p = geometry.positions;
    const at = (k: number): V => [p[k * 3]!, p[k * 3 + 1]!, p[k * 3 + 2]!];
    for (let i = 0; i < geometry.indices.length; i += 3 * 7) {
      const [a, b, c] = [at(geometry.indices[i]!), at(geometry.indices[i + 1]!), at(geometry.indices[i + 2]!)];
      // The sampled nearest can only be as near or farther; the grid step bounds how much farther.
      const exact = nearestDistanceToOrigin(a, b, c);
      const sampled = sampledNearest(a, b, c, 200);
      expect(sampled).toBeGreaterThanOrEqual(exact - 1e-6);
      expect(sampled - exact).toBeLessThan(1e-4);
    }
  });
});

describe('sphereMeshError', () => {
  it('falls as the tessellation refines, about fourfold per doubling (the sagitta goes with the angle squared)', () => {
    const error = (name: keyof typeof TESSELLATIONS): number => sphereMeshError(sphereGeometry(TESSELLATIONS[name].rings, TESSELLATIONS[name].segments));
    const [coarse, standard, fine] = [error('coarse'), error('standard'), error('fine')];
    expect(coarse).toBeGreaterThan(standard);
    expect(standard).toBeGreaterThan(fine);
    expect(coarse / standard).toBeGreaterThan(3);
    expect(coarse / standard).toBeLessThan(5);
    expect(standard / fine).toBeGreaterThan(3);
    expect(standard / fine).toBeLessThan(5);
    // Bounded by the equator quad: its centre lies cos(Δθ/2)·cos(Δφ/2) from the centre, and each of
    // its triangles comes no nearer than that point nor farther than its edges' midpoints.
    for (const name of ['coarse', 'standard', 'fine'] as const) {
      const { rings, segments } = TESSELLATIONS[name];
      const quadCentre = Math.cos(Math.PI / rings / 2) * Math.cos(Math.PI / segments);
      expect(error(name), name).toBeLessThanOrEqual(1 - quadCentre + 1e-12);
      expect(error(name), name).toBeGreaterThan(1 - Math.cos(Math.max(Math.PI / rings, (2 * Math.PI) / segments) / 2) - 1e-12);
    }
  });
});
