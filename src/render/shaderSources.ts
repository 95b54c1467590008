// Composes every shader program the renderer can build from the .glsl files in src/shaders.
//
// Each part is preceded by `#line 1 <part number>`, so a compiler message "ERROR: 2:14: ..." is
// mapped back to the file and line it came from (see describeShaderLog).

import { MAX_LIGHT_COUNT, SPECULAR_FADE_SLOPE } from '../lighting/limits.js';
import { INSTANCE_RECORD_VEC4S, INSTANCES_PER_DRAW } from './bindings.js';
import type { FragmentPrecision } from './options.js';
import { ALL_FEATURES, FEATURE_ATTENUATION, FEATURE_SPECULAR, hasLightSlotVariants, litVariantLabel, type LitVariant, type MirrorRole } from './litVariant.js';
import frameChunk from '../shaders/frame.glsl?raw';
import instanceChunk from '../shaders/instance.glsl?raw';
import lightingChunk from '../shaders/lighting.glsl?raw';
import litVertex from '../shaders/lit.vert.glsl?raw';
import litFragment from '../shaders/lit.frag.glsl?raw';
import litPerVertexVertex from '../shaders/litPerVertex.vert.glsl?raw';
import litPerVertexFragment from '../shaders/litPerVertex.frag.glsl?raw';
import lightSumChunk from '../shaders/lightSum.glsl?raw';
import litPerFragmentVertex from '../shaders/litPerFragment.vert.glsl?raw';
import litPerFragmentFragment from '../shaders/litPerFragment.frag.glsl?raw';
import emissiveVertex from '../shaders/emissive.vert.glsl?raw';
import emissiveFragment from '../shaders/emissive.frag.glsl?raw';
import presentVertex from '../shaders/present.vert.glsl?raw';
import presentFragment from '../shaders/present.frag.glsl?raw';
import mirrorVertex from '../shaders/mirror.vert.glsl?raw';
import mirrorFragment from '../shaders/mirror.frag.glsl?raw';

export type ShaderStage = 'vertex' | 'fragment';

export interface ShaderPart {
  file: string;
  source: string;
}

export interface ComposedShader {
  stage: ShaderStage;
  /** Files in the order they were joined; part k of a compiler message is parts[k - 1]. */
  parts: readonly ShaderPart[];
  source: string;
}

export interface ProgramSource {
  /** Its label in messages (litVariantLabel for the lit ones); the test instruments build one of theirs. */
  name: string;
  vertex: ComposedShader;
  fragment: ComposedShader;
}

const PRELUDE_FILE = '(prelude)';

/** A GLSL float literal with every digit of the value (8 becomes 8.0, 7.25 stays 7.25). */
function glslFloat(value: number): string {
  return Number.isInteger(value) ? value.toFixed(1) : String(value);
}

// Vertex stages always run at highp (GLSL ES's default there). Integers stay highp everywhere: a
// uniform used in both stages (light_count, light_index) must have one precision in both.
// `slots`: for the variants with light slots, how many lights the program sums (LIGHT_SLOTS), the
// size of its light arrays (LIGHT_ARRAY_SIZE: at least 1, GLSL has no empty arrays), and
// FOR_EACH_LIGHT(ADD), which expands to ADD(0) ADD(1) ... ADD(LIGHT_SLOTS - 1).
// `mirror`: the program's part in planar reflections (MIRRORED cuts at the mirror, REFLECTIVE blends with it).
function prelude(floatPrecision: FragmentPrecision, slots: number | null, features = ALL_FEATURES, mirror: MirrorRole = 'none'): string {
  const lines = [
    `#define HAS_SPECULAR ${features & FEATURE_SPECULAR ? 1 : 0}`,
    `#define HAS_ATTENUATION ${features & FEATURE_ATTENUATION ? 1 : 0}`,
    `#define MIRRORED ${mirror === 'mirrored' ? 1 : 0}`,
    `#define REFLECTIVE ${mirror === 'reflective' ? 1 : 0}`,
    `precision ${floatPrecision} float;`,
    'precision highp int;',
    `#define MAX_LIGHT_COUNT ${MAX_LIGHT_COUNT}`,
    `#define SPECULAR_FADE_SLOPE ${glslFloat(SPECULAR_FADE_SLOPE)}`,
    `#define INSTANCE_RECORD_VEC4S ${INSTANCE_RECORD_VEC4S}`,
    // INSTANCES_PER_DRAW records.
    `#define INSTANCE_BLOCK_VEC4S ${INSTANCES_PER_DRAW * INSTANCE_RECORD_VEC4S}`,
  ];
  if (slots !== null) {
    const each = Array.from({ length: slots }, (_, slot) => `ADD(${slot})`).join(' ');
    lines.push(`#define LIGHT_SLOTS ${slots}`, `#define LIGHT_ARRAY_SIZE ${Math.max(slots, 1)}`, `#define FOR_EACH_LIGHT(ADD) ${each}`);
  }
  return [...lines, ''].join('\n');
}

/**
 * A stage's source: the prelude (precision, limits, light slots), then the files in order; with a
 * mirror role, the reflection chunk of the stage before the last file (the stage's main).
 */
