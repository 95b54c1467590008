// Rectangles tessellated to the screen (surfaceMesh.ts), checked with the test's own camera: every
// triangle edge, cut to what the camera sees, is no longer on screen than the bound; the triangles
// cover every visible point of the face, face the way it does, and meet without T-junctions. The
// projection and frustum here are gl-matrix's perspective and lookAt in float64, not the renderer's.

import { glMatrix, mat4, quat, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { boxGeometry, planeGeometry, rectanglesOf, type FlatFace } from '../../src/render/geometry';
import { buildSurfaceMesh, needsTessellation, setSurfaceView, type SurfaceMesh } from '../../src/render/surfaceMesh';
import { createMazeGrid } from '../../src/maze/grid';
import { mazeChunks } from '../../src/maze/geometry';
import { bundledLevels } from '../maze/mazeWorld';

// gl-matrix makes float32 arrays by default: the oracle works in float64.
glMatrix.setMatrixArrayType(Array as unknown as Float32ArrayConstructor);

interface Camera {
  eye: vec3;
  target: vec3;
  fovY: number;
  near: number;
  width: number;
  height: number;
}

/** The camera's view (rotation only, as the renderer's) and projection, and the frame they set up. */
function useCamera(camera: Camera): { view: mat4; projection: mat4 } {
  const view = mat4.lookAt(mat4.create(), [0, 0, 0], vec3.subtract(vec3.create(), camera.target, camera.eye), [0, 1, 0]);
  const projection = mat4.perspective(mat4.create(), camera.fovY, camera.width / camera.height, camera.near, Infinity);
  const viewProjection = mat4.multiply(mat4.create(), projection, view);
  setSurfaceView({ cameraPosition: camera.eye, projection, viewProjection, near: camera.near, width: camera.width, height: camera.height, reversed: false });
  return { view, projection };
}

/** World point of the mesh's vertex `k`: model · (position + anchor), in float64. */
function worldVertex(mesh: SurfaceMesh, model: mat4, k: number): vec3 {
  const local = vec3.fromValues(mesh.positions[k * 3]! + mesh.anchor[0]!, mesh.positions[k * 3 + 1]! + mesh.anchor[1]!, mesh.positions[k * 3 + 2]! + mesh.anchor[2]!);
  return vec3.transformMat4(vec3.create(), local, model);
}

/** The segment a-b (camera-relative, in view space) cut to the frustum (near plane and four sides), or null. */
function clipSegment(a: vec3, b: vec3, camera: Camera): [vec3, vec3] | null {
  const tanY = Math.tan(camera.fovY / 2);
  const tanX = tanY * (camera.width / camera.height);
  // Inside: -z >= near, |x| <= -z tanX, |y| <= -z tanY; each as f(p) >= 0, linear in p.
  const planes: ((p: vec3) => number)[] = [
    (p) => -p[2]! - camera.near, (p) => -p[2]! * tanX - p[0]!, (p) => -p[2]! * tanX + p[0]!, (p) => -p[2]! * tanY - p[1]!, (p) => -p[2]! * tanY + p[1]!,
  ];
  let from = 0;
  let to = 1;
  for (const plane of planes) {
    const fa = plane(a);
    const fb = plane(b);
    if (fa < 0 && fb < 0) return null;
    if (fa < 0) from = Math.max(from, fa / (fa - fb));
    if (fb < 0) to = Math.min(to, fa / (fa - fb));
  }
  if (from >= to) return null;
  return [vec3.lerp(vec3.create(), a, b, from), vec3.lerp(vec3.create(), a, b, to)];
}

function toScreen(p: vec3, projection: mat4, camera: Camera): [number, number] {
  const clip = vec3.transformMat4(vec3.create(), p, projection);
  return [((clip[0]! + 1) / 2) * camera.width, ((clip[1]! + 1) / 2) * camera.height];
}

/** The longest triangle edge on screen, over the parts the camera sees. */
function longestVisibleEdge(mesh: SurfaceMesh, model: mat4, camera: Camera, view: mat4, projection: mat4): number {
  const inView = Array.from({ length: mesh.vertices }, (_, k) => vec3.transformMat4(vec3.create(), vec3.subtract(vec3.create(), worldVertex(mesh, model, k), camera.eye), view));
  let longest = 0;
  for (let i = 0; i < mesh.indices; i += 3) {
    for (let e = 0; e < 3; e++) {
      const segment = clipSegment(inView[mesh.indexData[i + e]!]!, inView[mesh.indexData[i + ((e + 1) % 3)]!]!, camera);
      if (!segment) continue;
      const [x0, y0] = toScreen(segment[0], projection, camera);
      const [x1, y1] = toScreen(segment[1], projection, camera);
      longest = Math.max(longest, Math.hypot(x1 - x0, y1 - y0));
    }
  }
  return longest;
}

/** The mesh's vertices in the face's own (x, y): coordinates along its half-axes, -1 to 1. */
function faceCoordinates(mesh: SurfaceMesh, face: FlatFace): [number, number][] {
  const dot = (a: ArrayLike<number>, b: ArrayLike<number>): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
  return Array.from({ length: mesh.vertices }, (_, k) => {
    const offset = [0, 1, 2].map((axis) => mesh.positions[k * 3 + axis]! + mesh.anchor[axis]! - face.centre[axis]!);
    return [dot(offset, face.u) / dot(face.u, face.u), dot(offset, face.v) / dot(face.v, face.v)];
  });
}

const cross2 = (o: [number, number], a: [number, number], b: [number, number]): number => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);

