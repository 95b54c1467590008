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
//
// A scene with a reflective plane (render/mirror.ts) first draws the scene mirrored in the plane into
// the mirror image, with the same code and its own records, then the frame, where the plane blends
// that image in (lighting/model.ts's reflection blend).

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
import { bindFrameDestination, litProgram, targetHeight, targetWidth, type Renderer } from '../../render/renderer.js';
import { hasLightSlotVariants } from '../../render/litVariant.js';
import type { FrameInputs } from '../../render/frameInputs.js';
import type { InstanceStream } from '../../render/instanceStream.js';
import type { LightSets } from '../../render/lightSets.js';
import type { FrameBlock } from '../../render/frameBlock.js';
import { depthFormatFor } from '../../render/depth.js';
import { REFLECTION_SCALES } from '../../render/options.js';
import { createMirrorPass, mirrorView, planeDistance, samePlane, sizeMirrorImage, worldPlaneOf, type MirrorPass } from '../../render/mirror.js';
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

/** Whether the world's scene has a reflective material, for useSceneFeatures: only then are the mirror's programs built. */
export function sceneIsReflective(world: GhostlightWorld): boolean {
  const { reflectance } = world.components.ObjectMaterial;
  for (const eid of world.queries.litDrawables()) if ((reflectance[eid] ?? 0) > 0) return true;
  return false;
}

/** A batch of reflective planes: drawn with the reflective programs (every feature), whatever their material's features. */
const REFLECTIVE_BATCH = -1;

/** What one pass draws with and into: the main frame's buffers, or the mirrored pass's. */
interface Pass {
  frame: FrameInputs;
  instances: InstanceStream;
  lightSets: LightSets;
  frameBlock: FrameBlock;
  /** The mirror this pass draws the scene in (mirrored pass), or the mirror drawn this frame (main pass), or null. */
  mirror: MirrorPass | null;
  readonly mirrored: boolean;
}

// The two passes' descriptions, filled in each frame (no allocation in a frame).
const mainPass: Pass = { frame: null!, instances: null!, lightSets: null!, frameBlock: null!, mirror: null, mirrored: false };
const mirroredPass: Pass = { frame: null!, instances: null!, lightSets: null!, frameBlock: null!, mirror: null, mirrored: true };

function passOf(pass: Pass, frame: FrameInputs, buffers: { instances: InstanceStream; lightSets: LightSets; frameBlock: FrameBlock }, mirror: MirrorPass | null): Pass {
  pass.frame = frame;
  pass.instances = buffers.instances;
  pass.lightSets = buffers.lightSets;
  pass.frameBlock = buffers.frameBlock;
  pass.mirror = mirror;
  return pass;
}

// Scratch, grown as needed and reused, so a frame allocates nothing but a sort's view.
const selection = createLightSelection();
const litBatches = createDrawBatches();
const emitterBatches = createDrawBatches();
const centre = new Float64Array(3);
const objectPlane = new Float64Array(4);
const planes = createFrustumPlanes();
let visible = new Int32Array(64);
/** Per visible object, the mesh it is drawn with this frame (levelOfDetail.ts). */
let drawnOf = new Int32Array(64);
let depthOf = new Float64Array(64);

/** Whether object `eid` lies in the mirror's plane with a reflective material: it shows the mirror image. */
function isMirror(world: GhostlightWorld, eid: number, mirror: MirrorPass): boolean {
  return (world.components.ObjectMaterial.reflectance[eid] ?? 0) > 0 && worldPlaneOf(world, eid, objectPlane) && samePlane(objectPlane, mirror.plane);
}

/**
 * Whether the mirrored pass draws object `eid` (bounding sphere at `centre`, `radius`): not the
 * mirror itself, nothing wholly behind its plane, only light sources if asked, nothing past the
 * distance cut-off from the mirrored camera.
 */
function keptInMirror(world: GhostlightWorld, renderer: Renderer, mirror: MirrorPass, eid: number, emitter: boolean, radius: number): boolean {
  if (planeDistance(mirror.plane, centre[0]!, centre[1]!, centre[2]!) < -radius) return false;
  if (!emitter && isMirror(world, eid, mirror)) return false;
  if (renderer.reflectedObjects === 'light-sources' && !emitter && world.components.Light.color[eid] === undefined) return false;
  const camera = mirror.view.cameraPosition;
  const distance = Math.hypot(centre[0]! - camera[0]!, centre[1]! - camera[1]!, centre[2]! - camera[2]!) - radius;
  return !(distance > renderer.reflectionDistance);
}

