// Render: every lit object the camera can see, then every visible emitter unlit. Objects wholly
// outside the view frustum are skipped, and objects are drawn near to far, so the depth test
// rejects hidden fragments before they are shaded. Each is drawn with its mesh, or with a coarser
// level of it when it is small on screen (render/levelOfDetail.ts).
//
// Each object is lit by the lights that reach it most strongly (at most MAX_LIGHT_COUNT of the
// scene's; render/lightSelection.ts). The variants with a program per light count draw batches:
// objects with the same lights and the same mesh are one batch, drawn as copies of the mesh in one
// call per INSTANCES_PER_DRAW objects (render/gpuMesh.ts), their matrices and materials records of
// a uniform buffer (render/instanceStream.ts: uploaded only where they changed), their lights one
// range of another (render/lightSets.ts), the camera and ambient the Frame block; each uploaded
// once per frame. The seed's split keeps the seed's way: one draw per object, its uniforms set per
// draw (and its lights only when they differ from what the program holds).

import { boundingSphere } from '../../render/boundingSphere.js';
import { addToBatch, createDrawBatches, layOutBatches, placeInBatch, resetDrawBatches, type DrawBatches } from '../../render/drawBatches.js';
import { createMaterialCache, uploadFrameUniforms, uploadObjectMaterial, uploadObjectTransform, uploadSelectedLights } from '../../render/drawUniforms.js';
import { uploadFrameBlock } from '../../render/frameBlock.js';
import { createFrustumPlanes, setFrustumPlanes, sphereOutsideFrustum } from '../../render/frustum.js';
import { INSTANCES_PER_DRAW } from '../../render/bindings.js';
import { drawMesh, drawMeshCopies, reserveCopies } from '../../render/gpuMesh.js';
import { drawnMesh } from '../../render/levelOfDetail.js';
import { beginSurfaces, drawnModel, gpuMeshOf } from '../../render/surfaceTessellation.js';
import { bindInstanceRange, reserveInstances, uploadInstances, writeEmitterInstance, writeLitInstance } from '../../render/instanceStream.js';
import { copySelection, createLightSelection, sameSelection, selectLights } from '../../render/lightSelection.js';
import { bindLightSet, lightSetOf, resetLightSets, uploadLightSets } from '../../render/lightSets.js';
import { featureSets, isUnattenuated, materialFeatures } from '../../render/sceneFeatures.js';
import { warmUpPrograms } from '../../render/warmUp.js';
import type { LinkedProgram } from '../../render/program.js';
import { litProgram, type Renderer } from '../../render/renderer.js';
import { hasLightSlotVariants } from '../../render/litVariant.js';
import type { GhostlightWorld } from '../world.js';

/** The shader feature sets the world's scene can use (render/sceneFeatures.ts), for useSceneFeatures. */
export function sceneFeatureSets(world: GhostlightWorld): number[] {
  const { ObjectMaterial, Light } = world.components;
  let diffuseOnly = false;
  for (const eid of world.queries.litDrawables()) if (materialFeatures(ObjectMaterial.specular[eid]!) === 0) diffuseOnly = true;
  let unattenuated = false;
  for (const eid of world.queries.lights()) if (isUnattenuated(Light.attenuation[eid]!)) unattenuated = true;
  return featureSets(diffuseOnly, unattenuated);
}

// Scratch, grown as needed and reused, so a frame allocates nothing but a sort's view.
const selection = createLightSelection();
const litBatches = createDrawBatches();
const emitterBatches = createDrawBatches();
const centre = new Float64Array(3);
const planes = createFrustumPlanes();
let visible = new Int32Array(64);
/** Per visible object, the mesh it is drawn with this frame (levelOfDetail.ts). */
let drawnOf = new Int32Array(64);
let depthOf = new Float64Array(64);

