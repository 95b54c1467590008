// The instruments of deterministic mode: read back the frame, the float frame the shader really
// wrote, and the exact per-pixel inputs it shaded (surface probe), so tests can hold the GPU to the
// float64 reference. Pixel arrays are plain number arrays (they cross into Playwright), bottom row
// first as GL reads them.

import { redraw } from '../ecs/pipeline.js';
import type { GhostlightWorld } from '../ecs/world.js';
import { SCENE_LIGHT_LIMIT } from '../lighting/limits.js';
import type { ReferenceLight, ReferenceMaterial, Vec3 } from '../lighting/model.js';
import { drainGlErrors } from '../render/context.js';
import { depthFormatFor } from '../render/depth.js';
import { uploadFrameUniforms, uploadObjectTransform, uploadSelectedLights } from '../render/drawUniforms.js';
import { boundingSphere } from '../render/boundingSphere.js';
import { createLightSelection, selectLights } from '../render/lightSelection.js';
import { drawMesh } from '../render/gpuMesh.js';
import { drawnMesh, libraryMesh } from '../render/levelOfDetail.js';
import { beginSurfaces, drawnModel, gpuMeshOf } from '../render/surfaceTessellation.js';
import { buildProgram, type LinkedProgram } from '../render/program.js';
import { drawAndRead, targetHeight, targetWidth, type Renderer } from '../render/renderer.js';
import { createFloatTarget, deleteTarget, readFloatAttachment, type RenderTarget } from '../render/renderTarget.js';
import { PROBE_BACKGROUND, PROBE_KIND } from './probeLabels.js';
import { SURFACE_PROBE_INTERFACE, SURFACE_PROBE_SOURCE } from './surfaceProbe.js';

export { PROBE_BACKGROUND, PROBE_KIND };

export interface PixelReadback {
  width: number;
  height: number;
  /** Four numbers per pixel, bottom row first. */
  rgba: number[];
}

export interface SurfaceProbeReadback {
  width: number;
  height: number;
  /** Per pixel: the interpolated to_camera (x, y, z) and the entity drawn there (or PROBE_BACKGROUND). */
  toCameraAndEntity: number[];
  /** Per pixel: the interpolated normal (x, y, z), not renormalised, and the PROBE_KIND. */
  normal: number[];
  /** Per uploaded light slot, per pixel: the interpolated to_light (x, y, z) and 1. */
  toLight: number[][];
}

/** What the lit program was given this frame, as float32 values, for the reference to shade. */
export interface ShadingInputsReadback {
  camera: Vec3;
  globalAmbient: Vec3;
  lights: ReferenceLight[];
  materials: Record<number, ReferenceMaterial>;
  names: Record<number, string>;
  /** Each emitter's colour (drawn unlit). */
  emissive: Record<number, Vec3>;
  /** The colour of pixels nothing is drawn on. */
  clearColor: Vec3;
  /** Each lit entity's Transformation: position, rotation (quaternion x, y, z, w) and scale. */
  transformations: Record<number, { position: Vec3; rotation: [number, number, number, number]; scale: Vec3 }>;
  /** Each emitter's Transformation, as for the lit ones (a reference casting rays needs their bodies too). */
  emitterTransformations: Record<number, { position: Vec3; rotation: [number, number, number, number]; scale: Vec3 }>;
  droppedLights: number;
  /**
   * Per lit entity, the `lights` (by index) it evaluates this frame: at most MAX_LIGHT_COUNT of
   * them, chosen as the render system chooses (render/lightSelection.ts, at its bounding sphere,
   * with the quality's light budget and cut-off).
   */
  selections: Record<number, number[]>;
  /** The name of the mesh each drawable is drawn with this frame (a coarser level of a sphere small on screen). */
  drawnMeshes: Record<number, string>;
}

export interface Instruments {
  readFrame(): PixelReadback;
  readFloatFrame(): PixelReadback;
  probeSurface(): SurfaceProbeReadback;
  shadingInputs(): ShadingInputsReadback;
  /**
   * Fills every LightSetup slot past light_count with a blinding light (or, with `nan`, NaN
   * values) until the next frame, to show the shaders never read them.
   */
  poisonUnusedLightSlots(nan?: boolean): number;
  /** GL errors queued since the last call. */
  glErrors(): string[];
}

// One per context, keyed weakly by its unlit programs, which a restored or new context replaces:
// the probe goes with the context it was built in.
const probePrograms = new WeakMap<object, LinkedProgram>();

