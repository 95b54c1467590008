// Mounting the game into any element of any page: the one entry point the page, embedders and the
// tests share. Deterministic mode replaces the real clock with a fixed step that advances only on
// request, and turns on GL error checks (the test pages add the instruments, src/testing/).

import { attachKeyboard } from './keyboard.js';
import { applyCanvasSize, watchContainerSize, type CanvasSizing } from './canvasSize.js';
import { showErrorPanel, showNotice } from './errorPanel.js';
import { claimContainer } from '../ui/containerClaim.js';
import { startFrameLoop, worldLoopCallbacks, type FrameLoopCallbacks } from './frameLoop.js';
import { cancelGameFrame, requestGameFrame } from './frameScheduler.js';
import { checkRenderQuality, QUALITY_PRESETS, TESSELLATIONS, type RenderQuality, type RenderQualityOptions } from '../settings/quality.js';
import { runFrame } from '../ecs/pipeline.js';
import { setReducedFlashing } from '../ecs/systems/ghostSystem.js';
import { createGhostlightWorld, type GhostlightWorld } from '../ecs/world.js';
import { warnIsolated, type IsolationReport } from '../ecs/isolationReport.js';
import { describeValue } from '../core/describe.js';
import { GhostlightInputError } from '../core/errors.js';
import { DEFAULT_FIXED_STEP, DEFAULT_PIXEL_RATIO_CAP, EXPECTED, isCanvasSide, isFixedStep, isPixelRatioCap, isSeed, MAX_SEED } from './optionLimits.js';
import { createRenderer, destroyRenderer, useLitVariant, useSceneFeatures, type Renderer } from '../render/renderer.js';
import { joinSharedContext, type ContextMembership } from '../render/sharedContext.js';
import { sceneFeatureSets, sceneIsReflective } from '../ecs/systems/render.js';
import type { SceneDescription } from '../scene/description.js';
import { roomScene } from '../scene/room.js';
import { spawnScene } from '../scene/spawn.js';

export interface GhostlightOptions {
  /** What to show; the room by default. */
  scene?: SceneDescription;
  /** Seed of the world's random generator (ghost flicker); random unless deterministic (then 1). */
  seed?: number;
  /** Fixed time step, frames only on step(), GL error checks on. */
  deterministic?: boolean;
  /** Seconds per frame in deterministic mode; default 1/60. */
  fixedStep?: number;
  /** A fixed drawing-buffer size in pixels instead of following the container. */
  size?: { width: number; height: number };
  /** Cap on the device pixel ratio used for the drawing buffer; default 2. */
  maxPixelRatio?: number;
  /**
   * The renderer's speed-for-accuracy options (src/settings/quality.ts); default QUALITY_PRESETS.high.
   * Change it later with setQuality.
   */
  quality?: RenderQualityOptions;
  /** Multisampling; default on for play, off in deterministic mode (one sample per pixel). */
  antialias?: boolean;
  /** Ghost lights fade instead of switching, under three changes a second (ecs/systems/ghostSystem.ts); default false. */
  reduceFlashing?: boolean;
  /** Where keys are listened for; default the canvas itself (focus it to play). */
  keyboardTarget?: EventTarget;
  /** Listen for keys at all; default true (off when the page drives the game by its API). */
  keyboard?: boolean;
  /** Runs on each new world after its scene is spawned (game state, extra components); may refuse by throwing. */
  setupWorld?: WorldSetup;
  /**
   * What one frame does, in step() and in the real-time loop: its fixed steps, then its draw. By
   * default the world's own (the engine's pipeline); a game passes its screens, HUD and sound.
   * With its own frame, step() runs while the context is lost too: the frame decides what then.
   */
  frame?: FrameLoopCallbacks;
  /** Called when a frame fails in play mode (the loop stops and the panel says why). */
  onError?: (error: unknown) => void;
  /**
   * Called when the browser takes the WebGL context away (a GPU reset, too many contexts). Until it
   * is restored nothing is drawn and step() refuses; without this hook a notice in the container
   * says what happened. The world is kept whole.
   */
  onContextLost?: () => void;
  /** Called once every GL resource has been rebuilt in the restored context, before the next frame. */
  onContextRestored?: () => void;
  /** Called when the drawing buffer changed size (which clears it): a caller that draws only on change draws again. */
  onResize?: () => void;
  /**
   * Told of each entity isolated for a bad value at run time (ecs/isolation.ts), once, inside the
   * frame, after the console warning every world gives; in every world this instance builds.
   */
  onIsolated?: (report: IsolationReport) => void;
}

/** Adds to a freshly spawned world; `names` maps each scene entity's name to its entity id. */
export type WorldSetup = (world: GhostlightWorld, names: ReadonlyMap<string, number>) => void;

