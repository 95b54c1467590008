// A built-in plane's or box's rectangles (geometry.ts, FlatFace) tessellated to the screen on the
// CPU: rows, and the points along each, spaced in proportion to their distance from the camera, so
// that no triangle edge is longer than a number of pixels wherever it can be seen; only the part of
// each rectangle inside the view frustum is covered, and rows are zipped together so that no vertex
// lies on another triangle's edge. Vertices are relative to an anchor at the camera's position in
// the object's frame, so float32 keeps them exact where they are near it.

import type { mat4 } from 'gl-matrix';
import { createFrustumPlanes, setFrustumPlanes } from './frustum.js';
import type { FlatFace } from './geometry.js';

/** The largest number of vertices one tessellated object may have; past it, its rows are spaced wider (SurfaceMesh.coarsened). */
export const MAX_SURFACE_VERTICES = 1 << 18;

/** What the tessellation needs of the frame: the camera, its matrices (camera-relative), and the target's size. */
export interface SurfaceView {
  readonly cameraPosition: ArrayLike<number>;
  readonly projection: mat4;
  readonly viewProjection: mat4;
  readonly near: number;
  readonly width: number;
  readonly height: number;
  /** Reversed-Z's [0, 1] clip depth (render/depth.ts), for the frustum's planes. */
  readonly reversed: boolean;
}

/** One object's tessellation: the first `vertices` and `indices` of the arrays (scratch, reused by the next call). */
export interface SurfaceMesh {
  vertices: number;
  indices: number;
  positions: Float32Array;
  normals: Float32Array;
  indexData: Uint32Array;
  /** The point of the object's own frame the positions are relative to. */
  readonly anchor: Float64Array;
  /** Times the spacing was doubled to stay within MAX_SURFACE_VERTICES (0: the bound holds). */
  coarsened: number;
}

let view: SurfaceView | null = null;
const planes = createFrustumPlanes();
/** Pixels per world unit at unit distance, worst over the frame: the perspective's stretch at the frustum's corner. */
let stretch = 0;

/** The frame the next calls tessellate for. */
export function setSurfaceView(next: SurfaceView): void {
  view = next;
  setFrustumPlanes(planes, next.viewProjection, next.reversed);
  // Projecting (X, Y, Z) to f·(X/Z, Y/Z) stretches by at most f·d/Z², d the distance: f/d·(1 + tan²) at the corner.
  const tanX = 1 / next.projection[0]!;
  const tanY = 1 / next.projection[5]!;
  stretch = next.projection[5]! * next.height * 0.5 * (1 + tanX * tanX + tanY * tanY);
}

function currentView(): SurfaceView {
  if (!view) throw new Error('surfaceMesh: setSurfaceView first');
  return view;
}

// A face's corners as multiples of its half-axes u and v, counter-clockwise.
const CORNER_U = [-1, 1, 1, -1] as const;
const CORNER_V = [-1, -1, 1, 1] as const;

// Scratch: a face clipped to the frustum, in camera-relative world coordinates, then in the face's (x, y).
const MAX_POLYGON = 4 + 6;
let polygon = new Float64Array(MAX_POLYGON * 3);
let clipped = new Float64Array(MAX_POLYGON * 3);
const faceX = new Float64Array(MAX_POLYGON);
const faceY = new Float64Array(MAX_POLYGON);

/** Clips the `count`-point polygon in `polygon` against the frustum; the points left. */
function clipToFrustum(count: number): number {
  for (let plane = 0; plane < 6 && count > 0; plane++) {
    const a = planes[plane * 4]!, b = planes[plane * 4 + 1]!, c = planes[plane * 4 + 2]!, d = planes[plane * 4 + 3]!;
    let kept = 0;
    for (let i = 0; i < count; i++) {
      const j = (i + 1) % count;
      const pi = a * polygon[i * 3]! + b * polygon[i * 3 + 1]! + c * polygon[i * 3 + 2]! + d;
      const pj = a * polygon[j * 3]! + b * polygon[j * 3 + 1]! + c * polygon[j * 3 + 2]! + d;
      if (pi >= 0) {
        for (let k = 0; k < 3; k++) clipped[kept * 3 + k] = polygon[i * 3 + k]!;
        kept++;
      }
      if ((pi >= 0) !== (pj >= 0)) {
        const t = pi / (pi - pj);
        for (let k = 0; k < 3; k++) clipped[kept * 3 + k] = polygon[i * 3 + k]! + t * (polygon[j * 3 + k]! - polygon[i * 3 + k]!);
        kept++;
      }
    }
    [polygon, clipped] = [clipped, polygon];
    count = kept;
  }
  return count;
}

