// A game's renderer: its GL objects in the page's shared context (sharedContext.ts), the programs it
// uses (built there once for every game, never inside a frame), its uploaded meshes, and where its
// frames go: the shared drawing buffer, handed to the game's own canvas (showFrame), or an
// off-screen target for the test instruments.

import { MAX_LIGHT_COUNT } from '../lighting/limits.js';
import type { DepthMode } from './depth.js';
import { createFrameTarget, deleteFrameTarget, type FrameTarget } from './frameTarget.js';
import { buildProgram, type LinkedProgram, type ProgramInterface, type UniformName } from './program.js';
import { EMISSIVE_MIRRORED_SOURCE, litProgramSource } from './shaderSources.js';
import {
  ALL_FEATURES, FEATURE_SETS, hasLightSlotVariants, litVariant, litVariantIndex, type LitVariant, type MirrorRole,
} from './litVariant.js';
import { deleteMirrorPass, type MirrorPass } from './mirror.js';
import { deleteMesh, uploadGeometry, type GpuMesh } from './gpuMesh.js';
import type { MeshLibrary } from './geometry.js';
import { createSurfacePool, deleteSurfacePool, type SurfacePool } from './surfacePool.js';
import { createFrameBlock, deleteFrameBlock, type FrameBlock } from './frameBlock.js';
import { createInstanceStream, deleteInstanceStream, type InstanceStream } from './instanceStream.js';
import { createLightSets, deleteLightSets, type LightSets } from './lightSets.js';
import type { RenderTarget } from './renderTarget.js';
import type { FragmentPrecision, LightingMode, ReflectedObjects, ReflectionResolution } from './options.js';
import { UNLIT_INTERFACE, type SharedContext, type UnlitPrograms } from './sharedContext.js';

