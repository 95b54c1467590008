// The renderer resource: the GL context, the programs built once at start-up, the uploaded meshes,
// and where frames go (the canvas, or an off-screen target for the test instruments).

import { createContext } from './context';
import { buildProgram, type LinkedProgram, type UniformName } from './program';
import { PROGRAM_SOURCES } from './shaderSources';
import { deleteMesh, uploadGeometry, type GpuMesh } from './gpuMesh';
import type { MeshLibrary } from './geometry';
import type { RenderTarget } from './renderTarget';
import type { LightingMode } from '../app/quality';

export interface Renderer {
  readonly gl: WebGL2RenderingContext;
  readonly canvas: HTMLCanvasElement;
  readonly programs: { readonly lit: LinkedProgram; readonly litPerVertex: LinkedProgram; readonly emissive: LinkedProgram };
  /** Which lit program the draw systems use: per fragment (`lit`, the seed's) or per vertex (`litPerVertex`). */
  lighting: LightingMode;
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
  /** Default 'fragment', the seed's split. */
  lighting?: LightingMode;
}

/** The uniforms each program must expose: all of them are set every frame or every draw. */
export const REQUIRED_UNIFORMS = {
  lit: [
    'model', 'normal_matrix', 'view_projection', 'light_position', 'light_count', 'camera_position',
    'diffuse', 'specular', 'ambient', 'shininess', 'light_color', 'light_attenuation', 'global_ambient',
  ],
  litPerVertex: [
    'model', 'normal_matrix', 'view_projection', 'light_position', 'light_count', 'camera_position',
    'diffuse', 'specular', 'ambient', 'shininess', 'light_color', 'light_attenuation', 'global_ambient',
  ],
  emissive: ['model', 'view_projection', 'emission'],
  surfaceProbe: ['model', 'normal_matrix', 'view_projection', 'light_position', 'light_count', 'camera_position', 'probe_entity', 'probe_kind', 'probe_slot'],
} as const satisfies Record<keyof typeof PROGRAM_SOURCES, readonly UniformName[]>;

export function createRenderer(canvas: HTMLCanvasElement, options: RendererOptions): Renderer {
  const gl = createContext(canvas, { antialias: options.antialias });
  // Every program is built now, never while playing: switching the lighting mode compiles nothing.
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
  gl.enable(gl.DEPTH_TEST);
  gl.depthFunc(gl.LESS);
  gl.enable(gl.CULL_FACE);
  gl.cullFace(gl.BACK);
  return {
    gl, canvas, programs, lighting: options.lighting ?? 'fragment',
    meshes: [], meshLibrary: null, target: null, checkErrors: options.checkErrors,
  };
}

/** The lit program for the renderer's lighting mode. */
export function litProgram(renderer: Renderer): LinkedProgram {
  return renderer.lighting === 'vertex' ? renderer.programs.litPerVertex : renderer.programs.lit;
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
  gl.deleteProgram(renderer.programs.lit.program);
  gl.deleteProgram(renderer.programs.litPerVertex.program);
  gl.deleteProgram(renderer.programs.emissive.program);
}