/** The distance in the face's plane from (s, t) to the convex polygon (faceX, faceY); 0 inside it. */
function distanceToPolygon(count: number, s: number, t: number): number {
  let inside = true;
  let nearest = Infinity;
  for (let i = 0; i < count; i++) {
    const j = (i + 1) % count;
    const ex = faceX[j]! - faceX[i]!, ey = faceY[j]! - faceY[i]!;
    const px = s - faceX[i]!, py = t - faceY[i]!;
    // Counter-clockwise in (x, y): the point is inside when left of every edge.
    if (ex * py - ey * px < 0) inside = false;
    const along = Math.min(1, Math.max(0, (px * ex + py * ey) / (ex * ex + ey * ey || 1)));
    nearest = Math.min(nearest, Math.hypot(px - along * ex, py - along * ey));
  }
  return inside ? 0 : nearest;
}

/** The polygon's extent in y over x in [from, to]: its points there and its edges' crossings of the two lines. */
function extentOver(count: number, from: number, to: number, into: Float64Array): boolean {
  let low = Infinity;
  let high = -Infinity;
  for (let i = 0; i < count; i++) {
    const x = faceX[i]!;
    const y = faceY[i]!;
    if (x >= from && x <= to) {
      low = Math.min(low, y);
      high = Math.max(high, y);
    }
    const j = (i + 1) % count;
    const x2 = faceX[j]!;
    for (let side = 0; side < 2; side++) {
      const line = side === 0 ? from : to;
      if ((x - line) * (x2 - line) < 0) {
        const crossing = y + ((line - x) / (x2 - x)) * (faceY[j]! - y);
        low = Math.min(low, crossing);
        high = Math.max(high, crossing);
      }
    }
  }
  into[0] = low;
  into[1] = high;
  return low <= high;
}

/** A list of numbers that grows as needed and is reused from frame to frame. */
interface Lines {
  values: Float64Array;
  length: number;
}

function push(lines: Lines, value: number): void {
  if (lines.length === lines.values.length) {
    const grown = new Float64Array(lines.values.length * 2);
    grown.set(lines.values);
    lines.values = grown;
  }
  lines.values[lines.length++] = value;
}

/**
 * Appends to `lines` positions along [from, to], both ends included, in order, each next one
 * `step` times its distance from `at` (at least `nearest`) further from it; their count.
 */
function spacedLines(from: number, to: number, at: number, nearest: number, step: number, lines: Lines): number {
  const first = lines.length;
  const start = Math.min(to, Math.max(from, at));
  // Downward from the start, then reversed into order, then upward.
  for (let x = start; ; x = Math.max(from, x - step * Math.max(nearest, at - x))) {
    push(lines, x);
    if (x <= from) break;
  }
  const values = lines.values;
  for (let i = first, j = lines.length - 1; i < j; i++, j--) [values[i], values[j]] = [values[j]!, values[i]!];
  for (let x = start; x < to; ) {
    x = Math.min(to, x + step * Math.max(nearest, x - at));
    push(lines, x);
  }
  return lines.length - first;
}

// Scratch for one object's mesh, grown as needed.
let positions = new Float32Array(3 * 1024);
let normals = new Float32Array(3 * 1024);
let indices = new Uint32Array(6 * 1024);
const rowX: Lines = { values: new Float64Array(256), length: 0 };
const rowY: Lines = { values: new Float64Array(4096), length: 0 };
let rowStart = new Int32Array(256);
let rowCount = new Int32Array(256);
const extent = new Float64Array(2);

