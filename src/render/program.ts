// Compiling and linking a program; a failure throws with the compiler's log mapped back to the
// .glsl file and line. Also finds the program's uniform locations and insists on the ones the
// renderer will set, so a misspelt name fails at start-up instead of drawing black.

import { ATTRIBUTE_LOCATIONS, UNIFORM_BLOCK_BINDINGS, type UniformBlockName } from './bindings.js';
import { describeShaderLog, type ComposedShader, type ProgramSource } from './shaderSources.js';

export class ShaderBuildError extends Error {
  override name = 'ShaderBuildError';
}

/** What a program must expose once linked: uniforms, and uniform blocks (each bound to its point). */
export interface ProgramInterface {
  readonly uniforms: readonly UniformName[];
  readonly blocks: readonly UniformBlockName[];
}

/** Every uniform name the renderer sets, in any program. */
const ALL_UNIFORMS = [
  'model', 'normal_matrix', 'view_projection', 'light_position', 'light_count', 'light_index', 'camera_position',
  'diffuse', 'specular', 'ambient', 'shininess', 'light_color', 'light_attenuation', 'global_ambient',
  'emission', 'probe_entity', 'probe_kind', 'probe_slot', 'mirror_plane', 'reflection', 'reflection_scale', 'reflectance',
] as const;

export type UniformName = (typeof ALL_UNIFORMS)[number];

export interface LinkedProgram {
  readonly name: string;
  readonly program: WebGLProgram;
  /** Every uniform name the renderer knows; null where this program has none (GL ignores null). */
  readonly uniforms: Readonly<Record<UniformName, WebGLUniformLocation | null>>;
}


function compileStage(gl: WebGL2RenderingContext, programName: string, shader: ComposedShader): WebGLShader {
  const handle = gl.createShader(shader.stage === 'vertex' ? gl.VERTEX_SHADER : gl.FRAGMENT_SHADER);
  if (!handle) throw new ShaderBuildError(`${programName} program: the GL context could not create a ${shader.stage} shader (context lost?)`);
  gl.shaderSource(handle, shader.source);
  gl.compileShader(handle);
  if (!gl.getShaderParameter(handle, gl.COMPILE_STATUS)) {
    const log = describeShaderLog(shader, gl.getShaderInfoLog(handle) ?? '(no log)');
    gl.deleteShader(handle);
    throw new ShaderBuildError(`${programName} program: the ${shader.stage} stage did not compile:\n${log}`);
  }
  return handle;
}

export function buildProgram(
  gl: WebGL2RenderingContext,
  source: ProgramSource,
  required: ProgramInterface,
): LinkedProgram {
  const vertex = compileStage(gl, source.name, source.vertex);
  let fragment: WebGLShader;
  try {
    fragment = compileStage(gl, source.name, source.fragment);
  } catch (error) {
    gl.deleteShader(vertex);
    throw error;
  }
  const program = gl.createProgram();
  if (!program) {
    gl.deleteShader(vertex);
    gl.deleteShader(fragment);
    throw new ShaderBuildError(`${source.name} program: the GL context could not create a program (context lost?)`);
  }
  gl.attachShader(program, vertex);
  gl.attachShader(program, fragment);
  for (const [attribute, location] of Object.entries(ATTRIBUTE_LOCATIONS)) gl.bindAttribLocation(program, location, attribute);
  gl.linkProgram(program);
  gl.deleteShader(vertex);
  gl.deleteShader(fragment);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
    const log = gl.getProgramInfoLog(program) ?? '(no log)';
    gl.deleteProgram(program);
    throw new ShaderBuildError(`${source.name} program: the stages did not link:\n${log}`);
  }
  const uniforms = {} as Record<UniformName, WebGLUniformLocation | null>;
  for (const name of ALL_UNIFORMS) uniforms[name] = gl.getUniformLocation(program, name);
  const missing: string[] = required.uniforms.filter((name) => uniforms[name] === null);
  for (const block of required.blocks) {
    const index = gl.getUniformBlockIndex(program, block);
    if (index === gl.INVALID_INDEX) missing.push(`block ${block}`);
    else gl.uniformBlockBinding(program, index, UNIFORM_BLOCK_BINDINGS[block]);
  }
  if (missing.length > 0) {
    gl.deleteProgram(program);
    throw new ShaderBuildError(
      `${source.name} program: uniform${missing.length > 1 ? 's' : ''} ${missing.join(', ')} not active after linking; ` +
        'each must be declared and used by its stage',
    );
  }
  return { name: source.name, program, uniforms };
}
