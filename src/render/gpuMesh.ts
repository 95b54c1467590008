// Uploads geometry once into a vertex array object; drawing it is then one bind and one call.

import { ATTRIBUTE_LOCATIONS } from './program';
import type { Geometry } from './geometry';

export interface GpuMesh {
  readonly vertexArray: WebGLVertexArrayObject;
  readonly indexCount: number;
  readonly buffers: readonly WebGLBuffer[];
}

function uploadAttribute(gl: WebGL2RenderingContext, location: number, data: Float32Array): WebGLBuffer {
  const buffer = gl.createBuffer();
  if (!buffer) throw new Error('could not create a vertex buffer');
  gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
  gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
  gl.enableVertexAttribArray(location);
  gl.vertexAttribPointer(location, 3, gl.FLOAT, false, 0, 0);
  return buffer;
}

export function uploadGeometry(gl: WebGL2RenderingContext, geometry: Geometry): GpuMesh {
  const vertexArray = gl.createVertexArray();
  const buffers: WebGLBuffer[] = [];
  try {
    if (!vertexArray) throw new Error('could not create a vertex array');
    gl.bindVertexArray(vertexArray);
    buffers.push(uploadAttribute(gl, ATTRIBUTE_LOCATIONS.vertex_position, geometry.positions));
    buffers.push(uploadAttribute(gl, ATTRIBUTE_LOCATIONS.vertex_normal, geometry.normals));
    const indexBuffer = gl.createBuffer();
    if (!indexBuffer) throw new Error('could not create an index buffer');
    buffers.push(indexBuffer);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indexBuffer);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, geometry.indices, gl.STATIC_DRAW);
    return { vertexArray, indexCount: geometry.indices.length, buffers };
  } catch (error) {
    if (vertexArray) gl.deleteVertexArray(vertexArray);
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

export function deleteMesh(gl: WebGL2RenderingContext, mesh: GpuMesh): void {
  gl.deleteVertexArray(mesh.vertexArray);
  for (const buffer of mesh.buffers) gl.deleteBuffer(buffer);
}