function ensure<T extends Float32Array | Uint32Array | Int32Array>(array: T, length: number, make: (n: number) => T): T {
  if (array.length >= length) return array;
  const grown = make(Math.max(length, array.length * 2));
  grown.set(array);
  return grown;
}

interface Built {
  vertices: number;
  indices: number;
}

/**
 * Appends face `face` of the object (model `model`, camera `camera`) tessellated with rows `step`
 * apart relative to their distance; false when it would pass `budget` vertices.
 */
function tessellateFace(face: FlatFace, model: ArrayLike<number>, camera: ArrayLike<number>, step: number, near: number, built: Built, budget: number): boolean {
  const m = model;
  // The face's centre, relative to the camera, and its world half-axes.
  const cx = m[0]! * face.centre[0] + m[4]! * face.centre[1] + m[8]! * face.centre[2] + m[12]! - camera[0]!;
  const cy = m[1]! * face.centre[0] + m[5]! * face.centre[1] + m[9]! * face.centre[2] + m[13]! - camera[1]!;
  const cz = m[2]! * face.centre[0] + m[6]! * face.centre[1] + m[10]! * face.centre[2] + m[14]! - camera[2]!;
  const ux = m[0]! * face.u[0] + m[4]! * face.u[1] + m[8]! * face.u[2];
  const uy = m[1]! * face.u[0] + m[5]! * face.u[1] + m[9]! * face.u[2];
  const uz = m[2]! * face.u[0] + m[6]! * face.u[1] + m[10]! * face.u[2];
  const vx = m[0]! * face.v[0] + m[4]! * face.v[1] + m[8]! * face.v[2];
  const vy = m[1]! * face.v[0] + m[5]! * face.v[1] + m[9]! * face.v[2];
  const vz = m[2]! * face.v[0] + m[6]! * face.v[1] + m[10]! * face.v[2];
  const a = Math.hypot(ux, uy, uz);
  const b = Math.hypot(vx, vy, vz);
  if (!(a > 0 && b > 0)) return true;
  // Normal u × v: a camera on its back side sees nothing of the face.
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const height = -(cx * nx + cy * ny + cz * nz) / (a * b);
  if (!(height > 0)) return true;
  for (let k = 0; k < 4; k++) {
    const su = CORNER_U[k]!, sv = CORNER_V[k]!;
    polygon[k * 3] = cx + su * ux + sv * vx;
    polygon[k * 3 + 1] = cy + su * uy + sv * vy;
    polygon[k * 3 + 2] = cz + su * uz + sv * vz;
  }
  const count = clipToFrustum(4);
  if (count < 3) return true;
  // In the face's own (x, y), world units from its centre; the camera is at (s, t), `height` above.
  let low = Infinity, high = -Infinity;
  for (let i = 0; i < count; i++) {
    const px = polygon[i * 3]! - cx, py = polygon[i * 3 + 1]! - cy, pz = polygon[i * 3 + 2]! - cz;
    faceX[i] = (px * ux + py * uy + pz * uz) / a;
    faceY[i] = (px * vx + py * vy + pz * vz) / b;
    low = Math.min(low, faceX[i]!);
    high = Math.max(high, faceX[i]!);
  }
  const s = -(cx * ux + cy * uy + cz * uz) / a;
  const t = -(cx * vx + cy * vy + cz * vz) / b;
  // Nothing visible of the face is nearer than this (and nothing nearer than the near plane is drawn).
  const nearest = Math.max(near, Math.hypot(height, distanceToPolygon(count, s, t)));
  // The rows, and along each the points, spaced for the nearest the row's two strips come to the camera.
  rowX.length = 0;
  rowY.length = 0;
  const rows = spacedLines(low, high, s, nearest, step, rowX);
  if (built.vertices + rows > budget) return false;
  rowStart = ensure(rowStart, rows, (n) => new Int32Array(n));
  rowCount = ensure(rowCount, rows, (n) => new Int32Array(n));
  for (let row = 0; row < rows; row++) {
    const before = rowX.values[Math.max(0, row - 1)]!;
    const after = rowX.values[Math.min(rows - 1, row + 1)]!;
    rowStart[row] = rowY.length;
    rowCount[row] = 0;
    if (!extentOver(count, before, after, extent)) continue;
    const rowNearest = Math.max(nearest, s < before ? before - s : s > after ? s - after : 0);
    rowCount[row] = spacedLines(extent[0]!, extent[1]!, t, rowNearest, step, rowY);
    if (built.vertices + rowY.length > budget) return false;
  }
  const points = rowY.length;
// Vertices, relative to the anchor (in the object's own frame): x and y back to the face's half-axes.
  const first = built.vertices;
  positions = ensure(positions, (first + points) * 3, (n) => new Float32Array(n));
  normals = ensure(normals, (first + points) * 3, (n) => new Float32Array(n));
  for (let row = 0; row < rows; row++) {
    const x = rowX.values[row]! / a;
    for (let k = 0; k < rowCount[row]!; k++) {
      const y = rowY.values[rowStart[row]! + k]! / b;
      const at = (first + rowStart[row]! + k) * 3;
      for (let axis = 0; axis < 3; axis++) {
        positions[at + axis] = face.centre[axis]! - mesh.anchor[axis]! + x * face.u[axis]! + y * face.v[axis]!;
        normals[at + axis] = face.normal[axis]!;
      }
    }
  }
  // Each pair of rows zipped into triangles: always advance the row whose next point is lower.
  indices = ensure(indices, built.indices + (points * 2 + rows) * 3, (n) => new Uint32Array(n));
  let n = built.indices;
  for (let row = 0; row + 1 < rows; row++) {
    const lowerCount = rowCount[row]!, upperCount = rowCount[row + 1]!;
    if (lowerCount === 0 || upperCount === 0) continue;
    const lower = first + rowStart[row]!, upper = first + rowStart[row + 1]!;
    let i = 0, k = 0;
    while (i < lowerCount - 1 || k < upperCount - 1) {
      const takeLower = k === upperCount - 1 || (i < lowerCount - 1 && rowY.values[rowStart[row]! + i + 1]! <= rowY.values[rowStart[row + 1]! + k + 1]!);
      indices[n++] = lower + i;
      indices[n++] = upper + k;
      if (takeLower) indices[n++] = lower + ++i;
      else indices[n++] = upper + ++k;
    }
  }
  // (x, y) maps to u × v's side: counter-clockwise in (x, y) is front-facing.
  built.vertices = first + points;
  built.indices = n;
  return true;
}

