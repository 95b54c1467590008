// The API boundary for building a world: each function checks its values first (naming the entity
// and field on error) and only then adds the component and writes it, so a refused value leaves
// the entity, and the world, as it was. tests/ecs/hostileComponents.test.ts fuzzes every one.

import { addComponent, addEntity, entityExists, hasComponent } from 'bitecs';
import { mat3, quat, vec3 } from 'gl-matrix';
import { createPosition, createWorldMatrix } from './components.js';
import { checkAttenuation, checkColor, checkGpuNumber, checkPosition, checkPositive, checkPositiveVec3, checkReflectance, checkScale, checkShininess, checkVec3 } from '../lighting/validate.js';
import { describeEntity, describeValue } from '../core/describe.js';
import { GhostlightInputError } from '../core/errors.js';
import { MAX_FOV_Y_DEGREES, MIN_FOV_Y_DEGREES, MIN_NEAR } from '../lighting/limits.js';
import type { Vec3 } from '../lighting/model.js';
import type { GhostlightWorld } from './world.js';

/**
 * "Light of entity 12 ("ghost-2")", once the entity is known to exist: bitecs would otherwise
 * refuse the component only after the stores were written, with an error that names no field.
 */
function where(world: GhostlightWorld, eid: number, component: string): string {
  if (typeof eid !== 'number' || !Number.isInteger(eid) || eid < 0 || !entityExists(world, eid)) {
    throw new GhostlightInputError(
      `${component} of entity ${describeValue(eid)}: no such entity in this world; expected an id from createNamedEntity (or the scene's names)`,
      'entity',
      eid,
    );
  }
  return `${component} of ${describeEntity(eid, world.components.Name[eid])}`;
}

/** The values argument of a setter: an object, before any field of it is read. */
function checkValues(at: string, values: unknown): void {
  if (typeof values !== 'object' || values === null || Array.isArray(values)) {
    throw new GhostlightInputError(`${at}: values are ${describeValue(values)}; expected an object of fields`, 'values', values);
  }
}

function checkBoolean(at: string, field: string, value: unknown): boolean {
  if (typeof value !== 'boolean') throw new GhostlightInputError(`${at}: ${field} is ${describeValue(value)}; expected true or false`, field, value);
  return value;
}

function ensure(world: GhostlightWorld, eid: number, component: object, create: () => void): void {
  if (hasComponent(world, eid, component)) return;
  create();
  addComponent(world, eid, component);
}

export function createNamedEntity(world: GhostlightWorld, name: string): number {
  // Checked before the entity exists: a refused name leaves the world without a new entity.
  if (typeof name !== 'string') {
    throw new GhostlightInputError(`createNamedEntity: name is ${describeValue(name)}; expected a string (errors name the entity by it)`, 'name', name);
  }
  const eid = addEntity(world);
  world.components.Name[eid] = name;
  return eid;
}

export interface TransformationValues {
  position: Vec3;
  /** Euler angles in degrees, applied x, then y, then z. */
  rotation?: Vec3;
  /** A number for uniform scale, or per axis; every axis > 0. */
  scale?: Vec3 | number;
}

export function setTransformation(world: GhostlightWorld, eid: number, values: TransformationValues): void {
  const at = where(world, eid, 'Transformation');
  checkValues(at, values);
  const position = checkPosition(at, 'position', values.position);
  const rotation = checkVec3(at, 'rotation', values.rotation ?? [0, 0, 0]);
  const scaleValue = values.scale ?? 1;
  const scale = checkScale(at, 'scale', typeof scaleValue === 'number' ? [scaleValue, scaleValue, scaleValue] : scaleValue);
  const c = world.components;
  ensure(world, eid, c.Transformation, () => {
    c.Transformation.position[eid] = createPosition();
    c.Transformation.rotation[eid] = quat.create();
    c.Transformation.scale[eid] = vec3.create();
  });
  vec3.set(c.Transformation.position[eid]!, ...position);
  quat.fromEuler(c.Transformation.rotation[eid]!, ...rotation);
  vec3.set(c.Transformation.scale[eid]!, ...scale);
}

