// The scenes of the side-by-side benchmark (Ghostlight against three.js), as plain data: a field of
// boxes and spheres on a grid under point lights, the same numbers handed to both renderers. Pure
// data, no DOM, so the Node side, the Ghostlight page and the three.js page all build it alike.
//
// ## How the seed's model is carried over to three.js (MeshPhongMaterial, r155+ lighting)
//
// Ghostlight (the seed, per light; src/lighting/model.ts):
//   I = C·m_d·lambert / attFactor + C·m_s·fade·phong^f / attFactor,   attFactor = x·d² + y·d + z
//   plus I_gaf·m_a once.  lambert = max(n·l, 0), phong = max(n·h, 0) with Blinn's half vector h,
//   fade = min(8·lambert, 1) where lambert > 0 (Ghostlight's correction: no highlight through the back).
//
// three.js 0.187 (lights_phong_pars_fragment, bsdfs, lights_pars_begin), per point light:
//   E   = C'·I' · 1/max(d^decay, 0.01)                (distance = 0: no cut-off window)
//   out = dotNL·E · ( m_d'/π  +  F_Schlick(m_s', 1, v·h) · ¼ · (f'/2 + 1)/π · (n·h)^f' )
//   plus ambientColor·ambientIntensity · m_d'/π       (the AmbientLight is irradiance into BRDF_Lambert)
//   F_Schlick(F0, 1, x) = F0 + (1 − F0)·2^((−5.55473·x − 6.98316)·x).
// PointLight.intensity is in candela and AmbientLight.intensity scales its colour; neither has a
// hidden π since r155 (the legacy-lights mode that had one is gone).
//
// The mapping (threeLight, threeMaterial, threeAmbient below) for the seed's attenuation
// (x, 0, z) with decay = 2:
//   - Light: colour C' = C, intensity I' = π / x. Then E·m_d/π = C·m_d/(x·d²): the diffuse term is
//     the seed's exactly (for d ≥ 0.1, where three.js's 1/max(d², 0.01) is 1/d²).
//   - Material: colour m_d' = m_d; shininess f' = f; specular m_s' = m_s · 8/(f + 2), which cancels
//     three.js's ¼·(f/2 + 1) energy normalisation (the π cancels against I'), so the specular is
//     C·m_s·dotNL·F/F0·(n·h)^f / (x·d²).
//   - Ambient: AmbientLight colour = global_ambient, intensity π, and Ghostlight's material ambient
//     set equal to the diffuse (three.js's Phong has no ambient colour of its own; its ambient
//     light reflects the diffuse colour): both give I_gaf·m_d exactly.
//   - z: Ghostlight refuses an attFactor that reaches 0 at d = 0 (src/lighting/validate.ts), so z is
//     its smallest allowed value, MIN_ATT_FACTOR = 1e-6. The lights hang at least LIGHT_HEIGHT −
//     the tallest object's top above anything lit, so z/(x·d²) < 1e-6: far below 1/255.
//
// What three.js's model cannot match (the differences that remain, largest first):
//   1. The specular is weighted by dotNL (three.js multiplies the whole BRDF by the irradiance
//      dotNL·E); the seed's specular is not, past Ghostlight's fade (min(8·lambert, 1), full above
//      7.2°). So three.js's highlights are dimmer by the factor lambert wherever the light is not
//      overhead: at a light 45° off the normal the highlight is 0.71 of the seed's.
//   2. Fresnel: three.js's specular colour is Schlick's F(m_s', 1, v·h), which rises to white as v·h
//      falls: +0.5 % of (1 − F0) at v·h = 0.7 (light and view 90° apart), +17 % at v·h = 0.3 (a
//      grazing configuration), where the seed keeps m_s. At v·h near 1 (light behind the camera)
//      they agree to 2^-12.5 of (1 − F0).
//   3. Energy normalisation is cancelled exactly per material by m_s' (item above), so it is not a
//      difference, but it makes m_s' exceed 1 for m_s·8/(f+2) > 1 (low shininess); three.js passes
//      it on unclamped.
//   4. Distance falloff below d = 0.1 (three.js clamps d² at 0.01; the seed divides by x·d² + z):
//      never reached in these scenes (the lights are above every object).
//   5. Light count: three.js evaluates every visible light; Ghostlight uploads at most its light
//      budget (8 at quality high), keeping the strongest at the camera. The benchmark's scenes use
//      at most 8 lights for comparisons of pixels; more lights compare speed only.
//   6. Geometry: three.js's SphereGeometry(1, 24, 16) has the same 24 × 16 grid of vertices as
//      Ghostlight's sphere (rotated 180° about y, which maps the grid onto itself), but splits each
//      quad along the other diagonal, so inside a quad the interpolated positions and normals differ
//      (by up to the quad's bend, a fraction of a pixel at these sizes). Boxes are identical planes.
//   7. Precision and space: three.js lights in view space, Ghostlight in world space: rounding only.
//   8. Output: three.js is set to write linear values (outputColorSpace = LinearSRGBColorSpace, no
//      tone mapping), as Ghostlight does; with its defaults (sRGB output) every pixel would differ.

