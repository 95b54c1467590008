// How many fragments Ghostlight shades per pixel it covers, on the head-to-head scenes: the share
// of the frame's lit-fragment work that the pixels × lights floor (bench/pages/floor.ts, each
// covered pixel once) does not do. Before the page loads, the lit programs' fragment stage is made
// to add 1/255 to red with blending on, so a pixel's red, less the clear colour's, counts the
// fragments that passed the depth test there. Prints figures and writes bench/results/overdraw.json;
// asserts only that the count is sane (no pixel near saturation, something covered).
//
//   npx playwright test -c bench/playwright.config.ts overdraw

import { mkdirSync, writeFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { benchScene } from './scenes/benchScene';
import { ghostlightBench } from './ghostlightBench';
import { HEAD_TO_HEAD_WORKLOADS } from './workloads';

/** In the page, before its script: every lit program counts its fragments instead of shading them. */
function countLitFragments(): void {
  const proto = WebGL2RenderingContext.prototype;
  const counting = new WeakSet<WebGLShader>();
  const countingPrograms = new WeakSet<WebGLProgram>();
  const { shaderSource, attachShader, useProgram } = proto;
  const shaded = 'frag_color = vec4(intensity, 1.0);';
  proto.shaderSource = function (this: WebGL2RenderingContext, shader: WebGLShader, source: string) {
    if (!source.includes(shaded)) return shaderSource.call(this, shader, source);
    counting.add(shader);
    return shaderSource.call(this, shader, source.replace(shaded, 'frag_color = vec4(1.0 / 255.0, 0.0, 0.0, 0.0);'));
  };
  proto.attachShader = function (this: WebGL2RenderingContext, program: WebGLProgram, shader: WebGLShader) {
    if (counting.has(shader)) countingPrograms.add(program);
    return attachShader.call(this, program, shader);
  };
  proto.useProgram = function (this: WebGL2RenderingContext, program: WebGLProgram | null) {
    if (program && countingPrograms.has(program)) {
      this.enable(this.BLEND);
      this.blendFunc(this.ONE, this.ONE);
    } else {
      this.disable(this.BLEND);
    }
    return useProgram.call(this, program);
  };
}

test('lit fragments per covered pixel, on the head-to-head scenes', async ({ browser }) => {
  test.setTimeout(600_000);
  const rows = [];
  for (const workload of HEAD_TO_HEAD_WORKLOADS) {
    const page = await browser.newPage();
    await page.addInitScript(countLitFragments);
    const scene = benchScene({ objects: workload.objects, lights: 8, seed: 1 });
    const ghostlight = ghostlightBench(page);
    await ghostlight.load(scene, workload);
    await ghostlight.run(1, { glErrorCheck: false });
    const frame = await ghostlight.readPixels();
    const clear = Math.round(scene.clearColor[0] * 255);
    let covered = 0;
    let fragments = 0;
    let deepest = 0;
    for (let i = 0; i < frame.width * frame.height; i++) {
      const count = frame.rgba[i * 4]! - clear;
      if (count <= 0) continue;
      covered++;
      fragments += count;
      deepest = Math.max(deepest, count);
    }
    const stats = await ghostlight.frameStats();
    console.log(
      `${workload.width}×${workload.height}, ${workload.objects} objects: ${covered} pixels covered (${((100 * covered) / (frame.width * frame.height)).toFixed(1)} %), ` +
        `${fragments} lit fragments, ${(fragments / covered).toFixed(3)} per covered pixel, at most ${deepest}; ${stats.drawCalls} draw calls`,
    );
    // A count that reaches 255 would have saturated: the figure would be too low.
    expect(deepest).toBeLessThan(255 - clear);
    expect(covered).toBeGreaterThan(0);
    rows.push({ ...workload, covered, fragments, perCoveredPixel: fragments / covered, deepest, drawCalls: stats.drawCalls });
    await page.close();
  }
  mkdirSync('bench/results', { recursive: true });
  writeFileSync('bench/results/overdraw.json', `${JSON.stringify({ date: new Date().toISOString(), lights: 8, rows }, null, 2)}\n`);
});
