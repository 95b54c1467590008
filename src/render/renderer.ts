// The renderer resource: the GL context, the programs built once at start-up, the uploaded meshes,
// and where frames go (the canvas, or an off-screen target for the test instruments).

import { createContext } from './context';
import { buildProgram, type LinkedProgram, type UniformName } from './program';
import { PROGRAM_SOURCES } from './shaderSources';
import { deleteMesh, uploadGeometry, type GpuMesh } from './gpuMesh';
import type { MeshLibrary } from './geometry';
import type { RenderTarget } from './renderTarget';

export interface Renderer {
  readonly gl: WebGL2RenderingContext;
  readonly canvas: HTMLCanvasElement;
  readonly programs: { readonly lit: LinkedProgram; readonly emissive: LinkedProgram };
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
}

/** The uniforms each program must expose: all of them are set every frame or every draw. */
export const REQUIRED_UNIFORMS = {
  lit: [
    'model', 'normal_matrix', 'view_projection', 'light_position', 'light_count', 'camera_position',
    'diffuse', 'specular', 'ambient', 'shininess', 'light_color', 'light_attenuation', 'global_ambient',
  ],
  emissive: ['model', 'view_projection', 'emission'],
  surfaceProbe: ['model', 'normal_matrix', 'view_projection', 'light_position', 'light_count', 'camera_position', 'probe_entity', 'probe_kind', 'probe_slot'],
} as const satisfies Record<keyof typeof PROGRAM_SOURCES, readonly UniformName[]>;

export function createRenderer(canvas: HTMLCanvasElement, options: RendererOptions): Renderer {
  const gl = createContext(canvas, { antialias: options.antialias });
  // Both programs are built now, never while playing.
  const lit = buildProgram(gl, PROGRAM_SOURCES.lit, REQUIRED_UNIFORMS.lit);
  let emissive: LinkedProgram;
  try {
    emissive = buildProgram(gl, PROGRAM_SOURCES.emissive, REQUIRED_UNIFORMS.emissive);
  } catch (error) {
    gl.deleteProgram(lit.program);
    throw error;
  }
  const programs = { lit, emissive };
  gl.enable(gl.DEPTH_TEST);
  gl.depthFunc(gl.LESS);
  gl.enable(gl.CULL_FACE);
  gl.cullFace(gl.BACK);
  return { gl, canvas, programs, meshes: [], meshLibrary: null, target: null, checkErrors: options.checkErrors };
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
  gl.deleteProgram(renderer.programs.emissive.program);
}
