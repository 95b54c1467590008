// Planar reflections: the mirror's plane, the view mirrored in it, and where the mirrored pass draws.
//
// A reflective plane shows what the camera would see if the world were mirrored through the plane.
// Mirroring the world about the plane n·p = h, seen from camera C, is the real world seen from the
// mirrored camera C' = C − 2(n·C − h)n through a mirrored view: with positions relative to C' (the
// frame is drawn camera-relative, docs/precision.md), clip = VP · R · (p − C'), R = I − 2nnᵀ. So the
// mirrored pass is the main pass with C' for the camera and VP·R for the view-projection: the real
// objects, the real lights, shaded with to_camera toward C' (back along the reflected ray), and
// drawn into a picture the reflective plane then samples at its own pixel. R flips handedness, so
// the pass culls with the opposite winding, and it cuts away whatever lies behind the plane
// (mirror.vert.glsl).

import { mat4, type vec3 } from 'gl-matrix';
import type { FrameInputs, FrameView } from './frameInputs.js';
import { FLOAT32_MAX } from '../lighting/limits.js';
import { createFrameBlock, deleteFrameBlock, type FrameBlock } from './frameBlock.js';
import { createInstanceStream, deleteInstanceStream, type InstanceStream } from './instanceStream.js';
import { createLightSets, deleteLightSets, type LightSets } from './lightSets.js';

/** A FrameView the mirror writes each frame, float64 throughout (gl-matrix's own arrays are float32). */
interface MirroredView extends FrameView {
  readonly view: mat4;
  readonly projection: mat4;
  readonly viewProjection: mat4;
  readonly cameraPosition: vec3;
  near: number;
  far: number;
}

const matrix64 = (): mat4 => new Float64Array(16) as unknown as mat4;

export interface MirrorPass {
  /** The mirror image, RGBA8, and its depth; filtered linearly when it is smaller than the frame (upscaled), else read as it is. */
  readonly framebuffer: WebGLFramebuffer;
  texture: WebGLTexture;
  readonly depth: WebGLRenderbuffer;
  width: number;
  height: number;
  depthFormat: number;
  linear: boolean;
  /** The pass's own records, light sets and Frame block, so that a still scene uploads none (as the main pass). */
  readonly instances: InstanceStream;
  readonly lightSets: LightSets;
  readonly frameBlock: FrameBlock;
  /** This frame's mirror: the plane n·p = h as (n, h), world space, float64. */
  readonly plane: Float64Array;
  /** The view mirrored in the plane, and the frame the pass draws (the world's objects with that view). */
  readonly view: MirroredView;
  readonly frame: { view: FrameView; globalAmbient: FrameInputs['globalAmbient']; meshes: FrameInputs['meshes']; components: FrameInputs['components'] };
  /** The plane relative to the mirrored camera, (n, n·C' − h), as the mirrored programs take it. */
  readonly clipPlane: Float32Array;
}

export function createMirrorPass(gl: WebGL2RenderingContext): MirrorPass {
  const framebuffer = gl.createFramebuffer();
  const texture = gl.createTexture();
  const depth = gl.createRenderbuffer();
  if (!framebuffer || !texture || !depth) throw new Error('the GL context could not create the mirror image (context lost?)');
  const view: MirroredView = { view: matrix64(), projection: matrix64(), viewProjection: matrix64(), cameraPosition: new Float64Array(3) as unknown as vec3, near: 0.05, far: 200 };
  return {
    framebuffer, texture, depth, width: 0, height: 0, depthFormat: 0, linear: false,
    instances: createInstanceStream(gl), lightSets: createLightSets(gl), frameBlock: createFrameBlock(gl),
    plane: new Float64Array(4), view,
    frame: { view, globalAmbient: undefined as never, meshes: undefined as never, components: undefined as never },
    clipPlane: new Float32Array(4),
  };
}

/**
 * Gives the mirror image this size, depth format and filter (a no-op when it has them), leaving its
 * framebuffer bound. At the frame's own size every lookup falls on a texel's centre, where nearest
 * and linear filtering read the same value, and nearest costs less.
 */
export function sizeMirrorImage(gl: WebGL2RenderingContext, pass: MirrorPass, width: number, height: number, depthFormat: number, linear: boolean): void {
  if (pass.width !== width || pass.height !== height || pass.depthFormat !== depthFormat || pass.linear !== linear) {
    // A texture's storage is immutable: a new size takes a new texture.
    gl.deleteTexture(pass.texture);
    pass.texture = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, pass.texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, width, height);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, linear ? gl.LINEAR : gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, linear ? gl.LINEAR : gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.bindRenderbuffer(gl.RENDERBUFFER, pass.depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, depthFormat, width, height);
    gl.bindRenderbuffer(gl.RENDERBUFFER, null);
    gl.bindFramebuffer(gl.FRAMEBUFFER, pass.framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, pass.texture, 0);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, pass.depth);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost()) {
      throw new Error(`the ${width}×${height} mirror image (RGBA8 and depth 0x${depthFormat.toString(16)}) is incomplete (status 0x${status.toString(16)})`);
    }
    pass.width = width;
    pass.height = height;
    pass.depthFormat = depthFormat;
    pass.linear = linear;
  }
  gl.bindFramebuffer(gl.FRAMEBUFFER, pass.framebuffer);
}

