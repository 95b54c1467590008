// What the browser's GL really built: WebGL2 on SwiftShader, and a lit program whose active
// uniforms are the seed's nine with the seed's types (none optimised away).

import { expect, test } from '@playwright/test';
import { openGhostlight } from './support/ghostlightPage';
import { FRAME_BLOCK_OFFSETS } from '../src/render/frameBlock';
import { litVariant, litVariantIndex } from '../src/render/litVariant';

test("the lit program exposes the seed's nine uniforms with their types", async ({ page }) => {
  const ghostlight = await openGhostlight(page);
  await page.evaluate(() => window.ghostlight!.setQuality({ ...window.ghostlight!.quality, lighting: 'split' }));
  const { renderer, uniforms } = await page.evaluate((seedIndex) => {
    const world = window.ghostlight!.world;
    const gl = world.renderer!.gl;
    const program = world.renderer!.litPrograms[seedIndex]!.program;
    const debug = gl.getExtension('WEBGL_debug_renderer_info');
    const names: Record<number, string> = { [gl.FLOAT_VEC3]: 'vec3', [gl.UNSIGNED_INT]: 'uint', [gl.FLOAT_MAT4]: 'mat4', [gl.FLOAT_MAT3]: 'mat3' };
    const active: Record<string, string> = {};
    for (let i = 0; i < gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS); i++) {
      const info = gl.getActiveUniform(program, i)!;
      const type = names[info.type] ?? `0x${info.type.toString(16)}`;
      active[info.name.replace('[0]', '')] = info.size > 1 ? `${type}[${info.size}]` : type;
    }
    return { renderer: debug ? String(gl.getParameter(debug.UNMASKED_RENDERER_WEBGL)) : 'unknown', uniforms: active };
  }, litVariantIndex(litVariant('split', 'highp')));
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

test("the starting quality's variant is built at start-up, one instanced program per light count, each reading all its inputs", async ({ page }) => {
  const ghostlight = await openGhostlight(page);
  const fullPrograms = Array.from({ length: 9 }, (_, slots) => litVariantIndex(litVariant('fragment', 'highp', slots)));
  const { variants, frameOffsets, frameSize } = await page.evaluate((variantIndices) => {
    const renderer = window.ghostlight!.world.renderer!;
    const gl = renderer.gl;
    const types: Record<number, string> = {
      [gl.FLOAT_VEC3]: 'vec3', [gl.FLOAT_VEC4]: 'vec4', [gl.UNSIGNED_INT]: 'uint', [gl.UNSIGNED_INT_VEC4]: 'uvec4', [gl.FLOAT_MAT4]: 'mat4', [gl.FLOAT_MAT3]: 'mat3',
    };
    // An array's name ends in [0], even an array of one.
    const typed = (info: WebGLActiveInfo): string => `${types[info.type] ?? info.type}${info.name.endsWith('[0]') ? `[${info.size}]` : ''}`;
    // What the driver kept after linking: attributes, and uniforms by the block they are in.
    const inputs = (program: WebGLProgram): Record<string, string> => {
      const found: Record<string, string> = {};
      for (let i = 0; i < gl.getProgramParameter(program, gl.ACTIVE_ATTRIBUTES); i++) {
        const info = gl.getActiveAttrib(program, i)!;
        if (!info.name.startsWith('vertex_')) found[info.name] = `attribute ${typed(info)}`;
      }
      const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
      const indices = Array.from({ length: count }, (_, i) => i);
      const blocks = gl.getActiveUniforms(program, indices, gl.UNIFORM_BLOCK_INDEX) as number[];
      for (const i of indices) {
        const info = gl.getActiveUniform(program, i)!;
        const block = blocks[i]! < 0 ? 'uniform' : gl.getActiveUniformBlockName(program, blocks[i]!);
        found[info.name.replace('[0]', '')] = `${block} ${typed(info)}`;
      }
      return found;
    };
    const variants = variantIndices.map((index) => {
      const built = renderer.litPrograms[index];
      return built ? inputs(built.program) : null;
    });
    // The Frame block's layout as the driver laid it out, against the offsets the renderer writes at.
    const program = renderer.litPrograms[variantIndices[8]!]!.program;
    const names = ['view_projection', 'camera_position', 'global_ambient'];
    const indices = gl.getUniformIndices(program, names)!;
    const offsets = gl.getActiveUniforms(program, indices, gl.UNIFORM_OFFSET) as number[];
    const frameIndex = gl.getUniformBlockIndex(program, 'Frame');
    return {
      variants,
      frameOffsets: Object.fromEntries(names.map((name, i) => [name, offsets[i]])),
      frameSize: gl.getActiveUniformBlockParameter(program, frameIndex, gl.UNIFORM_BLOCK_DATA_SIZE) as number,
    };
  }, fullPrograms);
  expect(frameOffsets).toEqual(FRAME_BLOCK_OFFSETS);
  expect(frameSize).toBeLessThanOrEqual(96);
  variants.forEach((active, slots) => {
    expect(active, `litPerFragment.${slots} built`).not.toBeNull();
    // None optimised away: a term missing from the sum would drop its input here. The count is the
    // program's own, so no light_count or light_index; each light array holds `slots` lights.
    // The object's matrices and material from its record (instance.glsl), picked by instance_copy.
    const expected: Record<string, string> = {
      instance_copy: 'attribute uint', instance_records: 'Instances uvec4[1024]',
      view_projection: 'Frame mat4', camera_position: 'Frame vec3', global_ambient: 'Frame vec3',
    };
    for (const name of ['light_position', 'light_color', 'light_attenuation']) if (slots > 0) expected[name] = `Lights vec4[${slots}]`;
    if (slots === 0) {
      // No light to read: the ambient term's inputs (and whatever the compiler keeps of the rest,
      // such as diffuse · 0, which IEEE arithmetic forbids it to fold), no light array.
      expect(active, 'litPerFragment.0').toMatchObject({ instance_records: expected.instance_records, global_ambient: expected.global_ambient });
      for (const name of ['light_position', 'light_color', 'light_attenuation']) expect(active, 'litPerFragment.0').not.toHaveProperty(name);
      return;
    }
    expect(active, `litPerFragment.${slots}`).toEqual(expected);
  });
  await ghostlight.expectClean();
});