export function composeShader(
  stage: ShaderStage, files: readonly ShaderPart[], floatPrecision: FragmentPrecision = 'highp', slots: number | null = null, features = ALL_FEATURES, mirror: MirrorRole = 'none',
): ComposedShader {
  const withMirror = mirror === 'none' ? files : [...files.slice(0, -1), stage === 'vertex' ? MIRROR_VERTEX : MIRROR_FRAGMENT, files[files.length - 1]!];
  const parts = [{ file: PRELUDE_FILE, source: prelude(floatPrecision, slots, features, mirror) }, ...withMirror];
  const body = parts.map((part, index) => `#line 1 ${index + 1}\n${part.source}`).join('\n');
  return { stage, parts, source: `#version 300 es\n${body}` };
}

/** A .glsl file of src/shaders as a part of a stage, named as compiler messages show it. */
export const shaderPart = (file: string, source: string): ShaderPart => ({ file: `src/shaders/${file}`, source });

const FRAME = shaderPart('frame.glsl', frameChunk);
const INSTANCE = shaderPart('instance.glsl', instanceChunk);
const LIGHTING = shaderPart('lighting.glsl', lightingChunk);
const LIGHT_SUM = shaderPart('lightSum.glsl', lightSumChunk);
const MIRROR_VERTEX = shaderPart('mirror.vert.glsl', mirrorVertex);
const MIRROR_FRAGMENT = shaderPart('mirror.frag.glsl', mirrorFragment);
/** The seed's vertex stage, which the test instruments' surface probe shares. */
export const LIT_VERTEX = shaderPart('lit.vert.glsl', litVertex);

/** A lit variant's two stages, composed when the renderer builds it. */
export function litProgramSource(variant: LitVariant): ProgramSource {
  const { lighting, precision, slots, features, mirror } = variant;
  const name = litVariantLabel(variant);
  if (!hasLightSlotVariants(lighting)) {
    return {
      name,
      vertex: composeShader('vertex', [LIT_VERTEX], 'highp', null, ALL_FEATURES, mirror),
      fragment: composeShader('fragment', [LIGHTING, shaderPart('lit.frag.glsl', litFragment)], precision, null, ALL_FEATURES, mirror),
    };
  }
  if (lighting === 'vertex') {
    // Gouraud: the same sum as per fragment, composed into the vertex stage instead.
    return {
      name,
      vertex: composeShader('vertex', [FRAME, INSTANCE, LIGHTING, LIGHT_SUM, shaderPart('litPerVertex.vert.glsl', litPerVertexVertex)], 'highp', slots, features, mirror),
      fragment: composeShader('fragment', [shaderPart('litPerVertex.frag.glsl', litPerVertexFragment)], precision, slots, features, mirror),
    };
  }
  return {
    name,
    vertex: composeShader('vertex', [FRAME, INSTANCE, shaderPart('litPerFragment.vert.glsl', litPerFragmentVertex)], 'highp', slots, features, mirror),
    fragment: composeShader('fragment', [FRAME, LIGHTING, LIGHT_SUM, shaderPart('litPerFragment.frag.glsl', litPerFragmentFragment)], precision, slots, features, mirror),
  };
}

/** The emitters' program: their emission, unlit. */
export const EMISSIVE_SOURCE: ProgramSource = {
  name: 'emissive',
  vertex: composeShader('vertex', [FRAME, INSTANCE, shaderPart('emissive.vert.glsl', emissiveVertex)]),
  fragment: composeShader('fragment', [shaderPart('emissive.frag.glsl', emissiveFragment)]),
};

/** The emitters' program in the mirrored pass: cut at the mirror's plane. */
export const EMISSIVE_MIRRORED_SOURCE: ProgramSource = {
  name: 'emissive.mirrored',
  vertex: composeShader('vertex', [FRAME, INSTANCE, shaderPart('emissive.vert.glsl', emissiveVertex)], 'highp', null, ALL_FEATURES, 'mirrored'),
  fragment: composeShader('fragment', [shaderPart('emissive.frag.glsl', emissiveFragment)], 'highp', null, ALL_FEATURES, 'mirrored'),
};

/** Copies a float-depth frame target to the canvas. */
export const PRESENT_SOURCE: ProgramSource = {
  name: 'present',
  vertex: composeShader('vertex', [shaderPart('present.vert.glsl', presentVertex)]),
  fragment: composeShader('fragment', [shaderPart('present.frag.glsl', presentFragment)]),
};

/**
 * Rewrites a compiler log's "0:12:" / "2:14:" locations as "src/shaders/lit.frag.glsl:14:", the
 * form a reader can open, and quotes the offending line.
 */
export function describeShaderLog(shader: ComposedShader, log: string): string {
  return log
    .split('\n')
    .filter((line) => line.trim() !== '')
    .map((line) =>
      line.replace(/\b(\d+):(\d+):/, (match, partText: string, lineText: string) => {
        const sourcePart = shader.parts[Number(partText) - 1];
        if (!sourcePart) return match;
        const lineNumber = Number(lineText);
        const quoted = sourcePart.source.split('\n')[lineNumber - 1]?.trim();
        return `${sourcePart.file}:${lineNumber}:${quoted ? ` [${quoted}]` : ''}`;
      }),
    )
    .join('\n');
}