export interface GhostlightInstance {
  readonly canvas: HTMLCanvasElement;
  /** The current world (replaced by loadScene). */
  readonly world: GhostlightWorld;
  readonly deterministic: boolean;
  /** Advances `frames` fixed steps and draws each (deterministic mode, or while stopped). */
  step(frames?: number): void;
  /** Starts the real-time loop (play mode); while the WebGL context is lost, as soon as it is back. */
  start(): void;
  stop(): void;
  /**
   * Draws the frame once, in the next animation frame, where no loop runs to draw it (a still
   * screen that changed). Nothing in deterministic mode (step() draws), while the loop runs, while
   * the context is lost, or after destroy; a draw that fails is reported as a frame that fails.
   */
  requestDraw(): void;
  /**
   * Replaces the scene; a scene that fails its checks (or its setup) throws and leaves the current
   * one running. `setup` defaults to the mount option `setupWorld`.
   */
  loadScene(scene: SceneDescription, setup?: WorldSetup): void;
  /** Ghost lights fade instead of switching, in this world and the next (ecs/systems/ghostSystem.ts). */
  setReduceFlashing(reduce: boolean): void;
  /** The render quality in force (a frozen copy). */
  readonly quality: Readonly<RenderQuality>;
  /**
   * Applies a render quality between frames: the lighting variant (built here if this renderer
   * has not built it yet, never inside a frame), the per-object light budget and cut-off from the
   * next frame, the resolution scale to the drawing buffer (which resizes it, so a deterministic
   * page shows the new size from the next step), the tessellation from the next loadScene. A bad
   * quality throws and changes nothing.
   */
  setQuality(quality: RenderQualityOptions): void;
  destroy(): void;
}

function checkOptions(options: GhostlightOptions): void {
  const fail = (field: string, message: string): never => {
    throw new GhostlightInputError(`mountGhostlight options: ${field} ${message}`);
  };
  if (options.seed !== undefined && !isSeed(options.seed)) fail('seed', `is ${describeValue(options.seed)}; expected ${EXPECTED.seed}`);
  if (options.fixedStep !== undefined && !isFixedStep(options.fixedStep)) {
    fail('fixedStep', `is ${describeValue(options.fixedStep)}; expected ${EXPECTED.fixedStep}`);
  }
  if (options.size) {
    for (const side of ['width', 'height'] as const) {
      const value = options.size[side];
      if (!isCanvasSide(value)) fail(`size.${side}`, `is ${describeValue(value)}; expected ${EXPECTED.canvasSide}`);
    }
  }
  if (options.maxPixelRatio !== undefined && !isPixelRatioCap(options.maxPixelRatio)) {
    fail('maxPixelRatio', `is ${describeValue(options.maxPixelRatio)}; expected ${EXPECTED.pixelRatioCap}`);
  }
  for (const flag of ['deterministic', 'antialias', 'keyboard', 'reduceFlashing'] as const) {
    if (options[flag] !== undefined && typeof options[flag] !== 'boolean') fail(flag, `is ${JSON.stringify(options[flag])}; expected true or false`);
  }
  for (const hook of ['onError', 'setupWorld', 'onContextLost', 'onContextRestored', 'onResize', 'onIsolated'] as const) {
    if (options[hook] !== undefined && typeof options[hook] !== 'function') fail(hook, 'is not a function');
  }
  if (options.frame !== undefined && !(typeof options.frame?.step === 'function' && typeof options.frame.draw === 'function')) {
    fail('frame', 'is not { step(seconds), draw() }');
  }
  if (options.quality !== undefined) checkRenderQuality('mountGhostlight options', options.quality);
  const target = options.keyboardTarget;
  if (target !== undefined && typeof (target as EventTarget | null)?.addEventListener !== 'function') {
    fail('keyboardTarget', `is ${String(target)}; expected an EventTarget such as window or an element`);
  }
}

function setLightSelection(renderer: Renderer, quality: Readonly<RenderQuality>): void {
  renderer.lightBudget = quality.lightBudget;
  renderer.lightCutoff = quality.lightCutoff;
  renderer.lodPixelError = quality.lodPixelError;
  renderer.maxTrianglePixels = quality.maxTrianglePixels;
  renderer.reflectedObjects = quality.reflectedObjects;
  renderer.reflectionDistance = quality.reflectionDistance;
}

