// Drawing with a program for the first time costs the GPU driver its pipeline: ANGLE and
// SwiftShader compile their routines for a program at its first draw, not at link. A scene whose
// lights switch on and off meets a light count's program for the first time while it plays, and
// that frame took three times the median (bench/speedAccuracy.bench.ts, independent flicker). So
// the first frame after programs are built draws one triangle with each of them, every vertex put
// behind the camera (clip w = -1) so nothing reaches a pixel, and the later frames find them ready.
// The programs are the shared context's: one game's warm-up serves every game on the page.

import { INSTANCE_RECORD_VEC4S, UNIFORM_BLOCK_BINDINGS } from './bindings.js';
import { FRAME_BLOCK_OFFSETS, sendFrameBlock } from './frameBlock.js';
import type { GpuMesh } from './gpuMesh.js';
import { bindInstanceRange, reserveInstances, uploadInstances } from './instanceStream.js';
import type { LinkedProgram } from './program.js';
import { hasLightSlotVariants } from './litVariant.js';
import type { Renderer } from './renderer.js';

const RECORD_WORDS = INSTANCE_RECORD_VEC4S * 4;
/** A Lights range for the largest program: 8 lights of 3 vec4s. */
const LIGHTS_BYTES = 8 * 48;

/** Draws one clipped triangle with every instanced lit program and the emitters' program not drawn with yet. */
export function warmUpPrograms(renderer: Renderer, mesh: GpuMesh): void {
  const { gl, instances, frameBlock } = renderer;
  const { warmed } = renderer.shared;
  const cold = new Set<LinkedProgram>([renderer.programs.emissive]);
  // The seed's split reads plain uniforms, not these blocks, and draws per object from the first frame anyway.
  if (hasLightSlotVariants(renderer.lighting)) {
    for (const bySlots of [...renderer.litByFeatures, renderer.mirroredPrograms, renderer.reflectivePrograms]) for (const program of bySlots) cold.add(program);
    if (renderer.mirroredPrograms.length > 0) cold.add(renderer.shared.emissiveMirrored!);
  }
  for (const program of cold) if (warmed.has(program)) cold.delete(program);
  if (cold.size === 0) return;
  // Record 0: the identity model, so a vertex's world position is (x, y, z, 1).
  reserveInstances(instances, 1);
  for (let column = 0; column < 4; column++) instances.floats[column * 5] = 1;
  instances.changedFrom = Math.min(instances.changedFrom, 0);
  instances.changedTo = Math.max(instances.changedTo, RECORD_WORDS);
  uploadInstances(gl, instances);
  bindInstanceRange(gl, instances, 0);
  // view_projection that maps every point to clip w = -1: behind the camera, clipped whole.
  frameBlock.data.fill(0);
  frameBlock.data[FRAME_BLOCK_OFFSETS.view_projection / 4 + 15] = -1;
  sendFrameBlock(gl, frameBlock);
  const lights = gl.createBuffer();
  gl.bindBuffer(gl.UNIFORM_BUFFER, lights);
  gl.bufferData(gl.UNIFORM_BUFFER, LIGHTS_BYTES, gl.STREAM_DRAW);
  gl.bindBufferRange(gl.UNIFORM_BUFFER, UNIFORM_BLOCK_BINDINGS.Lights, lights, 0, LIGHTS_BYTES);
  gl.bindVertexArray(mesh.vertexArray);
  for (const program of cold) {
    gl.useProgram(program.program);
    gl.drawElements(gl.TRIANGLES, 3, gl.UNSIGNED_SHORT, 0);
    warmed.add(program);
  }
  gl.bindVertexArray(null);
  gl.deleteBuffer(lights);
  // Record 0 goes back to whatever the next frame writes (compared against these values, so rewritten).
  instances.words.fill(0, 0, RECORD_WORDS);
  instances.changedFrom = 0;
  instances.changedTo = Math.max(instances.changedTo, RECORD_WORDS);
}