/** The drawables the pass's camera can see, nearest first; their count (the entities are in `visible`). */
function visibleNearestFirst(world: GhostlightWorld, renderer: Renderer, pass: Pass, drawables: readonly number[], emitters: boolean): number {
  const camera = pass.frame.view.cameraPosition;
  const mirror = pass.mirrored ? pass.mirror : null;
  let count = 0;
  for (const eid of drawables) {
    const radius = boundingSphere(world, eid, centre);
    if (mirror && !keptInMirror(world, renderer, mirror, eid, emitters, radius)) continue;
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
function batchLitObjects(world: GhostlightWorld, renderer: Renderer, pass: Pass): number {
  const { lightSets, instances, frame } = pass;
  const count = visibleNearestFirst(world, renderer, pass, world.queries.litDrawables(), false);
  const mainMirror = pass.mirrored ? null : pass.mirror;
  resetLightSets(lightSets);
  resetDrawBatches(litBatches);
  for (let i = 0; i < count; i++) {
    const eid = visible[i]!;
    // The same sphere culling judged it by (recomputed: a few reads, cheaper than keeping it per entity).
    const radius = boundingSphere(world, eid, centre);
    selectLights(world.lightSetup, centre, radius, renderer.lightBudget, renderer.lightCutoff, selection);
    renderer.frameStats.lightsEvaluated += selection.count;
    const lightSet = lightSetOf(lightSets, selection, world.lightSetup, frame.view.cameraPosition);
    drawnOf[i] = drawnMesh(frame, renderer, eid);
    const features = mainMirror && isMirror(world, eid, mainMirror)
      ? REFLECTIVE_BATCH
      : materialFeatures(world.components.ObjectMaterial.specular[eid]!) | lightSets.features[lightSet]!;
    addToBatch(litBatches, lightSet, drawnOf[i]!, features);
  }
  const end = layOutBatches(litBatches, 0);
  reserveInstances(instances, end);
  for (let i = 0; i < count; i++) {
    const eid = visible[i]!;
    writeLitInstance(instances, placeInBatch(litBatches, i), frame, eid, drawnModel(frame, renderer, eid, drawnOf[i]!));
  }
  return end;
}

/** The visible emitters into batches by mesh, their records from instance `base`; the instance after the last. */
function batchEmitters(world: GhostlightWorld, renderer: Renderer, pass: Pass, base: number): number {
  const { frame } = pass;
  const count = visibleNearestFirst(world, renderer, pass, world.queries.emissiveDrawables(), true);
  resetDrawBatches(emitterBatches);
  for (let i = 0; i < count; i++) {
    drawnOf[i] = drawnMesh(frame, renderer, visible[i]!);
    addToBatch(emitterBatches, 0, drawnOf[i]!);
  }
  const end = layOutBatches(emitterBatches, base);
  reserveInstances(pass.instances, end);
  for (let i = 0; i < count; i++) {
    const eid = visible[i]!;
    writeEmitterInstance(pass.instances, placeInBatch(emitterBatches, i), frame, eid, drawnModel(frame, renderer, eid, drawnOf[i]!));
  }
  return end;
}

/** The program a batch draws with in this pass. */
function batchProgram(renderer: Renderer, pass: Pass, emitters: boolean, lightCount: number, features: number): LinkedProgram {
  if (emitters) return pass.mirrored ? renderer.shared.emissiveMirrored! : renderer.programs.emissive;
  if (pass.mirrored) return renderer.mirroredPrograms[lightCount]!;
  return features === REFLECTIVE_BATCH ? renderer.reflectivePrograms[lightCount]! : litProgram(renderer, lightCount, features);
}

/** A mirror program's own uniforms, set as it comes into use: the plane it cuts at, or how it reads the mirror image. */
function setMirrorUniforms(renderer: Renderer, pass: Pass, program: LinkedProgram): void {
  const { gl } = renderer;
  if (pass.mirrored) gl.uniform4fv(program.uniforms.mirror_plane, pass.mirror!.clipPlane);
  else if (program.uniforms.reflection_scale) gl.uniform2f(program.uniforms.reflection_scale, 1 / targetWidth(renderer), 1 / targetHeight(renderer));
}

/** The batches' draw calls: lit ones with the program of their light count, or emitters' unlit. */
function drawBatches(renderer: Renderer, pass: Pass, batches: DrawBatches, emitters: boolean): void {
  const { gl, frameStats } = renderer;
  const { instances, lightSets } = pass;
  let current: LinkedProgram | null = null;
  for (let batch = 0; batch < batches.count; batch++) {
    const lightSet = batches.lightSet[batch]!;
    const features = batches.features[batch]!;
    const program = batchProgram(renderer, pass, emitters, emitters ? 0 : lightSets.lightCount[lightSet]!, features);
    if (program !== current) {
      gl.useProgram(program.program);
      current = program;
      if (pass.mirror && (pass.mirrored || features === REFLECTIVE_BATCH)) setMirrorUniforms(renderer, pass, program);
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

/**
 * The seed's way, for its split: each visible lit object a draw, its uniforms set for it. In the
 * main pass the reflective planes come last, with the reflective program; the mirrored pass draws
 * every object with the mirrored one.
 */
function drawLitPerObject(world: GhostlightWorld, renderer: Renderer, pass: Pass): void {
  const count = visibleNearestFirst(world, renderer, pass, world.queries.litDrawables(), false);
  const mainMirror = pass.mirrored ? null : pass.mirror;
  const program = pass.mirrored ? renderer.mirroredPrograms[0]! : litProgram(renderer, 0);
  let mirrors = 0;
  beginPerObject(renderer, pass, program);
  for (let i = 0; i < count; i++) {
    const eid = visible[i]!;
    if (mainMirror && isMirror(world, eid, mainMirror)) {
      // Kept at the front of the list, in order, for the reflective program's turn.
      visible[mirrors++] = eid;
      continue;
    }
    drawOneObject(world, renderer, pass, program, eid);
  }
  if (mirrors > 0) {
    const reflective = renderer.reflectivePrograms[0]!;
    beginPerObject(renderer, pass, reflective);
    for (let i = 0; i < mirrors; i++) {
      const eid = visible[i]!;
      renderer.gl.uniform1f(reflective.uniforms.reflectance, world.components.ObjectMaterial.reflectance[eid]!);
      drawOneObject(world, renderer, pass, reflective, eid);
    }
  }
  renderer.frameStats.drawCalls += count;
  renderer.frameStats.objectsDrawn += count;
}

function beginPerObject(renderer: Renderer, pass: Pass, program: LinkedProgram): void {
  renderer.gl.useProgram(program.program);
  uploadFrameUniforms(renderer.gl, program, pass.frame);
  if (pass.mirror && (pass.mirrored || program.uniforms.reflection_scale)) setMirrorUniforms(renderer, pass, program);
  held.count = NOT_THIS_FRAME;
  heldMaterial.valid = false;
}

function drawOneObject(world: GhostlightWorld, renderer: Renderer, pass: Pass, program: LinkedProgram, eid: number): void {
  const { gl } = renderer;
  const { frame } = pass;
  const radius = boundingSphere(world, eid, centre);
  selectLights(world.lightSetup, centre, radius, renderer.lightBudget, renderer.lightCutoff, selection);
  renderer.frameStats.lightsEvaluated += selection.count;
  // A held count of NOT_THIS_FRAME matches no selection, so the first draw uploads its lights.
  if (!sameSelection(selection, held)) {
    uploadSelectedLights(gl, program, world.lightSetup, selection, frame.view.cameraPosition);
    copySelection(selection, held);
  }
  const mesh = drawnMesh(frame, renderer, eid);
  uploadObjectTransform(gl, program, frame, eid, drawnModel(frame, renderer, eid, mesh));
  uploadObjectMaterial(gl, program, frame, eid, heldMaterial);
  drawMesh(gl, gpuMeshOf(renderer, mesh));
}

/** One pass: the lit objects and the emitters, with the pass's camera and into what is bound. */
function drawPass(world: GhostlightWorld, renderer: Renderer, pass: Pass): void {
  const { gl } = renderer;
  setFrustumPlanes(planes, pass.frame.view.viewProjection, renderer.depth.reversed);
  beginSurfaces(pass.frame, renderer);
  const instanced = hasLightSlotVariants(renderer.lighting);
  // Batches and records for every instanced draw first, then each buffer's one upload, then the draws.
  const litEnd = instanced ? batchLitObjects(world, renderer, pass) : 0;
  if (!instanced) drawLitPerObject(world, renderer, pass);
  batchEmitters(world, renderer, pass, litEnd);
  uploadInstances(gl, pass.instances);
  uploadFrameBlock(gl, pass.frameBlock, pass.frame);
  if (instanced) {
    uploadLightSets(gl, pass.lightSets);
    drawBatches(renderer, pass, litBatches, false);
  }
  drawBatches(renderer, pass, emitterBatches, true);
  gl.bindVertexArray(null);
}

/**
 * This frame's mirror: the plane of the first reflective object in view, when reflections are on,
 * the scene has their programs and the camera is in front of the plane; else null (no pass, and
 * reflective planes draw as if their reflectance were 0).
 */
function mirrorOfFrame(world: GhostlightWorld, renderer: Renderer): MirrorPass | null {
  if (renderer.reflection === 'off' || renderer.mirroredPrograms.length === 0) return null;
  setFrustumPlanes(planes, world.view.viewProjection, renderer.depth.reversed);
  const camera = world.view.cameraPosition;
  const { reflectance } = world.components.ObjectMaterial;
  for (const eid of world.queries.litDrawables()) {
    if (!((reflectance[eid] ?? 0) > 0) || !worldPlaneOf(world, eid, objectPlane)) continue;
    const radius = boundingSphere(world, eid, centre);
    if (sphereOutsideFrustum(planes, centre[0]! - camera[0]!, centre[1]! - camera[1]!, centre[2]! - camera[2]!, radius)) continue;
    renderer.mirror ??= createMirrorPass(renderer.gl);
    const mirror = renderer.mirror;
    mirror.plane.set(objectPlane);
    return mirrorView(world.view, mirror) ? mirror : null;
  }
  return null;
}

/** The scene mirrored in the plane, into the mirror image at the reflection's resolution; leaves the frame's destination bound. */
function drawMirrorImage(world: GhostlightWorld, renderer: Renderer, mirror: MirrorPass): void {
  const { gl, frameStats } = renderer;
  const scale = REFLECTION_SCALES[renderer.reflection];
  const width = Math.max(1, Math.ceil(targetWidth(renderer) * scale));
  const height = Math.max(1, Math.ceil(targetHeight(renderer) * scale));
  sizeMirrorImage(gl, mirror, width, height, depthFormatFor(gl, world.view.near, world.view.far), scale < 1);
  gl.viewport(0, 0, width, height);
  const clear = world.clearColor;
  gl.clearColor(clear[0]!, clear[1]!, clear[2]!, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  const { frame } = mirror;
  frame.globalAmbient = world.globalAmbient;
  frame.meshes = world.meshes;
  frame.components = world.components;
  // The mirror turns every triangle over: the front faces are the clockwise ones here.
  gl.frontFace(gl.CW);
  drawPass(world, renderer, passOf(mirroredPass, frame, mirror, mirror));
  gl.frontFace(gl.CCW);
  frameStats.mirroredDrawCalls = frameStats.drawCalls;
  frameStats.mirroredObjects = frameStats.objectsDrawn;
  bindFrameDestination(renderer);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, mirror.texture);
}

export function renderSystem(world: GhostlightWorld): void {
  const renderer = world.renderer;
  if (!renderer) return;
  const { gl } = renderer;
  const stats = renderer.frameStats;
  stats.drawCalls = 0;
  stats.objectsDrawn = 0;
  stats.lightsEvaluated = 0;
  stats.mirroredDrawCalls = 0;
  stats.mirroredObjects = 0;
  if (renderer.warmUpPending && renderer.meshes.length > 0) {
    warmUpPrograms(renderer, renderer.meshes[0]!);
    renderer.warmUpPending = false;
  }
  const mirror = mirrorOfFrame(world, renderer);
  if (mirror) drawMirrorImage(world, renderer, mirror);
  drawPass(world, renderer, passOf(mainPass, world, renderer, mirror));
  // Unbound, so that next frame's mirrored pass draws into the image without it also being read.
  if (mirror) gl.bindTexture(gl.TEXTURE_2D, null);
  stats.tessellatedObjects = renderer.surfaces.used;
  stats.tessellatedVertices = renderer.surfaces.vertices;
  stats.coarsenedObjects = renderer.surfaces.coarsened;
}
