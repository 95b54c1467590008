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
