// Uploads geometry into a vertex array object. Its buffers hold `copies` copies of the mesh, each
// vertex tagged with its copy (instance_copy): drawing the first copy draws one object (the seed's
// split, the test instruments), drawing n copies draws n objects of a batch in one call, each copy
// reading its own record (instance.glsl). A mesh starts with one copy and is replicated when a
// batch first needs more, up to INSTANCES_PER_DRAW and what 16-bit indices reach.

import { ATTRIBUTE_LOCATIONS, INSTANCES_PER_DRAW } from './bindings.js';
import type { Geometry } from './geometry.js';

export interface GpuMesh {
  vertexArray: WebGLVertexArrayObject;
  /** Indices of one copy. */
  readonly indexCount: number;
  /** Copies the buffers hold, and the most they may. */
  copies: number;
  readonly maxCopies: number;
  buffers: WebGLBuffer[];
  /** UNSIGNED_SHORT for library meshes; UNSIGNED_INT for the tessellated surfaces (surfaceTessellation.ts). */
  readonly indexType: GLenum;
  readonly geometry: Geometry;
}

/** 16-bit indices address 65,536 vertices. */
const INDEX_LIMIT = 65_536;

function uploadBuffer(gl: WebGL2RenderingContext, target: GLenum, data: ArrayBufferView, what: string, buffers: WebGLBuffer[]): WebGLBuffer {
  const buffer = gl.createBuffer();
  if (!buffer) throw new Error(`could not create ${what}`);
  buffers.push(buffer);
  gl.bindBuffer(target, buffer);
  gl.bufferData(target, data, gl.STATIC_DRAW);
  return buffer;
}

function replicate<T extends Float32Array | Uint16Array | Uint8Array>(make: (length: number) => T, one: ArrayLike<number>, copies: number, map: (value: number, copy: number) => number): T {
  const all = make(one.length * copies);
  for (let copy = 0; copy < copies; copy++) for (let i = 0; i < one.length; i++) all[copy * one.length + i] = map(one[i]!, copy);
  return all;
}

/** A vertex array over `copies` copies of the geometry, and its buffers. */
function buildCopies(gl: WebGL2RenderingContext, geometry: Geometry, copies: number): { vertexArray: WebGLVertexArrayObject; buffers: WebGLBuffer[] } {
  const buffers: WebGLBuffer[] = [];
  let vertexArray: WebGLVertexArrayObject | null = null;
  try {
    vertexArray = gl.createVertexArray();
    if (!vertexArray) throw new Error('could not create a vertex array');
    gl.bindVertexArray(vertexArray);
    const vertices = geometry.positions.length / 3;
    const same = (value: number): number => value;
    for (const [location, data] of [[ATTRIBUTE_LOCATIONS.vertex_position, geometry.positions], [ATTRIBUTE_LOCATIONS.vertex_normal, geometry.normals]] as const) {
      uploadBuffer(gl, gl.ARRAY_BUFFER, copies === 1 ? data : replicate((n) => new Float32Array(n), data, copies, same), 'a vertex buffer', buffers);
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, 3, gl.FLOAT, false, 0, 0);
    }
    const copyOf = replicate((n) => new Uint8Array(n), new Uint8Array(vertices), copies, (_, copy) => copy);
    uploadBuffer(gl, gl.ARRAY_BUFFER, copyOf, 'a vertex buffer', buffers);
    gl.enableVertexAttribArray(ATTRIBUTE_LOCATIONS.instance_copy);
    gl.vertexAttribIPointer(ATTRIBUTE_LOCATIONS.instance_copy, 1, gl.UNSIGNED_BYTE, 0, 0);
    const indices = replicate((n) => new Uint16Array(n), geometry.indices, copies, (index, copy) => index + copy * vertices);
    uploadBuffer(gl, gl.ELEMENT_ARRAY_BUFFER, indices, 'an index buffer', buffers);
    return { vertexArray, buffers };
  } catch (error) {
    if (vertexArray) gl.deleteVertexArray(vertexArray);
    for (const buffer of buffers) gl.deleteBuffer(buffer);
    throw new Error(`geometry "${geometry.name}": upload failed (${error instanceof Error ? error.message : String(error)}; context lost?)`);
  } finally {
    gl.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
  }
}

export function uploadGeometry(gl: WebGL2RenderingContext, geometry: Geometry): GpuMesh {
  const maxCopies = Math.max(1, Math.min(INSTANCES_PER_DRAW, Math.floor(INDEX_LIMIT / (geometry.positions.length / 3))));
  return { ...buildCopies(gl, geometry, 1), indexCount: geometry.indices.length, copies: 1, maxCopies, indexType: gl.UNSIGNED_SHORT, geometry };
}

/**
 * At least `wanted` copies (as many as the mesh may hold, if fewer), doubling so that a batch that
 * grows frame by frame rebuilds the buffers a few times only.
 */
export function reserveCopies(gl: WebGL2RenderingContext, mesh: GpuMesh, wanted: number): void {
  const target = Math.min(wanted, mesh.maxCopies);
  if (target <= mesh.copies) return;
  const copies = Math.min(mesh.maxCopies, Math.max(target, mesh.copies * 2));
  const built = buildCopies(gl, mesh.geometry, copies);
  deleteMesh(gl, mesh);
  Object.assign(mesh, built, { copies });
}

/** One object: the first copy (its uniforms or record set by the caller). */
export function drawMesh(gl: WebGL2RenderingContext, mesh: GpuMesh): void {
  gl.bindVertexArray(mesh.vertexArray);
  gl.drawElements(gl.TRIANGLES, mesh.indexCount, mesh.indexType, 0);
}

/** `count` objects (at most mesh.copies) in one call: copy k reads record k of the bound Instances range. */
export function drawMeshCopies(gl: WebGL2RenderingContext, mesh: GpuMesh, count: number): void {
  gl.bindVertexArray(mesh.vertexArray);
  gl.drawElements(gl.TRIANGLES, mesh.indexCount * count, mesh.indexType, 0);
}

export function deleteMesh(gl: WebGL2RenderingContext, mesh: GpuMesh): void {
  gl.deleteVertexArray(mesh.vertexArray);
  for (const buffer of mesh.buffers) gl.deleteBuffer(buffer);
}