import { createRandom } from '../../src/core/random';
import type { Vec3 } from '../../src/lighting/model';
import { MIN_ATT_FACTOR } from '../../src/lighting/limits';
import type { EntityDescription, SceneDescription } from '../../src/scene/description';
import { mirrorFloor, type BenchMirrorFloor, type BenchMirrorFloorOptions } from './mirrorFloor';

export type { Vec3 };

export interface BenchMaterial {
  diffuse: Vec3;
  specular: Vec3;
  /** A whole number (the seed's uint). */
  shininess: number;
}

export interface BenchObject {
  kind: 'box' | 'sphere';
  /** The centre of the unit mesh after scaling (objects rest on y = 0). */
  position: Vec3;
  /** Box side, or sphere radius (both unit meshes scaled uniformly). */
  scale: number;
  /** Degrees about +y. */
  rotationY: number;
  material: BenchMaterial;
}

export interface BenchLight {
  position: Vec3;
  color: Vec3;
  /** The seed's (x, y, z) of attFactor = x·d² + y·d + z; always (x, 0, MIN_ATT_FACTOR) here. */
  attenuation: Vec3;
}

export interface BenchFlicker {
  /** Indices into `lights` of the ghost lights, ascending (the order the GhostSystem walks them). */
  lights: number[];
  /** How many of them shine at once (the GhostSystem's budget). */
  budget: number;
}

export interface BenchScene {
  camera: { position: Vec3; lookAt: Vec3; fovY: number; near: number; far: number };
  objects: BenchObject[];
  lights: BenchLight[];
  globalAmbient: Vec3;
  clearColor: Vec3;
  /** Ghost lights that the GhostSystem (and its mirror for three.js) switches; null without flicker. */
  flicker: BenchFlicker | null;
  /** A reflective plane under the objects (bench/scenes/mirrorFloor.ts); absent: no floor at all. */
  mirrorFloor?: BenchMirrorFloor;
  /**
   * Per object, the lights (indices into `lights`, ascending) it is lit by, for a peer that can
   * limit lights per mesh (Babylon's includedOnlyMeshes): Ghostlight's own selection, read from its
   * page (bench/lightSelection.ts), for the same-picture row. Absent: every light lights every object.
   */
  objectLights?: number[][];
}

export interface BenchSceneOptions {
  /** 1 to MAX_OBJECTS. */
  objects: number;
  /** 1 or more; at least FLICKER_GHOSTS with flicker. */
  lights: number;
  /** Seed of createRandom: the same seed, the same scene. */
  seed: number;
  /** Marks FLICKER_GHOSTS of the lights as ghost lights. */
  flicker?: boolean;
  /** Ghost lights shining at once; default FLICKER_BUDGET. */
  flickerBudget?: number;
  /** A mirror floor under the objects, of this reflectance. */
  mirrorFloor?: BenchMirrorFloorOptions;
}

export const MAX_OBJECTS = 20_000;
export const FLICKER_GHOSTS = 4;
export const FLICKER_BUDGET = 2;

// The field's footprint stays the same at every object count (the grid gets finer), sized so the
// view is covered edge to edge at aspect 1 and 4:3 (see the camera below).
const FIELD_WIDTH = 36;
const FIELD_DEPTH = 26;
const FIELD_CENTRE_Z = -2.5;
/** Height of the lights above the ground; the tallest object reaches 0.75 of the grid cell. */
const LIGHT_HEIGHT = 6;
/** Where a light gives its colour undimmed (attFactor = 1): x = 1/REACH². */
const LIGHT_REACH = 6;

