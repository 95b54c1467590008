// Geometry on the CPU side (positions, normals, triangle indices) and the world's library of it.
// The renderer uploads each geometry once; entities refer to it by its index (MeshRef.mesh).

import { GhostlightInputError } from '../core/errors.js';
import { sphereMeshError } from './sphereMeshError.js';

export interface Geometry {
  readonly name: string;
  /** x, y, z per vertex. */
  readonly positions: Float32Array;
  /** One normal per vertex; may be zero-length (the surface then has no direction to light). */
  readonly normals: Float32Array;
  /** Counter-clockwise triangles, seen from the side the normals point to. */
  readonly indices: Uint16Array;
}

export interface MeshLibrary {
  readonly geometries: Geometry[];
  readonly byName: Map<string, number>;
  /** Per geometry: the largest distance of a vertex from its origin (a bounding sphere's radius). */
  readonly radius: number[];
  /**
   * Per geometry: the next coarser mesh of the same shape (-1 for none; see addSphereLevels), and
   * how deep the geometry's facets fall inside the shape it stands for, as a share of its radius
   * (0 for shapes it is exactly: boxes, planes, custom meshes).
   */
  readonly coarser: number[];
  readonly facetDepth: number[];
  /** For a box added by addBoxWithFaceSets: per region around it (BOX_REGIONS), the mesh of the faces facing it. */
  readonly facesByRegion: Map<number, Int32Array>;
  /**
   * For a geometry made only of flat-shaded rectangles (the built-in plane and boxes, the maze's
   * blocks; see rectanglesOf): those rectangles, which the renderer subdivides where they are large
   * on screen (surfaceTessellation.ts).
   */
  readonly flatFaces: Map<number, readonly FlatFace[]>;
  /** Per geometry: the plane it lies in, for a flat one (planeOf), else null; only a flat mesh can mirror. */
  readonly planes: (MeshPlane | null)[];
}

/** A plane in a mesh's own frame: the points p with normal · p = offset, facing along the unit normal. */
export interface MeshPlane {
  readonly normal: readonly [number, number, number];
  readonly offset: number;
}

/**
 * A rectangle of a mesh, in the mesh's own frame: its centre and its two half-axes, ordered so that
 * u × v points along its normal (the side its triangles face).
 */
export interface FlatFace {
  readonly centre: readonly [number, number, number];
  readonly u: readonly [number, number, number];
  readonly v: readonly [number, number, number];
  readonly normal: readonly [number, number, number];
}

export function createMeshLibrary(): MeshLibrary {
  return { geometries: [], byName: new Map(), radius: [], coarser: [], facetDepth: [], facesByRegion: new Map(), flatFaces: new Map(), planes: [] };
}

function boundingRadius(positions: Float32Array): number {
  let largest = 0;
  for (let i = 0; i < positions.length; i += 3) {
    largest = Math.max(largest, Math.hypot(positions[i]!, positions[i + 1]!, positions[i + 2]!));
  }
  return largest;
}

/**
 * Adds a geometry (checked) and returns its id. A name already present returns the existing id,
 * provided the data is the same: one name never stands for two shapes.
 */
export function addGeometry(library: MeshLibrary, geometry: Geometry): number {
  const existing = library.byName.get(geometry.name);
  if (existing !== undefined) {
    const known = library.geometries[existing]!;
    const same = (a: ArrayLike<number>, b: ArrayLike<number>): boolean =>
      a.length === b.length && Array.prototype.every.call(a, (value: number, index: number) => Object.is(value, b[index]));
    if (!same(known.positions, geometry.positions) || !same(known.normals, geometry.normals) || !same(known.indices, geometry.indices)) {
      throw new GhostlightInputError(`geometry "${geometry.name}": a different geometry already has this name; give each shape its own name`);
    }
    return existing;
  }
  checkGeometry(geometry);
  library.geometries.push(geometry);
  library.radius.push(boundingRadius(geometry.positions));
  library.coarser.push(-1);
  library.facetDepth.push(0);
  library.planes.push(planeOf(geometry));
  const id = library.geometries.length - 1;
  library.byName.set(geometry.name, id);
  const rectangles = rectanglesOf(geometry);
  if (rectangles) library.flatFaces.set(id, rectangles);
  return id;
}

/** How far from exact a rectangle's corners and normals may be, relative to its size. */
const RECTANGLE_TOLERANCE = 1e-6;

/**
 * The rectangles a geometry is made of, when every pair of triangles (a, b, c), (a, c, d) in its
 * index order is one: b - a ⊥ d - a, c = b + d - a, and all four normals along (b - a) × (d - a).
 * Null for any other geometry (a sphere, a custom shape), which is drawn as it is.
 */
