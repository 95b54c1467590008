// The Ghostlight side of the side-by-side benchmark: load / run / readPixels on the room page
// (the bare renderer, deterministic mode), shaped like the three.js page's (bench/pages/three.ts),
// so that a benchmark drives both through one RendererBench interface.
//
// What a timed frame is: window.ghostlight.step(1) (the whole pipeline: GhostSystem, light setup,
// matrices, drawing, and handing the frame to the game's canvas) and then a 1-pixel gl.readPixels,
// which waits for the GPU. In deterministic
// mode step(1) also ends with gl.getError() (Stop3DDraw: renderer.checkErrors), a round trip to the
// GPU process that three.js does not make; it is timed by default, as the page runs it, and
// `glErrorCheck: false` switches it off for the run to show what it costs.
//
// Independent flicker (`ghostSystem: false` at load, `independentFlicker` periods in run): the ghost
// lights are loaded as plain lights, keeping their names, and the page switches each one itself
// before every frame (Light.enabled), so that how many shine changes from frame to frame, which the
// GhostSystem (exactly `budget` at a time) never does. three.js does the same (bench/pages/three.ts).

import type { Page } from '@playwright/test';
import { QUALITY_PRESETS, type QualityName, type RenderQuality } from '../src/settings/quality';

/**
 * The quality module as the page's server serves it (each build its own presets): where it is now,
 * then where a baseline build from before src/settings/ kept it.
 */
export const SERVED_QUALITY_MODULES = ['/src/settings/quality.ts', '/src/app/quality.ts'];
import { BENCH_WORLD_SEED, DEFAULT_FLICKER_EVERY, FIXED_STEP, toSceneDescription, type BenchScene } from './scenes/benchScene';
import { installLinkCounter } from './pages/linkCounter';
import type { BenchLoadOptions, BenchRunOptions, BenchRunResult, BenchSize, FrameCounts, PixelFrame, RendererBench } from './pages/threeDriver';

export interface GhostlightLoadOptions extends BenchLoadOptions {
  /** Default QUALITY_PRESETS.high (full resolution, per fragment, 8 lights). */
  quality?: RenderQuality;
  /**
   * Instead of `quality`: a preset by name, as the served build defines it (another build's
   * presets may have fields this one lacks or adds; beforeAfter.bench.ts).
   */
  preset?: QualityName;
  /**
   * Default true: a flicker scene's ghost lights are ghosts, switched by the GhostSystem. false:
   * plain lights under the same names, for run()'s independentFlicker to switch.
   */
  ghostSystem?: boolean;
}

export interface GhostlightRunOptions extends BenchRunOptions {
  /** gl.getError() at the end of each step, as deterministic mode does; default true. */
  glErrorCheck?: boolean;
  /**
   * Per ghost light (in light order), a period in frames: before frame i of the run, ghost k shines
   * when floor(i / periods[k]) is even. Needs a scene loaded with ghostSystem: false.
   */
  independentFlicker?: number[];
}

/** The rule both pages follow for independent flicker; inlined in the page scripts, which cannot import. */
export function independentFlickerMask(frame: number, periods: readonly number[]): number {
  return periods.reduce((mask, period, k) => (Math.floor(frame / period) % 2 === 0 ? mask | (1 << k) : mask), 0);
}

export interface GhostlightBench extends RendererBench {
  load(scene: BenchScene, size: BenchSize, options?: GhostlightLoadOptions): Promise<void>;
  run(frames: number, options?: GhostlightRunOptions): Promise<BenchRunResult>;
}

const counted = new WeakSet<Page>();