/** The drawables the camera can see, nearest first; their count (the entities are in `visible`). */
function visibleNearestFirst(world: GhostlightWorld, drawables: readonly number[]): number {
  const camera = world.view.cameraPosition;
  let count = 0;
  for (const eid of drawables) {
    const radius = boundingSphere(world, eid, centre);
    // The planes are the camera-relative view-projection's: the centre goes in relative too.
    const x = centre[0]! - camera[0]!;
    const y = centre[1]! - camera[1]!;
    const z = centre[2]! - camera[2]!;
    if (sphereOutsideFrustum(planes, x, y, z, radius)) continue;
    if (count === visible.length) {
      visible = grow(visible, new Int32Array(count * 2));
      drawnOf = new Int32Array(count * 2);
    }
    if (eid >= depthOf.length) depthOf = grow(depthOf, new Float64Array(Math.max(eid + 1, depthOf.length * 2)));
    visible[count++] = eid;
    depthOf[eid] = x * x + y * y + z * z;
  }
  visible.subarray(0, count).sort(byDepth);
  return count;
}

const byDepth = (a: number, b: number): number => depthOf[a]! - depthOf[b]! || a - b;

function grow<T extends Int32Array | Float64Array>(from: T, to: T): T {
  to.set(from);
  return to;
}

/** The visible lit objects into batches by light set and mesh, their records from instance 0; the instances used. */
function batchLitObjects(world: GhostlightWorld, renderer: Renderer): number {
  const { lightSets, instances } = renderer;
  const count = visibleNearestFirst(world, world.queries.litDrawables());
  resetLightSets(lightSets);
  resetDrawBatches(litBatches);
  for (let i = 0; i < count; i++) {
    const eid = visible[i]!;
    // The same sphere culling judged it by (recomputed: a few reads, cheaper than keeping it per entity).
    const radius = boundingSphere(world, eid, centre);
    selectLights(world.lightSetup, centre, radius, renderer.lightBudget, renderer.lightCutoff, selection);
    renderer.frameStats.lightsEvaluated += selection.count;
    const lightSet = lightSetOf(lightSets, selection, world.lightSetup, world.view.cameraPosition);
    drawnOf[i] = drawnMesh(world, renderer, eid);
    addToBatch(litBatches, lightSet, drawnOf[i]!, materialFeatures(world.components.ObjectMaterial.specular[eid]!) | lightSets.features[lightSet]!);
  }
  const end = layOutBatches(litBatches, 0);
  reserveInstances(instances, end);
  for (let i = 0; i < count; i++) {
    const eid = visible[i]!;
    writeLitInstance(instances, placeInBatch(litBatches, i), world, eid, drawnModel(world, renderer, eid, drawnOf[i]!));
  }
  return end;
}

/** The visible emitters into batches by mesh, their records from instance `base`; the instance after the last. */
function batchEmitters(world: GhostlightWorld, renderer: Renderer, base: number): number {
  const count = visibleNearestFirst(world, world.queries.emissiveDrawables());
  resetDrawBatches(emitterBatches);
  for (let i = 0; i < count; i++) {
    drawnOf[i] = drawnMesh(world, renderer, visible[i]!);
    addToBatch(emitterBatches, 0, drawnOf[i]!);
  }
  const end = layOutBatches(emitterBatches, base);
  reserveInstances(renderer.instances, end);
  for (let i = 0; i < count; i++) {
    const eid = visible[i]!;
    writeEmitterInstance(renderer.instances, placeInBatch(emitterBatches, i), world, eid, drawnModel(world, renderer, eid, drawnOf[i]!));
  }
  return end;
}