export function rectanglesOf(geometry: Geometry): FlatFace[] | null {
  const { positions: p, normals: n, indices } = geometry;
  if (indices.length === 0 || indices.length % 6 !== 0) return null;
  const rectangles: FlatFace[] = [];
  const at = (vertex: number): [number, number, number] => [p[vertex * 3]!, p[vertex * 3 + 1]!, p[vertex * 3 + 2]!];
  for (let i = 0; i < indices.length; i += 6) {
    const [ia, ib, ic, ja, jc, id] = indices.subarray(i, i + 6) as unknown as number[];
    if (ja !== ia || jc !== ic) return null;
    const a = at(ia!), b = at(ib!), c = at(ic!), d = at(id!);
    const u = [0, 1, 2].map((k) => (b[k]! - a[k]!) / 2) as [number, number, number];
    const v = [0, 1, 2].map((k) => (d[k]! - a[k]!) / 2) as [number, number, number];
    const size = Math.hypot(...u) + Math.hypot(...v);
    const normal: [number, number, number] = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    const area = Math.hypot(...normal);
    if (!(area > 0) || Math.abs(u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) > RECTANGLE_TOLERANCE * size * size) return null;
    if ([0, 1, 2].some((k) => Math.abs(c[k]! - (b[k]! + d[k]! - a[k]!)) > RECTANGLE_TOLERANCE * size)) return null;
    for (let k = 0; k < 3; k++) normal[k]! /= area;
    for (const vertex of [ia!, ib!, ic!, id!]) {
      if ([0, 1, 2].some((k) => Math.abs(n[vertex * 3 + k]! - normal[k]!) > RECTANGLE_TOLERANCE)) return null;
    }
    rectangles.push({ centre: [0, 1, 2].map((k) => (a[k]! + c[k]!) / 2) as [number, number, number], u, v, normal });
  }
  return rectangles;
}

/** How far a flat mesh's vertices may lie off its plane, and its normals off the plane's, relative to its size. */
const PLANE_TOLERANCE = 1e-6;

/**
 * The plane a geometry lies in when every vertex's normal is the same unit-length direction and
 * every vertex lies in the plane through the first one across it; null otherwise (a box, a sphere,
 * a bent surface, a mesh with no triangles).
 */
export function planeOf(geometry: Geometry): MeshPlane | null {
  const { positions: p, normals: n } = geometry;
  if (geometry.indices.length === 0 || p.length === 0) return null;
  const length = Math.hypot(n[0]!, n[1]!, n[2]!);
  if (!(Math.abs(length - 1) <= PLANE_TOLERANCE)) return null;
  const normal: [number, number, number] = [n[0]! / length, n[1]! / length, n[2]! / length];
  const offset = normal[0] * p[0]! + normal[1] * p[1]! + normal[2] * p[2]!;
  let size = 0;
  for (let i = 0; i < p.length; i++) size = Math.max(size, Math.abs(p[i]!));
  for (let i = 0; i < p.length; i += 3) {
    if (Math.abs(n[i]! - normal[0]) > PLANE_TOLERANCE || Math.abs(n[i + 1]! - normal[1]) > PLANE_TOLERANCE || Math.abs(n[i + 2]! - normal[2]) > PLANE_TOLERANCE) return null;
    const along = normal[0] * p[i]! + normal[1] * p[i + 1]! + normal[2] * p[i + 2]!;
    if (Math.abs(along - offset) > PLANE_TOLERANCE * Math.max(size, 1)) return null;
  }
  return { normal, offset };
}

function checkGeometry(geometry: Geometry): void {
  const where = `geometry "${geometry.name}"`;
  const vertexCount = geometry.positions.length / 3;
  if (!Number.isInteger(vertexCount) || geometry.normals.length !== geometry.positions.length) {
    throw new GhostlightInputError(
      `${where}: positions (${geometry.positions.length} numbers) and normals (${geometry.normals.length}) ` +
        'must both hold three numbers per vertex',
    );
  }
  for (const [field, values] of [['positions', geometry.positions], ['normals', geometry.normals]] as const) {
    const bad = values.findIndex((value) => !Number.isFinite(value));
    if (bad >= 0) {
      throw new GhostlightInputError(
        `${where}: ${field}[${bad}] (vertex ${Math.floor(bad / 3)}) is ${values[bad]}; expected a finite number`,
      );
    }
  }
  if (geometry.indices.length % 3 !== 0) {
    throw new GhostlightInputError(`${where}: ${geometry.indices.length} indices; expected whole triangles (a multiple of 3)`);
  }
  const outOfRange = geometry.indices.findIndex((index) => index >= vertexCount);
  if (outOfRange >= 0) {
    throw new GhostlightInputError(
      `${where}: indices[${outOfRange}] is ${geometry.indices[outOfRange]}; expected a vertex below ${vertexCount}`,
    );
  }
}

// Each face of the unit cube: its normal axis and sign, and two in-plane axes ordered so (u × v) = normal.
const BOX_FACES: readonly [axis: number, sign: number, u: number, v: number][] = [
  [0, 1, 1, 2], [0, -1, 2, 1], [1, 1, 2, 0], [1, -1, 0, 2], [2, 1, 0, 1], [2, -1, 1, 0],
];

/**
 * A unit cube centred on the origin (side 1), flat-shaded: four vertices and one normal per face;
 * with `faces`, a 6-bit mask in BOX_FACES order (+x, -x, +y, -y, +z, -z), only those faces.
 */
