// Which mesh an object is drawn with: its own; for a sphere small on screen one of its coarser
// levels (geometry.ts, addSphereLevels), the coarsest whose facets fall no more than the renderer's
// lodPixelError pixels inside the true sphere on screen (at 128×128 with thousands of objects most
// spheres are a few pixels across, where 720 triangles draw what 8 draw to within half a pixel);
// for a box only the faces that face the camera (addBoxWithFaceSets), the same pixels for half the
// vertices. The render system and the surface probe both choose here, so the probe sees the frame's surface.

import type { FrameInputs } from './frameInputs.js';
import { boundingSphere } from './boundingSphere.js';
import { targetHeight, type Renderer } from './renderer.js';
import { tessellatedMesh } from './surfaceTessellation.js';

const centre = new Float64Array(3);

/**
 * An upper bound on the radius in pixels that a sphere of `radius`, its centre at (dx, dy, dz) from
 * the camera, covers: the radius times the largest pixels per world unit anywhere on the sphere.
 * Off the view axis perspective stretches the screen, so that scale is f·(H/2)/z·√(1 + t²), z the
 * view depth and t the tangent of the angle off the axis (the Jacobian's largest singular value),
 * bounded here by the sphere's nearest depth and widest lateral reach.
 */
export function pixelRadius(frame: FrameInputs, renderer: Renderer, dx: number, dy: number, dz: number, radius: number): number {
  const view = frame.view.view;
  // projection[5] is 1 / tan(fovY / 2): pixels per world unit at depth 1 on the axis is that times half the height.
  const pixelsAtUnitDepth = frame.view.projection[5]! * targetHeight(renderer) * 0.5;
  const depth = -(view[2]! * dx + view[6]! * dy + view[10]! * dz);
  const lateral = Math.sqrt(Math.max(dx * dx + dy * dy + dz * dz - depth * depth, 0));
  const nearest = Math.max(depth - radius, frame.view.near, 1e-6);
  const widest = (lateral + radius) / nearest;
  return ((radius * pixelsAtUnitDepth) / nearest) * Math.sqrt(1 + widest * widest);
}

// A camera this close to a face's plane (in the box's own frame, where the box is a unit cube) counts
// as on its outer side: the face is then drawn, and culling drops it if it faces away after all.
const FACE_MARGIN = 1e-6;

function sideOf(local: number): number {
  if (local > 0.5 - FACE_MARGIN) return 2;
  if (local < -0.5 + FACE_MARGIN) return 0;
  return 1;
}

/** The region (geometry.ts, BOX_REGIONS) around box entity `eid` that the camera is in. */
function cameraRegion(frame: FrameInputs, eid: number): number {
  const { Transformation } = frame.components;
  const position = Transformation.position[eid]!;
  const q = Transformation.rotation[eid]!;
  const scale = Transformation.scale[eid]!;
  const camera = frame.view.cameraPosition;
  const x = camera[0]! - position[0]!;
  const y = camera[1]! - position[1]!;
  const z = camera[2]! - position[2]!;
  // Rotated by the inverse (conjugate) of the unit quaternion q = (qx, qy, qz, qw): v + 2w(u × v) + 2u × (u × v), u = -q.xyz.
  const ux = -q[0]!;
  const uy = -q[1]!;
  const uz = -q[2]!;
  const w = q[3]!;
  const cx = uy * z - uz * y;
  const cy = uz * x - ux * z;
  const cz = ux * y - uy * x;
  const lx = x + 2 * (w * cx + uy * cz - uz * cy);
  const ly = y + 2 * (w * cy + uz * cx - ux * cz);
  const lz = z + 2 * (w * cz + ux * cy - uy * cx);
  return sideOf(lx / scale[0]!) + 3 * sideOf(ly / scale[1]!) + 9 * sideOf(lz / scale[2]!);
}

/**
 * The mesh entity `eid` is drawn with this frame: a library mesh, or for a built-in plane or box
 * large on screen a tessellated one (surfaceTessellation.ts; gpuMeshOf and drawnModel take the id).
 * Call it once per object per frame (or probe pass): each tessellated object takes a slot.
 */
export function drawnMesh(frame: FrameInputs, renderer: Renderer, eid: number): number {
  return tessellatedMesh(frame, renderer, eid, libraryMesh(frame, renderer, eid));
}

/** The library mesh entity `eid` is drawn from this frame: its own, a coarser level, or a box's facing faces. */
export function libraryMesh(frame: FrameInputs, renderer: Renderer, eid: number): number {
  const library = frame.meshes;
  let mesh = frame.components.MeshRef.mesh[eid]!;
  const faceSets = library.facesByRegion.get(mesh);
  if (faceSets) return faceSets[cameraRegion(frame, eid)]!;
  const tolerance = renderer.lodPixelError;
  if (library.coarser[mesh]! < 0 || tolerance <= 0) return mesh;
  const radius = boundingSphere(frame, eid, centre);
  const camera = frame.view.cameraPosition;
  const dx = centre[0]! - camera[0]!;
  const dy = centre[1]! - camera[1]!;
  const dz = centre[2]! - camera[2]!;
  const pixels = pixelRadius(frame, renderer, dx, dy, dz, radius);
  for (let coarser = library.coarser[mesh]!; coarser >= 0 && library.facetDepth[coarser]! * pixels <= tolerance; coarser = library.coarser[coarser]!) {
    mesh = coarser;
  }
  return mesh;
}