/** The batches' draw calls: lit ones with the program of their light count, or emitters' unlit. */
function drawBatches(renderer: Renderer, batches: DrawBatches, emitters: boolean): void {
  const { gl, instances, lightSets, frameStats } = renderer;
  let current: LinkedProgram | null = null;
  for (let batch = 0; batch < batches.count; batch++) {
    const lightSet = batches.lightSet[batch]!;
    const program = emitters ? renderer.programs.emissive : litProgram(renderer, lightSets.lightCount[lightSet]!, batches.features[batch]!);
    if (program !== current) {
      gl.useProgram(program.program);
      current = program;
    }
    if (!emitters) bindLightSet(gl, lightSets, lightSet);
    const mesh = gpuMeshOf(renderer, batches.mesh[batch]!);
    const first = batches.first[batch]!;
    const size = batches.size[batch]!;
    reserveCopies(gl, mesh, Math.min(size, INSTANCES_PER_DRAW));
    // A draw per run of as many objects as the mesh has copies (INSTANCES_PER_DRAW, or fewer for a big mesh).
    for (let start = 0; start < size; start += mesh.copies) {
      bindInstanceRange(gl, instances, first + start);
      drawMeshCopies(gl, mesh, Math.min(mesh.copies, size - start));
      frameStats.drawCalls++;
    }
    frameStats.objectsDrawn += size;
  }
}

// The lights and material the seed's split program holds this frame: count NOT_THIS_FRAME until
// its first draw.
const NOT_THIS_FRAME = -1;
const held = createLightSelection();
const heldMaterial = createMaterialCache();

/** The seed's way, for its split: each visible lit object a draw, its uniforms set for it. */
function drawLitPerObject(world: GhostlightWorld, renderer: Renderer): void {
  const { gl } = renderer;
  const count = visibleNearestFirst(world, world.queries.litDrawables());
  const lit = litProgram(renderer, 0);
  gl.useProgram(lit.program);
  uploadFrameUniforms(gl, lit, world);
  held.count = NOT_THIS_FRAME;
  heldMaterial.valid = false;
  for (let i = 0; i < count; i++) {
    const eid = visible[i]!;
    const radius = boundingSphere(world, eid, centre);
    selectLights(world.lightSetup, centre, radius, renderer.lightBudget, renderer.lightCutoff, selection);
    renderer.frameStats.lightsEvaluated += selection.count;
    // A held count of NOT_THIS_FRAME matches no selection, so the first draw uploads its lights.
    if (!sameSelection(selection, held)) {
      uploadSelectedLights(gl, lit, world.lightSetup, selection, world.view.cameraPosition);
      copySelection(selection, held);
    }
    const mesh = drawnMesh(world, renderer, eid);
    uploadObjectTransform(gl, lit, world, eid, drawnModel(world, renderer, eid, mesh));
    uploadObjectMaterial(gl, lit, world, eid, heldMaterial);
    drawMesh(gl, gpuMeshOf(renderer, mesh));
  }
  renderer.frameStats.drawCalls += count;
  renderer.frameStats.objectsDrawn += count;
}

export function renderSystem(world: GhostlightWorld): void {
  const renderer = world.renderer;
  if (!renderer) return;
  const { gl, instances, lightSets } = renderer;
  const stats = renderer.frameStats;
  stats.drawCalls = 0;
  stats.objectsDrawn = 0;
  stats.lightsEvaluated = 0;
  setFrustumPlanes(planes, world.view.viewProjection, renderer.depth.reversed);
  beginSurfaces(world, renderer);
  if (renderer.warmUpPending && renderer.meshes.length > 0) {
    warmUpPrograms(renderer, renderer.meshes[0]!);
    renderer.warmUpPending = false;
  }

  const instanced = hasLightSlotVariants(renderer.lighting);
  // Batches and records for every instanced draw first, then each buffer's one upload, then the draws.
  const litEnd = instanced ? batchLitObjects(world, renderer) : 0;
  if (!instanced) drawLitPerObject(world, renderer);
  batchEmitters(world, renderer, litEnd);
  uploadInstances(gl, instances);
  uploadFrameBlock(gl, renderer.frameBlock, world);
  if (instanced) {
    uploadLightSets(gl, lightSets);
    drawBatches(renderer, litBatches, false);
  }
  drawBatches(renderer, emitterBatches, true);
  gl.bindVertexArray(null);
  stats.tessellatedObjects = renderer.surfaces.used;
  stats.tessellatedVertices = renderer.surfaces.vertices;
  stats.coarsenedObjects = renderer.surfaces.coarsened;
}
