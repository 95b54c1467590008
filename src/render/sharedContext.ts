// The page's one WebGL2 context. Every game on a page draws through it, in turn, into an off-screen
// canvas and hands the frame to its own element's canvas (renderer.ts, showFrame), so that any
// number of games hold one of the few contexts a browser keeps alive, and each program is compiled
// once for all of them. When the context is lost, every game is told; when the browser gives it back
// (or, where it never does, as after an eviction, when a new one can be made) every game is told
// again and builds its own GL objects anew.
// Multisampling is the context's own, so games that antialias (play) and games that do not (the
// deterministic test frames, one sample per pixel) keep a context each: a page of either has one.

import { createContext } from './context.js';
import { setUpDepth, type DepthMode } from './depth.js';
import { buildProgram, type LinkedProgram, type ProgramInterface } from './program.js';
import { EMISSIVE_SOURCE, PRESENT_SOURCE } from './shaderSources.js';
import { LIT_VARIANT_INDICES } from './litVariant.js';

/** The unlit programs, built with the context. `present` copies a frame drawn off-screen into the canvas (frameTarget.ts). */
export interface UnlitPrograms {
  readonly emissive: LinkedProgram;
  readonly present: LinkedProgram;
}

export interface SharedContext {
  /**
   * Off-screen, never in the page. An OffscreenCanvas, whose frames are handed over whole
   * (transferToImageBitmap, no copy); where the browser has none, a detached canvas, copied from.
   */
  readonly canvas: OffscreenCanvas | HTMLCanvasElement;
  readonly gl: WebGL2RenderingContext;
  /** Reversed-Z or the standard fallback (depth.ts), set up once for the context. */
  readonly depth: DepthMode;
  readonly programs: UnlitPrograms;
  /** The lit programs any game built so far, by litVariantIndex (renderer.ts builds them). */
  readonly litPrograms: (LinkedProgram | undefined)[];
  /** The emitters' program of the mirrored pass, built by the first game whose scene reflects (renderer.ts). */
  emissiveMirrored: LinkedProgram | undefined;
  /** Programs already drawn with once: the driver's first-draw cost is paid once (warmUp.ts). */
  readonly warmed: WeakSet<LinkedProgram>;
  /** Between the browser's webglcontextlost and a working context again. */
  readonly lost: boolean;
}

/** A game drawing through the shared context. */
export interface ContextUser {
  /** The context is gone, and every GL object with it: draw nothing until `restored`. */
  lost(): void;
  /** A working context is back (the same one, or a new one): build every GL object again. */
  restored(): void;
}

export interface ContextMembership {
  /** The context as it stands now: after a replacement, another one than at joining. */
  current(): SharedContext;
  /** This game no longer draws; the last one to leave gives the context back to the browser. */
  leave(): void;
}

/**
 * How long a lost context waits for the browser to give it back before a new one is made. A GPU
 * reset comes back within a second or two; an evicted context (too many on the page) never does.
 */
export const RESTORE_WAIT_MS = 10_000;
/** A new context lost again soon after (evicted again) waits twice as long each time, up to this. */
const LONGEST_RESTORE_WAIT_MS = 300_000;
/** A context that lived this long resets the wait to RESTORE_WAIT_MS. */
const STEADY_MS = 60_000;

/** What an instanced program that reads no light exposes: the emitters', and a lit one with no light slot. */
export const UNLIT_INTERFACE: ProgramInterface = { uniforms: [], blocks: ['Frame', 'Instances'] };
// Its one sampler reads texture unit 0, the default.
const PRESENT_INTERFACE: ProgramInterface = { uniforms: [], blocks: [] };

interface PageContext extends SharedContext {
  lost: boolean;
  depth: DepthMode;
  programs: UnlitPrograms;
  warmed: WeakSet<LinkedProgram>;
  readonly createdAt: number;
  detach(): void;
}

/** The games sharing one context, and the context while any of them holds it. */
interface Slot {
  readonly antialias: boolean;
  context: PageContext | null;
  readonly users: Set<ContextUser>;
  replaceTimer: ReturnType<typeof setTimeout> | null;
  restoreWait: number;
}

const newSlot = (antialias: boolean): Slot => ({ antialias, context: null, users: new Set(), replaceTimer: null, restoreWait: RESTORE_WAIT_MS });
const slots = { antialiased: newSlot(true), aliased: newSlot(false) };

function buildUnlit(gl: WebGL2RenderingContext): UnlitPrograms {
  const emissive = buildProgram(gl, EMISSIVE_SOURCE, UNLIT_INTERFACE);
  try {
    return { emissive, present: buildProgram(gl, PRESENT_SOURCE, PRESENT_INTERFACE) };
  } catch (error) {
    gl.deleteProgram(emissive.program);
    throw error;
  }
}

/** State every game's frame relies on and none changes: set once per context. */
function setUpState(gl: WebGL2RenderingContext): DepthMode {
  const depth = setUpDepth(gl);
  gl.enable(gl.CULL_FACE);
  gl.cullFace(gl.BACK);
  return depth;
}

