// What the browser's GL really built: WebGL2 on SwiftShader, and a lit program whose active
// uniforms are the seed's nine with the seed's types (none optimised away).

import { expect, test } from '@playwright/test';
import { openGhostlight } from './support/ghostlightPage';

test("the lit program exposes the seed's nine uniforms with their types", async ({ page }) => {
  const ghostlight = await openGhostlight(page);
  const { renderer, uniforms } = await page.evaluate(() => {
    const world = window.ghostlight!.world;
    const gl = world.renderer!.gl;
    const program = world.renderer!.programs.lit.program;
    const debug = gl.getExtension('WEBGL_debug_renderer_info');
    const names: Record<number, string> = { [gl.FLOAT_VEC3]: 'vec3', [gl.UNSIGNED_INT]: 'uint', [gl.FLOAT_MAT4]: 'mat4', [gl.FLOAT_MAT3]: 'mat3' };
    const active: Record<string, string> = {};
    for (let i = 0; i < gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS); i++) {
      const info = gl.getActiveUniform(program, i)!;
      const type = names[info.type] ?? `0x${info.type.toString(16)}`;
      active[info.name.replace('[0]', '')] = info.size > 1 ? `${type}[${info.size}]` : type;
    }
    return { renderer: debug ? String(gl.getParameter(debug.UNMASKED_RENDERER_WEBGL)) : 'unknown', uniforms: active };
  });
  console.log(`WebGL2 renderer: ${renderer}`);
  expect(renderer).toContain('SwiftShader');
  expect(uniforms).toMatchObject({
    light_position: 'vec3[8]',
    light_count: 'uint',
    camera_position: 'vec3',
    diffuse: 'vec3',
    specular: 'vec3',
    shininess: 'uint',
    light_color: 'vec3[8]',
    light_attenuation: 'vec3[8]',
    global_ambient: 'vec3',
  });
  await ghostlight.expectClean();
});

test('the per-vertex lit program is built at start-up with every one of the lit program\'s uniforms active', async ({ page }) => {
  const ghostlight = await openGhostlight(page);
  const { lit, litPerVertex, distinct } = await page.evaluate(() => {
    const renderer = window.ghostlight!.world.renderer!;
    const gl = renderer.gl;
    const activeUniforms = (program: WebGLProgram): Record<string, string> => {
      const active: Record<string, string> = {};
      for (let i = 0; i < gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS); i++) {
        const info = gl.getActiveUniform(program, i)!;
        active[info.name.replace('[0]', '')] = `0x${info.type.toString(16)}[${info.size}]`;
      }
      return active;
    };
    return {
      lit: activeUniforms(renderer.programs.lit.program),
      litPerVertex: activeUniforms(renderer.programs.litPerVertex.program),
      distinct: renderer.programs.lit.program !== renderer.programs.litPerVertex.program,
    };
  });
  expect(distinct).toBe(true);
  // The seed's nine, the matrices, ambient and light_index (which lights each object evaluates).
  expect(Object.keys(lit)).toHaveLength(14);
  // None optimised away: a term missing from the per-vertex sum would drop its uniform here.
  expect(litPerVertex).toEqual(lit);
  await ghostlight.expectClean();
});
