// Uploads geometry once, into two vertex array objects over the same buffers: one for drawing an
// object at a time (the seed's split, the test instruments), one with the per-instance attributes
// on (instanceStream.ts) for drawing a batch of objects in one call.

import { ATTRIBUTE_LOCATIONS } from './bindings';
import type { Geometry } from './geometry';
import { enableInstanceAttributes, pointInstanceAttributes, type InstanceStream } from './instanceStream';

export interface GpuMesh {
  readonly vertexArray: WebGLVertexArrayObject;
  readonly instancedVertexArray: WebGLVertexArrayObject;
  readonly indexCount: number;
  readonly buffers: readonly WebGLBuffer[];
}

function uploadBuffer(gl: WebGL2RenderingContext, target: GLenum, data: Float32Array | Uint16Array, what: string): WebGLBuffer {
  const buffer = gl.createBuffer();
  if (!buffer) throw new Error(`could not create ${what}`);
  gl.bindBuffer(target, buffer);
  gl.bufferData(target, data, gl.STATIC_DRAW);
  return buffer;
}

/** A vertex array over the mesh's position, normal and index buffers. */
function meshVertexArray(gl: WebGL2RenderingContext, positions: WebGLBuffer, normals: WebGLBuffer, indices: WebGLBuffer): WebGLVertexArrayObject {
  const vertexArray = gl.createVertexArray();
  if (!vertexArray) throw new Error('could not create a vertex array');
  gl.bindVertexArray(vertexArray);
  for (const [location, buffer] of [[ATTRIBUTE_LOCATIONS.vertex_position, positions], [ATTRIBUTE_LOCATIONS.vertex_normal, normals]] as const) {
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.enableVertexAttribArray(location);
    gl.vertexAttribPointer(location, 3, gl.FLOAT, false, 0, 0);
  }
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indices);
  return vertexArray;
}

export function uploadGeometry(gl: WebGL2RenderingContext, geometry: Geometry): GpuMesh {
  const buffers: WebGLBuffer[] = [];
  const vertexArrays: WebGLVertexArrayObject[] = [];
  try {
    gl.bindVertexArray(null);
    const positions = uploadBuffer(gl, gl.ARRAY_BUFFER, geometry.positions, 'a vertex buffer');
    buffers.push(positions);
    const normals = uploadBuffer(gl, gl.ARRAY_BUFFER, geometry.normals, 'a vertex buffer');
    buffers.push(normals);
    const indices = uploadBuffer(gl, gl.ELEMENT_ARRAY_BUFFER, geometry.indices, 'an index buffer');
    buffers.push(indices);
    const vertexArray = meshVertexArray(gl, positions, normals, indices);
    vertexArrays.push(vertexArray);
    const instancedVertexArray = meshVertexArray(gl, positions, normals, indices);
    vertexArrays.push(instancedVertexArray);
    enableInstanceAttributes(gl);
    return { vertexArray, instancedVertexArray, indexCount: geometry.indices.length, buffers };
  } catch (error) {
    for (const vertexArray of vertexArrays) gl.deleteVertexArray(vertexArray);
    for (const buffer of buffers) gl.deleteBuffer(buffer);
    throw new Error(`geometry "${geometry.name}": upload failed (${error instanceof Error ? error.message : String(error)}; context lost?)`);
  } finally {
    gl.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
  }
}

export function drawMesh(gl: WebGL2RenderingContext, mesh: GpuMesh): void {
  gl.bindVertexArray(mesh.vertexArray);
  gl.drawElements(gl.TRIANGLES, mesh.indexCount, gl.UNSIGNED_SHORT, 0);
}

/** `count` objects of the mesh in one call, their records from `first` on. */
export function drawMeshInstances(gl: WebGL2RenderingContext, mesh: GpuMesh, stream: InstanceStream, first: number, count: number): void {
  gl.bindVertexArray(mesh.instancedVertexArray);
  pointInstanceAttributes(gl, stream, first);
  gl.drawElementsInstanced(gl.TRIANGLES, mesh.indexCount, gl.UNSIGNED_SHORT, 0, count);
}

export function deleteMesh(gl: WebGL2RenderingContext, mesh: GpuMesh): void {
  gl.deleteVertexArray(mesh.vertexArray);
  gl.deleteVertexArray(mesh.instancedVertexArray);
  for (const buffer of mesh.buffers) gl.deleteBuffer(buffer);
}