export interface Renderer {
  /** The shared context's. */
  readonly gl: WebGL2RenderingContext;
  readonly shared: SharedContext;
  /** The game's own canvas, which shows its frames: its size is the frame's. */
  readonly canvas: HTMLCanvasElement;
  /** How the canvas is given frames: whole, as bitmaps (from an OffscreenCanvas), or copied in. */
  readonly view: ImageBitmapRenderingContext | CanvasRenderingContext2D;
  /** Set while a frame is read back before it is shown (drawAndRead). */
  holdFrame: boolean;
  readonly programs: UnlitPrograms;
  /**
   * The lit programs built so far in the shared context, by litVariantIndex. The starting quality's
   * variant is built at start-up, another when a quality first asks for it (useLitVariant), never
   * in a frame. A variant with light slots is built whole: every count from 0 to MAX_LIGHT_COUNT.
   */
  readonly litPrograms: readonly (LinkedProgram | undefined)[];
  /** Which lit variant the draw systems use (set through useLitVariant, which builds it first). */
  readonly lighting: LightingMode;
  readonly precision: FragmentPrecision;
  /**
   * The lit programs of that variant by the terms a draw needs (litVariant.ts, FEATURE_*) and
   * the number of lights it evaluates (0 to MAX_LIGHT_COUNT), looked up per draw without building
   * a key. A feature set not built for this scene holds the full programs, which are right for
   * every draw; the seed's split is the same program everywhere.
   */
  readonly litByFeatures: readonly (readonly LinkedProgram[])[];
  /** Whether programs were built since the last frame, which then draws with each once (warmUp.ts). */
  warmUpPending: boolean;
  /** The feature sets the current scene can use (useSceneFeatures), built with every lit variant. */
  readonly sceneFeatures: readonly number[];
  /** Lights each object evaluates at most, and the contribution below which one is skipped (lightSelection.ts). */
  lightBudget: number;
  lightCutoff: number;
  /** How many pixels a sphere's mesh may fall inside the true sphere on screen (levelOfDetail.ts); 0 draws every mesh as it is. */
  lodPixelError: number;
  /**
   * The longest a triangle of a built-in plane or box face may be on screen, in pixels: larger
   * faces are tessellated to the screen each frame (surfaceTessellation.ts); 0 draws them as they are.
   */
  maxTrianglePixels: number;
  /** Planar reflections (options.ts): the mirror image's resolution, what it draws, and its distance cut-off. */
  readonly reflection: ReflectionResolution;
  reflectedObjects: ReflectedObjects;
  reflectionDistance: number;
  /** Whether the current scene has a reflective material (useSceneFeatures). */
  readonly sceneReflective: boolean;
  /**
   * The lit programs of the two mirror roles (litVariant.ts, MirrorRole) by light count, for the
   * variant in use: built only for a scene with a reflective material and reflections on, else empty.
   */
  readonly mirroredPrograms: readonly LinkedProgram[];
  readonly reflectivePrograms: readonly LinkedProgram[];
  /** The mirrored pass's image and buffers, made the first frame that draws a mirror. */
  mirror: MirrorPass | null;
  /** This frame's tessellated surfaces. */
  readonly surfaces: SurfacePool;
  /** Uploaded geometry, by index into `meshLibrary`. */
  readonly meshes: GpuMesh[];
  /** The library `meshes` was uploaded from (a new scene brings a new one). */
  meshLibrary: MeshLibrary | null;
  /** Where the draw systems render; null is the canvas. */
  target: RenderTarget | null;
  /**
   * Where a canvas frame whose clip range needs float depth is drawn, then copied into the shared
   * drawing buffer (depth.ts); made the first time one does.
   */
  frame: FrameTarget | null;
  /** Whether the frame being drawn goes through `frame` (set by Start3DDraw, read by Stop3DDraw). */
  floatDepth: boolean;
  readonly antialias: boolean;
  /** Reversed-Z or the standard fallback (depth.ts); the camera system projects to match. */
  readonly depth: DepthMode;
  /**
   * Read gl.getError() at the end of every frame and throw on any error. It waits for the GPU, so
   * it is on in deterministic (test) mode and off for play.
   */
  checkErrors: boolean;
  /** The instanced draws' GPU data: per-object records, the frame's light sets, the Frame block. */
  readonly instances: InstanceStream;
  readonly lightSets: LightSets;
  readonly frameBlock: FrameBlock;
  /** What the last frame drew: filled by the render system, read by the benchmarks and tests. */
  readonly frameStats: FrameStats;
}

export interface FrameStats {
  /** draw calls, lit and emissive */
  drawCalls: number;
  /** objects drawn (after culling), lit and emissive */
  objectsDrawn: number;
  /** lights evaluated, summed over the lit objects drawn (each object's selected lights) */
  lightsEvaluated: number;
  /** objects drawn tessellated to the screen (surfaceTessellation.ts), their vertices, and those spaced wider to fit MAX_SURFACE_VERTICES */
  tessellatedObjects: number;
  tessellatedVertices: number;
  coarsenedObjects: number;
  /** Of the draw calls and objects above, those of the mirrored pass (0 when no mirror was drawn). */
  mirroredDrawCalls: number;
  mirroredObjects: number;
}

export interface RendererOptions {
  /** Multisampling; off for test frames, so every pixel is one sample the reference can match. */
  antialias: boolean;
  checkErrors: boolean;
  /** Default 'split', the seed's. */
  lighting?: LightingMode;
  /** Default 'highp'. */
  precision?: FragmentPrecision;
  /** Default 'full'. */
  reflection?: ReflectionResolution;
}

/** The seed's nine uniforms, the three matrices, ambient, and light_index (the per-object selection). */
const LIT_UNIFORMS = [
  'model', 'normal_matrix', 'view_projection', 'light_position', 'light_count', 'light_index', 'camera_position',
  'diffuse', 'specular', 'ambient', 'shininess', 'light_color', 'light_attenuation', 'global_ambient',
] as const satisfies readonly UniformName[];

/**
 * The instanced variants (one per light count) read no plain uniform: the object's matrices and
 * material come from its record in the Instances block, the camera and ambient from the Frame
 * block, the lights from the Lights block (none with no slot).
 */
