// The three.js peer of the side-by-side benchmark: the same BenchScene drawn by three's
// WebGLRenderer with MeshPhongMaterial, as close to the seed's model as three.js's allows (the
// mapping and the differences that remain: bench/scenes/benchScene.ts). Served by the Vite dev
// server at /bench/pages/three.html; driven through window.threeBench (bench/pages/threeDriver.ts).
//
// Set as a three.js user would leave it, apart from what the comparison needs: linear output and
// no tone mapping (Ghostlight writes linear values), no multisampling, pixel ratio 1, materials
// and geometries shared. Objects keep three's defaults (matrixAutoUpdate, frustumCulled), so each
// frame recomputes every world matrix as Ghostlight's BuildTransformationMatrix does.

import * as THREE from 'three';
import {
  BENCH_WORLD_SEED, createGhostFlickerMirror, DEFAULT_FLICKER_EVERY, ghostFlickerSettings,
  threeAmbient, threeLight, threeMaterial, type BenchScene, type GhostFlickerMirror, type Vec3,
} from '../scenes/benchScene';
import { installLinkCounter, programLinks } from './linkCounter';
import { timeFrames } from './timedFrames';
import { addThreeMirrorFloor } from './threeMirrorFloor';

export interface BenchSize {
  width: number;
  height: number;
}

export interface BenchLoadOptions {
  /**
   * Seed of the ghost-flicker mirror: the seed of the Ghostlight page it must keep in step with
   * (default BENCH_WORLD_SEED, which the Ghostlight driver opens its page with).
   */
  flickerSeed?: number;
  /** Frames between the GhostSystem's picks until run() says otherwise; default DEFAULT_FLICKER_EVERY. */
  flickerEvery?: number;
}

export interface BenchRunOptions {
  /** Frames between ghost picks from this run on (a flicker scene only). */
  flickerEvery?: number;
  /**
   * Instead of the GhostSystem's picks: per ghost light, a period in frames; before frame i of the
   * run ghost k shines when floor(i / periods[k]) is even (as bench/ghostlightBench.ts switches
   * Ghostlight's), so how many lights shine changes, and with it three.js's light count.
   */
  independentFlicker?: number[];
}

export interface BenchRunResult {
  /** Milliseconds per frame, each ended by a 1-pixel gl.readPixels so the GPU has finished it. */
  times: number[];
  /** gl.linkProgram calls during the run. */
  programLinks: number;
  /** gl.linkProgram calls from the page's start to the end of load() (its warm-up frame included). */
  programLinksAtLoad: number;
  /** Per frame, which ghost lights shone (ghostMask); empty without flicker. */
  ghostMasks: number[];
}

export interface PixelFrame {
  width: number;
  height: number;
  /** Four bytes per pixel, bottom row first (as gl.readPixels returns them). */
  rgba: number[];
}

/** What the last frame drew, in the same terms for both renderers (see RendererBench.frameStats). */
export interface FrameCounts {
  drawCalls: number;
  /** Lights evaluated, summed over the draws: for three.js draws × the visible point lights (each draw evaluates them all). */
  lightsEvaluated: number;
}

export interface ThreeBench {
  /**
   * Replaces the scene (and the renderer: a fresh context, programs built anew), draws one warm-up
   * frame. Throws when a program of the scene does not link (too many lights for the GPU, say),
   * with the driver's log, rather than time frames that draw nothing.
   */
  load(scene: BenchScene, size: BenchSize, options?: BenchLoadOptions): void;
  run(frames: number, options?: BenchRunOptions): BenchRunResult;
  /** The current frame, drawn again (the flicker does not advance) and read back whole. */
  readPixels(): PixelFrame;
  /** The last frame's draw calls (renderer.info.render.calls) and lights evaluated. */
  frameStats(): FrameCounts;
}

declare global {
  interface Window {
    threeBench?: ThreeBench;
  }
}

// Before any context exists, so that every program three.js links is counted.
installLinkCounter();

interface Loaded {
  renderer: THREE.WebGLRenderer;
  scene: THREE.Scene;
  camera: THREE.PerspectiveCamera;
  ghostLights: THREE.PointLight[];
  mirror: GhostFlickerMirror | null;
  linksAtLoad: number;
  dispose(): void;
}

let loaded: Loaded | null = null;
const pixel = new Uint8Array(4);

// Color.setRGB takes the working colour space (linear sRGB), so the numbers reach the shader as given.
const color = (value: Vec3): THREE.Color => new THREE.Color().setRGB(value[0], value[1], value[2]);