const MATERIAL_PALETTE_SIZE = 12;
const SHININESS_CHOICES = [8, 16, 32, 64, 128];

/**
 * A field of boxes and spheres on a grid, `lights` point lights above it, deterministic from the
 * seed. Few materials (a palette of MATERIAL_PALETTE_SIZE) so that three.js can share them, as a
 * game would.
 */
export function benchScene(options: BenchSceneOptions): BenchScene {
  const { objects: count, lights: lightCount, seed, flicker = false, flickerBudget = FLICKER_BUDGET } = options;
  if (!Number.isInteger(count) || count < 1 || count > MAX_OBJECTS) {
    throw new RangeError(`benchScene: objects is ${count}; expected a whole number from 1 to ${MAX_OBJECTS}`);
  }
  if (!Number.isInteger(lightCount) || lightCount < (flicker ? FLICKER_GHOSTS : 1)) {
    throw new RangeError(`benchScene: lights is ${lightCount}; expected a whole number >= ${flicker ? FLICKER_GHOSTS : 1}`);
  }
  if (!Number.isInteger(flickerBudget) || flickerBudget < 0 || flickerBudget > FLICKER_GHOSTS) {
    throw new RangeError(`benchScene: flickerBudget is ${flickerBudget}; expected a whole number from 0 to ${FLICKER_GHOSTS}`);
  }
  const random = createRandom(seed);
  const round = (value: number): number => Math.round(value * 1e4) / 1e4;

  const palette: BenchMaterial[] = Array.from({ length: MATERIAL_PALETTE_SIZE }, () => {
    const gray = round(random.range(0.15, 0.6));
    return {
      diffuse: [round(random.range(0.15, 0.9)), round(random.range(0.15, 0.9)), round(random.range(0.15, 0.9))],
      specular: [gray, gray, gray],
      shininess: SHININESS_CHOICES[random.integer(SHININESS_CHOICES.length)]!,
    };
  });

  // As square cells as the footprint allows.
  const columns = Math.max(1, Math.round(Math.sqrt((count * FIELD_WIDTH) / FIELD_DEPTH)));
  const rows = Math.ceil(count / columns);
  const cellX = FIELD_WIDTH / columns;
  const cellZ = FIELD_DEPTH / rows;
  const cell = Math.min(cellX, cellZ);
  const objects: BenchObject[] = [];
  for (let i = 0; i < count; i++) {
    const column = i % columns;
    const row = Math.floor(i / columns);
    const kind = random.next() < 0.5 ? 'box' : 'sphere';
    // Box side or sphere radius, so that either fits its cell with a gap.
    const scale = round(kind === 'box' ? cell * random.range(0.45, 0.75) : cell * random.range(0.22, 0.37));
    const jitter = cell * 0.1;
    objects.push({
      kind,
      position: [
        round(-FIELD_WIDTH / 2 + (column + 0.5) * cellX + random.range(-jitter, jitter)),
        kind === 'box' ? scale / 2 : scale,
        round(FIELD_CENTRE_Z - FIELD_DEPTH / 2 + (row + 0.5) * cellZ + random.range(-jitter, jitter)),
      ],
      scale,
      rotationY: round(random.range(0, 90)),
      material: palette[random.integer(palette.length)]!,
    });
  }

  // Lights on their own coarse grid over the field, so every part of it is lit by some; brightness
  // per light falls with their number so that 1 and 20 lights both leave most pixels unsaturated.
  const lightColumns = Math.max(1, Math.round(Math.sqrt((lightCount * FIELD_WIDTH) / FIELD_DEPTH)));
  const lightRows = Math.ceil(lightCount / lightColumns);
  const brightness = Math.min(1, Math.sqrt(8 / lightCount)) * 0.55;
  const lights: BenchLight[] = [];
  for (let i = 0; i < lightCount; i++) {
    const column = i % lightColumns;
    const row = Math.floor(i / lightColumns);
    lights.push({
      position: [
        round(-FIELD_WIDTH / 2 + ((column + 0.5) * FIELD_WIDTH) / lightColumns + random.range(-1, 1)),
        round(LIGHT_HEIGHT + random.range(-0.5, 0.5)),
        round(FIELD_CENTRE_Z - FIELD_DEPTH / 2 + ((row + 0.5) * FIELD_DEPTH) / lightRows + random.range(-1, 1)),
      ],
      color: [
        round(brightness * random.range(0.6, 1)),
        round(brightness * random.range(0.6, 1)),
        round(brightness * random.range(0.6, 1)),
      ],
      attenuation: [1 / (LIGHT_REACH * LIGHT_REACH), 0, MIN_ATT_FACTOR],
    });
  }

  // Evenly spread over the lights, so the flicker is seen across the field.
  const ghostLights = flicker
    ? Array.from({ length: FLICKER_GHOSTS }, (_, k) => Math.floor(((k + 0.5) * lightCount) / FLICKER_GHOSTS))
    : [];

  // 63° down onto the field: its four view corners land inside the footprint at aspect 1 to 4:3.
  const camera: BenchScene['camera'] = { position: [0, 18, 9], lookAt: [0, 0, 0], fovY: 50, near: 0.5, far: 100 };
  // Boxes stand on their centre − scale/2, spheres on centre − radius: all on y = 0 today.
  const lowest = objects.reduce((low, object) => Math.min(low, object.position[1] - (object.kind === 'box' ? object.scale / 2 : object.scale)), Infinity);
  return {
    camera,
    objects,
    lights,
    globalAmbient: [0.04, 0.04, 0.05],
    clearColor: [0, 0, 0],
    flicker: flicker ? { lights: ghostLights, budget: flickerBudget } : null,
    ...(options.mirrorFloor ? { mirrorFloor: mirrorFloor(options.mirrorFloor, lowest, camera.lookAt) } : {}),
  };
}

