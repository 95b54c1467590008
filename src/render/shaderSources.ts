// Composes every shader program the renderer can build from the .glsl files in src/shaders.
//
// Each part is preceded by `#line 1 <part number>`, so a compiler message "ERROR: 2:14: ..." is
// mapped back to the file and line it came from (see describeShaderLog).

import { MAX_LIGHT_COUNT, SPECULAR_FADE_SLOPE } from '../lighting/limits';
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
import surfaceProbeFragment from '../shaders/surfaceProbe.frag.glsl?raw';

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
  name: ProgramName;
  vertex: ComposedShader;
  fragment: ComposedShader;
}

import type { FragmentPrecision, LightingMode } from '../app/quality';

/** The lit variants: 'lit' is the seed's program (split, highp); the rest trade speed for accuracy. */
export type LitProgramName = 'lit' | 'litPerVertex' | 'litPerFragment' | 'lit.mediump' | 'litPerVertex.mediump' | 'litPerFragment.mediump';
export type ProgramName = LitProgramName | 'emissive' | 'surfaceProbe';

const LIT_BASE_NAMES: Readonly<Record<LightingMode, 'lit' | 'litPerVertex' | 'litPerFragment'>> = {
  split: 'lit',
  vertex: 'litPerVertex',
  fragment: 'litPerFragment',
};

export function litProgramName(lighting: LightingMode, precision: FragmentPrecision): LitProgramName {
  const base = LIT_BASE_NAMES[lighting];
  return precision === 'highp' ? base : `${base}.mediump`;
}

const PRELUDE_FILE = '(prelude)';

/** A GLSL float literal with every digit of the value (8 becomes 8.0, 7.25 stays 7.25). */
function glslFloat(value: number): string {
  return Number.isInteger(value) ? value.toFixed(1) : String(value);
}

// Vertex stages always run at highp (GLSL ES's default there). Integers stay highp everywhere: a
// uniform used in both stages (light_count, light_index) must have one precision in both.
function prelude(floatPrecision: FragmentPrecision): string {
  return [
    `precision ${floatPrecision} float;`,
    'precision highp int;',
    `#define MAX_LIGHT_COUNT ${MAX_LIGHT_COUNT}`,
    `#define SPECULAR_FADE_SLOPE ${glslFloat(SPECULAR_FADE_SLOPE)}`,
    '',
  ].join('\n');
}

function compose(stage: ShaderStage, files: readonly ShaderPart[], floatPrecision: FragmentPrecision = 'highp'): ComposedShader {
  const parts = [{ file: PRELUDE_FILE, source: prelude(floatPrecision) }, ...files];
  const body = parts.map((part, index) => `#line 1 ${index + 1}\n${part.source}`).join('\n');
  return { stage, parts, source: `#version 300 es\n${body}` };
}

const part = (file: string, source: string): ShaderPart => ({ file: `src/shaders/${file}`, source });

const LIGHTING = part('lighting.glsl', lightingChunk);
const LIGHT_SUM = part('lightSum.glsl', lightSumChunk);
const LIT_VERTEX = part('lit.vert.glsl', litVertex);

function litVariants(precision: FragmentPrecision): Record<string, ProgramSource> {
  const name = (lighting: LightingMode): LitProgramName => litProgramName(lighting, precision);
  return {
    [name('split')]: {
      name: name('split'),
      vertex: compose('vertex', [LIT_VERTEX]),
      fragment: compose('fragment', [LIGHTING, part('lit.frag.glsl', litFragment)], precision),
    },
    // Gouraud: the same formula, composed into the vertex stage instead.
    [name('vertex')]: {
      name: name('vertex'),
      vertex: compose('vertex', [LIGHTING, LIGHT_SUM, part('litPerVertex.vert.glsl', litPerVertexVertex)]),
      fragment: compose('fragment', [part('litPerVertex.frag.glsl', litPerVertexFragment)], precision),
    },
    [name('fragment')]: {
      name: name('fragment'),
      vertex: compose('vertex', [part('litPerFragment.vert.glsl', litPerFragmentVertex)]),
      fragment: compose('fragment', [LIGHTING, LIGHT_SUM, part('litPerFragment.frag.glsl', litPerFragmentFragment)], precision),
    },
  };
}

/** Every program the renderer can build; the shader validation test walks this same list. */
export const PROGRAM_SOURCES = {
  ...litVariants('highp'),
  ...litVariants('mediump'),
  emissive: {
    name: 'emissive',
    vertex: compose('vertex', [part('emissive.vert.glsl', emissiveVertex)]),
    fragment: compose('fragment', [part('emissive.frag.glsl', emissiveFragment)]),
  },
  surfaceProbe: {
    name: 'surfaceProbe',
    vertex: compose('vertex', [LIT_VERTEX]),
    fragment: compose('fragment', [part('surfaceProbe.frag.glsl', surfaceProbeFragment)]),
  },
} as Readonly<Record<ProgramName, ProgramSource>>;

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
