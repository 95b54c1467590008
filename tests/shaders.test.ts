// Every program the renderer can build compiles and links under Khronos' reference compiler as
// GLSL ES 3.00, and the lit program declares the seed's nine uniforms in the seed's stages.

import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { MAX_LIGHT_COUNT } from '../src/lighting/limits';
import { PROGRAM_SOURCES, describeShaderLog, type ComposedShader } from '../src/render/shaderSources';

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
  for (const program of Object.values(PROGRAM_SOURCES)) {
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
      ...PROGRAM_SOURCES.lit.fragment,
      source: PROGRAM_SOURCES.lit.fragment.source.replace('light_reflection(n, v,', 'light_reflection(n, w,'),
    };
    const result = runValidator([writeStage('broken', broken)]);
    expect(result.ok).toBe(false);
    // The log points back at the .glsl file and line a reader can open.
    expect(describeShaderLog(broken, result.output)).toMatch(/src\/shaders\/lit\.frag\.glsl:\d+: \[.*light_reflection/);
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
  const vertexUniforms = declaredUniforms(PROGRAM_SOURCES.lit.vertex);
  const fragmentUniforms = declaredUniforms(PROGRAM_SOURCES.lit.fragment);

  for (const [name, type, stages] of SEED_UNIFORMS) {
    it(`${name}: ${type} in the ${stages} stage`, () => {
      const expectVertex = stages.includes('vertex');
      const expectFragment = stages.includes('fragment');
      expect(vertexUniforms.get(name), `${name} in the vertex stage`).toBe(expectVertex ? type : undefined);
      expect(fragmentUniforms.get(name), `${name} in the fragment stage`).toBe(expectFragment ? type : undefined);
    });
  }

  it('MAX_LIGHT_COUNT is the static #define the loops run to', () => {
    for (const shader of [PROGRAM_SOURCES.lit.vertex, PROGRAM_SOURCES.lit.fragment]) {
      expect(shader.source).toContain(`#define MAX_LIGHT_COUNT ${MAX_LIGHT_COUNT}\n`);
      expect(shader.source).toMatch(/for \(int i = 0; i < MAX_LIGHT_COUNT; \+\+i\) \{\s*(\/\/[^\n]*\s*)?if \(uint\(i\) >= light_count\) break;/);
    }
    expect(MAX_LIGHT_COUNT).toBe(8);
  });
});