/** The scene for Ghostlight: built-in meshes, one light entity per light, the free camera. */
export function toSceneDescription(scene: BenchScene, options: { fixedStep?: number; flickerEvery?: number } = {}): SceneDescription {
  const ghosts = new Set(scene.flicker?.lights ?? []);
  const entities: EntityDescription[] = scene.objects.map((object, i) => ({
    name: `object-${i}`,
    mesh: object.kind,
    position: object.position,
    rotation: [0, object.rotationY, 0],
    scale: object.scale,
    // ambient = diffuse: three.js's Phong reflects the ambient light by the diffuse colour.
    material: { diffuse: object.material.diffuse, specular: object.material.specular, ambient: object.material.diffuse, shininess: object.material.shininess },
  }));
  const floor = scene.mirrorFloor;
  if (floor) {
    const { diffuse, specular, shininess } = floor.material;
    entities.push({
      name: 'mirror-floor',
      mesh: 'plane',
      position: floor.position,
      scale: [floor.size[0], 1, floor.size[1]],
      material: { diffuse, specular, ambient: diffuse, shininess, reflectance: floor.reflectance },
    });
  }
  scene.lights.forEach((light, i) => {
    entities.push({
      name: ghosts.has(i) ? `ghost-light-${i}` : `light-${i}`,
      position: light.position,
      light: { color: light.color, attenuation: light.attenuation },
      ...(ghosts.has(i) ? { ghost: true } : {}),
    });
  });
  const { position, lookAt, fovY, near, far } = scene.camera;
  return {
    globalAmbient: scene.globalAmbient,
    clearColor: scene.clearColor,
    camera: { position, lookAt, fovY, near, far },
    ...(scene.flicker ? { ghostFlicker: ghostFlickerSettings(scene.flicker, options.flickerEvery ?? DEFAULT_FLICKER_EVERY, options.fixedStep ?? FIXED_STEP) } : {}),
    entities,
  };
}

/**
 * The seed of the Ghostlight page's world (its `seed=` flag), whose generator the GhostSystem draws
 * from: the three.js page's flicker mirror must use the same one to switch the same ghosts.
 */
export const BENCH_WORLD_SEED = 7;

/** Ghostlight's deterministic step (1/60 s), which the GhostSystem's intervals are measured in. */
export const FIXED_STEP = 1 / 60;
export const DEFAULT_FLICKER_EVERY = 6;