export function boxGeometry(faces = 0b111111): Geometry {
  const positions: number[] = [];
  const normals: number[] = [];
  const indices: number[] = [];
  BOX_FACES.forEach(([axis, sign, u, v], face) => {
    if (!(faces & (1 << face))) return;
    const base = positions.length / 3;
    for (const [a, b] of [[-1, -1], [1, -1], [1, 1], [-1, 1]] as const) {
      const p = [0, 0, 0];
      p[axis] = 0.5 * sign;
      p[u] = 0.5 * a;
      p[v] = 0.5 * b;
      const n = [0, 0, 0];
      n[axis] = sign;
      positions.push(...p);
      normals.push(...n);
    }
    indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
  });
  return {
    name: faces === 0b111111 ? 'box' : `box-faces-${faces.toString(2).padStart(6, '0')}`,
    positions: new Float32Array(positions),
    normals: new Float32Array(normals),
    indices: new Uint16Array(indices),
  };
}

/**
 * The region of a point in the box's own frame, per axis: beyond the + face (2), beyond the - face
 * (0), or between the two planes (1); the region is x + 3y + 9z, 0 to 26.
 */
export const BOX_REGIONS = 27;

/** The faces (a BOX_FACES mask) whose outer side holds every point of a region: those that face it. */
export function facesFacing(region: number): number {
  let faces = 0;
  for (let axis = 0, rest = region; axis < 3; axis++, rest = Math.floor(rest / 3)) {
    const side = rest % 3;
    if (side === 2) faces |= 1 << (axis * 2);
    if (side === 0) faces |= 1 << (axis * 2 + 1);
  }
  return faces;
}

/**
 * Adds the unit box and, per region around it, the box of only the faces that face that region
 * (a camera there sees no other face: the rest are back faces, which culling drops after their
 * vertices were shaded); returns the box's id. A region facing no face (inside the box) keeps the
 * whole box: nothing is lost by drawing what culling removes.
 */
export function addBoxWithFaceSets(library: MeshLibrary): number {
  const box = addGeometry(library, boxGeometry());
  const byRegion = new Int32Array(BOX_REGIONS);
  for (let region = 0; region < BOX_REGIONS; region++) {
    const faces = facesFacing(region);
    byRegion[region] = faces === 0 ? box : addGeometry(library, boxGeometry(faces));
  }
  library.facesByRegion.set(box, byRegion);
  return box;
}

/** A unit sphere (radius 1) with smooth normals, `rings` × `segments` quads. */
export function sphereGeometry(rings = 16, segments = 24): Geometry {
  const positions: number[] = [];
  const indices: number[] = [];
  for (let ring = 0; ring <= rings; ring++) {
    const theta = (ring / rings) * Math.PI;
    for (let segment = 0; segment <= segments; segment++) {
      const phi = (segment / segments) * 2 * Math.PI;
      positions.push(Math.sin(theta) * Math.cos(phi), Math.cos(theta), -Math.sin(theta) * Math.sin(phi));
    }
  }
  const stride = segments + 1;
  for (let ring = 0; ring < rings; ring++) {
    for (let segment = 0; segment < segments; segment++) {
      const a = ring * stride + segment;
      const b = a + stride;
      if (ring > 0) indices.push(a, b, a + 1);
      if (ring < rings - 1) indices.push(a + 1, b, b + 1);
    }
  }
  return {
    name: `sphere-${rings}x${segments}`,
    positions: new Float32Array(positions),
    normals: new Float32Array(positions),
    indices: new Uint16Array(indices),
  };
}

/**
 * The coarser levels a sphere may be drawn with when it is small on screen (levelOfDetail.ts), as
 * rings × segments; a sphere gets those coarser than its own tessellation in both.
 */
const SPHERE_LEVELS: readonly [rings: number, segments: number][] = [[12, 18], [8, 12], [6, 9], [4, 6], [3, 4], [2, 4]];

/**
 * Adds a unit sphere of `rings` × `segments` and its coarser levels, each linked to the next by
 * `coarser`, with its facet depth; returns the sphere's id (the finest level).
 */
export function addSphereLevels(library: MeshLibrary, rings: number, segments: number): number {
  const levels = [[rings, segments] as const, ...SPHERE_LEVELS.filter(([r, s]) => r < rings && s < segments)];
  const ids = levels.map(([r, s]) => {
    const id = addGeometry(library, sphereGeometry(r, s));
    library.facetDepth[id] = sphereMeshError(library.geometries[id]!);
    return id;
  });
  ids.slice(1).forEach((id, level) => (library.coarser[ids[level]!] = id));
  return ids[0]!;
}

/** A unit square in the xz plane (side 1, centred), facing +y. */
export function planeGeometry(): Geometry {
  return {
    name: 'plane',
    positions: new Float32Array([-0.5, 0, 0.5, 0.5, 0, 0.5, 0.5, 0, -0.5, -0.5, 0, -0.5]),
    normals: new Float32Array([0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0]),
    indices: new Uint16Array([0, 1, 2, 0, 2, 3]),
  };
}
