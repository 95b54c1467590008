// The per-instance records: written from the components, compared as they are written, and only the
// span that changed is uploaded, so a still scene sends nothing to the GPU frame after frame.

import { describe, expect, it } from 'vitest';
import type { GhostlightWorld } from '../../src/ecs/world';
import { createInstanceStream, reserveInstances, uploadInstances, writeLitInstance } from '../../src/render/instanceStream';

/** Records what uploadInstances sends: [byte offset, floats] per call. */
function recordingGl() {
  const uploads: [offset: number, floats: number][] = [];
  const gl = {
    UNIFORM_BUFFER: 0x8a11, DYNAMIC_DRAW: 0x88e8, UNIFORM_BUFFER_OFFSET_ALIGNMENT: 0x8a34,
    getParameter: () => 256, createBuffer: () => ({}), bindBuffer: () => {},
    bufferData: (_target: number, data: Float32Array) => uploads.push([0, data.length]),
    bufferSubData: (_target: number, offset: number, _data: Float32Array, _from: number, length: number) => uploads.push([offset, length]),
  };
  return { gl: gl as unknown as WebGL2RenderingContext, uploads };
}

/** The camera the records are written relative to: far out, so that a missing subtraction shows. */
const CAMERA = [1e7, -2e6, 0.5];

function worldOf(objects: number): GhostlightWorld {
  const range = (make: (eid: number) => Float32Array | Float64Array) => Array.from({ length: objects }, (_, eid) => make(eid));
  // Each model matrix is all `eid` but its translation, which is CAMERA + eid + 0.25.
  const model = (eid: number) => {
    const matrix = new Float64Array(16).fill(eid);
    for (let k = 0; k < 3; k++) matrix[12 + k] = CAMERA[k]! + eid + 0.25;
    return matrix;
  };
  return {
    view: { cameraPosition: new Float64Array(CAMERA) },
    components: {
      TransformationMatrix: { model: range(model), normal: range((eid) => new Float32Array(9).fill(-eid)) },
      ObjectMaterial: {
        diffuse: range(() => new Float32Array([0.5, 0.25, 1])), specular: range(() => new Float32Array(3)), ambient: range(() => new Float32Array([0.1, 0.1, 0.1])),
        shininess: Array.from({ length: objects }, (_, eid) => eid * 3),
        reflectance: Array.from({ length: objects }, () => 0),
      },
    },
  } as unknown as GhostlightWorld;
}

describe('the instance stream', () => {
  it('uploads everything once, then only the records that changed, and nothing for a still frame', () => {
    const { gl, uploads } = recordingGl();
    const stream = createInstanceStream(gl);
    const world = worldOf(100);
    const frame = () => {
      reserveInstances(stream, 100);
      for (let i = 0; i < 100; i++) writeLitInstance(stream, i, world, i, world.components.TransformationMatrix.model[i]!);
      uploads.length = 0;
      uploadInstances(gl, stream);
      return [...uploads];
    };
    const first = frame();
    expect(first).toHaveLength(1);
    expect(first[0]![1]).toBeGreaterThanOrEqual(100 * 64);
    // The records hold the components as instance.glsl reads them (a record is 64 words): entity
    // 7's model in vec4s 0-3 (its translation relative to the camera, subtracted in float64), its
    // normal matrix's columns in 4-6, diffuse in 7, shininess a uint in 10 and the reflectance after it.
    expect(Array.from(stream.floats.subarray(7 * 64, 7 * 64 + 16))).toEqual([...new Array(12).fill(7), 7.25, 7.25, 7.25, 7]);
    expect(Array.from(stream.floats.subarray(7 * 64 + 16, 7 * 64 + 28))).toEqual([-7, -7, -7, 0, -7, -7, -7, 0, -7, -7, -7, 0]);
    expect(Array.from(stream.floats.subarray(7 * 64 + 28, 7 * 64 + 31))).toEqual([0.5, 0.25, 1]);
    expect(stream.words[7 * 64 + 40]).toBe(21);
    expect(stream.floats[7 * 64 + 41]).toBe(0);
    expect(frame()).toEqual([]);
    world.components.TransformationMatrix.model[40]![12] += 2.5;
    world.components.ObjectMaterial.shininess[42] = 1;
    // Records 40 to 42: from record 40's first word to record 42's reflectance (word 41 of its 64), the last a lit record writes.
    expect(frame()).toEqual([[40 * 256, 2 * 64 + 42]]);
    world.components.ObjectMaterial.reflectance[3] = 0.25;
    expect(frame()).toEqual([[3 * 256, 42]]);
    expect(stream.floats[3 * 64 + 41]).toBe(0.25);
    expect(frame()).toEqual([]);
    // A camera that moves moves every object relative to it: every record goes up again.
    const camera = world.view.cameraPosition as Float64Array;
    camera[0] = camera[0]! + 1;
    expect(frame()).toEqual([[0, 99 * 64 + 42]]);
    expect(stream.floats[7 * 64 + 12]).toBe(6.25);
  });
});