/**
 * The GhostSystem's settings for a pick every `every` frames: min = max interval, so the random
 * generator decides only which ghosts shine, never when. (The countdown is a float sum of steps, so
 * a pick may come a frame late now and then; the mirror below does the same sums and stays in step.)
 */
export function ghostFlickerSettings(flicker: BenchFlicker, every: number, fixedStep = FIXED_STEP): { budget: number; minInterval: number; maxInterval: number } {
  if (!Number.isInteger(every) || every < 1) throw new RangeError(`flickerEvery is ${every}; expected a whole number of frames >= 1`);
  const interval = every * fixedStep;
  return { budget: flicker.budget, minInterval: interval, maxInterval: interval };
}

export interface GhostFlickerMirror {
  /** Runs one frame of the GhostSystem; returns which ghosts shine (true per ghost, in walk order). */
  advance(): readonly boolean[];
  /** Changes the intervals from now on, as writing world.ghostFlicker's fields does. */
  setIntervals(minInterval: number, maxInterval: number): void;
  readonly shining: readonly boolean[];
}

/**
 * src/ecs/systems/ghostSystem.ts, step for step, outside any world: the same generator (the world's
 * seed), the same countdown arithmetic and the same walk, so that with the seed of the Ghostlight
 * page, the same fixed step and the same settings it switches the same ghosts in the same frames.
 * It holds only while nothing else draws from the world's generator (true of a scene without a
 * maze). A change to the GhostSystem must be made here too; peer.bench.ts compares the two.
 */
export function createGhostFlickerMirror(
  seed: number,
  ghostCount: number,
  settings: { budget: number; minInterval: number; maxInterval: number },
  fixedStep = FIXED_STEP,
): GhostFlickerMirror {
  const random = createRandom(seed);
  const state = { ...settings, countdown: 0 };
  // Lights start enabled (a spawned Light is), until the first pick.
  const shining = Array.from({ length: ghostCount }, () => true);
  return {
    shining,
    setIntervals(minInterval, maxInterval) {
      state.minInterval = minInterval;
      state.maxInterval = maxInterval;
    },
    advance() {
      state.countdown -= fixedStep;
      if (state.countdown > 0) return shining;
      state.countdown += random.range(state.minInterval, state.maxInterval);
      if (state.countdown <= 0) state.countdown = state.minInterval;
      shining.fill(false);
      let remaining = ghostCount;
      const picks = Math.min(state.budget, remaining);
      for (let pick = 0; pick < picks; pick++) {
        let index = random.integer(remaining);
        for (let k = 0; k < ghostCount; k++) {
          if (shining[k]) continue;
          if (index-- === 0) {
            shining[k] = true;
            break;
          }
        }
        remaining--;
      }
      return shining;
    },
  };
}

/** Bit k set when the k-th ghost light shines: a frame's flicker state in one number. */
export function ghostMask(shining: readonly boolean[]): number {
  return shining.reduce((mask, on, k) => (on ? mask | (1 << k) : mask), 0);
}

/** three.js PointLight (decay 2, distance 0) values that reproduce the seed's x·d² attenuation. */
export function threeLight(light: BenchLight): { color: Vec3; intensity: number; decay: 2; distance: 0 } {
  const [x, y] = light.attenuation;
  if (!(x > 0) || y !== 0) {
    throw new RangeError(`threeLight: attenuation (${light.attenuation.join(', ')}); three.js models only (x > 0, 0, ~0) as intensity / d²`);
  }
  return { color: light.color, intensity: Math.PI / x, decay: 2, distance: 0 };
}

/** MeshPhongMaterial values: the specular scaled to cancel three.js's (f/2 + 1)/4 normalisation. */
export function threeMaterial(material: BenchMaterial): { color: Vec3; specular: Vec3; shininess: number } {
  const k = 8 / (material.shininess + 2);
  const [r, g, b] = material.specular;
  return { color: material.diffuse, specular: [r * k, g * k, b * k], shininess: material.shininess };
}

/** AmbientLight values giving global_ambient · m_d (three.js divides by π in BRDF_Lambert). */
export function threeAmbient(globalAmbient: Vec3): { color: Vec3; intensity: number } {
  return { color: globalAmbient, intensity: Math.PI };
}
