// The renderer resource: the GL context, the programs built so far (never inside a frame), the uploaded meshes,
// and where frames go (the canvas, or an off-screen target for the test instruments).

import { MAX_LIGHT_COUNT } from '../lighting/limits';
import { createContext } from './context';
import { buildProgram, type LinkedProgram, type UniformName } from './program';
import { litProgramName, PROGRAM_SOURCES, type LitProgramName } from './shaderSources';
import { deleteMesh, uploadGeometry, type GpuMesh } from './gpuMesh';
import type { MeshLibrary } from './geometry';
import type { RenderTarget } from './renderTarget';
import type { FragmentPrecision, LightingMode } from '../app/quality';

/**
 * The programs built so far. The seed's `lit`, the Gouraud `litPerVertex` and `emissive` are built
 * at start-up; another lit variant when a quality first asks for it (useLitVariant), never in a frame.
 */
export type RendererPrograms = { readonly emissive: LinkedProgram; readonly lit: LinkedProgram; readonly litPerVertex: LinkedProgram } & Partial<
  Record<LitProgramName, LinkedProgram>
>;

export interface Renderer {
  readonly gl: WebGL2RenderingContext;
  readonly canvas: HTMLCanvasElement;
  readonly programs: RendererPrograms;
  /** Which lit variant the draw systems use (set through useLitVariant, which builds it first). */
  readonly lighting: LightingMode;
  readonly precision: FragmentPrecision;
  /** Lights each object evaluates at most, and the contribution below which one is skipped (lightSelection.ts). */
  lightBudget: number;
  lightCutoff: number;
  /** Uploaded geometry, by index into `meshLibrary`. */
  readonly meshes: GpuMesh[];
  /** The library `meshes` was uploaded from (a new scene brings a new one). */
  meshLibrary: MeshLibrary | null;
  /** Where the draw systems render; null is the canvas. */
  target: RenderTarget | null;
  /**
   * Read gl.getError() at the end of every frame and throw on any error. It waits for the GPU, so
   * it is on in deterministic (test) mode and off for play.
   */
  checkErrors: boolean;
}

export interface RendererOptions {
  antialias: boolean;
  checkErrors: boolean;
  /** Default 'split', the seed's. */
  lighting?: LightingMode;
  /** Default 'highp'. */
  precision?: FragmentPrecision;
}

const LIT_UNIFORMS = [
  'model', 'normal_matrix', 'view_projection', 'light_position', 'light_count', 'light_index', 'camera_position',
  'diffuse', 'specular', 'ambient', 'shininess', 'light_color', 'light_attenuation', 'global_ambient',
] as const satisfies readonly UniformName[];

/** The uniforms each program must expose: all of them are set every frame or every draw. */
export const REQUIRED_UNIFORMS = {
  lit: LIT_UNIFORMS,
  litPerVertex: LIT_UNIFORMS,
  litPerFragment: LIT_UNIFORMS,
  'lit.mediump': LIT_UNIFORMS,
  'litPerVertex.mediump': LIT_UNIFORMS,
  'litPerFragment.mediump': LIT_UNIFORMS,
  emissive: ['model', 'view_projection', 'emission'],
  surfaceProbe: ['model', 'normal_matrix', 'view_projection', 'light_position', 'light_count', 'light_index', 'camera_position', 'probe_entity', 'probe_kind', 'probe_slot'],
} as const satisfies Record<keyof typeof PROGRAM_SOURCES, readonly UniformName[]>;

export function createRenderer(canvas: HTMLCanvasElement, options: RendererOptions): Renderer {
  const gl = createContext(canvas, { antialias: options.antialias });
  // The seed's program, Gouraud and the emitters now; the quality's own variant just below.
  const built: LinkedProgram[] = [];
  const build = (name: 'lit' | 'litPerVertex' | 'emissive'): LinkedProgram => {
    const program = buildProgram(gl, PROGRAM_SOURCES[name], REQUIRED_UNIFORMS[name]);
    built.push(program);
    return program;
  };
  let programs: Renderer['programs'];
  try {
    programs = { lit: build('lit'), litPerVertex: build('litPerVertex'), emissive: build('emissive') };
  } catch (error) {
    for (const program of built) gl.deleteProgram(program.program);
    throw error;
  }
  const renderer: Renderer = {
    gl, canvas, programs, lighting: 'split', precision: 'highp', lightBudget: MAX_LIGHT_COUNT, lightCutoff: 0,
    meshes: [], meshLibrary: null, target: null, checkErrors: options.checkErrors,
  };
  try {
    useLitVariant(renderer, options.lighting ?? 'split', options.precision ?? 'highp');
  } catch (error) {
    destroyRenderer(renderer);
    throw error;
  }
  gl.enable(gl.DEPTH_TEST);
  gl.depthFunc(gl.LESS);
  gl.enable(gl.CULL_FACE);
  gl.cullFace(gl.BACK);
  return renderer;
}

/**
 * Makes a lit variant the one the draw systems use, building it first if this renderer has not yet.
 * Called at start-up and by setQuality (behind the game's menus), never by a frame. A variant that
 * fails to build throws and leaves the current one in use.
 */
export function useLitVariant(renderer: Renderer, lighting: LightingMode, precision: FragmentPrecision): void {
  const name = litProgramName(lighting, precision);
  const programs = renderer.programs as Partial<Record<LitProgramName, LinkedProgram>>;
  programs[name] ??= buildProgram(renderer.gl, PROGRAM_SOURCES[name], REQUIRED_UNIFORMS[name]);
  Object.assign(renderer, { lighting, precision });
}

/** The lit program for the renderer's lighting mode and precision. */
export function litProgram(renderer: Renderer): LinkedProgram {
  return renderer.programs[litProgramName(renderer.lighting, renderer.precision)]!;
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

/** Width and height of what the draw systems render into. */
export function targetWidth(renderer: Renderer): number {
  return renderer.target ? renderer.target.width : renderer.gl.drawingBufferWidth;
}

export function targetHeight(renderer: Renderer): number {
  return renderer.target ? renderer.target.height : renderer.gl.drawingBufferHeight;
}

function deleteMeshes(renderer: Renderer): void {
  for (const mesh of renderer.meshes) deleteMesh(renderer.gl, mesh);
  renderer.meshes.length = 0;
}

export function destroyRenderer(renderer: Renderer): void {
  const { gl } = renderer;
  deleteMeshes(renderer);
  for (const program of new Set(Object.values(renderer.programs))) gl.deleteProgram(program.program);
}
