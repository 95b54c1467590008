// Render: every lit object the camera can see, nearest first, with its model matrix, its
// ObjectMaterial and the lights it evaluates; then every visible emitter unlit. Objects wholly
// outside the view frustum are skipped; drawing near to far lets the depth test reject hidden
// fragments before they are shaded.
//
// The lit uniforms go up with each lit program's first draw of the frame. Each object gets the
// lights that reach it most strongly (at most MAX_LIGHT_COUNT of the scene's), packed into slots 0,
// 1, ... of the program it draws with: the seed's split is one program looped to light_count; the
// other variants have a program per light count. A program is given lights only when they differ
// from what it already holds this frame: in a scene of at most eight lights, once a frame.

import { boundingSphere } from '../../render/boundingSphere';
import { drawMesh } from '../../render/gpuMesh';
import { createMaterialCache, uploadFrameUniforms, uploadObjectMaterial, uploadObjectTransform, uploadSelectedLights } from '../../render/drawUniforms';
import { createFrustumPlanes, setFrustumPlanes, sphereOutsideFrustum } from '../../render/frustum';
import { copySelection, createLightSelection, sameSelection, selectLights } from '../../render/lightSelection';
import { MAX_LIGHT_COUNT } from '../../lighting/limits';
import { hasLightSlotVariants } from '../../render/shaderSources';
import type { LinkedProgram } from '../../render/program';
import { litProgram } from '../../render/renderer';
import type { GhostlightWorld } from '../world';

// Scratch, grown as needed and reused, so a frame allocates nothing but a sort's view.
const selection = createLightSelection();
// Per lit program of the frame (by light count; the seed's split uses entry 0 only): the lights it
// holds (count NOT_THIS_FRAME until its first draw of the frame, which also uploads the frame's
// uniforms), and its material.
const NOT_THIS_FRAME = -1;
const held = Array.from({ length: MAX_LIGHT_COUNT + 1 }, createLightSelection);
const materials = Array.from({ length: MAX_LIGHT_COUNT + 1 }, createMaterialCache);
const centre = new Float64Array(3);
const planes = createFrustumPlanes();
let visible = new Int32Array(64);
let depthOf = new Float64Array(64);

/** The drawables the camera can see, nearest first; their count (the entities are in `visible`). */
function visibleNearestFirst(world: GhostlightWorld, drawables: readonly number[]): number {
  const camera = world.view.cameraPosition;
  let count = 0;
  for (const eid of drawables) {
    const radius = boundingSphere(world, eid, centre);
    if (sphereOutsideFrustum(planes, centre[0]!, centre[1]!, centre[2]!, radius)) continue;
    if (count === visible.length) visible = grow(visible, new Int32Array(count * 2));
    if (eid >= depthOf.length) depthOf = grow(depthOf, new Float64Array(Math.max(eid + 1, depthOf.length * 2)));
    visible[count++] = eid;
    depthOf[eid] = (centre[0]! - camera[0]!) ** 2 + (centre[1]! - camera[1]!) ** 2 + (centre[2]! - camera[2]!) ** 2;
  }
  visible.subarray(0, count).sort(byDepth);
  return count;
}

const byDepth = (a: number, b: number): number => depthOf[a]! - depthOf[b]! || a - b;

function grow<T extends Int32Array | Float64Array>(from: T, to: T): T {
  to.set(from);
  return to;
}

export function renderSystem(world: GhostlightWorld): void {
  const renderer = world.renderer;
  if (!renderer) return;
  const { gl, programs, meshes } = renderer;
  const { MeshRef, Emissive, TransformationMatrix } = world.components;
  setFrustumPlanes(planes, world.view.viewProjection);

  const { lightSetup } = world;
  const slotted = hasLightSlotVariants(renderer.lighting);
  const stats = renderer.frameStats;
  for (let entry = 0; entry < held.length; entry++) held[entry]!.count = NOT_THIS_FRAME;
  let current: LinkedProgram | null = null;
  const litCount = visibleNearestFirst(world, world.queries.litDrawables());
  stats.drawCalls = litCount;
  stats.objectsDrawn = litCount;
  stats.lightsEvaluated = 0;
  for (let i = 0; i < litCount; i++) {
    const eid = visible[i]!;
    // The same sphere culling judged it by (recomputed: a few reads, cheaper than keeping it per entity).
    const radius = boundingSphere(world, eid, centre);
    selectLights(lightSetup, centre, radius, renderer.lightBudget, renderer.lightCutoff, selection);
    stats.lightsEvaluated += selection.count;
    const entry = slotted ? selection.count : 0;
    const lit = litProgram(renderer, selection.count);
    if (lit !== current) {
      gl.useProgram(lit.program);
      current = lit;
    }
    if (held[entry]!.count === NOT_THIS_FRAME) {
      uploadFrameUniforms(gl, lit, world);
      materials[entry]!.valid = false;
    }
    // A held count of NOT_THIS_FRAME matches no selection, so the first draw uploads its lights.
    if (!sameSelection(selection, held[entry]!)) {
      uploadSelectedLights(gl, lit, lightSetup, selection);
      copySelection(selection, held[entry]!);
    }
    uploadObjectTransform(gl, lit, world, eid);
    uploadObjectMaterial(gl, lit, world, eid, materials[entry]);
    drawMesh(gl, meshes[MeshRef.mesh[eid]!]!);
  }

  const emitterCount = visibleNearestFirst(world, world.queries.emissiveDrawables());
  stats.drawCalls += emitterCount;
  stats.objectsDrawn += emitterCount;
  if (emitterCount === 0) return;
  const emissive = programs.emissive;
  gl.useProgram(emissive.program);
  gl.uniformMatrix4fv(emissive.uniforms.view_projection, false, world.view.viewProjection);
  for (let i = 0; i < emitterCount; i++) {
    const eid = visible[i]!;
    gl.uniformMatrix4fv(emissive.uniforms.model, false, TransformationMatrix.model[eid]!);
    gl.uniform3fv(emissive.uniforms.emission, Emissive.color[eid]!);
    drawMesh(gl, meshes[MeshRef.mesh[eid]!]!);
  }
}
