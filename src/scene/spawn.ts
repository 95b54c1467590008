// Builds a world's entities from a SceneDescription, checking every value on the way. Spawn into a
// fresh world: if anything is refused, throw it away, and the running world is untouched.

import { vec3 } from 'gl-matrix';
import {
  createNamedEntity, setCamera, setCollider, setEmissive, setGhost, setLight, setMaterial, setMesh,
  setPlayer, setStaticCollider, setSteering, setTransformation, setVelocity,
} from '../ecs/entities.js';
import { addComponent } from 'bitecs';
import type { GhostlightWorld } from '../ecs/world.js';
import { MAX_SCALE } from '../lighting/limits.js';
import { checkColor, checkGpuNumber, checkPosition } from '../lighting/validate.js';
import { GhostlightInputError } from '../core/errors.js';
import { addBoxWithFaceSets, addGeometry, addSphereLevels, boxGeometry, planeGeometry, sphereGeometry, type Geometry } from '../render/geometry.js';
import type { BuiltInMesh, CameraDescription, EntityDescription, SceneDescription } from './description.js';

/** Refuses any field a description level does not know: a typo must not be dropped silently. */
function checkFields(where: string, value: unknown, allowed: readonly string[]): void {
  if (!value || typeof value !== 'object' || Array.isArray(value)) {
    throw new GhostlightInputError(`${where}: is ${JSON.stringify(value)}; expected an object`);
  }
  for (const key of Object.keys(value)) {
    if (!allowed.includes(key)) {
      throw new GhostlightInputError(`${where}: unknown field "${key}"; expected one of ${allowed.join(', ')}`);
    }
  }
}

function checkFlag(where: string, field: string, value: unknown): boolean {
  if (value === undefined) return false;
  if (typeof value !== 'boolean') throw new GhostlightInputError(`${where}: ${field} is ${JSON.stringify(value)}; expected true or false`);
  return value;
}

const SCENE_FIELDS = ['globalAmbient', 'clearColor', 'camera', 'ghostFlicker', 'entities'] as const;
const ENTITY_FIELDS = [
  'name', 'position', 'rotation', 'scale', 'mesh', 'material', 'emissive', 'light', 'velocity', 'collider', 'solid', 'player', 'ghost',
] as const;
const CAMERA_FIELDS = ['position', 'lookAt', 'fovY', 'near', 'far', 'follow'] as const;

const BUILT_IN_MESHES: Record<BuiltInMesh, (world: GhostlightWorld) => Geometry> = {
  box: () => boxGeometry(),
  // As finely as the world's quality asks (its tessellation).
  sphere: (world) => sphereGeometry(world.sphereDetail.rings, world.sphereDetail.segments),
  plane: planeGeometry,
};

export function spawnScene(world: GhostlightWorld, scene: SceneDescription): Map<string, number> {
  if (!scene || typeof scene !== 'object' || !Array.isArray(scene.entities)) {
    throw new GhostlightInputError('scene: expected an object with an "entities" array and a "camera"');
  }
  checkFields('scene', scene, SCENE_FIELDS);
  if (scene.globalAmbient !== undefined) vec3.set(world.globalAmbient, ...checkColor('scene', 'globalAmbient', scene.globalAmbient));
  if (scene.clearColor !== undefined) vec3.set(world.clearColor, ...checkColor('scene', 'clearColor', scene.clearColor));
  applyGhostFlicker(world, scene.ghostFlicker);

  const byName = new Map<string, number>();
  scene.entities.forEach((description, index) => {
    const name = description?.name;
    if (typeof name !== 'string' || name === '') {
      throw new GhostlightInputError(`scene.entities[${index}]: name is ${JSON.stringify(name)}; expected a non-empty string`);
    }
    if (byName.has(name)) throw new GhostlightInputError(`scene.entities[${index}]: name "${name}" is used twice; names must be unique`);
    checkEntityFields(description);
    byName.set(name, spawnEntity(world, description));
  });
  spawnCameras(world, scene.camera, byName);
  return byName;
}

/** The shape of one entity description: known fields only, and combinations that can be drawn. */
function checkEntityFields(description: EntityDescription): void {
  const at = `entity "${description.name}"`;
  checkFields(at, description, ENTITY_FIELDS);
  const nested: Array<[keyof EntityDescription, readonly string[]]> = [
    ['material', ['diffuse', 'specular', 'ambient', 'shininess', 'reflectance']],
    ['light', ['color', 'attenuation', 'enabled']],
    ['collider', ['radius', 'bounce']],
    ['player', ['speed', 'responsiveness']],
  ];
  for (const [field, allowed] of nested) {
    if (description[field] !== undefined) checkFields(`${at}: ${field}`, description[field], allowed);
  }
  checkFlag(at, 'solid', description.solid);
  checkFlag(at, 'ghost', description.ghost);
  const looks = (description.material !== undefined ? 1 : 0) + (description.emissive !== undefined ? 1 : 0);
  if (description.mesh !== undefined && looks !== 1) {
    throw new GhostlightInputError(
      `${at}: has a mesh and ${looks === 0 ? 'neither material nor emissive; nothing would draw it' : 'both material and emissive; give it one'}`,
    );
  }
  if (description.mesh === undefined && looks > 0) {
    throw new GhostlightInputError(`${at}: has ${description.material !== undefined ? 'a material' : 'an emissive colour'} but no mesh to show it on`);
  }
}