/** `origin` is the server to load from: by default the one the config starts, or another build's (beforeAfter.bench.ts). */
export function ghostlightBench(page: Page, origin = ''): GhostlightBench {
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
      await page.goto(`${origin}/?scene=room&deterministic&seed=${seed}&size=${size.width}x${size.height}`);
      await page.waitForFunction(() => document.body.dataset.ghostlight !== undefined);
      const state = await page.evaluate(() => document.body.dataset.ghostlight);
      if (state !== 'ready') {
        const panel = await page.evaluate(() => document.querySelector('.ghostlight-error')?.textContent ?? 'no error panel');
        throw new Error(`Ghostlight did not start (state "${state}"): ${panel}`);
      }
      const full = toSceneDescription(scene, { fixedStep: FIXED_STEP, flickerEvery: options.flickerEvery ?? DEFAULT_FLICKER_EVERY });
      // Without the ghost tag (and the GhostSystem's settings) nothing but the page switches them.
      const { ghostFlicker: _ghostFlicker, ...withoutFlicker } = full;
      const description =
        options.ghostSystem === false ? { ...withoutFlicker, entities: full.entities.map(({ ghost: _ghost, ...entity }) => entity) } : full;
      const quality = options.quality ?? QUALITY_PRESETS.high;
      await page.evaluate(
        async ({ description, quality, preset, qualityModules }) => {
          const game = window.ghostlight!;
          let presets: typeof QUALITY_PRESETS | undefined;
          for (const path of preset ? qualityModules : []) {
            presets ??= await import(/* @vite-ignore */ path).then((module: typeof import('../src/settings/quality')) => module.QUALITY_PRESETS, () => undefined);
          }
          if (preset && !presets) throw new Error(`no quality module at ${qualityModules.join(' or ')}`);
          const served = preset ? presets![preset] : quality;
          // Quality first: tessellation is built as a scene spawns, so it applies only to the next loadScene.
          game.setQuality(served);
          game.loadScene(description);
          // The warm-up frame, as the three.js page draws one: meshes are uploaded on first use.
          game.step(1);
          const gl = game.world.renderer!.gl;
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
          (window as { __benchLinksAtLoad?: number }).__benchLinksAtLoad = window.__benchProgramLinks ?? 0;
        },
        { description, quality, preset: options.preset, qualityModules: SERVED_QUALITY_MODULES },
      );
    },
    run: (frames, options = {}) =>
      page.evaluate(
        ({ frames, flickerEvery, glErrorCheck, fixedStep, periods }) => {
          const game = window.ghostlight!;
          const world = game.world;
          const renderer = world.renderer!;
          const gl = renderer.gl;
          if (flickerEvery !== null) {
            world.ghostFlicker.minInterval = flickerEvery * fixedStep;
            world.ghostFlicker.maxInterval = flickerEvery * fixedStep;
          }
          const enabled = world.components.Light.enabled;
          // Independent flicker: the ghost lights found by name, in light order as three.js holds them.
          const named = world.components.Name.flatMap((name, eid) => {
            const match = /^ghost-light-(\d+)$/.exec(name ?? '');
            return match && enabled[eid] !== undefined ? [{ eid, index: Number(match[1]) }] : [];
          });
          named.sort((a, b) => a.index - b.index);
          if (periods !== null && named.length !== periods.length) {
            throw new Error(`independentFlicker: ${periods.length} periods for ${named.length} ghost lights named ghost-light-N`);
          }
          const ghosts = periods !== null ? named.map((entry) => entry.eid) : Array.from(world.queries.ghosts());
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
              if (periods !== null) {
                // Inside the timed frame: three.js sets light.visible inside its timed frame too.
                for (let k = 0; k < periods.length; k++) enabled[ghosts[k]!] = Math.floor(i / periods[k]!) % 2 === 0;
              }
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
        {
          frames,
          flickerEvery: options.flickerEvery ?? null,
          glErrorCheck: options.glErrorCheck ?? true,
          fixedStep: FIXED_STEP,
          periods: options.independentFlicker ?? null,
        },
      ),
    // A baseline build from before src/testing/ kept its instruments on the instance.
    readPixels: (): Promise<PixelFrame> =>
      page.evaluate(() => (window.ghostlightInstruments ?? (window.ghostlight as unknown as { instruments: NonNullable<Window['ghostlightInstruments']> }).instruments).readFrame()),
    // The renderer's own count of the last frame (src/render/renderer.ts FrameStats).
    frameStats: (): Promise<FrameCounts> =>
      page.evaluate(() => {
        const { drawCalls, lightsEvaluated } = window.ghostlight!.world.renderer!.frameStats;
        return { drawCalls, lightsEvaluated };
      }),
  };
}
