// Which mesh an object is drawn with: its own, or for a sphere small on screen one of its coarser
// levels (geometry.ts, addSphereLevels), the coarsest whose facets fall no more than the renderer's
// lodPixelError pixels inside the true sphere on screen. At 128×128 with thousands of objects most
// spheres are a few pixels across, where 720 triangles draw what 24 draw to within half a pixel.
// The render system and the surface probe both choose here, so the probe sees the frame's surface.

import type { GhostlightWorld } from '../ecs/world';
import { boundingSphere } from './boundingSphere';
import { targetHeight, type Renderer } from './renderer';

const centre = new Float64Array(3);

/**
 * An upper bound on the radius in pixels that a sphere of `radius` at `distance` from the camera
 * covers: the perspective scale at its nearest point (at least the near plane's distance away).
 */
export function pixelRadius(world: GhostlightWorld, renderer: Renderer, distance: number, radius: number): number {
  // projection[5] is 1 / tan(fovY / 2): pixels per world unit at distance 1 is that times half the height.
  const pixelsAtUnitDistance = world.view.projection[5]! * targetHeight(renderer) * 0.5;
  const nearest = Math.max(distance - radius, 1e-6);
  return (radius / nearest) * pixelsAtUnitDistance;
}

/** The mesh entity `eid` is drawn with this frame. */
export function drawnMesh(world: GhostlightWorld, renderer: Renderer, eid: number): number {
  const library = world.meshes;
  let mesh = world.components.MeshRef.mesh[eid]!;
  const tolerance = renderer.lodPixelError;
  if (library.coarser[mesh]! < 0 || tolerance <= 0) return mesh;
  const radius = boundingSphere(world, eid, centre);
  const camera = world.view.cameraPosition;
  const dx = centre[0]! - camera[0]!;
  const dy = centre[1]! - camera[1]!;
  const dz = centre[2]! - camera[2]!;
  const pixels = pixelRadius(world, renderer, Math.sqrt(dx * dx + dy * dy + dz * dz), radius);
  for (let coarser = library.coarser[mesh]!; coarser >= 0 && library.facetDepth[coarser]! * pixels <= tolerance; coarser = library.coarser[coarser]!) {
    mesh = coarser;
  }
  return mesh;
}
