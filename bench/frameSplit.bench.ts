// Where a frame's time goes: the page's JavaScript (Ghostlight's step) against the wait for the GPU
// process (the 1-pixel readPixels after it), and the functions that take the most of the page's
// CPU time by Chrome's sampling profiler, on the speed/accuracy scene at 128×128 (where the pixels
// cost little) with 1,000 and 5,000 objects. Prints figures; asserts nothing about time.

import { test } from '@playwright/test';
import { QUALITY_PRESETS } from '../src/settings/quality';
import { ghostlightBench } from './ghostlightBench';
import { benchScene } from './scenes/benchScene';

const FRAMES = 10;

interface ProfileNode {
  id: number;
  callFrame: { functionName: string; url: string; lineNumber: number };
}

for (const objects of [1_000, 5_000]) {
  test(`frame split at 128×128, ${objects} objects`, async ({ page }) => {
    test.setTimeout(600_000);
    const ghostlight = ghostlightBench(page);
    await ghostlight.load(benchScene({ objects, lights: 8, seed: 1 }), { width: 128, height: 128 }, { quality: QUALITY_PRESETS.high });
    await ghostlight.run(5, { glErrorCheck: false });
    const split = await page.evaluate((frames) => {
      const game = window.ghostlight!;
      const renderer = game.world.renderer!;
      const gl = renderer.gl;
      const pixel = new Uint8Array(4);
      const checkErrors = renderer.checkErrors;
      renderer.checkErrors = false;
      let script = 0;
      let wait = 0;
      for (let i = 0; i < frames; i++) {
        const start = performance.now();
        game.step(1);
        const stepped = performance.now();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        script += stepped - start;
        wait += performance.now() - stepped;
      }
      renderer.checkErrors = checkErrors;
      return { script: script / frames, wait: wait / frames };
    }, FRAMES);

    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
    await cdp.send('Profiler.start');
    await ghostlight.run(FRAMES, { glErrorCheck: false });
    const { profile } = (await cdp.send('Profiler.stop')) as unknown as { profile: { nodes: ProfileNode[]; samples: number[]; timeDeltas: number[] } };
    const nodes = new Map(profile.nodes.map((node) => [node.id, node]));
    const selfTime = new Map<string, number>();
    profile.samples.forEach((id, i) => {
      const { functionName, url, lineNumber } = nodes.get(id)!.callFrame;
      const where = `${functionName || '(anonymous)'} ${url.replace(/^.*?\/(src|bench|node_modules)\//, '$1/').replace(/\?.*$/, '')}:${lineNumber + 1}`;
      selfTime.set(where, (selfTime.get(where) ?? 0) + (profile.timeDeltas[i] ?? 0));
    });
    const top = [...selfTime].sort((a, b) => b[1] - a[1]).slice(0, 12);
    console.log(
      `128×128, ${objects} objects, mean of ${FRAMES} frames: script ${split.script.toFixed(1)} ms, waiting for the GPU process ${split.wait.toFixed(1)} ms\n` +
        `most self time over ${FRAMES} frames:\n${top.map(([where, us]) => `  ${(us / 1000).toFixed(1).padStart(8)} ms  ${where}`).join('\n')}`,
    );
  });
}