function requireRenderer(world: GhostlightWorld): Renderer {
  if (!world.renderer) throw new Error('instruments need a world with a renderer');
  return world.renderer;
}

function vec3Of(values: ArrayLike<number>, offset = 0): Vec3 {
  return [values[offset]!, values[offset + 1]!, values[offset + 2]!];
}

function withTarget<T>(world: GhostlightWorld, renderer: Renderer, colorCount: number, use: (target: RenderTarget) => T): T {
  const { gl } = renderer;
  // Depth tested as the canvas's frame tests it, so the probe sees the surfaces the frame shows.
  const depthFormat = depthFormatFor(gl, world.view.near, world.view.far);
  const target = createFloatTarget(gl, targetWidth(renderer), targetHeight(renderer), colorCount, depthFormat);
  const previous = renderer.target;
  renderer.target = target;
  try {
    return use(target);
  } finally {
    renderer.target = previous;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    deleteTarget(gl, target);
  }
}

const probeSelection = createLightSelection();
const selection = createLightSelection();

function drawProbePass(world: GhostlightWorld, renderer: Renderer, probe: LinkedProgram, target: RenderTarget, slot: number): void {
  const { gl } = renderer;
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  gl.viewport(0, 0, target.width, target.height);
  gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, PROBE_BACKGROUND]);
  gl.clearBufferfv(gl.COLOR, 1, [0, 0, 0, 0]);
  gl.clearBufferfv(gl.COLOR, 2, [0, 0, 0, 0]);
  gl.clearBufferfv(gl.DEPTH, 0, [renderer.depth.clearDepth]);
  gl.useProgram(probe.program);
  uploadFrameUniforms(gl, probe, world);
  // The probe pass draws every object (no culling): the pool starts again for it.
  beginSurfaces(world, renderer);
  // The pass's light alone, in slot 0: a scene may hold more lights than one draw can.
  probeSelection.count = slot >= 0 ? 1 : 0;
  probeSelection.indices[0] = Math.max(slot, 0);
  probeSelection.leading = slot === 0;
  uploadSelectedLights(gl, probe, world.lightSetup, probeSelection, world.view.cameraPosition);
  gl.uniform1i(probe.uniforms.probe_slot, slot >= 0 ? 0 : -1);
  const { MeshRef } = world.components;
  // Emitters are drawn too, so they hide what they hide in the real frame.
  for (const [entities, kind] of [
    [world.queries.litDrawables(), PROBE_KIND.lit],
    [world.queries.emissiveDrawables(), PROBE_KIND.emitter],
  ] as const) {
    gl.uniform1f(probe.uniforms.probe_kind, kind);
    for (const eid of entities) {
      const mesh = drawnMesh(world, renderer, eid);
      uploadObjectTransform(gl, probe, world, eid, drawnModel(world, renderer, eid, mesh));
      gl.uniform1f(probe.uniforms.probe_entity, eid);
      drawMesh(gl, gpuMeshOf(renderer, mesh));
    }
  }
  gl.bindVertexArray(null);
  const errors = drainGlErrors(gl);
  if (errors.length > 0) throw new Error(`surface probe: WebGL reported ${errors.join(', ')}`);
}

