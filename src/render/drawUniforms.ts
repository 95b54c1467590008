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

export function uploadObjectMaterial(gl: WebGL2RenderingContext, program: LinkedProgram, world: GhostlightWorld, eid: number): void {
  const { ObjectMaterial } = world.components;
  const u = program.uniforms;
  gl.uniform3fv(u.diffuse, ObjectMaterial.diffuse[eid]!);
  gl.uniform3fv(u.specular, ObjectMaterial.specular[eid]!);
  gl.uniform3fv(u.ambient, ObjectMaterial.ambient[eid]!);
  gl.uniform1ui(u.shininess, ObjectMaterial.shininess[eid]!);
}

/** Which lights the next draws evaluate: light_count and light_index. */
export function uploadLightSelection(gl: WebGL2RenderingContext, program: LinkedProgram, selection: LightSelection): void {
  gl.uniform1ui(program.uniforms.light_count, selection.count);
  gl.uniform1iv(program.uniforms.light_index, selection.indices);
}