function createPageContext(slot: Slot): PageContext {
  const canvas = typeof OffscreenCanvas === 'undefined' ? Object.assign(document.createElement('canvas'), { width: 1, height: 1 }) : new OffscreenCanvas(1, 1);
  const gl = createContext(canvas, slot.antialias);
  let programs: UnlitPrograms;
  try {
    programs = buildUnlit(gl);
  } catch (error) {
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    throw error;
  }
  const made: PageContext = {
    canvas, gl, depth: setUpState(gl), programs, litPrograms: new Array<LinkedProgram | undefined>(LIT_VARIANT_INDICES).fill(undefined), emissiveMirrored: undefined,
    warmed: new WeakSet(), lost: false, createdAt: performance.now(),
    detach() {
      canvas.removeEventListener('webglcontextlost', onLost);
      canvas.removeEventListener('webglcontextrestored', onRestored);
    },
  };
  const onLost = (event: Event): void => {
    // Asks the browser to give it back.
    event.preventDefault();
    if (slot.context !== made || made.lost) return;
    made.lost = true;
    if (performance.now() - made.createdAt >= STEADY_MS) slot.restoreWait = RESTORE_WAIT_MS;
    for (const user of [...slot.users]) user.lost();
    scheduleReplacement(slot, slot.restoreWait);
  };
  const onRestored = (): void => {
    if (slot.context !== made || !made.lost) return;
    // The old programs and state went with the old context: nothing of them to delete.
    try {
      made.depth = setUpState(gl);
      made.programs = buildUnlit(gl);
    } catch (error) {
      // Restored but unusable: the replacement already scheduled may do better.
      console.error(error);
      return;
    }
    made.litPrograms.fill(undefined);
    made.emissiveMirrored = undefined;
    made.warmed = new WeakSet();
    made.lost = false;
    clearReplacement(slot);
    for (const user of [...slot.users]) user.restored();
  };
  canvas.addEventListener('webglcontextlost', onLost);
  canvas.addEventListener('webglcontextrestored', onRestored);
  return made;
}

function clearReplacement(slot: Slot): void {
  if (slot.replaceTimer !== null) clearTimeout(slot.replaceTimer);
  slot.replaceTimer = null;
}

function scheduleReplacement(slot: Slot, wait: number): void {
  clearReplacement(slot);
  slot.replaceTimer = setTimeout(() => replaceLostContext(slot), wait);
}

/** Makes a new context the slot's, in place of a lost one (or none), and tells the games already there. */
function installContext(slot: Slot, next: PageContext): void {
  const replaced = slot.context;
  replaced?.detach();
  slot.context = next;
  clearReplacement(slot);
  if (replaced) for (const user of [...slot.users]) user.restored();
}

/** The browser did not give the lost context back: a new one takes its place, for every game. */
function replaceLostContext(slot: Slot): void {
  slot.replaceTimer = null;
  if (!slot.context?.lost || slot.users.size === 0) return;
  slot.restoreWait = Math.min(slot.restoreWait * 2, LONGEST_RESTORE_WAIT_MS);
  let next: PageContext;
  try {
    next = createPageContext(slot);
  } catch (error) {
    console.warn(`Ghostlight: a new WebGL context could not be made (${(error as Error).message}); trying again in ${slot.restoreWait / 1000} s`);
    scheduleReplacement(slot, slot.restoreWait);
    return;
  }
  installContext(slot, next);
}

/**
 * Joins the page's context for games with or without multisampling, making it if no such game
 * holds one (which throws WebGLUnavailableError where the browser has no WebGL2 or will not make a
 * context, and ShaderBuildError where the unlit programs do not build). A game joining while the
 * context is lost gets a new one at once, and so do the games already there.
 */
export function joinSharedContext(user: ContextUser, antialias: boolean): ContextMembership {
  const slot = antialias ? slots.antialiased : slots.aliased;
  if (!slot.context || slot.context.lost) installContext(slot, createPageContext(slot));
  slot.users.add(user);
  return {
    current: () => {
      if (!slot.context || !slot.users.has(user)) throw new Error('the shared WebGL context was left by this game');
      return slot.context;
    },
    leave: () => {
      if (!slot.users.delete(user) || slot.users.size > 0 || !slot.context) return;
      // The last game gone: its programs deleted, and the context given back to the browser now
      // rather than at garbage collection (browsers keep only a few alive).
      const { gl, programs, litPrograms, emissiveMirrored, lost } = slot.context;
      if (!lost) for (const program of [...Object.values(programs), ...litPrograms, emissiveMirrored]) if (program) gl.deleteProgram(program.program);
      slot.context.detach();
      gl.getExtension('WEBGL_lose_context')?.loseContext();
      slot.context = null;
      clearReplacement(slot);
      slot.restoreWait = RESTORE_WAIT_MS;
    },
  };
}

/**
 * Gives the off-screen drawing buffer the game's size, which its frame is handed over at: a no-op
 * while games of one size follow each other, a new buffer when the size changes.
 */
export function sizeDrawingBuffer(shared: SharedContext, width: number, height: number): void {
  const { canvas } = shared;
  if (canvas.width !== width) canvas.width = width;
  if (canvas.height !== height) canvas.height = height;
}
