// Uploading uniforms: the scene's (once per frame, the seed's Start3DDraw) and each object's (per
// draw). Shared by the render system and the surface probe, so both see identical inputs.

import type { GhostlightWorld } from '../ecs/world';
import { ALL_LIGHTS, type LightSelection } from './lightSelection';
import type { LinkedProgram } from './program';

export function uploadSceneUniforms(gl: WebGL2RenderingContext, program: LinkedProgram, world: GhostlightWorld): void {
  const u = program.uniforms;
  const setup = world.lightSetup;
  gl.uniformMatrix4fv(u.view_projection, false, world.view.viewProjection);
  gl.uniform3fv(u.camera_position, world.view.cameraPosition);
  // The whole arrays go up every frame (the seed's choice); slots past light_count are never read.
  gl.uniform3fv(u.light_position, setup.position);
  gl.uniform3fv(u.light_color, setup.color);
  gl.uniform3fv(u.light_attenuation, setup.attenuation);
  gl.uniform1ui(u.light_count, setup.count);
  // Every object evaluates every light unless the render system selects fewer for it.
  gl.uniform1iv(u.light_index, ALL_LIGHTS);
  gl.uniform3fv(u.global_ambient, world.globalAmbient);
}

export function uploadObjectTransform(gl: WebGL2RenderingContext, program: LinkedProgram, world: GhostlightWorld, eid: number): void {
  const { TransformationMatrix } = world.components;
  gl.uniformMatrix4fv(program.uniforms.model, false, TransformationMatrix.model[eid]!);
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
export function uploadObjectMaterial(gl: WebGL2RenderingContext, program: LinkedProgram, world: GhostlightWorld, eid: number, cache?: MaterialCache): void {
  const { ObjectMaterial } = world.components;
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

/** Which lights the next draws evaluate: light_count and light_index. */
export function uploadLightSelection(gl: WebGL2RenderingContext, program: LinkedProgram, selection: LightSelection): void {
  gl.uniform1ui(program.uniforms.light_count, selection.count);
  gl.uniform1iv(program.uniforms.light_index, selection.indices);
}