export function deleteMirrorPass(gl: WebGL2RenderingContext, pass: MirrorPass): void {
  gl.deleteFramebuffer(pass.framebuffer);
  gl.deleteTexture(pass.texture);
  gl.deleteRenderbuffer(pass.depth);
  deleteInstanceStream(gl, pass.instances);
  deleteLightSets(gl, pass.lightSets);
  deleteFrameBlock(gl, pass.frameBlock);
}

/** How far a reflective object's plane may be from the mirror's and still be drawn as part of it (normals, and offset per unit of it). */
const COPLANAR_TOLERANCE = 1e-6;

/**
 * The world plane of object `eid`'s flat mesh (geometry.ts, planeOf) into `out` as (n, h), n unit;
 * false if its mesh is not flat, or its transform squashes the plane to nothing.
 */
export function worldPlaneOf(frame: FrameInputs, eid: number, out: Float64Array): boolean {
  const local = frame.meshes.planes[frame.components.MeshRef.mesh[eid]!];
  if (!local) return false;
  const model = frame.components.TransformationMatrix.model[eid]!;
  const normalMatrix = frame.components.TransformationMatrix.normal[eid]!;
  const [lx, ly, lz] = local.normal;
  let nx = normalMatrix[0]! * lx + normalMatrix[3]! * ly + normalMatrix[6]! * lz;
  let ny = normalMatrix[1]! * lx + normalMatrix[4]! * ly + normalMatrix[7]! * lz;
  let nz = normalMatrix[2]! * lx + normalMatrix[5]! * ly + normalMatrix[8]! * lz;
  const length = Math.hypot(nx, ny, nz);
  if (!(length > 0 && length < Infinity)) return false;
  nx /= length;
  ny /= length;
  nz /= length;
  // A point of the local plane (offset · normal), in the world: its projection on n is h.
  const px = lx * local.offset;
  const py = ly * local.offset;
  const pz = lz * local.offset;
  const wx = model[0]! * px + model[4]! * py + model[8]! * pz + model[12]!;
  const wy = model[1]! * px + model[5]! * py + model[9]! * pz + model[13]!;
  const wz = model[2]! * px + model[6]! * py + model[10]! * pz + model[14]!;
  out[0] = nx;
  out[1] = ny;
  out[2] = nz;
  out[3] = nx * wx + ny * wy + nz * wz;
  return true;
}

/** Whether two planes (n, h) are the same one, to COPLANAR_TOLERANCE. */
export function samePlane(a: Float64Array, b: Float64Array): boolean {
  const scale = Math.max(1, Math.abs(a[3]!));
  return Math.abs(a[0]! - b[0]!) <= COPLANAR_TOLERANCE && Math.abs(a[1]! - b[1]!) <= COPLANAR_TOLERANCE && Math.abs(a[2]! - b[2]!) <= COPLANAR_TOLERANCE &&
    Math.abs(a[3]! - b[3]!) <= COPLANAR_TOLERANCE * scale;
}

/** Signed distance of point (x, y, z) from the plane (n, h): positive in front (the side the plane faces). */
export function planeDistance(plane: Float64Array, x: number, y: number, z: number): number {
  return plane[0]! * x + plane[1]! * y + plane[2]! * z - plane[3]!;
}

const reflection = matrix64();

/**
 * The pass's view mirrored in its plane, from the frame's view: the camera C' mirrored, V·R and
 * VP·R. False (draw no mirror) when the camera is not in front of the plane (below it or in it, it
 * sees no mirror), or the mirrored view leaves float32.
 */
export function mirrorView(from: FrameView, pass: MirrorPass): boolean {
  const { plane, view } = pass;
  const c = from.cameraPosition;
  const height = planeDistance(plane, c[0]!, c[1]!, c[2]!);
  if (!(height > 0)) return false;
  const [nx, ny, nz] = [plane[0]!, plane[1]!, plane[2]!];
  view.cameraPosition[0] = c[0]! - 2 * height * nx;
  view.cameraPosition[1] = c[1]! - 2 * height * ny;
  view.cameraPosition[2] = c[2]! - 2 * height * nz;
  // R = I − 2nnᵀ, column-major (symmetric, so either way).
  (reflection as unknown as Float64Array).set([1 - 2 * nx * nx, -2 * nx * ny, -2 * nx * nz, 0, -2 * ny * nx, 1 - 2 * ny * ny, -2 * ny * nz, 0, -2 * nz * nx, -2 * nz * ny, 1 - 2 * nz * nz, 0, 0, 0, 0, 1]);
  mat4.multiply(view.view, from.view, reflection);
  mat4.copy(view.projection, from.projection);
  mat4.multiply(view.viewProjection, from.viewProjection, reflection);
  view.near = from.near;
  view.far = from.far;
  for (let k = 0; k < 16; k++) if (!(Math.abs(view.viewProjection[k]!) <= FLOAT32_MAX)) return false;
  const clip = pass.clipPlane;
  clip[0] = nx;
  clip[1] = ny;
  clip[2] = nz;
  clip[3] = nx * view.cameraPosition[0]! + ny * view.cameraPosition[1]! + nz * view.cameraPosition[2]! - plane[3]!;
  return true;
}
