// Every program the renderer can build compiles and links under Khronos' reference compiler as
// GLSL ES 3.00, and the lit program declares the seed's nine uniforms in the seed's stages.

import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { MAX_LIGHT_COUNT } from '../src/lighting/limits';
import { INSTANCE_RECORD_VEC4S, INSTANCES_PER_DRAW } from '../src/render/bindings';
import { ALL_FEATURES, allLitVariants, FEATURE_ATTENUATION, FEATURE_SPECULAR, litVariant } from '../src/render/litVariant';
import { EMISSIVE_MIRRORED_SOURCE, EMISSIVE_SOURCE, PRESENT_SOURCE, describeShaderLog, litProgramSource, type ComposedShader } from '../src/render/shaderSources';
import { SURFACE_PROBE_SOURCE } from '../src/testing/surfaceProbe';

function findValidator(): string {
  const candidate = process.env.GLSLANG_VALIDATOR ?? 'glslangValidator';
  const probe = spawnSync(candidate, ['--version'], { encoding: 'utf8' });
  if (probe.error || probe.status !== 0) {
    throw new Error(
      `glslangValidator not found (tried "${candidate}"). Install Khronos' reference compiler: ` +
        '`apt-get install glslang-tools`, or set GLSLANG_VALIDATOR to its path.',
    );
  }
  return candidate;
}

const validator = findValidator();
/** The seed's own program: split, highp. */
const SEED_PROGRAM = litProgramSource(litVariant('split', 'highp'));
const workDirectory = mkdtempSync(join(tmpdir(), 'ghostlight-glsl-'));

function writeStage(programName: string, shader: ComposedShader): string {
  const path = join(workDirectory, `${programName}.${shader.stage === 'vertex' ? 'vert' : 'frag'}`);
  writeFileSync(path, shader.source);
  return path;
}

function runValidator(args: string[]): { ok: boolean; output: string } {
  const result = spawnSync(validator, args, { encoding: 'utf8' });
  return { ok: result.status === 0, output: `${result.stdout}${result.stderr}` };
}