export interface MaterialValues {
  diffuse: Vec3;
  specular?: Vec3;
  /** The seed's material_a; defaults to the diffuse colour. */
  ambient?: Vec3;
  /** The seed's f, a whole number; defaults to 1. */
  shininess?: number;
  /** How much of what it mirrors a flat mesh shows, 0 to 1; defaults to 0 (no reflection). */
  reflectance?: number;
}

export function setMaterial(world: GhostlightWorld, eid: number, values: MaterialValues): void {
  const at = where(world, eid, 'ObjectMaterial');
  checkValues(at, values);
  const diffuse = checkColor(at, 'diffuse', values.diffuse);
  const specular = checkColor(at, 'specular', values.specular ?? [0, 0, 0]);
  const ambient = checkColor(at, 'ambient', values.ambient ?? diffuse);
  const shininess = checkShininess(at, values.shininess ?? 1);
  const reflectance = checkReflectance(at, values.reflectance ?? 0);
  if (reflectance > 0) checkMirrorMesh(world, eid, at);
  const m = world.components.ObjectMaterial;
  ensure(world, eid, m, () => {
    m.diffuse[eid] = vec3.create();
    m.specular[eid] = vec3.create();
    m.ambient[eid] = vec3.create();
  });
  vec3.set(m.diffuse[eid]!, ...diffuse);
  vec3.set(m.specular[eid]!, ...specular);
  vec3.set(m.ambient[eid]!, ...ambient);
  m.shininess[eid] = shininess;
  m.reflectance[eid] = reflectance;
}

/** A reflective material mirrors in its mesh's plane: the mesh must be flat (geometry.ts, planeOf). */
function checkMirrorMesh(world: GhostlightWorld, eid: number, at: string): void {
  const mesh = world.components.MeshRef.mesh[eid];
  if (mesh === undefined) throw new GhostlightInputError(`${at}: reflectance needs a mesh to mirror in; give the entity its mesh (a plane) first`);
  if (!world.meshes.planes[mesh]) {
    const name = world.meshes.geometries[mesh]?.name ?? String(mesh);
    throw new GhostlightInputError(`${at}: reflectance is for flat meshes (a plane mirrors), and mesh "${name}" is not flat; expected a 'plane' or geometry whose vertices and normals all lie in one plane`);
  }
}

export interface LightValues {
  color: Vec3;
  /** attFactor = x·d² + y·d + z; defaults to the seed's infinite light (0, 0, 1). */
  attenuation?: Vec3;
  enabled?: boolean;
}

export function setLight(world: GhostlightWorld, eid: number, values: LightValues): void {
  const at = where(world, eid, 'Light');
  checkValues(at, values);
  const color = checkColor(at, 'color', values.color);
  const attenuation = checkAttenuation(at, values.attenuation ?? [0, 0, 1]);
  const enabled = checkBoolean(at, 'enabled', values.enabled ?? true);
  const light = world.components.Light;
  ensure(world, eid, light, () => {
    light.color[eid] = vec3.create();
    light.attenuation[eid] = vec3.create();
  });
  vec3.set(light.color[eid]!, ...color);
  vec3.set(light.attenuation[eid]!, ...attenuation);
  light.enabled[eid] = enabled;
}

export function setEmissive(world: GhostlightWorld, eid: number, color: Vec3): void {
  const checked = checkColor(where(world, eid, 'Emissive'), 'color', color);
  const emissive = world.components.Emissive;
  ensure(world, eid, emissive, () => (emissive.color[eid] = vec3.create()));
  vec3.set(emissive.color[eid]!, ...checked);
}

/** An index into the world's mesh library (MeshRef.mesh). */
export function checkMeshIndex(world: GhostlightWorld, at: string, field: string, mesh: unknown): number {
  const count = world.meshes.geometries.length;
  if (typeof mesh !== 'number' || !Number.isInteger(mesh) || mesh < 0 || mesh >= count) {
    throw new GhostlightInputError(`${at}: ${field} is ${describeValue(mesh)}; expected a whole number below ${count}, an index into the mesh library`, field, mesh);
  }
  return mesh;
}