const corners = new Float64Array(8);

/**
 * Whether the face drawn as it is (two triangles) has no edge longer than `pixels` on screen: its
 * corners projected, when all are in front of the near plane (else it may be clipped: false).
 */
function fitsOnScreen(face: FlatFace, model: ArrayLike<number>, pixels: number): boolean {
  const { viewProjection: p, cameraPosition: camera, near } = currentView();
  const m = model;
  const halfWidth = currentView().width / 2;
  const halfHeight = currentView().height / 2;
  for (let k = 0; k < 4; k++) {
    const su = CORNER_U[k]!, sv = CORNER_V[k]!;
    const lx = face.centre[0] + su * face.u[0] + sv * face.v[0];
    const ly = face.centre[1] + su * face.u[1] + sv * face.v[1];
    const lz = face.centre[2] + su * face.u[2] + sv * face.v[2];
    const x = m[0]! * lx + m[4]! * ly + m[8]! * lz + m[12]! - camera[0]!;
    const y = m[1]! * lx + m[5]! * ly + m[9]! * lz + m[13]! - camera[1]!;
    const z = m[2]! * lx + m[6]! * ly + m[10]! * lz + m[14]! - camera[2]!;
    const w = p[3]! * x + p[7]! * y + p[11]! * z + p[15]!;
    if (!(w >= near)) return false;
    corners[k * 2] = ((p[0]! * x + p[4]! * y + p[8]! * z + p[12]!) / w) * halfWidth;
    corners[k * 2 + 1] = ((p[1]! * x + p[5]! * y + p[9]! * z + p[13]!) / w) * halfHeight;
  }
  // The four sides and both diagonals (whichever the mesh splits the face along).
  for (const [i, j] of FACE_EDGES) {
    if (Math.hypot(corners[i * 2]! - corners[j * 2]!, corners[i * 2 + 1]! - corners[j * 2 + 1]!) > pixels) return false;
  }
  return true;
}

