// Rectangles large on screen (built-in planes and boxes, the maze's blocks: geometry.ts, flatFaces)
// drawn this frame with triangles no longer than the renderer's maxTrianglePixels (surfaceMesh.ts
// builds them). Big triangles are what SwiftShader interpolates positions across with drift, and
// what Gouraud lighting leaves with no vertex where the light falls (docs/precision.md). Each such
// object gets a pooled GPU mesh, rewritten each frame, and a model matrix moved to the mesh's
// anchor; a surface small on screen keeps its library mesh and costs nothing extra.

import type { FrameInputs } from './frameInputs';
import { ATTRIBUTE_LOCATIONS } from './bindings';
import { boundingSphere } from './boundingSphere';
import type { GpuMesh } from './gpuMesh';
import { buildSurfaceMesh, needsTessellation, setSurfaceView, type SurfaceMesh } from './surfaceMesh';
import { targetHeight, targetWidth, type Renderer } from './renderer';

/** A pooled mesh rewritten each frame it is used, and the model matrix its vertices are relative to. */
interface SurfaceSlot {
  readonly mesh: GpuMesh;
  readonly positionBuffer: WebGLBuffer;
  readonly normalBuffer: WebGLBuffer;
  readonly copyBuffer: WebGLBuffer;
  readonly indexBuffer: WebGLBuffer;
  /** Vertices the copy buffer (all zeros) has room for. */
  vertexCapacity: number;
  readonly model: Float64Array;
}

export interface SurfacePool {
  readonly slots: SurfaceSlot[];
  /** Slots used since beginSurfaces. */
  used: number;
  /** Objects this frame whose tessellation would have passed MAX_SURFACE_VERTICES (surfaceMesh.ts) and were spaced wider. */
  coarsened: number;
  /** Vertices of the tessellated meshes this frame. */
  vertices: number;
}

export function createSurfacePool(): SurfacePool {
  return { slots: [], used: 0, coarsened: 0, vertices: 0 };
}

/** Ids below this are pool slots: slot k is SURFACE_MESH_BASE - k (negative, so never a library mesh). */
const SURFACE_MESH_BASE = -1;

export function isSurfaceMesh(id: number): boolean {
  return id <= SURFACE_MESH_BASE;
}

/** The GPU mesh of a drawn-mesh id: a library mesh, or a pool slot of this frame. */
export function gpuMeshOf(renderer: Renderer, id: number): GpuMesh {
  return isSurfaceMesh(id) ? renderer.surfaces.slots[SURFACE_MESH_BASE - id]!.mesh : renderer.meshes[id]!;
}

/** The float64 model matrix an object drawn with mesh `id` goes up with: its own, or its slot's anchored one. */
export function drawnModel(frame: FrameInputs, renderer: Renderer, eid: number, id: number): ArrayLike<number> {
  return isSurfaceMesh(id) ? renderer.surfaces.slots[SURFACE_MESH_BASE - id]!.model : frame.components.TransformationMatrix.model[eid]!;
}

export function beginSurfaces(frame: FrameInputs, renderer: Renderer): void {
  const pool = renderer.surfaces;
  pool.used = 0;
  pool.coarsened = 0;
  pool.vertices = 0;
  const { cameraPosition, projection, viewProjection, near } = frame.view;
  setSurfaceView({ cameraPosition, projection, viewProjection, near, width: targetWidth(renderer), height: targetHeight(renderer), reversed: renderer.depth.reversed });
}

function createSlot(gl: WebGL2RenderingContext): SurfaceSlot {
  const vertexArray = gl.createVertexArray();
  const positionBuffer = gl.createBuffer();
  const normalBuffer = gl.createBuffer();
  const copyBuffer = gl.createBuffer();
  const indexBuffer = gl.createBuffer();
  if (!vertexArray || !positionBuffer || !normalBuffer || !copyBuffer || !indexBuffer) {
    // Nothing half-made is kept: whatever was created goes back.
    if (vertexArray) gl.deleteVertexArray(vertexArray);
    for (const buffer of [positionBuffer, normalBuffer, copyBuffer, indexBuffer]) if (buffer) gl.deleteBuffer(buffer);
    throw new Error('could not create a tessellated surface\'s buffers (context lost?)');
  }
  gl.bindVertexArray(vertexArray);
  for (const [location, buffer] of [[ATTRIBUTE_LOCATIONS.vertex_position, positionBuffer], [ATTRIBUTE_LOCATIONS.vertex_normal, normalBuffer]] as const) {
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.enableVertexAttribArray(location);
    gl.vertexAttribPointer(location, 3, gl.FLOAT, false, 0, 0);
  }
  // Every vertex is copy 0: one object, its record the first of the bound range.
  gl.bindBuffer(gl.ARRAY_BUFFER, copyBuffer);
  gl.enableVertexAttribArray(ATTRIBUTE_LOCATIONS.instance_copy);
  gl.vertexAttribIPointer(ATTRIBUTE_LOCATIONS.instance_copy, 1, gl.UNSIGNED_BYTE, 0, 0);
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indexBuffer);
  gl.bindVertexArray(null);
  gl.bindBuffer(gl.ARRAY_BUFFER, null);
  const mesh: GpuMesh = {
    vertexArray, indexCount: 0, copies: 1, maxCopies: 1, buffers: [positionBuffer, normalBuffer, copyBuffer, indexBuffer], indexType: gl.UNSIGNED_INT,
    geometry: { name: 'tessellated surface', positions: new Float32Array(0), normals: new Float32Array(0), indices: new Uint16Array(0) },
  };
  return { mesh, positionBuffer, normalBuffer, copyBuffer, indexBuffer, vertexCapacity: 0, model: new Float64Array(16) };
}

