// How far a tessellated sphere's facets fall inside the true sphere: the surface error that the
// per-pixel error measure cannot see, since its float64 reference shades the rasterised mesh
// itself. For each triangle (its corners on the unit sphere) the point nearest the centre is the
// foot of the perpendicular from the centre to its plane, which is the triangle's circumcentre,
// when that lies inside the triangle; otherwise it lies on an edge, nearest at the edge's midpoint
// (the corners are equidistant from the centre). Exact, so no sampling density to choose.

/** A triangle mesh: three numbers per vertex, three vertex indices per triangle (a Geometry, geometry.ts). */
interface Triangles {
  readonly positions: ArrayLike<number>;
  readonly indices: ArrayLike<number>;
}

type V = [number, number, number];

const sub = (a: V, b: V): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: V, b: V): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: V, b: V): V => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const length = (a: V): number => Math.sqrt(dot(a, a));

function corner(geometry: Triangles, index: number): V {
  const p = geometry.positions;
  return [p[index * 3]!, p[index * 3 + 1]!, p[index * 3 + 2]!];
}

/** The distance from the origin to the nearest point of triangle abc. */
export function nearestDistanceToOrigin(a: V, b: V, c: V): number {
  const ab = sub(b, a);
  const ac = sub(c, a);
  const normal = cross(ab, ac);
  const area2 = dot(normal, normal);
  if (area2 === 0) return Math.min(length(a), length(b), length(c));
  // The foot of the perpendicular from the origin, in barycentric coordinates (u for b, v for c).
  const distanceToPlane = dot(normal, a) / Math.sqrt(area2);
  const unit: V = [normal[0] / Math.sqrt(area2), normal[1] / Math.sqrt(area2), normal[2] / Math.sqrt(area2)];
  const foot: V = [unit[0] * distanceToPlane, unit[1] * distanceToPlane, unit[2] * distanceToPlane];
  const ap = sub(foot, a);
  const u = dot(cross(ap, ac), normal) / area2;
  const v = dot(cross(ab, ap), normal) / area2;
  if (u >= 0 && v >= 0 && u + v <= 1) return Math.abs(distanceToPlane);
  return Math.min(nearestOnSegment(a, b), nearestOnSegment(b, c), nearestOnSegment(c, a));
}

function nearestOnSegment(a: V, b: V): number {
  const ab = sub(b, a);
  const t = Math.min(Math.max(-dot(a, ab) / dot(ab, ab), 0), 1);
  return length([a[0] + ab[0] * t, a[1] + ab[1] * t, a[2] + ab[2] * t]);
}

/**
 * The deepest any facet of a unit-sphere mesh falls below the sphere, as a share of the radius:
 * 1 − the smallest distance from the centre to any triangle.
 */
export function sphereMeshError(geometry: Triangles): number {
  let nearest = Infinity;
  const indices = geometry.indices;
  for (let i = 0; i < indices.length; i += 3) {
    const d = nearestDistanceToOrigin(corner(geometry, indices[i]!), corner(geometry, indices[i + 1]!), corner(geometry, indices[i + 2]!));
    nearest = Math.min(nearest, d);
  }
  return 1 - nearest;
}