/** Whether face point (x, y) is seen: in front of the near plane and inside the four sides. */
function seen(face: FlatFace, model: mat4, camera: Camera, view: mat4, x: number, y: number): boolean {
  const local = vec3.fromValues(...([0, 1, 2].map((k) => face.centre[k]! + x * face.u[k]! + y * face.v[k]!) as [number, number, number]));
  const p = vec3.transformMat4(vec3.create(), vec3.subtract(vec3.create(), vec3.transformMat4(vec3.create(), local, model), camera.eye), view);
  return clipSegment(p, p, camera) !== null;
}

/** The single face of a one-face mesh, tessellated, with the checks every case makes. */
function checkFace(face: FlatFace, model: mat4, camera: Camera, pixels: number): { mesh: SurfaceMesh; longest: number } {
  const { view, projection } = useCamera(camera);
  const mesh = buildSurfaceMesh([face], model, pixels);
  expect(mesh.coarsened).toBe(0);
  expect(mesh.indices).toBeGreaterThan(0);
  const longest = longestVisibleEdge(mesh, model, camera, view, projection);
  expect(longest).toBeLessThanOrEqual(pixels);
  const points = faceCoordinates(mesh, face);
  const triangles: [number, number, number][] = [];
  for (let i = 0; i < mesh.indices; i += 3) triangles.push([mesh.indexData[i]!, mesh.indexData[i + 1]!, mesh.indexData[i + 2]!]);
  // Every triangle faces the face's way (counter-clockwise in x, y) or is degenerate.
  for (const [a, b, c] of triangles) expect(cross2(points[a]!, points[b]!, points[c]!)).toBeGreaterThanOrEqual(0);
  // Every point of the face the camera sees is in some triangle (a fixed grid of them).
  let checked = 0;
  for (let i = 0; i <= 40; i++) {
    for (let j = 0; j <= 40; j++) {
      const x = -1 + (2 * i) / 40, y = -1 + (2 * j) / 40;
      if (!seen(face, model, camera, view, x, y)) continue;
      checked++;
      // Within float32's rounding of the vertices (relative to the anchor) outside an edge counts as on it.
      const p: [number, number] = [x, y];
      const leftOf = (a: [number, number], b: [number, number]): boolean => cross2(a, b, p) >= -1e-6 * Math.hypot(b[0] - a[0], b[1] - a[1]);
      const inside = triangles.some(([a, b, c]) => leftOf(points[a]!, points[b]!) && leftOf(points[b]!, points[c]!) && leftOf(points[c]!, points[a]!));
      if (!inside) throw new Error(`face point (${x}, ${y}) is seen (camera at ${Array.from(camera.eye).join(", ")}) but no triangle covers it`);
    }
  }
  expect(checked).toBeGreaterThan(0);
  return { mesh, longest };
}