// Whole new storage each time (bufferData, not bufferSubData): rewriting a buffer that the last
// frame's draws still read would make the driver wait for them.
function upload(gl: WebGL2RenderingContext, slot: SurfaceSlot, built: SurfaceMesh): void {
  for (const [buffer, data] of [[slot.positionBuffer, built.positions], [slot.normalBuffer, built.normals]] as const) {
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, data, gl.DYNAMIC_DRAW, 0, built.vertices * 3);
  }
  if (built.vertices > slot.vertexCapacity) {
    slot.vertexCapacity = Math.max(built.vertices, slot.vertexCapacity * 2);
    gl.bindBuffer(gl.ARRAY_BUFFER, slot.copyBuffer);
    gl.bufferData(gl.ARRAY_BUFFER, slot.vertexCapacity, gl.STATIC_DRAW);
  }
  gl.bindBuffer(gl.ARRAY_BUFFER, null);
  // The index buffer belongs to the vertex array: bind it there to fill it.
  gl.bindVertexArray(slot.mesh.vertexArray);
  gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, built.indexData, gl.DYNAMIC_DRAW, 0, built.indices);
  gl.bindVertexArray(null);
  (slot.mesh as { indexCount: number }).indexCount = built.indices;
}

const centre = new Float64Array(3);

/**
 * The mesh id to draw object `eid` (library mesh `mesh`) with this frame: `mesh` itself when it has
 * no flat faces or none of its faces has an edge longer than maxTrianglePixels on screen, else a
 * pool slot holding it tessellated to the screen.
 */
export function tessellatedMesh(frame: FrameInputs, renderer: Renderer, eid: number, mesh: number): number {
  const pixels = renderer.maxTrianglePixels;
  const faces = frame.meshes.flatFaces.get(mesh);
  if (!faces || !(pixels > 0)) return mesh;
  const camera = frame.view.cameraPosition;
  const radius = boundingSphere(frame, eid, centre);
  const distance = Math.hypot(centre[0]! - camera[0]!, centre[1]! - camera[1]!, centre[2]! - camera[2]!);
  const model = frame.components.TransformationMatrix.model[eid]!;
  if (!needsTessellation(faces, model, radius, distance, pixels)) return mesh;
  const built = buildSurfaceMesh(faces, model, pixels);
  // Nothing of it in view (culling judged its bounding sphere only): its own mesh draws nothing either.
  if (built.indices === 0) return mesh;
  const pool = renderer.surfaces;
  if (built.coarsened > 0) pool.coarsened++;
  if (pool.used === pool.slots.length) pool.slots.push(createSlot(renderer.gl));
  const slot = pool.slots[pool.used]!;
  upload(renderer.gl, slot, built);
  pool.vertices += built.vertices;
  // The model moved to the anchor: model · translate(anchor), in float64.
  const anchor = built.anchor;
  slot.model.set(model);
  for (let row = 0; row < 3; row++) slot.model[12 + row] = model[12 + row]! + model[row]! * anchor[0]! + model[4 + row]! * anchor[1]! + model[8 + row]! * anchor[2]!;
  return SURFACE_MESH_BASE - pool.used++;
}

export function deleteSurfacePool(gl: WebGL2RenderingContext, pool: SurfacePool): void {
  for (const slot of pool.slots) {
    gl.deleteVertexArray(slot.mesh.vertexArray);
    for (const buffer of slot.mesh.buffers) gl.deleteBuffer(buffer);
  }
  pool.slots.length = 0;
  pool.used = 0;
}
