// What an instance costs SwiftShader, in raw WebGL2 with no Ghostlight code: the same 2,500 small
// 12-triangle meshes (a 24-vertex box's count, random triangles a hundredth of clip space across,
// the same each run, into a 32×32 buffer so the pixels cost nothing), drawn (a) as one drawElementsInstanced of 2,500
// instances, (b) as 2,500 one-instance draws, and (c) as 27 drawElements over a buffer that holds
// 96 copies of the mesh, each copy's offset a per-vertex attribute. Ghostlight's instanced batches
// are (a); if (a) costs what (b) does, the GPU runs each instance as its own draw, and only merged
// geometry like (c) saves the per-object cost. Prints the median of 7 frames each; asserts nothing.

import { test } from '@playwright/test';

test('SwiftShader: one instanced draw against a draw per instance against replicated geometry', async ({ page }) => {
  test.setTimeout(600_000);
  await page.goto('about:blank');
  const result = await page.evaluate(() => {
    const canvas = document.createElement('canvas');
    canvas.width = 32;
    canvas.height = 32;
    const gl = canvas.getContext('webgl2')!;
    const program = gl.createProgram()!;
    const sources = [
      [gl.VERTEX_SHADER, '#version 300 es\nin vec3 p; in vec4 offset; void main() { gl_Position = vec4(p * 0.01 + offset.xyz, 1.0); }'],
      [gl.FRAGMENT_SHADER, '#version 300 es\nprecision highp float; out vec4 c; void main() { c = vec4(1.0); }'],
    ] as const;
    for (const [type, source] of sources) {
      const shader = gl.createShader(type)!;
      gl.shaderSource(shader, source);
      gl.compileShader(shader);
      gl.attachShader(program, shader);
    }
    gl.bindAttribLocation(program, 0, 'p');
    gl.bindAttribLocation(program, 1, 'offset');
    gl.linkProgram(program);
    gl.useProgram(program);
    const OBJECTS = 2500;
    const VERTICES = 24;
    const TRIANGLES = 12;
    const COPIES = 96;
    // A fixed linear congruential sequence, so every run draws the same triangles.
    let state = 12345;
    const random = (): number => (state = (Math.imul(state, 1103515245) + 12345) >>> 0) / 2 ** 32;
    const positions = new Float32Array(VERTICES * 3).map(() => random());
    const indices = new Uint16Array(TRIANGLES * 3).map(() => Math.floor(random() * VERTICES));
    const offsets = new Float32Array(OBJECTS * 4).map(() => random() * 2 - 1);
    const buffer = (target: number, data: ArrayBufferView): void => {
      gl.bindBuffer(target, gl.createBuffer());
      gl.bufferData(target, data, gl.STATIC_DRAW);
    };
    const attribute = (location: number, size: number, data: Float32Array, divisor: number): void => {
      buffer(gl.ARRAY_BUFFER, data);
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, size, gl.FLOAT, false, 0, 0);
      gl.vertexAttribDivisor(location, divisor);
    };
    const instanced = gl.createVertexArray()!;
    gl.bindVertexArray(instanced);
    attribute(0, 3, positions, 0);
    attribute(1, 4, offsets, 1);
    buffer(gl.ELEMENT_ARRAY_BUFFER, indices);
    const replicated = gl.createVertexArray()!;
    gl.bindVertexArray(replicated);
    const copyPositions = new Float32Array(COPIES * VERTICES * 3);
    const copyOffsets = new Float32Array(COPIES * VERTICES * 4);
    const copyIndices = new Uint16Array(COPIES * TRIANGLES * 3);
    for (let copy = 0; copy < COPIES; copy++) {
      copyPositions.set(positions, copy * VERTICES * 3);
      for (let v = 0; v < VERTICES; v++) copyOffsets.set(offsets.subarray(copy * 4, copy * 4 + 4), (copy * VERTICES + v) * 4);
      for (let i = 0; i < TRIANGLES * 3; i++) copyIndices[copy * TRIANGLES * 3 + i] = indices[i]! + copy * VERTICES;
    }
    attribute(0, 3, copyPositions, 0);
    attribute(1, 4, copyOffsets, 0);
    buffer(gl.ELEMENT_ARRAY_BUFFER, copyIndices);
    const pixel = new Uint8Array(4);
    const medianOf7 = (draw: () => void): number => {
      const times: number[] = [];
      for (let run = 0; run < 7; run++) {
        const start = performance.now();
        draw();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        times.push(performance.now() - start);
      }
      return times.sort((a, b) => a - b)[3]!;
    };
    return {
      oneInstancedDraw: medianOf7(() => {
        gl.bindVertexArray(instanced);
        gl.drawElementsInstanced(gl.TRIANGLES, TRIANGLES * 3, gl.UNSIGNED_SHORT, 0, OBJECTS);
      }),
      drawPerInstance: medianOf7(() => {
        gl.bindVertexArray(instanced);
        for (let i = 0; i < OBJECTS; i++) gl.drawElementsInstanced(gl.TRIANGLES, TRIANGLES * 3, gl.UNSIGNED_SHORT, 0, 1);
      }),
      replicatedGeometry: medianOf7(() => {
        gl.bindVertexArray(replicated);
        for (let i = 0; i < OBJECTS; i += COPIES) gl.drawElements(gl.TRIANGLES, Math.min(COPIES, OBJECTS - i) * TRIANGLES * 3, gl.UNSIGNED_SHORT, 0);
      }),
    };
  });
  console.log(
    `2,500 objects of 12 triangles, median of 7 frames: one instanced draw ${result.oneInstancedDraw.toFixed(1)} ms, ` +
      `a draw per instance ${result.drawPerInstance.toFixed(1)} ms, 96-copy replicated geometry ${result.replicatedGeometry.toFixed(1)} ms`,
  );
});
