// The GPU side of surface tessellation (surfaceTessellation.ts): a pool of meshes rewritten each frame
// they are used, one per object tessellated that frame, created as needed and kept for later frames.

import { ATTRIBUTE_LOCATIONS } from './bindings.js';
import type { GpuMesh } from './gpuMesh.js';
import type { SurfaceMesh } from './surfaceMesh.js';

/** A pooled mesh rewritten each frame it is used, and the model matrix its vertices are relative to. */
export interface SurfaceSlot {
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
export const SURFACE_MESH_BASE = -1;

export function isSurfaceMesh(id: number): boolean {
  return id <= SURFACE_MESH_BASE;
}

export function createSlot(gl: WebGL2RenderingContext): SurfaceSlot {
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
export function uploadSurface(gl: WebGL2RenderingContext, slot: SurfaceSlot, built: SurfaceMesh): void {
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

export function deleteSurfacePool(gl: WebGL2RenderingContext, pool: SurfacePool): void {
  for (const slot of pool.slots) {
    gl.deleteVertexArray(slot.mesh.vertexArray);
    for (const buffer of slot.mesh.buffers) gl.deleteBuffer(buffer);
  }
  pool.slots.length = 0;
  pool.used = 0;
}