const SLOT_INTERFACE: ProgramInterface = { uniforms: [], blocks: ['Frame', 'Instances', 'Lights'] };

/** The uniforms and blocks a lit program must expose: all of them are set every frame or every draw. */
export function requiredInterface(variant: LitVariant): ProgramInterface {
  if (!hasLightSlotVariants(variant.lighting)) return { uniforms: LIT_UNIFORMS, blocks: [] };
  return variant.slots === 0 ? UNLIT_INTERFACE : SLOT_INTERFACE;
}

/** The game's canvas as a picture, opaque as the frames are: given bitmaps where the shared canvas makes them. */
function viewOf(canvas: HTMLCanvasElement, shared: SharedContext): ImageBitmapRenderingContext | CanvasRenderingContext2D {
  const view = 'transferToImageBitmap' in shared.canvas ? canvas.getContext('bitmaprenderer', { alpha: false }) : canvas.getContext('2d', { alpha: false });
  if (!view) throw new Error('the game\'s canvas would not give a context to show its frames in (it has another context?)');
  return view;
}

/** A renderer for the game whose frames `canvas` shows, in the page's shared context (sharedContext.ts). */
export function createRenderer(canvas: HTMLCanvasElement, shared: SharedContext, options: RendererOptions): Renderer {
  const { gl } = shared;
  const renderer: Renderer = {
    gl, shared, canvas, view: viewOf(canvas, shared), holdFrame: false, programs: shared.programs, litPrograms: shared.litPrograms,
    lighting: 'split', precision: 'highp', litByFeatures: [], sceneFeatures: [], warmUpPending: true, lightBudget: MAX_LIGHT_COUNT, lightCutoff: 0, lodPixelError: 0, maxTrianglePixels: 0,
    reflection: options.reflection ?? 'full', reflectedObjects: 'all', reflectionDistance: Infinity, sceneReflective: false, mirroredPrograms: [], reflectivePrograms: [], mirror: null,
    surfaces: createSurfacePool(),
    meshes: [], meshLibrary: null, target: null, frame: null, floatDepth: false, antialias: options.antialias,
    depth: shared.depth, checkErrors: options.checkErrors,
    instances: createInstanceStream(gl), lightSets: createLightSets(gl), frameBlock: createFrameBlock(gl),
    frameStats: { drawCalls: 0, objectsDrawn: 0, lightsEvaluated: 0, tessellatedObjects: 0, tessellatedVertices: 0, coarsenedObjects: 0, mirroredDrawCalls: 0, mirroredObjects: 0 },
  };
  try {
    useLitVariant(renderer, options.lighting ?? 'split', options.precision ?? 'highp', renderer.reflection);
  } catch (error) {
    destroyRenderer(renderer);
    throw error;
  }
  return renderer;
}

/** Builds the variants the shared context lacks; all or nothing (a variant missing one light count could not draw every object). */
function buildPrograms(renderer: Renderer, variants: readonly LitVariant[]): void {
  const programs = renderer.litPrograms as (LinkedProgram | undefined)[];
  const built: number[] = [];
  try {
    for (const variant of variants) {
      const index = litVariantIndex(variant);
      if (programs[index]) continue;
      programs[index] = buildProgram(renderer.gl, litProgramSource(variant), requiredInterface(variant));
      built.push(index);
    }
  } catch (error) {
    for (const index of built) {
      renderer.gl.deleteProgram(programs[index]!.program);
      programs[index] = undefined;
    }
    throw error;
  }
}

/** A lit variant's programs with a feature set (and mirror role): one per light count, or the split's one. */
function variantsOf(lighting: LightingMode, precision: FragmentPrecision, features: number, mirror: MirrorRole = 'none'): LitVariant[] {
  if (!hasLightSlotVariants(lighting)) return [litVariant(lighting, precision, MAX_LIGHT_COUNT, ALL_FEATURES, mirror)];
  return Array.from({ length: MAX_LIGHT_COUNT + 1 }, (_, slots) => litVariant(lighting, precision, slots, features, mirror));
}

