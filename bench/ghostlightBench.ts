// The Ghostlight side of the side-by-side benchmark: load / run / readPixels on the room page
// (the bare renderer, deterministic mode), shaped like the three.js page's (bench/pages/three.ts),
// so that a benchmark drives both through one RendererBench interface.
//
// What a timed frame is: window.ghostlight.step(1) (the whole pipeline: GhostSystem, light setup,
// matrices, drawing) and then a 1-pixel gl.readPixels, which waits for the GPU. In deterministic
// mode step(1) also ends with gl.getError() (Stop3DDraw: renderer.checkErrors), a round trip to the
// GPU process that three.js does not make; it is timed by default, as the page runs it, and
// `glErrorCheck: false` switches it off for the run to show what it costs.

import type { Page } from '@playwright/test';
import { QUALITY_PRESETS, type RenderQuality } from '../src/app/quality';
import { BENCH_WORLD_SEED, DEFAULT_FLICKER_EVERY, FIXED_STEP, toSceneDescription, type BenchScene } from './scenes/benchScene';
import { installLinkCounter } from './pages/linkCounter';
import type { BenchLoadOptions, BenchRunOptions, BenchRunResult, BenchSize, PixelFrame, RendererBench } from './pages/threeDriver';

export interface GhostlightLoadOptions extends BenchLoadOptions {
  /** Default QUALITY_PRESETS.high (full resolution, per fragment, 8 lights). */
  quality?: RenderQuality;
}

export interface GhostlightRunOptions extends BenchRunOptions {
  /** gl.getError() at the end of each step, as deterministic mode does; default true. */
  glErrorCheck?: boolean;
}

export interface GhostlightBench extends RendererBench {
  load(scene: BenchScene, size: BenchSize, options?: GhostlightLoadOptions): Promise<void>;
  run(frames: number, options?: GhostlightRunOptions): Promise<BenchRunResult>;
}

const counted = new WeakSet<Page>();

export function ghostlightBench(page: Page): GhostlightBench {
  return {
    name: 'Ghostlight',
    async load(scene, size, options = {}) {
      // Before the page's script runs: the renderer links all its programs at start-up.
      if (!counted.has(page)) {
        await page.addInitScript(installLinkCounter);
        counted.add(page);
      }
      await page.setViewportSize({ width: Math.max(size.width, 320), height: Math.max(size.height, 240) });
      const seed = options.flickerSeed ?? BENCH_WORLD_SEED;
      await page.goto(`/?scene=room&deterministic&seed=${seed}&size=${size.width}x${size.height}`);
      await page.waitForFunction(() => document.body.dataset.ghostlight !== undefined);
      const state = await page.evaluate(() => document.body.dataset.ghostlight);
      if (state !== 'ready') {
        const panel = await page.evaluate(() => document.querySelector('.ghostlight-error')?.textContent ?? 'no error panel');
        throw new Error(`Ghostlight did not start (state "${state}"): ${panel}`);
      }
      const description = toSceneDescription(scene, { fixedStep: FIXED_STEP, flickerEvery: options.flickerEvery ?? DEFAULT_FLICKER_EVERY });
      const quality = options.quality ?? QUALITY_PRESETS.high;
      await page.evaluate(
        ({ description, quality }) => {
          const game = window.ghostlight!;
          game.loadScene(description);
          game.setQuality(quality);
          // The warm-up frame, as the three.js page draws one: meshes are uploaded on first use.
          game.step(1);
          const gl = game.world.renderer!.gl;
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
          (window as { __benchLinksAtLoad?: number }).__benchLinksAtLoad = window.__benchProgramLinks ?? 0;
        },
        { description, quality },
      );
    },
    run: (frames, options = {}) =>
      page.evaluate(
        ({ frames, flickerEvery, glErrorCheck, fixedStep }) => {
          const game = window.ghostlight!;
          const world = game.world;
          const renderer = world.renderer!;
          const gl = renderer.gl;
          if (flickerEvery !== null) {
            world.ghostFlicker.minInterval = flickerEvery * fixedStep;
            world.ghostFlicker.maxInterval = flickerEvery * fixedStep;
          }
          const ghosts = Array.from(world.queries.ghosts());
          const enabled = world.components.Light.enabled;
          const checkErrors = renderer.checkErrors;
          renderer.checkErrors = glErrorCheck;
          const pixel = new Uint8Array(4);
          const links = (): number => window.__benchProgramLinks ?? 0;
          const linksBefore = links();
          const times: number[] = [];
          const ghostMasks: number[] = [];
          try {
            for (let i = 0; i < frames; i++) {
              const start = performance.now();
              game.step(1);
              gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
              times.push(performance.now() - start);
              if (ghosts.length > 0) ghostMasks.push(ghosts.reduce((mask, eid, k) => (enabled[eid] ? mask | (1 << k) : mask), 0));
            }
          } finally {
            renderer.checkErrors = checkErrors;
          }
          return {
            times,
            programLinks: links() - linksBefore,
            programLinksAtLoad: (window as { __benchLinksAtLoad?: number }).__benchLinksAtLoad ?? 0,
            ghostMasks,
          };
        },
        { frames, flickerEvery: options.flickerEvery ?? null, glErrorCheck: options.glErrorCheck ?? true, fixedStep: FIXED_STEP },
      ),
    readPixels: (): Promise<PixelFrame> => page.evaluate(() => window.ghostlight!.instruments!.readFrame()),
  };
}
