// The browser half of the soak: the game played for many frames in one page, through level
// completions, game overs and restarts (each a new scene: new meshes, new buffers), with the live
// GL objects counted by kind (every create* minus its delete*) and the JS heap read after a full
// collection. At every restart the game is in the same state (level 1 just loaded), so the counts
// there must be the same each time: anything a scene change or a frame forgets to give back shows
// as a rising count. npm test runs a short version; `npm run soak:browser` runs 10,000 frames.
//
// Environment: GHOSTLIGHT_GL_SOAK_FRAMES (default 1,200).

import { expect, test, type Page } from '@playwright/test';
import { openGame } from './support/gamePage';
import { countGlObjects } from './support/glObjectCounts';
import { heapSummary, largestGrowth, type HeapSummary } from './support/heapSnapshot';

const FRAMES = Number(process.env.GHOSTLIGHT_GL_SOAK_FRAMES ?? 1200);
if (!(Number.isInteger(FRAMES) && FRAMES >= 600)) throw new Error(`GHOSTLIGHT_GL_SOAK_FRAMES is ${process.env.GHOSTLIGHT_GL_SOAK_FRAMES}; expected a whole number of frames >= 600`);
/** Frames between restarts: long enough to finish both tiny levels (and lose some lives). */
const CYCLE = 300;
interface Checkpoint {
  frame: number;
  gl: Record<string, number>;
  heapBytes: number;
  entities: number;
}

test(`${FRAMES} frames of play through level changes and restarts leave the GL object count and the heap flat`, async ({ page }) => {
  test.setTimeout(60_000 + FRAMES * 60);
  await countGlObjects(page);
  const game = await openGame(page, { level: 'tiny,tiny-east', play: true, width: 96, height: 64 });
  const cdp = await page.context().newCDPSession(page);
  const checkpoint = async (frame: number): Promise<Checkpoint> => {
    await cdp.send('HeapProfiler.collectGarbage');
    const { usedSize } = await cdp.send('Runtime.getHeapUsage');
    const { gl, entities } = await page.evaluate(() => ({
      gl: window.liveGlObjects!(),
      entities: window.ghostlightGame!.instance.world.queries.litDrawables().length + window.ghostlightGame!.instance.world.queries.emissiveDrawables().length,
    }));
    return { frame, gl, heapBytes: usedSize, entities };
  };

  const checkpoints: Checkpoint[] = [];
  /** Heap snapshots at the second restart and the last, for what grew between them. */
  let warmHeap: HeapSummary | null = null;
  const seen = { levelChanges: 0, gameOvers: 0, wins: 0 };
  let frame = 0;
  while (frame < FRAMES) {
    // One call a cycle, the same function each time: the page compiles it once, and the harness
    // adds nothing to the heap it measures.
    const events = await page.evaluate(({ frames, first }) => {
      const g = window.ghostlightGame!;
      g.restart();
      g.step(1);
      const keys = ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown'];
      const counted = { levelChanges: 0, gameOvers: 0, wins: 0 };
      let level = g.state().level;
      for (let i = 0; i < frames; i++) {
        // Left first (the pellets are there), then a turn now and then (the corridor mostly refuses it).
        if ((first + i) % 40 === 0) g.press(keys[Math.floor((first + i) / 40) % 4]!);
        g.step(1);
        const state = g.state();
        if (state.level !== level) counted.levelChanges++;
        level = state.level;
        if (state.screen === 'gameOver' || state.screen === 'won') {
          if (state.screen === 'gameOver') counted.gameOvers++;
          else counted.wins++;
          g.restart();
        }
      }
      g.restart();
      g.step(1);
      return counted;
    }, { frames: CYCLE, first: frame });
    seen.levelChanges += events.levelChanges;
    seen.gameOvers += events.gameOvers;
    seen.wins += events.wins;
    frame += CYCLE;
    checkpoints.push(await checkpoint(frame));
    if (checkpoints.length === 2) warmHeap = await heapSummary(cdp);
  }
  const lastHeap = await heapSummary(cdp);

  const first = checkpoints[0]!;
  const last = checkpoints.at(-1)!;
  console.log(`GL soak: ${frame} frames, ${checkpoints.length} restarts, ${seen.levelChanges} level changes, ${seen.wins} wins, ${seen.gameOvers} game overs`);
  console.log(`  GL objects at the first restart ${JSON.stringify(first.gl)}, at the last ${JSON.stringify(last.gl)}`);
  // The first cycle compiles and caches what every later one reuses: the heap is judged from the second restart.
  const warm = checkpoints[1]!;
  const growth = last.heapBytes - warm.heapBytes;
  const engineGrowth = lastHeap.engineBytes - warmHeap!.engineBytes;
  const objectGrowth = lastHeap.totalBytes - lastHeap.engineBytes - (warmHeap!.totalBytes - warmHeap!.engineBytes);
  console.log(`  heap after GC: ${warm.heapBytes} B at the second restart, ${last.heapBytes} B at the last (${growth >= 0 ? '+' : ''}${growth} B)`);
  console.log(`  of the heap snapshots' growth: ${engineGrowth} B V8's code and internals, ${objectGrowth} B the page's objects`);
  console.log(`  heap at each restart (KB): ${checkpoints.map((c) => Math.round(c.heapBytes / 1024)).join(', ')}`);
  console.log(`  drawables at each restart: ${checkpoints.map((c) => c.entities).join(', ')}`);

  // The play went through what creates and frees GL objects: scenes loaded for level changes.
  expect(seen.levelChanges).toBeGreaterThan(0);
  // The same state each restart: the same GL objects, kind by kind, and the same drawables.
  for (const c of checkpoints) {
    expect(c.gl, `GL objects at frame ${c.frame}`).toEqual(first.gl);
    expect(c.entities, `drawables at frame ${c.frame}`).toBe(first.entities);
  }
  // What the page keeps, V8's own aside: within 32 KB from the second restart to the last (one
  // scene kept a cycle, entities, meshes and all, is far more). V8's code and caches grow for a
  // while as it re-optimises, then stop (520 to 535 KB over 32 cycles in two 10,000-frame runs,
  // two thirds of it in the first ten).
  expect(objectGrowth, largestGrowth(warmHeap!, lastHeap)).toBeLessThan(32 * 1024);
  await game.expectClean();
});