function spawnEntity(world: GhostlightWorld, description: EntityDescription): number {
  const eid = createNamedEntity(world, description.name);
  setTransformation(world, eid, description);
  if (description.mesh !== undefined) setMesh(world, eid, addGeometryOf(world, description));
  if (description.material) setMaterial(world, eid, description.material);
  if (description.emissive) setEmissive(world, eid, description.emissive);
  if (description.light) setLight(world, eid, description.light);
  if (description.velocity || description.collider || description.player) setVelocity(world, eid, description.velocity ?? [0, 0, 0]);
  if (description.collider) setCollider(world, eid, description.collider.radius, description.collider.bounce ?? false);
  if (description.solid === true) setStaticCollider(world, eid, solidHalfExtents(world, eid, description));
  if (description.player) {
    setPlayer(world, eid, description.player.speed);
    setSteering(world, eid, description.player.responsiveness ?? 10);
  }
  if (description.ghost === true) setGhost(world, eid);
  return eid;
}

function addGeometryOf(world: GhostlightWorld, description: EntityDescription): number {
  // A built-in sphere comes with its coarser levels, for when it is small on screen.
  if (description.mesh === 'sphere') return addSphereLevels(world.meshes, world.sphereDetail.rings, world.sphereDetail.segments);
  // A built-in box comes with the sets of its faces that face each region around it.
  if (description.mesh === 'box') return addBoxWithFaceSets(world.meshes);
  const geometry = geometryOf(world, description);
  try {
    return addGeometry(world.meshes, geometry);
  } catch (error) {
    if (error instanceof GhostlightInputError) throw new GhostlightInputError(`entity "${description.name}": ${error.message}`);
    throw error;
  }
}

function geometryOf(world: GhostlightWorld, description: EntityDescription): Geometry {
  const mesh = description.mesh;
  if (typeof mesh === 'string') {
    if (Object.hasOwn(BUILT_IN_MESHES, mesh)) return BUILT_IN_MESHES[mesh as BuiltInMesh](world);
  } else if (mesh && typeof mesh === 'object') {
    const at = `entity "${description.name}": mesh`;
    for (const field of ['positions', 'normals', 'indices'] as const) {
      if (!Array.isArray(mesh[field])) throw new GhostlightInputError(`${at}.${field} is not an array; expected numbers`);
    }
    if (typeof mesh.name !== 'string' || mesh.name === '') throw new GhostlightInputError(`${at}.name must be a non-empty string`);
    checkFields(at, mesh, ['name', 'positions', 'normals', 'indices']);
    const badIndex = mesh.indices.findIndex((index) => !Number.isInteger(index) || index < 0 || index > 0xffff);
    if (badIndex >= 0) {
      throw new GhostlightInputError(`${at}.indices[${badIndex}] is ${mesh.indices[badIndex]}; expected a whole number from 0 to 65535`);
    }
    // Checked before they become float32, so the message shows the value given.
    mesh.positions.forEach((value, index) => {
      const number = checkGpuNumber(at, `positions[${index}]`, value);
      if (Math.abs(number) > MAX_SCALE) {
        throw new GhostlightInputError(`${at}.positions[${index}] is ${number}; expected a coordinate from -${MAX_SCALE} to ${MAX_SCALE} (scale the entity instead)`);
      }
    });
    mesh.normals.forEach((value, index) => checkGpuNumber(at, `normals[${index}]`, value));
    return {
      name: `custom:${mesh.name}`,
      positions: new Float32Array(mesh.positions),
      normals: new Float32Array(mesh.normals),
      indices: new Uint16Array(mesh.indices),
    };
  }
  throw new GhostlightInputError(
    `entity "${description.name}": mesh is ${JSON.stringify(mesh)}; expected one of ${Object.keys(BUILT_IN_MESHES).join(', ')} or { name, positions, normals, indices }`,
  );
}