describe('the per-vertex (Gouraud) lit program', () => {
  const vertexUniforms = declaredUniforms(PROGRAM_SOURCES.litPerVertex.vertex);
  const fragmentUniforms = declaredUniforms(PROGRAM_SOURCES.litPerVertex.fragment);
  const litUniforms = new Map([...declaredUniforms(PROGRAM_SOURCES.lit.vertex), ...declaredUniforms(PROGRAM_SOURCES.lit.fragment)]);

  it("declares every one of the lit program's uniforms, with the same types, in the vertex stage", () => {
    // The seed's nine, the three matrices, ambient, and light_index (the per-object light selection).
    expect(litUniforms.size).toBe(14);
    expect(Object.fromEntries(vertexUniforms)).toEqual(Object.fromEntries(litUniforms));
    // The fragment stage only writes the interpolated colour.
    expect(fragmentUniforms.size).toBe(0);
  });

  it("evaluates lighting.glsl's light_reflection in the vertex stage, looped to light_count, plus the global ambient", () => {
    const vertex = PROGRAM_SOURCES.litPerVertex.vertex;
    expect(vertex.parts.map((p) => p.file)).toEqual(['(prelude)', 'src/shaders/lighting.glsl', 'src/shaders/lightSum.glsl', 'src/shaders/litPerVertex.vert.glsl']);
    expect(vertex.source).toMatch(/vertex_intensity = lit_intensity\(n, v, world_position\);/);
    expect(vertex.source).toContain(`#define MAX_LIGHT_COUNT ${MAX_LIGHT_COUNT}\n`);
    expect(vertex.source).toMatch(/for \(int i = 0; i < MAX_LIGHT_COUNT; \+\+i\) \{\s*(\/\/[^\n]*\s*)?if \(uint\(i\) >= light_count\) break;\s*int light = light_index\[i\];\s*intensity \+= light_color\[light\] \*\s*light_reflection\(/);
    expect(vertex.source).toMatch(/global_ambient \* ambient/);
    expect(PROGRAM_SOURCES.litPerVertex.fragment.source).not.toContain('light_reflection');
  });
});

describe('the fully per-fragment lit program', () => {
  const vertexUniforms = declaredUniforms(PROGRAM_SOURCES.litPerFragment.vertex);
  const fragmentUniforms = declaredUniforms(PROGRAM_SOURCES.litPerFragment.fragment);
  const litUniforms = new Map([...declaredUniforms(PROGRAM_SOURCES.lit.vertex), ...declaredUniforms(PROGRAM_SOURCES.lit.fragment)]);

  it('transforms in the vertex stage and does all the lighting, with every lit uniform, in the fragment stage', () => {
    expect([...vertexUniforms.keys()].sort()).toEqual(['model', 'normal_matrix', 'view_projection']);
    const lighting = new Map([...litUniforms].filter(([name]) => !vertexUniforms.has(name)));
    expect(Object.fromEntries(fragmentUniforms)).toEqual(Object.fromEntries(lighting));
  });

  it('interpolates the world position and the normal only, and forms to_light in the fragment stage', () => {
    const vertex = PROGRAM_SOURCES.litPerFragment.vertex.source;
    expect([...vertex.matchAll(/^out\s+vec3\s+(\w+);/gm)].map((match) => match[1])).toEqual(['world_position', 'normal']);
    const fragment = PROGRAM_SOURCES.litPerFragment.fragment;
    expect(fragment.parts.map((p) => p.file)).toEqual(['(prelude)', 'src/shaders/lighting.glsl', 'src/shaders/lightSum.glsl', 'src/shaders/litPerFragment.frag.glsl']);
    expect(fragment.source).toMatch(/light_position\[light\] - position/);
    expect(fragment.source).toMatch(/lit_intensity\(n, v, world_position\)/);
  });
});

describe('the mediump variants', () => {
  for (const name of ['lit', 'litPerVertex', 'litPerFragment'] as const) {
    it(`${name}.mediump runs its fragment stage at mediump and is otherwise ${name}`, () => {
      const highp = PROGRAM_SOURCES[name];
      const mediump = PROGRAM_SOURCES[`${name}.mediump`];
      expect(mediump.vertex.source).toBe(highp.vertex.source);
      expect(mediump.fragment.source).toBe(highp.fragment.source.replace('precision highp float;', 'precision mediump float;'));
      expect(mediump.fragment.source).toContain('precision mediump float;\nprecision highp int;');
    });
  }

  it('keep distances and attenuation highp, where 16-bit floats overflow past 65504', () => {
    const split = PROGRAM_SOURCES['lit.mediump'].fragment.source;
    for (const declaration of ['in highp vec3 to_light[MAX_LIGHT_COUNT];', 'in highp vec3 to_camera;', 'in highp vec3 normal;',
      'uniform highp vec3 light_color[MAX_LIGHT_COUNT];', 'uniform highp vec3 light_attenuation[MAX_LIGHT_COUNT];',
      'highp float safe_length(highp vec3 v)', 'highp float att_factor(highp vec3 attenuation, highp float d)']) {
      expect(split).toContain(declaration);
    }
    const full = PROGRAM_SOURCES['litPerFragment.mediump'].fragment.source;
    for (const declaration of ['in highp vec3 world_position;', 'uniform highp vec3 light_position[MAX_LIGHT_COUNT];', 'uniform highp vec3 camera_position;']) {
      expect(full).toContain(declaration);
    }
  });
});
