// The world: bitecs entities, this world's component stores, and the resources systems share
// (LightSetup, time, input, the seeded random generator, the view, the renderer).

import { createWorld, type World } from 'bitecs';
import { mat4, vec3 } from 'gl-matrix';
import { createLightSetup, type LightSetup } from '../lighting/lightSetup.js';
import { createRandom, type RandomGenerator } from '../core/random.js';
import type { Renderer } from '../render/renderer.js';
import { createMeshLibrary, type MeshLibrary } from '../render/geometry.js';
import { createComponents, createPosition, createWorldMatrix, type Components } from './components.js';
import { createInput, type Input } from './input.js';
import { createQueries, type Queries } from './queries.js';
import { warnIsolated, type IsolationReport } from './isolationReport.js';

export interface Time {
  /** Seconds this frame advances the simulation by. */
  delta: number;
  /** Seconds simulated so far. */
  elapsed: number;
  /** Frames run so far. */
  frame: number;
}

/**
 * What the active camera sees this frame, written by the camera system, all in float64. The frame is
 * drawn relative to the camera (docs/precision.md): `view` is the camera's rotation alone, and
 * `viewProjection` takes a point's offset from the camera (p − cameraPosition, formed in float64)
 * to clip space.
 */
export interface View {
  readonly view: mat4;
  readonly projection: mat4;
  readonly viewProjection: mat4;
  /** The seed's camera_position, absolute; the shaders see the camera at the origin. */
  readonly cameraPosition: vec3;
  /** Width / height of the drawing surface. */
  aspect: number;
  /** The active camera's clip distances (far may be Infinity); they decide the depth buffer (render/depth.ts). */
  near: number;
  far: number;
}

/** The GhostSystem's settings and clock. */
export interface GhostFlicker {
  /** How many ghost lights shine at once, at most. */
  budget: number;
  /** Seconds between redistributions, drawn uniformly from [minInterval, maxInterval). */
  minInterval: number;
  maxInterval: number;
  /** Seconds until the next redistribution. */
  countdown: number;
  /**
   * Reduced flashing (reduceFlashing below): each light fades in and out over FADE seconds
   * instead of switching, and picks come at least REDUCED_MIN_INTERVAL apart.
   */
  reduced: boolean;
  /** Reduced: each ghost light's level now, 0 to 1, and whether the last pick lit it, by entity. */
  readonly level: number[];
  readonly lit: boolean[];
}

export interface CameraRig {
  /** The entity whose camera draws the frame. */
  active: number;
  follow: number;
  free: number;
}

export interface Resources {
  components: Components;
  queries: Queries;
  lightSetup: LightSetup;
  time: Time;
  input: Input;
  random: RandomGenerator;
  view: View;
  /** The seed's global_ambient (I_gaf). */
  globalAmbient: vec3;
  /** The colour the frame is cleared to where nothing is drawn. */
  clearColor: vec3;
  ghostFlicker: GhostFlicker;
  cameras: CameraRig;
  meshes: MeshLibrary;
  /** How finely spawnScene tessellates built-in spheres (the quality's tessellation). */
  sphereDetail: { rings: number; segments: number };
  /** Null for a world simulated without drawing (unit tests, servers). */
  renderer: Renderer | null;
  /** The error that stopped a frame part-way; such a world runs no further frames. */
  failure: Error | null;
  /** Every entity isolated so far for a bad value, in order, one report each (ecs/isolation.ts). */
  isolated: IsolationReport[];
  /**
   * Called once per isolated entity, as it is isolated, inside the frame; by default a
   * console.warn of the report's message. A page that reports problems its own way replaces it.
   */
  onIsolated: (report: IsolationReport) => void;
}

export type GhostlightWorld = World<Resources>;

export interface WorldOptions {
  seed: number;
}

export function createGhostlightWorld(options: WorldOptions): GhostlightWorld {
  const components = createComponents();
  const world = createWorld<Resources>({
    components,
    queries: undefined as unknown as Queries,
    lightSetup: createLightSetup(),
    time: { delta: 0, elapsed: 0, frame: 0 },
    input: createInput(),
    random: createRandom(options.seed),
    view: {
      view: createWorldMatrix(),
      projection: createWorldMatrix(),
      viewProjection: createWorldMatrix(),
      cameraPosition: createPosition(),
      aspect: 4 / 3,
      near: 0.05,
      far: 200,
    },
    globalAmbient: vec3.fromValues(0.05, 0.05, 0.06),
    clearColor: vec3.fromValues(0, 0, 0),
    ghostFlicker: { budget: 2, minInterval: 0.08, maxInterval: 0.45, countdown: 0, reduced: false, level: [], lit: [] },
    cameras: { active: -1, follow: -1, free: -1 },
    meshes: createMeshLibrary(),
    sphereDetail: { rings: 16, segments: 24 },
    renderer: null,
    failure: null,
    isolated: [],
    onIsolated: warnIsolated,
  });
  world.queries = createQueries(world, components);
  return world;
}