/** A mirror role's programs by light count (the split's one at every count). */
function mirrorTable(renderer: Renderer, lighting: LightingMode, precision: FragmentPrecision, mirror: MirrorRole): LinkedProgram[] {
  const variants = variantsOf(lighting, precision, ALL_FEATURES, mirror);
  return Array.from({ length: MAX_LIGHT_COUNT + 1 }, (_, slots) => renderer.litPrograms[litVariantIndex(variants[Math.min(slots, variants.length - 1)]!)]!);
}

/** The emitters' mirrored program, built once for the shared context. */
function buildEmissiveMirrored(renderer: Renderer): void {
  renderer.shared.emissiveMirrored ??= buildProgram(renderer.gl, EMISSIVE_MIRRORED_SOURCE, UNLIT_INTERFACE);
}

/**
 * Builds a lit variant (its full programs and those of the scene's feature sets) and makes it the
 * one the draw systems use. Called at start-up, by setQuality (behind the game's menus) and when a
 * scene loads, never by a frame. A variant that fails to build throws and leaves the current one in use.
 */
function useVariant(
  renderer: Renderer, lighting: LightingMode, precision: FragmentPrecision, sceneFeatures: readonly number[], reflective: boolean, reflection: ReflectionResolution,
): void {
  const slotted = hasLightSlotVariants(lighting);
  const featureSets = slotted ? [ALL_FEATURES, ...sceneFeatures.filter((features) => features !== ALL_FEATURES)] : [ALL_FEATURES];
  // "Model only what a scene requires": the mirror's programs only for a scene that reflects, with reflections on.
  const mirrors = reflective && reflection !== 'off';
  const mirrorVariants = mirrors ? [...variantsOf(lighting, precision, ALL_FEATURES, 'mirrored'), ...variantsOf(lighting, precision, ALL_FEATURES, 'reflective')] : [];
  buildPrograms(renderer, [...featureSets.flatMap((features) => variantsOf(lighting, precision, features)), ...mirrorVariants]);
  if (mirrors) buildEmissiveMirrored(renderer);
  const table = (features: number): LinkedProgram[] => {
    const variants = variantsOf(lighting, precision, featureSets.includes(features) ? features : ALL_FEATURES);
    return Array.from({ length: MAX_LIGHT_COUNT + 1 }, (_, slots) => renderer.litPrograms[litVariantIndex(variants[Math.min(slots, variants.length - 1)]!)]!);
  };
  const litByFeatures = Array.from({ length: FEATURE_SETS }, (_, features) => table(features));
  const mirroredPrograms = mirrors ? mirrorTable(renderer, lighting, precision, 'mirrored') : [];
  const reflectivePrograms = mirrors ? mirrorTable(renderer, lighting, precision, 'reflective') : [];
  Object.assign(renderer, {
    lighting, precision, litByFeatures, sceneFeatures: [...sceneFeatures], sceneReflective: reflective, reflection, mirroredPrograms, reflectivePrograms, warmUpPending: true,
  });
}

/**
 * Makes a lit variant (and a reflection resolution) the one the draw systems use, building it (with
 * the scene's feature sets, and its mirror programs if the scene reflects) first if needed.
 */
export function useLitVariant(renderer: Renderer, lighting: LightingMode, precision: FragmentPrecision, reflection: ReflectionResolution = renderer.reflection): void {
  useVariant(renderer, lighting, precision, renderer.sceneFeatures, renderer.sceneReflective, reflection);
}

/**
 * A scene has loaded that can use these feature sets (sceneFeatures.ts), and has a reflective
 * material or not: builds their programs now, so that no light switched, added or removed while it
 * plays links one.
 */
export function useSceneFeatures(renderer: Renderer, featureSets: readonly number[], reflective = false): void {
  useVariant(renderer, renderer.lighting, renderer.precision, featureSets, reflective, renderer.reflection);
}

