// Shared helpers for the ECS and scene tests: small scenes spawned into fresh worlds, frame stepping,
// and the geometry the physics checks measure with. Not a test file itself.

import {
  createNamedEntity, setCamera, setCollider, setEmissive, setLight, setMaterial, setMesh, setPlayer, setStaticCollider, setSteering,
  setTransformation, setVelocity,
} from '../../src/ecs/entities';
import { PIPELINE, runFrame, type PipelineStep } from '../../src/ecs/pipeline';
import { createGhostlightWorld, type GhostlightWorld } from '../../src/ecs/world';
import type { CameraDescription, EntityDescription, SceneDescription } from '../../src/scene/description';
import { addGeometry, boxGeometry } from '../../src/render/geometry';
import { spawnScene } from '../../src/scene/spawn';

/** The fixed time step the tests simulate with. */
export const DT = 1 / 60;

export interface Spawned {
  world: GhostlightWorld;
  ids: Map<string, number>;
  /** The entity id of a named entity; throws if the scene has none of that name. */
  id(name: string): number;
}

export interface SpawnOptions {
  seed?: number;
  camera?: CameraDescription;
  ghostFlicker?: SceneDescription['ghostFlicker'];
}

/** A camera well away from everything, looking at the origin, with no follow camera. */
export const PLAIN_CAMERA: CameraDescription = { position: [0, 10, 20], lookAt: [0, 0, 0] };

export function spawn(entities: EntityDescription[], options: SpawnOptions = {}): Spawned {
  const world = createGhostlightWorld({ seed: options.seed ?? 1 });
  const scene: SceneDescription = { camera: options.camera ?? PLAIN_CAMERA, entities };
  if (options.ghostFlicker) scene.ghostFlicker = options.ghostFlicker;
  const ids = spawnScene(world, scene);
  return {
    world,
    ids,
    id(name: string): number {
      const eid = ids.get(name);
      if (eid === undefined) throw new Error(`test scene has no entity "${name}"`);
      return eid;
    },
  };
}

/** Runs `count` frames of `delta` seconds, calling `each` after every frame with its index. */
export function runFrames(
  world: GhostlightWorld,
  count: number,
  each?: (frame: number) => void,
  delta = DT,
  steps: readonly PipelineStep[] = PIPELINE,
): void {
  for (let frame = 0; frame < count; frame++) {
    runFrame(world, delta, steps);
    each?.(frame);
  }
}

/** The pipeline steps with the given names, in pipeline order. */
export function stepsNamed(...names: string[]): PipelineStep[] {
  const steps = PIPELINE.filter((step) => names.includes(step.name));
  if (steps.length !== names.length) throw new Error(`unknown step among ${names.join(', ')}`);
  return steps;
}

/** Distance from a point to an axis-aligned box (0 inside it), computed here independently. */
export function distanceToBox(point: ArrayLike<number>, center: ArrayLike<number>, half: ArrayLike<number>): number {
  let sum = 0;
  for (let k = 0; k < 3; k++) {
    const low = center[k]! - half[k]!;
    const high = center[k]! + half[k]!;
    const p = point[k]!;
    const gap = p < low ? low - p : p > high ? p - high : 0;
    sum += gap * gap;
  }
  return Math.sqrt(sum);
}

export function toArray(values: ArrayLike<number>): number[] {
  return Array.from(values);
}

/** Plain material, so that a mesh has something to draw it with. */
export const GREY = { diffuse: [0.5, 0.5, 0.5] as [number, number, number] };

/** An entity with every component the API can give it, set to ordinary values. */
export function fullEntity(world: GhostlightWorld, name: string): number {
  const eid = createNamedEntity(world, name);
  setTransformation(world, eid, { position: [1, 2, 3], rotation: [10, 20, 30], scale: [1, 2, 3] });
  setMaterial(world, eid, { diffuse: [0.8, 0.1, 0.1], specular: [0.5, 0.5, 0.5], shininess: 32 });
  setLight(world, eid, { color: [0.6, 0.3, 1.2], attenuation: [0.1, 0, 1] });
  setEmissive(world, eid, [1, 0.5, 0.2]);
  setMesh(world, eid, addGeometry(world.meshes, boxGeometry()));
  setVelocity(world, eid, [0.5, 0, -0.5]);
  setSteering(world, eid, 10);
  setCollider(world, eid, 0.3, false);
  setStaticCollider(world, eid, [1, 1, 1]);
  setPlayer(world, eid, 3);
  setCamera(world, eid, { fovY: 60, near: 0.1, far: 100 });
  return eid;
}