export function createInstruments(currentWorld: () => GhostlightWorld): Instruments {
  return {
    readFrame() {
      const world = currentWorld();
      const renderer = requireRenderer(world);
      const { gl } = renderer;
      return drawAndRead(renderer, () => redraw(world), () => {
        const width = targetWidth(renderer);
        const height = targetHeight(renderer);
        const pixels = new Uint8Array(width * height * 4);
        gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
        return { width, height, rgba: Array.from(pixels) };
      });
    },

    readFloatFrame() {
      const world = currentWorld();
      const renderer = requireRenderer(world);
      return withTarget(world, renderer, 1, (target) => {
        redraw(world);
        return { width: target.width, height: target.height, rgba: Array.from(readFloatAttachment(renderer.gl, target, 0)) };
      });
    },

    probeSurface() {
      const world = currentWorld();
      const renderer = requireRenderer(world);
      const { gl } = renderer;
      let program = probePrograms.get(renderer.programs);
      if (!program) {
        // Built on first use: only tests ever probe.
        program = buildProgram(gl, SURFACE_PROBE_SOURCE, SURFACE_PROBE_INTERFACE);
        probePrograms.set(renderer.programs, program);
      }
      const probe = program;
      const slots = world.lightSetup.count;
      return withTarget(world, renderer, 3, (target) => {
        const result: SurfaceProbeReadback = { width: target.width, height: target.height, toCameraAndEntity: [], normal: [], toLight: [] };
        // One pass per light slot (one pass even with none): a pass reads back one to_light.
        for (let slot = 0; slot < Math.max(slots, 1); slot++) {
          drawProbePass(world, renderer, probe, target, slot < slots ? slot : -1);
          if (slot === 0) {
            result.toCameraAndEntity = Array.from(readFloatAttachment(gl, target, 0));
            result.normal = Array.from(readFloatAttachment(gl, target, 1));
          }
          if (slot < slots) result.toLight.push(Array.from(readFloatAttachment(gl, target, 2)));
        }
        return result;
      });
    },

    shadingInputs() {
      const world = currentWorld();
      const setup = world.lightSetup;
      const { ObjectMaterial, Name, Transformation, Emissive } = world.components;
      const lights: ReferenceLight[] = [];
      for (let i = 0; i < setup.count; i++) {
        lights.push({
          position: vec3Of(setup.position, i * 3),
          color: vec3Of(setup.color, i * 3),
          attenuation: vec3Of(setup.attenuation, i * 3),
        });
      }
      const materials: Record<number, ReferenceMaterial> = {};
      const names: Record<number, string> = {};
      const transformations: ShadingInputsReadback['transformations'] = {};
      const selections: Record<number, number[]> = {};
      const drawnMeshes: Record<number, string> = {};
      const transformationOf = (eid: number): ShadingInputsReadback['transformations'][number] => {
        const rotation = Transformation.rotation[eid]!;
        return { position: vec3Of(Transformation.position[eid]!), rotation: [rotation[0]!, rotation[1]!, rotation[2]!, rotation[3]!], scale: vec3Of(Transformation.scale[eid]!) };
      };
      const meshName = (eid: number): string => world.meshes.geometries[renderer ? libraryMesh(world, renderer, eid) : world.components.MeshRef.mesh[eid]!]?.name ?? '';
      const renderer = world.renderer;
      const centre = [0, 0, 0];
      for (const eid of world.queries.litDrawables()) {
        if (renderer) {
          const radius = boundingSphere(world, eid, centre);
          selectLights(setup, centre, radius, renderer.lightBudget, renderer.lightCutoff, selection);
          selections[eid] = Array.from(selection.indices.subarray(0, selection.count));
        } else {
          selections[eid] = lights.map((_, index) => index);
        }
        transformations[eid] = transformationOf(eid);
        materials[eid] = {
          diffuse: vec3Of(ObjectMaterial.diffuse[eid]!),
          specular: vec3Of(ObjectMaterial.specular[eid]!),
          ambient: vec3Of(ObjectMaterial.ambient[eid]!),
          shininess: ObjectMaterial.shininess[eid]!,
          reflectance: ObjectMaterial.reflectance[eid]!,
        };
        names[eid] = Name[eid] ?? '';
        drawnMeshes[eid] = meshName(eid);
      }
      const emissive: Record<number, Vec3> = {};
      const emitterTransformations: ShadingInputsReadback['emitterTransformations'] = {};
      for (const eid of world.queries.emissiveDrawables()) {
        emissive[eid] = vec3Of(Emissive.color[eid]!);
        emitterTransformations[eid] = transformationOf(eid);
        names[eid] = Name[eid] ?? '';
        drawnMeshes[eid] = meshName(eid);
      }
      return {
        camera: vec3Of(world.view.cameraPosition),
        emissive,
        clearColor: vec3Of(world.clearColor),
        globalAmbient: vec3Of(world.globalAmbient),
        lights,
        materials,
        names,
        transformations,
        emitterTransformations,
        droppedLights: setup.dropped,
        selections,
        drawnMeshes,
      };
    },

    poisonUnusedLightSlots(nan = false) {
      const setup = currentWorld().lightSetup;
      const camera = currentWorld().view.cameraPosition;
      for (let slot = setup.count; slot < SCENE_LIGHT_LIMIT; slot++) {
        for (let k = 0; k < 3; k++) {
          setup.position[slot * 3 + k] = nan ? Number.NaN : camera[k]!;
          setup.color[slot * 3 + k] = nan ? Number.NaN : 1000;
          setup.attenuation[slot * 3 + k] = nan ? Number.NaN : k === 2 ? 1 : 0;
        }
      }
      return SCENE_LIGHT_LIMIT - setup.count;
    },

    glErrors() {
      return drainGlErrors(requireRenderer(currentWorld()).gl);
    },
  };
}