/**
 * The lit program for the renderer's lighting mode and precision that evaluates `slots` lights with
 * the terms `features` says (the full one where that set is not built); for the seed's split, its
 * one program whatever the count.
 */
export function litProgram(renderer: Renderer, slots: number, features: number = ALL_FEATURES): LinkedProgram {
  return renderer.litByFeatures[features]![slots]!;
}

/** Uploads geometry added to the library since the last call (normally only at scene start). */
export function syncMeshes(renderer: Renderer, library: MeshLibrary): void {
  if (renderer.meshLibrary !== library) {
    deleteMeshes(renderer);
    renderer.meshLibrary = library;
  }
  for (let id = renderer.meshes.length; id < library.geometries.length; id++) {
    renderer.meshes.push(uploadGeometry(renderer.gl, library.geometries[id]!));
  }
}

/** Width and height of what the draw systems render into: the target, or the game's canvas. */
export function targetWidth(renderer: Renderer): number {
  return renderer.target ? renderer.target.width : renderer.canvas.width;
}

export function targetHeight(renderer: Renderer): number {
  return renderer.target ? renderer.target.height : renderer.canvas.height;
}

/** Gives the frame just drawn in the shared drawing buffer to the game's canvas, before another game draws there. */
export function showFrame(renderer: Renderer): void {
  const { view, shared } = renderer;
  // Lost, but not yet told (the event comes later): GL drew nothing, and a transfer would throw.
  if (renderer.gl.isContextLost()) return;
  if ('transferFromImageBitmap' in view) view.transferFromImageBitmap((shared.canvas as OffscreenCanvas).transferToImageBitmap());
  else view.drawImage(shared.canvas, 0, 0);
}

/**
 * Draws a frame for the canvas with `draw` and reads it with `read` while the shared drawing buffer
 * still holds it, then shows it (a bitmap handed over leaves the buffer blank). A draw that throws
 * shows nothing.
 */
export function drawAndRead<T>(renderer: Renderer, draw: () => void, read: () => T): T {
  const target = renderer.target;
  renderer.target = null; // the canvas, whatever an instrument had bound
  renderer.holdFrame = true;
  try {
    draw();
    const result = read();
    showFrame(renderer);
    return result;
  } finally {
    renderer.holdFrame = false;
    renderer.target = target;
  }
}

function deleteMeshes(renderer: Renderer): void {
  for (const mesh of renderer.meshes) deleteMesh(renderer.gl, mesh);
  renderer.meshes.length = 0;
}

/** Deletes the game's own GL objects; the programs are the shared context's, kept for the other games. */
export function destroyRenderer(renderer: Renderer): void {
  const { gl } = renderer;
  deleteMeshes(renderer);
  deleteSurfacePool(gl, renderer.surfaces);
  deleteInstanceStream(gl, renderer.instances);
  deleteLightSets(gl, renderer.lightSets);
  deleteFrameBlock(gl, renderer.frameBlock);
  if (renderer.frame) deleteFrameTarget(gl, renderer.frame);
  if (renderer.mirror) deleteMirrorPass(gl, renderer.mirror);
}

/** Binds where the frame is drawn (the target, the float-depth frame buffer, or the shared drawing buffer) and its viewport. */
export function bindFrameDestination(renderer: Renderer): void {
  const { gl } = renderer;
  if (renderer.target) gl.bindFramebuffer(gl.FRAMEBUFFER, renderer.target.framebuffer);
  else if (renderer.floatDepth) gl.bindFramebuffer(gl.FRAMEBUFFER, frameTargetOf(renderer).framebuffer);
  else gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.viewport(0, 0, targetWidth(renderer), targetHeight(renderer));
}

/** The float-depth frame buffer, made on first use (the maze's and most clip ranges never need it). */
export function frameTargetOf(renderer: Renderer): FrameTarget {
  renderer.frame ??= createFrameTarget(renderer.gl, renderer.antialias);
  return renderer.frame;
}
