// Uploading uniforms: the frame's (with each lit program's first draw of a frame), each object's
// lights (when they differ from what its program holds) and each object's transform and material.
// Shared by the render system and the surface probe, so both see identical inputs. Positions go up
// relative to the camera, subtracted in float64 first (docs/precision.md): camera_position is 0.

import type { FrameInputs } from './frameInputs.js';
import type { LightSetup } from '../lighting/lightSetup.js';
import { MAX_LIGHT_COUNT } from '../lighting/limits.js';
import { ALL_LIGHTS, type LightSelection } from './lightSelection.js';
import type { LinkedProgram } from './program.js';

/**
 * What every lit program takes once per frame: the camera and the global ambient, and for the
 * seed's split (looped to light_count through light_index) the identity light_index, since each
 * draw's lights arrive packed into slots 0, 1, ... (a program without light_index ignores it).
 */
export function uploadFrameUniforms(gl: WebGL2RenderingContext, program: LinkedProgram, frame: FrameInputs): void {
  const u = program.uniforms;
  viewProjection32.set(frame.view.viewProjection);
  gl.uniformMatrix4fv(u.view_projection, false, viewProjection32);
  gl.uniform3fv(u.camera_position, CAMERA_AT_ORIGIN);
  gl.uniform3fv(u.global_ambient, frame.globalAmbient);
  gl.uniform1iv(u.light_index, ALL_LIGHTS);
}

// float32 copies of the float64 matrices, made per upload: no allocation per draw.
const viewProjection32 = new Float32Array(16);
const model32 = new Float32Array(16);
const CAMERA_AT_ORIGIN = new Float32Array(3);

// Scratch for a selection's lights, packed into slots 0, 1, ...: no allocation per draw.
const packedPosition = new Float32Array(MAX_LIGHT_COUNT * 3);
const packedColor = new Float32Array(MAX_LIGHT_COUNT * 3);
const packedAttenuation = new Float32Array(MAX_LIGHT_COUNT * 3);

/** The selection's values of `from` into slots 0, 1, ..., each less `offset` (zero but for positions). */
function pack(from: ArrayLike<number>, selection: LightSelection, into: Float32Array, offset: ArrayLike<number> = CAMERA_AT_ORIGIN): Float32Array {
  for (let i = 0; i < selection.count; i++) {
    const slot = selection.indices[i]!;
    into[i * 3] = from[slot * 3]! - offset[0]!;
    into[i * 3 + 1] = from[slot * 3 + 1]! - offset[1]!;
    into[i * 3 + 2] = from[slot * 3 + 2]! - offset[2]!;
  }
  return into;
}

/**
 * The selected lights into the program's slots 0 to count - 1, in LightSetup order, and for the
 * seed's split its light_count. A selection of the first `count` slots (every light of a small
 * scene, the common case) goes up straight from the LightSetup, without packing. The seed uploaded
 * the whole LightSetup instead, which capped a scene at MAX_LIGHT_COUNT lights. The positions are
 * always packed: they go up relative to `camera`.
 */
export function uploadSelectedLights(gl: WebGL2RenderingContext, program: LinkedProgram, setup: LightSetup, selection: LightSelection, camera: ArrayLike<number>): void {
  const u = program.uniforms;
  gl.uniform1ui(u.light_count, selection.count);
  const length = selection.count * 3;
  if (length === 0) return;
  gl.uniform3fv(u.light_position, pack(setup.position, selection, packedPosition, camera), 0, length);
  if (selection.leading) {
    gl.uniform3fv(u.light_color, setup.color, 0, length);
    gl.uniform3fv(u.light_attenuation, setup.attenuation, 0, length);
    return;
  }
  gl.uniform3fv(u.light_color, pack(setup.color, selection, packedColor), 0, length);
  gl.uniform3fv(u.light_attenuation, pack(setup.attenuation, selection, packedAttenuation), 0, length);
}

/** The object's matrices; `model` is its model matrix as drawn (levelOfDetail.ts, drawnModel). */
export function uploadObjectTransform(gl: WebGL2RenderingContext, program: LinkedProgram, frame: FrameInputs, eid: number, model: ArrayLike<number>): void {
  const { TransformationMatrix } = frame.components;
  const camera = frame.view.cameraPosition;
  model32.set(model);
  model32[12] = model[12]! - camera[0]!;
  model32[13] = model[13]! - camera[1]!;
  model32[14] = model[14]! - camera[2]!;
  gl.uniformMatrix4fv(program.uniforms.model, false, model32);
  gl.uniformMatrix3fv(program.uniforms.normal_matrix, false, TransformationMatrix.normal[eid]!);
}

/** The material a program holds now, so a draw with the same one uploads nothing. */
export interface MaterialCache {
  readonly values: Float32Array;
  /** False until the first upload of a frame. */
  valid: boolean;
}

export function createMaterialCache(): MaterialCache {
  return { values: new Float32Array(10), valid: false };
}

/**
 * The object's ObjectMaterial, unless `cache` says the program already holds exactly it (pellets,
 * walls and floors share one material: most draws of a maze upload none).
 */
export function uploadObjectMaterial(gl: WebGL2RenderingContext, program: LinkedProgram, frame: FrameInputs, eid: number, cache?: MaterialCache): void {
  const { ObjectMaterial } = frame.components;
  const diffuse = ObjectMaterial.diffuse[eid]!;
  const specular = ObjectMaterial.specular[eid]!;
  const ambient = ObjectMaterial.ambient[eid]!;
  const shininess = ObjectMaterial.shininess[eid]!;
  if (cache) {
    const held = cache.values;
    if (cache.valid && held[0] === diffuse[0] && held[1] === diffuse[1] && held[2] === diffuse[2] && held[3] === specular[0] && held[4] === specular[1] &&
      held[5] === specular[2] && held[6] === ambient[0] && held[7] === ambient[1] && held[8] === ambient[2] && held[9] === shininess) {
      return;
    }
    held.set(diffuse, 0);
    held.set(specular, 3);
    held.set(ambient, 6);
    held[9] = shininess;
    cache.valid = true;
  }
  const u = program.uniforms;
  gl.uniform3fv(u.diffuse, diffuse);
  gl.uniform3fv(u.specular, specular);
  gl.uniform3fv(u.ambient, ambient);
  gl.uniform1ui(u.shininess, shininess);
}