/** No vertex lies inside another triangle's edge (where a crack could open). */
function expectNoTJunctions(mesh: SurfaceMesh, face: FlatFace): void {
  const points = faceCoordinates(mesh, face);
  const edges = new Map<string, [number, number]>();
  for (let i = 0; i < mesh.indices; i += 3) {
    for (let e = 0; e < 3; e++) {
      const a = mesh.indexData[i + e]!, b = mesh.indexData[i + ((e + 1) % 3)]!;
      edges.set(a < b ? `${a},${b}` : `${b},${a}`, [a, b]);
    }
  }
  // Vertices bucketed by a grid of cells, so each edge looks only at those near it.
  const lengths = [...edges.values()].map(([a, b]) => Math.hypot(points[b]![0] - points[a]![0], points[b]![1] - points[a]![1])).sort((x, y) => x - y);
  const cell = lengths[lengths.length >> 1]!;
  const buckets = new Map<string, number[]>();
  const key = (i: number, j: number): string => `${i},${j}`;
  points.forEach((p, k) => {
    const at = key(Math.floor(p[0] / cell), Math.floor(p[1] / cell));
    buckets.set(at, [...(buckets.get(at) ?? []), k]);
  });
  for (const [a, b] of edges.values()) {
    const pa = points[a]!, pb = points[b]!;
    const length = Math.hypot(pb[0] - pa[0], pb[1] - pa[1]);
    for (let i = Math.floor(Math.min(pa[0], pb[0]) / cell); i <= Math.floor(Math.max(pa[0], pb[0]) / cell); i++) {
      for (let j = Math.floor(Math.min(pa[1], pb[1]) / cell); j <= Math.floor(Math.max(pa[1], pb[1]) / cell); j++) {
        for (const k of buckets.get(key(i, j)) ?? []) {
          if (k === a || k === b) continue;
          const p = points[k]!;
          const along = ((p[0] - pa[0]) * (pb[0] - pa[0]) + (p[1] - pa[1]) * (pb[1] - pa[1])) / (length * length);
          if (along <= 1e-9 || along >= 1 - 1e-9) continue;
          if (Math.abs(cross2(pa, pb, p)) / length < 1e-7) throw new Error(`vertex ${k} lies on edge ${a}-${b}: a T-junction`);
        }
      }
    }
  }
}

const PLANE = rectanglesOf(planeGeometry())![0]!;

function groundModel(side: number, at: vec3 = [0, 0, 0]): mat4 {
  return mat4.fromRotationTranslationScale(mat4.create(), quat.create(), at, [side, 1, side]);
}

