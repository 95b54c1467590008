// The pixels × lights floor of the head-to-head: what no forward renderer of the scene can beat,
// each covered pixel shaded once with every light and nothing else. One draw of a full-screen
// triangle, scissored to as many pixels as Ghostlight's frame covers (`?pixels=`), runs
// Ghostlight's own per-fragment light sum (src/shaders/lighting.glsl, lightSum.glsl) over the
// scene's lights: no geometry, no overdraw, no per-object data, no culling or sorting. Each pixel
// gets its own position and normal (from its coordinates), so the compiler cannot fold the lights.
// Driven through window.peerBench as the peers are (bench/pages/peerDriver.ts, floorPage).

import { ALL_FEATURES } from '../../src/render/litVariant';
import { composeShader, shaderPart } from '../../src/render/shaderSources';
import lightingChunk from '../../src/shaders/lighting.glsl?raw';
import lightSumChunk from '../../src/shaders/lightSum.glsl?raw';
import type { BenchScene } from '../scenes/benchScene';
import { exposePeerBench, type EngineScene } from './peerPage';
import type { BenchSize } from './three';

const VERTEX = shaderPart('floor (vertex)', `
void main() {
  // The full-screen triangle: (-1, -1), (3, -1), (-1, 3).
  gl_Position = vec4(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1), 0.0, 1.0);
}
`);

const UNIFORMS = shaderPart('floor (uniforms)', `
uniform highp vec3 camera_position;
uniform vec3 global_ambient;
uniform highp vec4 field;
uniform vec3 material_d;
uniform vec3 material_s;
uniform vec3 material_a;
uniform uint material_f;
`);

const MAIN = shaderPart('floor (main)', `
out vec4 frag_color;
void main() {
  highp vec2 uv = gl_FragCoord.xy * field.zw;
  highp vec3 position = vec3(field.x * (uv.x - 0.5), 0.0, field.y * (uv.y - 0.5));
  vec3 n = safe_normalize(vec3(uv.x - 0.5, 1.0, uv.y - 0.5));
  vec3 v = safe_normalize(camera_position - position);
  frag_color = vec4(lit_intensity(n, v, position, material_d, material_s, material_a, material_f), 1.0);
}
`);

function compile(gl: WebGL2RenderingContext, type: number, source: string): WebGLShader {
  const shader = gl.createShader(type)!;
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) throw new Error(`the floor's shader did not compile: ${gl.getShaderInfoLog(shader)}`);
  return shader;
}

function coveredPixels(size: BenchSize): number {
  const asked = Number(new URLSearchParams(location.search).get('pixels'));
  const all = size.width * size.height;
  if (!(Number.isInteger(asked) && asked >= 1 && asked <= all)) throw new Error(`pixels=${asked}: expected the covered pixels, a whole number from 1 to ${all}`);
  return asked;
}

function buildFloor(canvas: HTMLCanvasElement, scene: BenchScene, size: BenchSize): EngineScene {
  const gl = canvas.getContext('webgl2', { antialias: false, depth: false, preserveDrawingBuffer: false });
  if (!gl) throw new Error('the floor page got no WebGL2 context');
  const lights = scene.lights.length;
  const pixels = coveredPixels(size);
  const program = gl.createProgram()!;
  gl.attachShader(program, compile(gl, gl.VERTEX_SHADER, composeShader('vertex', [VERTEX]).source));
  gl.attachShader(program, compile(gl, gl.FRAGMENT_SHADER, composeShader('fragment', [UNIFORMS, shaderPart('lighting.glsl', lightingChunk), shaderPart('lightSum.glsl', lightSumChunk), MAIN], 'highp', lights, ALL_FEATURES).source));
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(`the floor's program did not link: ${gl.getProgramInfoLog(program)}`);
  gl.useProgram(program);

  // The Lights block as lightSum.glsl reads it: positions, colours, attenuations, a vec4 each.
  const block = new Float32Array(lights * 12);
  const write = (k: number, shining: boolean): void => {
    const light = scene.lights[k]!;
    block.set([...light.position, 1], k * 4);
    block.set(shining ? [...light.color, 1] : [0, 0, 0, 1], (lights + k) * 4);
    block.set([...light.attenuation, 0], (2 * lights + k) * 4);
  };
  scene.lights.forEach((_, k) => write(k, true));
  const buffer = gl.createBuffer();
  gl.bindBuffer(gl.UNIFORM_BUFFER, buffer);
  gl.bufferData(gl.UNIFORM_BUFFER, block, gl.DYNAMIC_DRAW);
  gl.uniformBlockBinding(program, gl.getUniformBlockIndex(program, 'Lights'), 0);
  gl.bindBufferBase(gl.UNIFORM_BUFFER, 0, buffer);

  const material = scene.objects[0]!.material;
  const at = (name: string): WebGLUniformLocation | null => gl.getUniformLocation(program, name);
  gl.uniform3fv(at('camera_position'), scene.camera.position);
  gl.uniform3fv(at('global_ambient'), scene.globalAmbient);
  // The field's extent in x and z, and the pixel-to-[0, 1] scale.
  const extent = Math.max(...scene.objects.map((o) => Math.max(Math.abs(o.position[0]), Math.abs(o.position[2])))) * 2 + 1;
  gl.uniform4f(at('field'), extent, extent, 1 / size.width, 1 / size.height);
  gl.uniform3fv(at('material_d'), material.diffuse);
  gl.uniform3fv(at('material_s'), material.specular);
  gl.uniform3fv(at('material_a'), material.diffuse);
  gl.uniform1ui(at('material_f'), material.shininess);

  // As many pixels as Ghostlight's frame covers: whole rows, then part of one.
  const rows = Math.floor(pixels / size.width);
  const rest = pixels - rows * size.width;
  gl.viewport(0, 0, size.width, size.height);
  gl.enable(gl.SCISSOR_TEST);
  const ghosts = scene.flicker?.lights ?? [];
  let dirty = false;
  return {
    gl,
    ghostCount: ghosts.length,
    setGhost(index, shining) {
      write(ghosts[index]!, shining);
      dirty = true;
    },
    render() {
      if (dirty) {
        gl.bufferSubData(gl.UNIFORM_BUFFER, 0, block);
        dirty = false;
      }
      gl.disable(gl.SCISSOR_TEST);
      gl.clearColor(scene.clearColor[0], scene.clearColor[1], scene.clearColor[2], 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      gl.enable(gl.SCISSOR_TEST);
      gl.scissor(0, 0, size.width, rows);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      if (rest > 0) {
        gl.scissor(0, rows, rest, 1);
        gl.drawArrays(gl.TRIANGLES, 0, 3);
      }
    },
    counts: () => ({ drawCalls: rest > 0 ? 2 : 1, lightsEvaluated: pixels * lights }),
    dispose() {
      gl.deleteProgram(program);
      gl.deleteBuffer(buffer);
    },
  };
}

exposePeerBench('pixels × lights floor', buildFloor);
