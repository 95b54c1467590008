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

test('the starting quality\'s variant is built at start-up, one program per light count, each with its uniforms active', async ({ page }) => {
  const ghostlight = await openGhostlight(page);
  const { seed, variants } = await page.evaluate(() => {
    const renderer = window.ghostlight!.world.renderer!;
    const gl = renderer.gl;
    const activeUniforms = (program: WebGLProgram): Record<string, number> => {
      const active: Record<string, number> = {};
      for (let i = 0; i < gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS); i++) {
        const info = gl.getActiveUniform(program, i)!;
        active[info.name.replace('[0]', '')] = info.size;
      }
      return active;
    };
    const programs = renderer.programs as unknown as Record<string, { program: WebGLProgram } | undefined>;
    const variants: (Record<string, number> | null)[] = [];
    for (let slots = 0; slots <= 8; slots++) {
      const built = programs[`litPerFragment.${slots}`];
      variants.push(built ? activeUniforms(built.program) : null);
    }
    return { seed: activeUniforms(renderer.programs.lit.program), variants };
  });
  // The seed's nine, the matrices, ambient and light_index (which lights each object evaluates).
  expect(Object.keys(seed)).toHaveLength(14);
  const lightArrays = ['light_position', 'light_color', 'light_attenuation'];
  variants.forEach((active, slots) => {
    expect(active, `litPerFragment.${slots} built`).not.toBeNull();
    if (slots === 0) {
      // No light to read: the ambient term's uniforms (and whatever the compiler keeps of the rest,
      // such as diffuse · 0, which IEEE arithmetic forbids it to fold), no light array.
      expect(Object.keys(active!), 'litPerFragment.0').toEqual(expect.arrayContaining(['ambient', 'global_ambient', 'model', 'view_projection']));
      for (const name of lightArrays) expect(active, 'litPerFragment.0').not.toHaveProperty(name);
      return;
    }
    // None optimised away: a term missing from the sum would drop its uniform here. The count is
    // the program's own, so no light_count or light_index; each light array holds `slots` lights.
    const expected = Object.fromEntries(Object.keys(seed).filter((name) => name !== 'light_count' && name !== 'light_index')
      .map((name) => [name, lightArrays.includes(name) ? slots : seed[name]]));
    expect(active, `litPerFragment.${slots}`).toEqual(expected);
  });
  await ghostlight.expectClean();
});