/** Something drawn: a mesh, and the matrices BuildTransformationMatrix keeps for it. */
export function setMesh(world: GhostlightWorld, eid: number, mesh: number): void {
  const at = where(world, eid, 'MeshRef');
  checkMeshIndex(world, at, 'mesh', mesh);
  const c = world.components;
  if (!hasComponent(world, eid, c.Transformation)) throw new GhostlightInputError(`${at}: needs a Transformation first, to be drawn somewhere`, 'mesh', mesh);
  ensure(world, eid, c.TransformationMatrix, () => {
    c.TransformationMatrix.model[eid] = createWorldMatrix();
    c.TransformationMatrix.normal[eid] = mat3.create();
  });
  ensure(world, eid, c.MeshRef, () => {});
  c.MeshRef.mesh[eid] = mesh;
}

export function setVelocity(world: GhostlightWorld, eid: number, velocity: Vec3): void {
  const checked = checkPosition(where(world, eid, 'Velocity'), 'linear', velocity);
  const v = world.components.Velocity;
  ensure(world, eid, v, () => (v.linear[eid] = vec3.create()));
  vec3.set(v.linear[eid]!, ...checked);
}

export function setSteering(world: GhostlightWorld, eid: number, responsiveness: number): void {
  const checked = checkPositive(where(world, eid, 'Steering'), 'responsiveness', responsiveness);
  const s = world.components.Steering;
  ensure(world, eid, s, () => (s.desired[eid] = vec3.create()));
  s.responsiveness[eid] = checked;
}

export function setCollider(world: GhostlightWorld, eid: number, radius: number, bounce: boolean): void {
  const at = where(world, eid, 'Collider');
  const checked = checkPositive(at, 'radius', radius);
  checkBoolean(at, 'bounce', bounce);
  const collider = world.components.Collider;
  ensure(world, eid, collider, () => {});
  collider.radius[eid] = checked;
  collider.bounce[eid] = bounce;
}

export function setStaticCollider(world: GhostlightWorld, eid: number, halfExtents: Vec3): void {
  const at = where(world, eid, 'StaticCollider');
  const checked = checkPositiveVec3(at, 'halfExtents', halfExtents);
  const s = world.components.StaticCollider;
  ensure(world, eid, s, () => (s.halfExtents[eid] = vec3.create()));
  vec3.set(s.halfExtents[eid]!, ...checked);
}

export function setPlayer(world: GhostlightWorld, eid: number, speed: number): void {
  const checked = checkPositive(where(world, eid, 'Player'), 'speed', speed);
  ensure(world, eid, world.components.Player, () => {});
  world.components.Player.speed[eid] = checked;
}

export function setGhost(world: GhostlightWorld, eid: number): void {
  const at = where(world, eid, 'Ghost');
  if (!hasComponent(world, eid, world.components.Light)) {
    throw new GhostlightInputError(`${at}: needs a Light for the GhostSystem to switch`);
  }
  ensure(world, eid, world.components.Ghost, () => {});
}

export interface CameraValues {
  /** Vertical field of view in degrees, between 1 and 179; default 60. */
  fovY?: number;
  /** At least MIN_NEAR; default 0.05. */
  near?: number;
  /** Beyond near, or Infinity for no far plane; default 200. */
  far?: number;
}

export function setCamera(world: GhostlightWorld, eid: number, values: CameraValues): void {
  const at = where(world, eid, 'Camera');
  checkValues(at, values);
  const fovY = checkGpuNumber(at, 'fovY', values.fovY ?? 60);
  if (!(fovY >= MIN_FOV_Y_DEGREES && fovY <= MAX_FOV_Y_DEGREES)) {
    throw new GhostlightInputError(`${at}: fovY is ${fovY}; expected degrees from ${MIN_FOV_Y_DEGREES} to ${MAX_FOV_Y_DEGREES}`, 'fovY', fovY);
  }
  const near = checkPositive(at, 'near', values.near ?? 0.05);
  if (!(near >= MIN_NEAR)) throw new GhostlightInputError(`${at}: near is ${near}; expected at least ${MIN_NEAR} (MIN_NEAR), where depth still resolves`, 'near', near);
  const far = values.far === Infinity ? Infinity : checkPositive(at, 'far', values.far ?? 200);
  if (!(far > near)) throw new GhostlightInputError(`${at}: far is ${far}; expected more than near (${near})`, 'far', far);
  const camera = world.components.Camera;
  ensure(world, eid, camera, () => {});
  camera.fovY[eid] = (fovY * Math.PI) / 180;
  camera.near[eid] = near;
  camera.far[eid] = far;
}