/** The axis-aligned box around the entity's scaled and rotated mesh, centred on its position. */
function solidHalfExtents(world: GhostlightWorld, eid: number, description: EntityDescription): [number, number, number] {
  if (description.mesh === undefined) {
    throw new GhostlightInputError(`entity "${description.name}": solid needs a mesh to take its size from`);
  }
  const geometry = world.meshes.geometries[world.components.MeshRef.mesh[eid]!]!;
  const { scale, rotation } = world.components.Transformation;
  const corner = vec3.create();
  const half: [number, number, number] = [0, 0, 0];
  for (let i = 0; i < geometry.positions.length; i += 3) {
    vec3.set(corner, geometry.positions[i]!, geometry.positions[i + 1]!, geometry.positions[i + 2]!);
    vec3.transformQuat(corner, vec3.multiply(corner, corner, scale[eid]!), rotation[eid]!);
    for (let k = 0; k < 3; k++) half[k] = Math.max(half[k]!, Math.abs(corner[k]!));
  }
  return half;
}

function applyGhostFlicker(world: GhostlightWorld, settings: SceneDescription['ghostFlicker']): void {
  if (!settings) return;
  checkFields('scene.ghostFlicker', settings, ['budget', 'minInterval', 'maxInterval']);
  const flicker = world.ghostFlicker;
  const budget = checkGpuNumber('scene.ghostFlicker', 'budget', settings.budget ?? flicker.budget);
  const minInterval = checkGpuNumber('scene.ghostFlicker', 'minInterval', settings.minInterval ?? flicker.minInterval);
  const maxInterval = checkGpuNumber('scene.ghostFlicker', 'maxInterval', settings.maxInterval ?? flicker.maxInterval);
  if (!Number.isInteger(budget) || budget < 0) {
    throw new GhostlightInputError(`scene.ghostFlicker: budget is ${budget}; expected a whole number >= 0`);
  }
  if (!(minInterval > 0 && maxInterval >= minInterval)) {
    throw new GhostlightInputError(
      `scene.ghostFlicker: intervals are ${minInterval}..${maxInterval} s; expected 0 < minInterval <= maxInterval`,
    );
  }
  Object.assign(flicker, { budget, minInterval, maxInterval });
}

function spawnCameras(world: GhostlightWorld, description: CameraDescription, byName: Map<string, number>): void {
  if (!description || typeof description !== 'object') {
    throw new GhostlightInputError('scene.camera: missing; expected { position, lookAt, ... }');
  }
  checkFields('scene.camera', description, CAMERA_FIELDS);
  const position = checkPosition('scene.camera', 'position', description.position);
  const lookAt = checkPosition('scene.camera', 'lookAt', description.lookAt);
  const direction = vec3.subtract(vec3.create(), lookAt, position);
  const length = vec3.length(direction);
  if (!(length > 0)) throw new GhostlightInputError('scene.camera: lookAt equals position; expected a point to look toward');
  const c = world.components;

  const free = createNamedEntity(world, 'camera.free');
  setTransformation(world, free, { position });
  setCamera(world, free, description);
  addComponent(world, free, c.FreeCamera);
  c.FreeCamera.yaw[free] = Math.atan2(-direction[0]!, -direction[2]!);
  c.FreeCamera.pitch[free] = Math.asin(direction[1]! / length);
  c.FreeCamera.speed[free] = 4;
  c.FreeCamera.turnSpeed[free] = 1.8;
  world.cameras.free = free;
  world.cameras.active = free;

  const follow = description.follow;
  if (!follow) return;
  checkFields('scene.camera.follow', follow, ['target', 'distance', 'height', 'yaw', 'stiffness']);
  const target = byName.get(follow.target);
  if (target === undefined) {
    throw new GhostlightInputError(`scene.camera.follow: target "${follow.target}" is not an entity of this scene`);
  }
  const eid = createNamedEntity(world, 'camera.follow');
  setTransformation(world, eid, { position });
  setCamera(world, eid, description);
  addComponent(world, eid, c.FollowCamera);
  c.FollowCamera.target[eid] = target;
  const distance = checkGpuNumber('scene.camera.follow', 'distance', follow.distance);
  // At distance 0 the camera sits on its target (or straight above it), with no view direction.
  if (!(distance > 0)) throw new GhostlightInputError(`scene.camera.follow: distance is ${distance}; expected a number > 0`);
  c.FollowCamera.distance[eid] = distance;
  c.FollowCamera.height[eid] = checkGpuNumber('scene.camera.follow', 'height', follow.height);
  c.FollowCamera.yaw[eid] = (checkGpuNumber('scene.camera.follow', 'yaw', follow.yaw ?? 0) * Math.PI) / 180;
  const stiffness = checkGpuNumber('scene.camera.follow', 'stiffness', follow.stiffness ?? 4);
  if (!(stiffness > 0)) throw new GhostlightInputError(`scene.camera.follow: stiffness is ${stiffness}; expected a number > 0 (per second)`);
  c.FollowCamera.stiffness[eid] = stiffness;
  world.cameras.follow = eid;
  world.cameras.active = eid;
}
