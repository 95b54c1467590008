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
  if (!buffer) throw new Error('the GL context could not create a buffer (context lost?)');
  gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
  gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
  gl.enableVertexAttribArray(location);
  gl.vertexAttribPointer(location, 3, gl.FLOAT, false, 0, 0);
  return buffer;
}

export function uploadGeometry(gl: WebGL2RenderingContext, geometry: Geometry): GpuMesh {
  const vertexArray = gl.createVertexArray();
  const indexBuffer = gl.createBuffer();
  if (!vertexArray || !indexBuffer) throw new Error(`geometry "${geometry.name}": the GL context could not create buffers (context lost?)`);
  gl.bindVertexArray(vertexArray);
  const buffers = [
    uploadAttribute(gl, ATTRIBUTE_LOCATIONS.vertex_position, geometry.positions),
    uploadAttribute(gl, ATTRIBUTE_LOCATIONS.vertex_normal, geometry.normals),
    indexBuffer,
  ];
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indexBuffer);
  gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, geometry.indices, gl.STATIC_DRAW);
  gl.bindVertexArray(null);
  gl.bindBuffer(gl.ARRAY_BUFFER, null);
  return { vertexArray, indexCount: geometry.indices.length, buffers };
}

export function drawMesh(gl: WebGL2RenderingContext, mesh: GpuMesh): void {
  gl.bindVertexArray(mesh.vertexArray);
  gl.drawElements(gl.TRIANGLES, mesh.indexCount, gl.UNSIGNED_SHORT, 0);
}

export function deleteMesh(gl: WebGL2RenderingContext, mesh: GpuMesh): void {
  gl.deleteVertexArray(mesh.vertexArray);
  for (const buffer of mesh.buffers) gl.deleteBuffer(buffer);
}
