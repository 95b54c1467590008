// Rectangles large on screen (built-in planes and boxes, the maze's blocks: geometry.ts, flatFaces)
// drawn this frame with triangles no longer than the renderer's maxTrianglePixels (surfaceMesh.ts
// builds them). Big triangles are what SwiftShader interpolates positions across with drift, and
// what Gouraud lighting leaves with no vertex where the light falls (docs/precision.md). Each such
// object gets a pooled GPU mesh, rewritten each frame, and a model matrix moved to the mesh's
// anchor; a surface small on screen keeps its library mesh and costs nothing extra.

import type { FrameInputs } from './frameInputs.js';
import { boundingSphere } from './boundingSphere.js';
import type { GpuMesh } from './gpuMesh.js';
import { buildSurfaceMesh, needsTessellation, setSurfaceView } from './surfaceMesh.js';
import { createSlot, isSurfaceMesh, SURFACE_MESH_BASE, uploadSurface } from './surfacePool.js';
import { targetHeight, targetWidth, type Renderer } from './renderer.js';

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
  uploadSurface(renderer.gl, slot, built);
  pool.vertices += built.vertices;
  // The model moved to the anchor: model · translate(anchor), in float64.
  const anchor = built.anchor;
  slot.model.set(model);
  for (let row = 0; row < 3; row++) slot.model[12 + row] = model[12 + row]! + model[row]! * anchor[0]! + model[4 + row]! * anchor[1]! + model[8 + row]! * anchor[2]!;
  return SURFACE_MESH_BASE - pool.used++;
}