const FACE_EDGES: readonly (readonly [number, number])[] = [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2], [1, 3]];

/**
 * Whether the object (faces `faces`, model `model`, bounding sphere of `radius` at `distance` from
 * the camera) has a face edge longer than `pixels` on screen, drawn as it is.
 */
export function needsTessellation(faces: readonly FlatFace[], model: ArrayLike<number>, radius: number, distance: number, pixels: number): boolean {
  // No edge of it is longer on screen than its longest face diagonal seen from its bounding sphere's nearest point.
  const m = model;
  const scale = Math.max(Math.hypot(m[0]!, m[1]!, m[2]!), Math.hypot(m[4]!, m[5]!, m[6]!), Math.hypot(m[8]!, m[9]!, m[10]!));
  const longest = Math.min(2 * radius, scale * longestDiagonal(faces));
  if ((longest * stretch) / Math.max(distance - radius, currentView().near) <= pixels) return false;
  for (const face of faces) if (!fitsOnScreen(face, model, pixels)) return true;
  return false;
}

const diagonals = new WeakMap<readonly FlatFace[], number>();

/** The longest diagonal of the faces, in the mesh's own units (the longest any of their edges can be). */
function longestDiagonal(faces: readonly FlatFace[]): number {
  let longest = diagonals.get(faces);
  if (longest === undefined) {
    longest = faces.reduce((most, face) => Math.max(most, 2 * Math.hypot(...face.u, ...face.v)), 0);
    diagonals.set(faces, longest);
  }
  return longest;
}

const mesh: SurfaceMesh = {
  vertices: 0, indices: 0, positions: new Float32Array(0), normals: new Float32Array(0), indexData: new Uint32Array(0), anchor: new Float64Array(3), coarsened: 0,
};

/** The object's faces tessellated so that no edge is longer than `pixels` on screen (within `budget` vertices). */
export function buildSurfaceMesh(faces: readonly FlatFace[], model: ArrayLike<number>, pixels: number, budget = MAX_SURFACE_VERTICES): SurfaceMesh {
  const { cameraPosition: camera, near } = currentView();
  localPoint(model, camera, mesh.anchor);
  // An edge spans at most one row's spacing across and one point's spacing along, each at most
  // `step` times the distance of its nearer end: √2·step·distance long, pixels on screen.
  let step = pixels / (Math.SQRT2 * stretch);
  mesh.coarsened = 0;
  for (;;) {
    built.vertices = 0;
    built.indices = 0;
    let fits = true;
    for (const face of faces) if (fits) fits = tessellateFace(face, model, camera, step, near, built, budget);
    if (fits) break;
    mesh.coarsened++;
    step *= 2;
  }
  mesh.vertices = built.vertices;
  mesh.indices = built.indices;
  mesh.positions = positions;
  mesh.normals = normals;
  mesh.indexData = indices;
  return mesh;
}

const built: Built = { vertices: 0, indices: 0 };

/** `point` (world) in the frame of `model` (a rotation, a positive scale per axis and a translation). */
function localPoint(model: ArrayLike<number>, point: ArrayLike<number>, into: Float64Array): void {
  const dx = point[0]! - model[12]!, dy = point[1]! - model[13]!, dz = point[2]! - model[14]!;
  for (let axis = 0; axis < 3; axis++) {
    const cx = model[axis * 4]!, cy = model[axis * 4 + 1]!, cz = model[axis * 4 + 2]!;
    // Columns are orthogonal: the coordinate along one is the projection on it over its squared length.
    into[axis] = (dx * cx + dy * cy + dz * cz) / (cx * cx + cy * cy + cz * cz);
  }
}

