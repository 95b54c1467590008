// What every peer page but three.js's shares (babylon.ts, playcanvas.ts): the load / run /
// readPixels / frameStats of bench/pages/three.ts around an engine that only builds a scene and
// draws a frame, so that each engine's page holds its mapping and nothing else. The timed frames
// are bench/pages/timedFrames.ts's, as the three.js page's are, so that the figures compare.

import {
  BENCH_WORLD_SEED, createGhostFlickerMirror, DEFAULT_FLICKER_EVERY, ghostFlickerSettings,
  type BenchScene, type GhostFlickerMirror,
} from '../scenes/benchScene';
import { installLinkCounter, programLinks } from './linkCounter';
import { timeFrames } from './timedFrames';
import type { BenchLoadOptions, BenchRunOptions, BenchRunResult, BenchSize, FrameCounts, PixelFrame, ThreeBench } from './three';

/** One scene as an engine holds it. */
export interface EngineScene {
  readonly gl: WebGL2RenderingContext;
  /** The ghost lights in the scene's flicker order (BenchFlicker.lights). */
  readonly ghostCount: number;
  setGhost(index: number, shining: boolean): void;
  /** Draws one frame into the canvas (the caller reads a pixel after it). */
  render(): void;
  /** What the last render drew. */
  counts(): FrameCounts;
  /** Before the warm-up frame: waits for what the engine builds asynchronously (Babylon's programs). */
  prepare?(): Promise<void>;
  /** After the warm-up frame: what the engine needs a drawn frame for (Babylon's freezeActiveMeshes). */
  settle?(): Promise<void>;
  dispose(): void;
}

/** Builds an engine's scene on a fresh canvas; throws (with the engine's reason) when it cannot. */
export type BuildEngineScene = (canvas: HTMLCanvasElement, scene: BenchScene, size: BenchSize) => EngineScene;

/** A peer page's interface: the three.js page's, with a load that may wait for the engine. */
export interface PeerBench extends Omit<ThreeBench, 'load'> {
  load(scene: BenchScene, size: BenchSize, options?: BenchLoadOptions): Promise<void>;
}

declare global {
  interface Window {
    /** The peer page's bench (babylon.html, playcanvas.html); see bench/pages/peerDriver.ts. */
    peerBench?: PeerBench;
  }
}

interface Loaded {
  engine: EngineScene;
  mirror: GhostFlickerMirror | null;
  linksAtLoad: number;
}

/** The configuration the page was opened with (`?config=`), or `fallback`. */
export function pageConfig<T extends string>(allowed: readonly T[], fallback: T): T {
  const asked = new URLSearchParams(location.search).get('config') ?? fallback;
  if (!(allowed as readonly string[]).includes(asked)) throw new Error(`config=${asked}: expected one of ${allowed.join(', ')}`);
  return asked as T;
}

/**
 * Installs window.peerBench for an engine and marks <body data-peer-bench="ready">. Call before the
 * engine creates any context: the link counter must see every program.
 */
export function exposePeerBench(engineName: string, build: BuildEngineScene): void {
  installLinkCounter();
  let loaded: Loaded | null = null;
  const pixel = new Uint8Array(4);

  const dispose = (): void => {
    loaded?.engine.dispose();
    loaded = null;
    document.querySelector('canvas')?.remove();
  };

  function frame(state: Loaded, advance: boolean, shiningNow?: readonly boolean[]): void {
    if (shiningNow) {
      shiningNow.forEach((on, k) => state.engine.setGhost(k, on));
    } else if (advance && state.mirror) {
      state.mirror.advance().forEach((on, k) => state.engine.setGhost(k, on));
    }
    state.engine.render();
    const gl = state.engine.gl;
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  }

  const requireLoaded = (call: string): Loaded => {
    if (!loaded) throw new Error(`${engineName} peerBench.${call}: no scene; call load(scene, size) first`);
    return loaded;
  };

  window.peerBench = {
    async load(scene: BenchScene, size: BenchSize, options: BenchLoadOptions = {}): Promise<void> {
      dispose();
      const canvas = document.createElement('canvas');
      canvas.width = size.width;
      canvas.height = size.height;
      canvas.style.width = `${size.width}px`;
      canvas.style.height = `${size.height}px`;
      document.body.append(canvas);
      const engine = build(canvas, scene, size);
      const mirror = scene.flicker
        ? createGhostFlickerMirror(
            options.flickerSeed ?? BENCH_WORLD_SEED,
            engine.ghostCount,
            ghostFlickerSettings(scene.flicker, options.flickerEvery ?? DEFAULT_FLICKER_EVERY),
          )
        : null;
      loaded = { engine, mirror, linksAtLoad: 0 };
      // The warm-up frame, as the other pages draw one: programs are built here, on first use.
      try {
        await engine.prepare?.();
        frame(loaded, true);
        await engine.settle?.();
      } catch (error) {
        dispose();
        throw error;
      }
      loaded.linksAtLoad = programLinks();
    },
    run(frames: number, options: BenchRunOptions = {}): BenchRunResult {
      const state = requireLoaded('run');
      return timeFrames(`${engineName} peerBench`, {
        ghostCount: state.engine.ghostCount, mirror: state.mirror, linksAtLoad: state.linksAtLoad,
        frame: (shiningNow) => frame(state, true, shiningNow),
      }, frames, options);
    },
    readPixels(): PixelFrame {
      const state = requireLoaded('readPixels');
      // No preserveDrawingBuffer: the frame is read in the same task that draws it.
      frame(state, false);
      const gl = state.engine.gl;
      const width = gl.drawingBufferWidth;
      const height = gl.drawingBufferHeight;
      const rgba = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, rgba);
      return { width, height, rgba: Array.from(rgba) };
    },
    frameStats(): FrameCounts {
      return requireLoaded('frameStats').engine.counts();
    },
  };
  document.body.dataset.peerBench = 'ready';
}