describe('shader validation (glslangValidator, GLSL ES 3.00)', () => {
  // The test instruments' probe too: it is built from the renderer's parts, in the browser tests.
  for (const program of [...allLitVariants().map(litProgramSource), EMISSIVE_SOURCE, EMISSIVE_MIRRORED_SOURCE, PRESENT_SOURCE, SURFACE_PROBE_SOURCE]) {
    it(`${program.name}: both stages compile and link`, () => {
      expect(program.vertex.source.startsWith('#version 300 es\n')).toBe(true);
      expect(program.fragment.source.startsWith('#version 300 es\n')).toBe(true);
      const vertexPath = writeStage(program.name, program.vertex);
      const fragmentPath = writeStage(program.name, program.fragment);
      for (const [shader, path] of [
        [program.vertex, vertexPath],
        [program.fragment, fragmentPath],
      ] as const) {
        const compiled = runValidator([path]);
        expect(compiled.ok, describeShaderLog(shader, compiled.output)).toBe(true);
      }
      const linked = runValidator(['-l', vertexPath, fragmentPath]);
      expect(linked.ok, linked.output).toBe(true);
    });
  }

  it('the validator really rejects a broken stage (the check can fail)', () => {
    const broken: ComposedShader = {
      ...SEED_PROGRAM.fragment,
      source: SEED_PROGRAM.fragment.source.replace('light_weights(n, v,', 'light_weights(n, w,'),
    };
    const result = runValidator([writeStage('broken', broken)]);
    expect(result.ok).toBe(false);
    // The log points back at the .glsl file and line a reader can open.
    expect(describeShaderLog(broken, result.output)).toMatch(/src\/shaders\/lit\.frag\.glsl:\d+: \[.*light_weights/);
  });
});

// The seed's "Distribution of the Data" table: name, GLSL type, and the stages that declare it.
const SEED_UNIFORMS: ReadonlyArray<[name: string, type: string, stages: string]> = [
  ['light_position', `vec3[${MAX_LIGHT_COUNT}]`, 'vertex'],
  ['light_count', 'uint', 'vertex & fragment'],
  ['camera_position', 'vec3', 'vertex'],
  ['diffuse', 'vec3', 'fragment'],
  ['specular', 'vec3', 'fragment'],
  ['shininess', 'uint', 'fragment'],
  ['light_color', `vec3[${MAX_LIGHT_COUNT}]`, 'fragment'],
  ['light_attenuation', `vec3[${MAX_LIGHT_COUNT}]`, 'fragment'],
  ['global_ambient', 'vec3', 'fragment'],
];

/** Uniform declarations after the preprocessor, as glslangValidator sees them (-E). */
function declaredUniforms(shader: ComposedShader): Map<string, string> {
  const path = writeStage(`uniforms-${shader.stage}`, shader);
  const preprocessed = execFileSync(validator, ['-E', path], { encoding: 'utf8' });
  const uniforms = new Map<string, string>();
  // An explicit precision (highp on the geometry of the mediump variants) is not part of the type.
  for (const match of preprocessed.matchAll(/^\s*uniform\s+(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+(\w+)\s*(\[\s*(\d+)\s*\])?\s*;/gm)) {
    const [, type, name, , size] = match;
    uniforms.set(name!, size ? `${type}[${size}]` : type!);
  }
  return uniforms;
}

describe("the lit program and the seed's table of nine uniforms", () => {
  const vertexUniforms = declaredUniforms(SEED_PROGRAM.vertex);
  const fragmentUniforms = declaredUniforms(SEED_PROGRAM.fragment);

  for (const [name, type, stages] of SEED_UNIFORMS) {
    it(`${name}: ${type} in the ${stages} stage`, () => {
      const expectVertex = stages.includes('vertex');
      const expectFragment = stages.includes('fragment');
      expect(vertexUniforms.get(name), `${name} in the vertex stage`).toBe(expectVertex ? type : undefined);
      expect(fragmentUniforms.get(name), `${name} in the fragment stage`).toBe(expectFragment ? type : undefined);
    });
  }

  it('MAX_LIGHT_COUNT is the static #define the loops run to', () => {
    for (const shader of [SEED_PROGRAM.vertex, SEED_PROGRAM.fragment]) {
      expect(shader.source).toContain(`#define MAX_LIGHT_COUNT ${MAX_LIGHT_COUNT}\n`);
      expect(shader.source).toMatch(/for \(int i = 0; i < MAX_LIGHT_COUNT; \+\+i\) \{\s*(\/\/[^\n]*\s*)?if \(uint\(i\) >= light_count\) break;/);
    }
    expect(MAX_LIGHT_COUNT).toBe(8);
  });
});

/** The preprocessed source (glslangValidator -E): macros such as FOR_EACH_LIGHT expanded. */
function preprocessed(name: string, shader: ComposedShader): string {
  return execFileSync(validator, ['-E', writeStage(`pre-${name}`, shader)], { encoding: 'utf8' });
}

/** The light slots a preprocessed stage reads, by the constant indices of light_color / light_position outside declarations (blocks too). */
function slotsRead(source: string, array: 'light_position' | 'light_color'): number[] {
  const body = source.replace(/layout\s*\(\s*std140\s*\)\s*uniform\s+\w+\s*\{[^}]*\}\s*;/g, '').replace(/^\s*uniform\b.*$/gm, '');
  return [...new Set([...body.matchAll(new RegExp(`${array}\\[(\\d+)\\]`, 'g'))].map((match) => Number(match[1])))].sort((a, b) => a - b);
}

const seedUniforms = new Map([...declaredUniforms(SEED_PROGRAM.vertex), ...declaredUniforms(SEED_PROGRAM.fragment)]);

/**
 * What a preprocessed stage reads by name: plain uniforms ("uniform vec3"), uniform block members
 * ("Frame vec3", "Lights vec4[8]") and, in a vertex stage, attributes ("attribute mat4").
 */
function declaredInputs(shader: ComposedShader): Map<string, string> {
  const source = preprocessed(`inputs-${shader.stage}`, shader);
  const inputs = new Map<string, string>();
  const member = /^\s*(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+(\w+)\s*(?:\[\s*(\d+)\s*\])?\s*;/gm;
  const typed = (type: string, size: string | undefined): string => (size ? `${type}[${size}]` : type);
  for (const [, block, body] of source.matchAll(/^\s*layout\s*\(\s*std140\s*\)\s*uniform\s+(\w+)\s*\{([^}]*)\}\s*;/gm)) {
    for (const [, type, name, size] of body!.matchAll(member)) inputs.set(name!, `${block} ${typed(type!, size)}`);
  }
  for (const [, type, name, size] of declaredUniformMatches(source)) inputs.set(name!, `uniform ${typed(type!, size)}`);
  if (shader.stage === 'vertex') {
    for (const [, type, name] of source.matchAll(/^\s*in\s+(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+(\w+)\s*;/gm)) {
      if (!name!.startsWith('vertex_')) inputs.set(name!, `attribute ${type}`);
    }
  }
  return inputs;
}

function declaredUniformMatches(source: string): RegExpMatchArray[] {
  return [...source.matchAll(/^\s*uniform\s+(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+(\w+)\s*(?:\[\s*(\d+)\s*\])?\s*;/gm)];
}

/**
 * The lit inputs of an instanced variant with `slots` light slots: the object's matrices and
 * material from its record in the Instances block (picked by the vertex's instance_copy), the
 * camera and ambient from the Frame block, the lights from the Lights block as vec4s (std140's
 * stride for a vec3 array), no light_count or light_index.
 */
function slotVariantInputs(slots: number): Record<string, string> {
  const expected: Record<string, string> = {
    instance_copy: 'attribute uint', instance_records: `Instances uvec4[${INSTANCES_PER_DRAW * INSTANCE_RECORD_VEC4S}]`,
    view_projection: 'Frame mat4', camera_position: 'Frame vec3', global_ambient: 'Frame vec3',
  };
  if (slots > 0) for (const name of ['light_position', 'light_color', 'light_attenuation']) expected[name] = `Lights vec4[${slots}]`;
  return expected;
}

/** Where an instanced vertex stage takes the seed's per-object values from: its record. */
const FROM_RECORD = ['instance_model()', 'instance_normal_matrix()', 'instance_diffuse()', 'instance_specular()', 'instance_ambient()', 'instance_shininess()'];

const SLOT_COUNTS = Array.from({ length: MAX_LIGHT_COUNT + 1 }, (_, slots) => slots);

describe('the per-vertex (Gouraud) lit programs, one per light count', () => {
  it("the seed's program has the seed's nine uniforms, the three matrices, ambient and light_index", () => {
    expect(seedUniforms.size).toBe(14);
  });

  for (const slots of SLOT_COUNTS) {
    it(`litPerVertex.${slots}: the lit inputs in the vertex stage, and an unrolled sum over slots 0 to ${slots - 1}`, () => {
      const program = litProgramSource(litVariant('vertex', 'highp', slots));
      expect(Object.fromEntries(declaredInputs(program.vertex))).toEqual(slotVariantInputs(slots));
      // The fragment stage only writes the interpolated colour.
      expect(declaredInputs(program.fragment).size).toBe(0);
      expect(program.vertex.parts.map((p) => p.file)).toEqual(['(prelude)', 'src/shaders/frame.glsl', 'src/shaders/instance.glsl', 'src/shaders/lighting.glsl',
        'src/shaders/lightSum.glsl', 'src/shaders/litPerVertex.vert.glsl']);
      expect(program.vertex.source).toMatch(/vertex_intensity = lit_intensity\(n, v, world_position, instance_diffuse\(\), instance_specular\(\), instance_ambient\(\), instance_shininess\(\)\);/);
      for (const value of FROM_RECORD) expect(program.vertex.source).toContain(value);
      const source = preprocessed(program.name, program.vertex);
      // Every slot read at a constant index, each exactly once per array: no loop, no light_index.
      expect(slotsRead(source, 'light_color')).toEqual(SLOT_COUNTS.slice(0, slots));
      expect(slotsRead(source, 'light_position')).toEqual(SLOT_COUNTS.slice(0, slots));
      expect(source).not.toMatch(/\bfor\s*\(/);
      expect(source).toMatch(/global_ambient \* material_a/);
      expect(program.fragment.source).not.toContain('light_weights');
    });
  }
});

describe('the fully per-fragment lit programs, one per light count', () => {
  for (const slots of SLOT_COUNTS) {
    it(`litPerFragment.${slots}: transforms in the vertex stage, and sums slots 0 to ${slots - 1} unrolled in the fragment stage`, () => {
      const program = litProgramSource(litVariant('fragment', 'highp', slots));
      const vertexInputs = declaredInputs(program.vertex);
      const fragmentInputs = declaredInputs(program.fragment);
      const expected = slotVariantInputs(slots);
      // The vertex stage: the object's record and the Frame block (whose camera and ambient it does not read), no lights.
      const vertexOnly = (kind: string): boolean => kind.startsWith('attribute') || kind.startsWith('Instances');
      expect(Object.fromEntries(vertexInputs)).toEqual(Object.fromEntries(Object.entries(expected).filter(([, kind]) => !kind.startsWith('Lights'))));
      expect(Object.fromEntries(fragmentInputs)).toEqual(Object.fromEntries(Object.entries(expected).filter(([, kind]) => !vertexOnly(kind))));
      for (const value of FROM_RECORD) expect(program.vertex.source).toContain(value);
      // Only the world position and the normal are interpolated (the material is flat); to_light is formed per fragment.
      expect([...program.vertex.source.matchAll(/^out\s+vec3\s+(\w+);/gm)].map((match) => match[1])).toEqual(['world_position', 'normal']);
      expect([...preprocessed(program.name, program.vertex).matchAll(/^flat out\s+\w+\s+(\w+);/gm)].map((match) => match[1]))
        .toEqual(['material_diffuse', 'material_specular', 'material_ambient', 'material_shininess']);
      expect(program.fragment.parts.map((p) => p.file)).toEqual(['(prelude)', 'src/shaders/frame.glsl', 'src/shaders/lighting.glsl', 'src/shaders/lightSum.glsl',
        'src/shaders/litPerFragment.frag.glsl']);
      const source = preprocessed(program.name, program.fragment);
      expect(slotsRead(source, 'light_position')).toEqual(SLOT_COUNTS.slice(0, slots));
      expect(slotsRead(source, 'light_color')).toEqual(SLOT_COUNTS.slice(0, slots));
      for (let slot = 0; slot < slots; slot++) expect(source).toMatch(new RegExp(`light_position\\[${slot}\\]\\s*\\.\\s*xyz\\s*-\\s*position`));
      expect(source).not.toMatch(/\bfor\s*\(/);
      expect(source).toMatch(/lit_intensity\(n, v, world_position, material_diffuse, material_specular, material_ambient, material_shininess\)/);
    });
  }
});

describe('the mediump variants', () => {
  it('each runs its fragment stage at mediump and is otherwise its highp program', () => {
    const highpVariants = allLitVariants().filter((variant) => variant.precision === 'highp');
    // The split: one program per mirror role; the slotted modes: each feature set, and the two mirror roles' full one, per count.
    expect(highpVariants.length).toBe(3 + 2 * (MAX_LIGHT_COUNT + 1) * (4 + 2));
    for (const variant of highpVariants) {
      const highp = litProgramSource(variant);
      const mediump = litProgramSource({ ...variant, precision: 'mediump' });
      expect(mediump.name).toBe(highp.name === 'lit' ? 'lit.mediump' : highp.name.replace('.', '.mediump.'));
      expect(mediump.vertex.source, mediump.name).toBe(highp.vertex.source);
      expect(mediump.fragment.source, mediump.name).toBe(highp.fragment.source.replace('precision highp float;', 'precision mediump float;'));
      expect(mediump.fragment.source).toContain('precision mediump float;\nprecision highp int;');
    }
  });

  it('keep distances and attenuation highp, where 16-bit floats overflow past 65504', () => {
    const geometry = ['highp float largest_component(highp vec3 v)', 'highp float length_and_direction(highp vec3 v, out highp vec3 direction)',
      'highp float att_factor(highp vec3 attenuation, highp float d)', 'highp vec2 light_weights('];
    const split = litProgramSource(litVariant('split', 'mediump')).fragment.source;
    for (const declaration of ['in highp vec3 to_light[MAX_LIGHT_COUNT];', 'in highp vec3 to_camera;', 'in highp vec3 normal;',
      'uniform highp vec3 light_color[MAX_LIGHT_COUNT];', 'uniform highp vec3 light_attenuation[MAX_LIGHT_COUNT];', ...geometry]) {
      expect(split).toContain(declaration);
    }
    const full = litProgramSource(litVariant('fragment', 'mediump', 8)).fragment.source;
    for (const declaration of ['in highp vec3 world_position;', 'highp vec4 light_position[LIGHT_ARRAY_SIZE];', 'highp vec3 camera_position;',
      'highp vec3 diffuse_sum', 'highp vec3 specular_sum', ...geometry]) {
      expect(full).toContain(declaration);
    }
  });
});

describe('the variants derived from a scene (no specular code, no attenuation maths)', () => {
  for (const mode of ['vertex', 'fragment'] as const) {
    it(`${mode}: .diffuse drops the specular term, .unattenuated the attFactor, and each is otherwise the full program`, () => {
      const stage = (features: number) => {
        const program = litProgramSource(litVariant(mode, 'highp', 4, features));
        return preprocessed(program.name, mode === 'vertex' ? program.vertex : program.fragment);
      };
      // From light_weights on: the calls it makes and the sum (the helpers it may call are defined before it).
      const body = (source: string): string => source.slice(source.indexOf('highp vec2 light_weights('));
      const specularCall = /specular_term\(n, s,/;
      const attenuationCall = /att_factor\(attenuation, d\)/;
      const full = body(stage(FEATURE_SPECULAR | FEATURE_ATTENUATION));
      expect(full).toMatch(specularCall);
      expect(full).toMatch(attenuationCall);
      expect(full).toMatch(/specular_sum \+=/);
      const diffuse = body(stage(FEATURE_ATTENUATION));
      expect(diffuse).not.toMatch(specularCall);
      expect(diffuse).not.toMatch(/specular_sum \+=/);
      expect(diffuse).toMatch(attenuationCall);
      const unattenuated = body(stage(FEATURE_SPECULAR));
      expect(unattenuated).toMatch(specularCall);
      expect(unattenuated).not.toMatch(attenuationCall);
      const neither = body(stage(0));
      for (const absent of [specularCall, attenuationCall, /specular_sum \+=/]) expect(neither).not.toMatch(absent);
      // Every light still summed at a constant slot.
      for (const source of [diffuse, unattenuated, neither]) expect(slotsRead(source, 'light_color')).toEqual([0, 1, 2, 3]);
    });
  }
});

describe('the mirror roles (planar reflections)', () => {
  const roles = (lighting: 'split' | 'vertex' | 'fragment') => ({
    none: litProgramSource(litVariant(lighting, 'highp', 3)),
    mirrored: litProgramSource(litVariant(lighting, 'highp', 3, ALL_FEATURES, 'mirrored')),
    reflective: litProgramSource(litVariant(lighting, 'highp', 3, ALL_FEATURES, 'reflective')),
  });
  for (const lighting of ['split', 'vertex', 'fragment'] as const) {
    it(`${lighting}: only the mirrored variant cuts at the mirror's plane, only the reflective one reads the mirror image`, () => {
      const { none, mirrored, reflective } = roles(lighting);
      const stages = (program: typeof none) => [preprocessed(`${program.name}-v`, program.vertex), preprocessed(`${program.name}-f`, program.fragment)] as const;
      const [noneVertex, noneFragment] = stages(none);
      const [mirroredVertex, mirroredFragment] = stages(mirrored);
      const [reflectiveVertex, reflectiveFragment] = stages(reflective);
      for (const source of [noneVertex, noneFragment, reflectiveVertex, reflectiveFragment]) expect(source).not.toMatch(/mirror_plane|discard/);
      expect(mirroredVertex).toMatch(/mirror_side\s*=\s*mirror_distance\(/);
      expect(mirroredFragment).toMatch(/if\s*\(\s*mirror_side\s*<\s*0\.0\s*\)\s*discard/);
      for (const source of [noneFragment, mirroredFragment]) expect(source).not.toMatch(/\btexture\s*\(/);
      expect(reflectiveFragment).toMatch(/texture\s*\(\s*reflection\s*,\s*gl_FragCoord\s*\.\s*xy\s*\*\s*reflection_scale\s*\)/);
      expect(reflectiveFragment).toMatch(/with_reflection\(/);
    });
  }

  it('the mirrored emitters cut at the plane as the lit programs do', () => {
    expect(preprocessed('emissive-mirrored-f', EMISSIVE_MIRRORED_SOURCE.fragment)).toMatch(/if\s*\(\s*mirror_side\s*<\s*0\.0\s*\)\s*discard/);
    expect(preprocessed('emissive-f', EMISSIVE_SOURCE.fragment)).not.toMatch(/discard/);
  });
});