function load(description: BenchScene, size: BenchSize, options: BenchLoadOptions = {}): void {
  loaded?.dispose();
  loaded = null;
  document.querySelector('canvas')?.remove();
  const canvas = document.createElement('canvas');
  document.body.append(canvas);
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: false });
  renderer.setPixelRatio(1);
  renderer.setSize(size.width, size.height);
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  renderer.toneMapping = THREE.NoToneMapping;
  renderer.setClearColor(color(description.clearColor), 1);
  // In place of three's console.error: the reason goes into load's exception.
  const shaderErrors: string[] = [];
  renderer.debug.onShaderError = (gl, program, vertexShader, fragmentShader) => {
    // three passes the GL program; @types/three calls it its own WebGLProgram class, which stopped
    // passing for the DOM one once @babylonjs/core gave that interface (optional) members.
    const logs = [gl.getProgramInfoLog(program as unknown as globalThis.WebGLProgram), gl.getShaderInfoLog(vertexShader), gl.getShaderInfoLog(fragmentShader)];
    shaderErrors.push(logs.map((log) => (log ?? '').trim()).filter((log) => log !== '').join(' / ') || 'link failed with an empty log');
  };

  const scene = new THREE.Scene();
  const geometries = {
    box: new THREE.BoxGeometry(1, 1, 1),
    // Ghostlight's default sphere: 16 rings × 24 segments (src/render/geometry.ts sphereGeometry()).
    sphere: new THREE.SphereGeometry(1, 24, 16),
  };
  const materials = new Map<string, THREE.MeshPhongMaterial>();
  for (const object of description.objects) {
    const key = JSON.stringify(object.material);
    let material = materials.get(key);
    if (!material) {
      const values = threeMaterial(object.material);
      material = new THREE.MeshPhongMaterial({ color: color(values.color), specular: color(values.specular), shininess: values.shininess });
      materials.set(key, material);
    }
    const mesh = new THREE.Mesh(geometries[object.kind], material);
    mesh.position.set(...object.position);
    mesh.rotation.y = (object.rotationY * Math.PI) / 180;
    mesh.scale.setScalar(object.scale);
    scene.add(mesh);
  }
  const ghosts = description.flicker?.lights ?? [];
  const ghostLights: THREE.PointLight[] = [];
  description.lights.forEach((light, i) => {
    const values = threeLight(light);
    const point = new THREE.PointLight(color(values.color), values.intensity, values.distance, values.decay);
    point.position.set(...light.position);
    scene.add(point);
    if (ghosts.includes(i)) ghostLights.push(point);
  });
  const ambient = threeAmbient(description.globalAmbient);
  scene.add(new THREE.AmbientLight(color(ambient.color), ambient.intensity));
  const mirrorFloor = description.mirrorFloor ? addThreeMirrorFloor(scene, description.mirrorFloor, size, color) : null;
  // The Reflector renders inside render(), whose info.reset() would drop the main pass's first draws
  // from the count: the page resets it per frame instead (frame()).
  if (mirrorFloor) renderer.info.autoReset = false;

  const { position, lookAt, fovY, near, far } = description.camera;
  const camera = new THREE.PerspectiveCamera(fovY, size.width / size.height, near, far);
  camera.position.set(...position);
  camera.lookAt(...lookAt);

  const mirror = description.flicker
    ? createGhostFlickerMirror(
        options.flickerSeed ?? BENCH_WORLD_SEED,
        ghostLights.length,
        ghostFlickerSettings(description.flicker, options.flickerEvery ?? DEFAULT_FLICKER_EVERY),
      )
    : null;

  loaded = {
    renderer,
    scene,
    camera,
    ghostLights,
    mirror,
    linksAtLoad: 0,
    dispose() {
      geometries.box.dispose();
      geometries.sphere.dispose();
      mirrorFloor?.dispose();
      for (const material of materials.values()) material.dispose();
      renderer.dispose();
      renderer.forceContextLoss();
    },
  };
  // The warm-up frame, as Ghostlight's load steps one: programs are built here, on first use.
  frame(loaded, true);
  loaded.linksAtLoad = programLinks();
  if (shaderErrors.length > 0) {
    loaded.dispose();
    loaded = null;
    const lights = description.lights.length;
    throw new Error(`three.js could not link its program for ${lights} point light${lights === 1 ? '' : 's'}: ${shaderErrors[0]!.slice(0, 600)}`);
  }
}

/** One frame as Ghostlight's step(1) does it: the flicker first, then the drawing, then the sync. */
function frame(state: Loaded, advance: boolean, shiningNow?: readonly boolean[]): void {
  if (shiningNow) {
    state.ghostLights.forEach((light, k) => {
      light.visible = shiningNow[k]!;
    });
  } else if (advance && state.mirror) {
    const shining = state.mirror.advance();
    state.ghostLights.forEach((light, k) => {
      // visible, not intensity: a hidden light leaves three's light count, which is what recompiles.
      light.visible = shining[k]!;
    });
  }
  if (!state.renderer.info.autoReset) state.renderer.info.reset();
  state.renderer.render(state.scene, state.camera);
  const gl = state.renderer.getContext();
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
}

function requireLoaded(call: string): Loaded {
  if (!loaded) throw new Error(`threeBench.${call}: no scene; call load(scene, size) first`);
  return loaded;
}

function run(frames: number, options: BenchRunOptions = {}): BenchRunResult {
  const state = requireLoaded('run');
  return timeFrames('threeBench', {
    ghostCount: state.ghostLights.length, mirror: state.mirror, linksAtLoad: state.linksAtLoad,
    frame: (shiningNow) => frame(state, true, shiningNow),
  }, frames, options);
}

function readPixels(): PixelFrame {
  const state = requireLoaded('readPixels');
  // preserveDrawingBuffer is false: the frame is read in the same task that draws it.
  frame(state, false);
  const gl = state.renderer.getContext();
  const width = gl.drawingBufferWidth;
  const height = gl.drawingBufferHeight;
  const rgba = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, rgba);
  return { width, height, rgba: Array.from(rgba) };
}

function frameStats(): FrameCounts {
  const state = requireLoaded('frameStats');
  let pointLights = 0;
  state.scene.traverseVisible((object) => {
    if ((object as THREE.PointLight).isPointLight) pointLights++;
  });
  const drawCalls = state.renderer.info.render.calls;
  return { drawCalls, lightsEvaluated: drawCalls * pointLights };
}

window.threeBench = { load, run, readPixels, frameStats };
document.body.dataset.threeBench = 'ready';