export function mountGhostlight(container: HTMLElement, options: GhostlightOptions = {}): GhostlightInstance {
  if (!(container instanceof HTMLElement)) {
    throw new GhostlightInputError(`mountGhostlight: container is ${String(container)}; expected an HTML element to draw into`);
  }
  checkOptions(options);
  const deterministic = options.deterministic ?? false;
  const seed = options.seed ?? (deterministic ? 1 : Math.floor(Math.random() * MAX_SEED));
  const fixedStep = options.fixedStep ?? DEFAULT_FIXED_STEP;
  let quality = checkRenderQuality('mountGhostlight options', options.quality ?? QUALITY_PRESETS.high);
  let reduceFlashing = options.reduceFlashing === true;
  const sizing: CanvasSizing = {
    ...(options.size ? { fixed: options.size } : {}),
    maxPixelRatio: options.maxPixelRatio ?? DEFAULT_PIXEL_RATIO_CAP,
    resolutionScale: quality.resolutionScale,
  };

  // The error panel covers the container, which needs a positioned box for that; put back on destroy.
  const releaseContainer = claimContainer(container);
  const canvas = document.createElement('canvas');
  canvas.className = 'ghostlight-canvas';
  canvas.tabIndex = 0;
  Object.assign(canvas.style, { display: 'block', outline: 'none', width: '100%', height: '100%' });
  container.append(canvas);

  const fail = (error: unknown): never => {
    showErrorPanel(container, error);
    throw error;
  };
  const clearErrorPanel = (): void => container.querySelector('.ghostlight-error')?.remove();

  const antialias = options.antialias ?? !deterministic;
  // The page's one WebGL context, which every game on it draws through (render/sharedContext.ts).
  let membership: ContextMembership;
  /** A renderer for the quality in force, with the light selection set: at mount, and after a lost context returns. */
  const newRenderer = (): Renderer => {
    const next = createRenderer(canvas, membership.current(), {
      antialias, checkErrors: deterministic, lighting: quality.lighting, precision: quality.precision, reflection: quality.reflection,
    });
    setLightSelection(next, quality);
    return next;
  };
  let renderer: Renderer;
  try {
    membership = joinSharedContext({ lost: () => onContextLost(), restored: () => onContextRestored() }, antialias);
  } catch (error) {
    canvas.remove();
    releaseContainer();
    return fail(error);
  }
  try {
    renderer = newRenderer();
  } catch (error) {
    membership.leave();
    canvas.remove();
    releaseContainer();
    return fail(error);
  }
  /** Between the context's loss and its return: no GL call can do anything, so the world is drawn by none. */
  let contextLost = false;

  const buildWorld = (scene: SceneDescription, setup = options.setupWorld): GhostlightWorld => {
    const next = createGhostlightWorld({ seed });
    const toldOfIsolation = options.onIsolated;
    if (toldOfIsolation) {
      next.onIsolated = (report) => {
        warnIsolated(report);
        toldOfIsolation(report);
      };
    }
    // Tessellation is geometry, built as the scene spawns: a new quality's takes effect with the next scene.
    next.sphereDetail = TESSELLATIONS[quality.tessellation];
    const names = spawnScene(next, scene);
    next.ghostFlicker.reduced = reduceFlashing;
    setup?.(next, names);
    // While the context is lost the programs are built when it returns (onContextRestored).
    if (contextLost) return next;
    // The shader variants this scene can use, built now: nothing links while it plays.
    useSceneFeatures(renderer, sceneFeatureSets(next), sceneIsReflective(next));
    next.renderer = renderer;
    return next;
  };

  let world: GhostlightWorld;
  try {
    world = buildWorld(options.scene ?? roomScene());
  } catch (error) {
    destroyRenderer(renderer);
    membership.leave();
    canvas.remove();
    releaseContainer();
    return fail(error);
  }

  const resize = (): void => {
    const before = `${canvas.width}x${canvas.height}`;
    applyCanvasSize(canvas, container, sizing);
    world.view.aspect = canvas.width / canvas.height;
    if (`${canvas.width}x${canvas.height}` !== before) options.onResize?.();
  };
  resize();
  const unwatchSize = sizing.fixed ? () => {} : watchContainerSize(container, resize);
  const listenToKeys = (next: GhostlightWorld): (() => void) =>
    options.keyboard === false ? () => {} : attachKeyboard(options.keyboardTarget ?? canvas, next.input);
  let detachInput = listenToKeys(world);

  let stopLoop: (() => void) | null = null;
  let drawRequest = 0;
  const onFrameError = (error: unknown): void => {
    stopLoop = null;
    console.error(error);
    showErrorPanel(container, error);
    options.onError?.(error);
  };
  // A lost context is the browser's, and the shared context asks for it back: the world is kept,
  // drawn by no renderer meanwhile (the draw systems skip a world without one), and every GL
  // resource is built again in the restored (or a new) context. A play loop that was running runs again.
  let resumeLoopOnRestore = false;
  let lostNotice: HTMLElement | null = null;
  const onContextLost = (): void => {
    contextLost = true;
    resumeLoopOnRestore = stopLoop !== null;
    stopLoop?.();
    stopLoop = null;
    world.renderer = null;
    if (options.onContextLost) options.onContextLost();
    else lostNotice = showNotice(container, 'The graphics were lost (the GPU was reset, or the browser needed the context). Waiting for the browser to give them back; nothing is lost.');
  };
  const onContextRestored = (): void => {
    let next: Renderer;
    try {
      next = newRenderer();
      useSceneFeatures(next, sceneFeatureSets(world), sceneIsReflective(world));
    } catch (error) {
      onFrameError(error);
      return;
    }
    // The old renderer's objects went with the lost context: nothing of it to delete.
    renderer = next;
    world.renderer = next;
    contextLost = false;
    lostNotice?.remove();
    lostNotice = null;
    options.onContextRestored?.();
    if (resumeLoopOnRestore) instance.start();
  };

  let destroyed = false;
  const refuseIfDestroyed = (call: string): void => {
    if (destroyed) throw new Error(`${call}: this Ghostlight instance was destroyed; mount a new one`);
  };

  const instance: GhostlightInstance = {
    canvas,
    get world() {
      return world;
    },
    deterministic,
    step(frames = 1) {
      refuseIfDestroyed('step');
      const frame = options.frame;
      if (contextLost && !frame) throw new Error('step: the WebGL context is lost; frames go on once the browser restores it (or a new one is made)');
      if (!(Number.isInteger(frames) && frames >= 0)) {
        throw new GhostlightInputError(`step: frames is ${frames}; expected a whole number >= 0`);
      }
      for (let i = 0; i < frames; i++) {
        if (frame) {
          frame.step(fixedStep);
          frame.draw();
        } else {
          runFrame(world, fixedStep);
        }
      }
    },
    start() {
      refuseIfDestroyed('start');
      if (deterministic) throw new Error('start: deterministic mode advances only by step(n)');
      // Paused while the context is lost: the loop starts when it is back.
      if (contextLost) {
        resumeLoopOnRestore = true;
        return;
      }
      if (!stopLoop) {
        stopLoop = startFrameLoop(options.frame ?? worldLoopCallbacks(() => world), onFrameError, {
          step: fixedStep, requestFrame: requestGameFrame, cancelFrame: cancelGameFrame,
        });
      }
    },
    requestDraw() {
      if (destroyed || deterministic || stopLoop || drawRequest !== 0) return;
      drawRequest = requestGameFrame(() => {
        drawRequest = 0;
        if (destroyed || stopLoop || contextLost) return;
        try {
          (options.frame ?? worldLoopCallbacks(() => world)).draw();
        } catch (error) {
          onFrameError(error);
        }
      });
    },
    stop() {
      stopLoop?.();
      stopLoop = null;
      resumeLoopOnRestore = false;
    },
    loadScene(scene, setup) {
      refuseIfDestroyed('loadScene');
      const next = buildWorld(scene, setup);
      detachInput();
      detachInput = listenToKeys(next);
      world = next;
      resize();
      // A scene that loaded runs again: whatever stopped the last one no longer stands.
      clearErrorPanel();
    },
    get quality() {
      return quality;
    },
    setReduceFlashing(reduce) {
      refuseIfDestroyed('setReduceFlashing');
      if (typeof reduce !== 'boolean') throw new GhostlightInputError(`setReduceFlashing: reduce is ${describeValue(reduce)}; expected true or false`);
      reduceFlashing = reduce;
      setReducedFlashing(world, reduce);
    },
    setQuality(next) {
      refuseIfDestroyed('setQuality');
      const checked = checkRenderQuality('setQuality', next);
      // Builds the variant if this renderer has not yet: here, between frames, never inside one. With
      // the context lost there is no renderer to build for: the restored one is built with this quality.
      if (!contextLost) useLitVariant(renderer, checked.lighting, checked.precision, checked.reflection);
      quality = checked;
      if (!contextLost) setLightSelection(renderer, checked);
      if (sizing.resolutionScale !== checked.resolutionScale) {
        sizing.resolutionScale = checked.resolutionScale;
        resize();
      }
    },
    destroy() {
      if (destroyed) return;
      destroyed = true;
      instance.stop();
      if (drawRequest !== 0) cancelGameFrame(drawRequest);
      detachInput();
      unwatchSize();
      lostNotice?.remove();
      // A lost context's objects are gone (and not the restored context's to delete).
      if (!contextLost) destroyRenderer(renderer);
      membership.leave();
      canvas.remove();
      clearErrorPanel();
      releaseContainer();
    },
  };
  return instance;
}