describe('surfaces tessellated to the screen', () => {
  it('the built-in plane and box are found to be rectangles; a sphere is not', () => {
    expect(rectanglesOf(planeGeometry())).toHaveLength(1);
    expect(rectanglesOf(boxGeometry())).toHaveLength(6);
    expect(rectanglesOf(boxGeometry(0b000101))).toHaveLength(2);
    const skewed = { ...planeGeometry(), positions: new Float32Array([-0.5, 0, 0.5, 0.5, 0, 0.5, 0.7, 0, -0.5, -0.5, 0, -0.5]) };
    expect(rectanglesOf(skewed)).toBeNull();
  });

  it("every bundled level's maze blocks, walls and floor, are found to be rectangles, one per tile face", () => {
    for (const level of bundledLevels()) {
      for (const chunk of mazeChunks(createMazeGrid(level))) {
        const { positions, normals, indices } = chunk.mesh;
        const rectangles = rectanglesOf({ name: chunk.name, positions: new Float32Array(positions), normals: new Float32Array(normals), indices: new Uint16Array(indices) });
        expect(rectangles, `${level.name ?? ''} ${chunk.name}`).not.toBeNull();
        expect(rectangles!.length).toBe(indices.length / 6);
      }
    }
  });

  it('a ground of side 1e6 seen at a grazing angle: edges within the bound where seen, all of it covered', () => {
    for (const pixels of [48, 256]) {
      const camera: Camera = { eye: [0, 6, 8], target: [0, 0, -4], fovY: Math.PI / 3, near: 0.05, width: 480, height: 320 };
      const { mesh, longest } = checkFace(PLANE, groundModel(1e6), camera, pixels);
      console.log(`ground 1e6, ${pixels} px: ${mesh.vertices} vertices, ${mesh.indices / 3} triangles, longest visible edge ${longest.toFixed(1)} px`);
      expect(longest).toBeGreaterThan(pixels / 4);
    }
  }, 60_000);

  it('holds with the camera a hair above the ground, with a tiny near plane, and at 1e7 from the origin', () => {
    const cases: [string, Camera, mat4][] = [
      ['1e-3 above, near 1e-6', { eye: [3, 1e-3, 2], target: [3, 0, -10], fovY: Math.PI / 3, near: 1e-6, width: 128, height: 96 }, groundModel(1e6)],
      ['at 1e7', { eye: [1e7 + 3, 2, 1e7 - 5], target: [1e7, 0, 1e7 - 20], fovY: 1, near: 0.05, width: 128, height: 96 }, groundModel(1e4, [1e7, 0, 1e7])],
    ];
    for (const [name, camera, model] of cases) {
      const { mesh, longest } = checkFace(PLANE, model, camera, 32);
      console.log(`ground, camera ${name}: ${mesh.vertices} vertices, longest visible edge ${longest.toFixed(1)} px`);
    }
  }, 60_000);

  it('holds for a rotated, unevenly scaled box face close to the camera, and leaves no T-junctions', () => {
    const model = mat4.fromRotationTranslationScale(mat4.create(), quat.fromEuler(quat.create(), 20, 35, -10), [0.5, 0, -3], [8, 0.5, 3]);
    const camera: Camera = { eye: [0, 0.4, 1], target: [0.5, 0, -3], fovY: Math.PI / 3, near: 0.05, width: 160, height: 120 };
    const { view } = useCamera(camera);
    const faces = rectanglesOf(boxGeometry())!;
    const facing = faces.filter((face) => {
      const centre = vec3.transformMat4(vec3.create(), face.centre as vec3, model);
      const normal = vec3.transformMat4(vec3.create(), vec3.add(vec3.create(), face.centre as vec3, face.normal as vec3), model);
      vec3.subtract(normal, normal, centre);
      return vec3.dot(normal, vec3.subtract(vec3.create(), camera.eye, centre)) > 0 && seen(face, model, camera, view, 0, 0);
    });
    expect(facing.length).toBeGreaterThan(0);
    for (const face of facing) expectNoTJunctions(checkFace(face, model, camera, 24).mesh, face);
  }, 60_000);

  it('a face small on screen needs no tessellation; the same face close up does', () => {
    const camera: Camera = { eye: [0, 5, 40], target: [0, 0, 0], fovY: Math.PI / 3, near: 0.05, width: 480, height: 320 };
    useCamera(camera);
    const model = groundModel(1);
    const radius = Math.SQRT1_2;
    expect(needsTessellation([PLANE], model, radius, Math.hypot(5, 40), 64)).toBe(false);
    useCamera({ ...camera, eye: [0, 0.5, 0.5] });
    expect(needsTessellation([PLANE], model, radius, Math.hypot(0.5, 0.5), 64)).toBe(true);
  });

  it('past the vertex budget the rows are spaced wider, and it says so', () => {
    useCamera({ eye: [0, 1e-3, 0], target: [0, 0, -10], fovY: Math.PI / 3, near: 1e-6, width: 480, height: 320 });
    const mesh = buildSurfaceMesh([PLANE], groundModel(1e6), 8, 2000);
    expect(mesh.coarsened).toBeGreaterThan(0);
    expect(mesh.vertices).toBeLessThanOrEqual(2000);
    expect(mesh.indices).toBeGreaterThan(0);
  });
});
