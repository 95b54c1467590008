// IsolateBadValues: once a frame, after every step that writes positions, velocities, lights and
// materials (the physics, the maze's rules and looks) and before anything is built from them for
// the GPU (the camera's view, the LightSetup, the matrices, the draw), every value those uploads
// read is checked against the entity API's own rules (lighting/validate.ts). Game code may write
// components directly and a step may compute a bad value; either way the entity is isolated
// (ecs/isolation.ts) and the frame goes on without it.
//
// One place, so each value is checked once a frame: the steps after it trust what it passed, and
// the steps before it cannot spread a bad value to another entity (the only contact between
// bodies is a sphere against a static box, and collision.ts keeps that from carrying one across).
// Numbers only on the way through: the messages are built only for an entity that fails.

import { checkAttenuation, checkColor, checkPosition, checkPositive, checkPositiveVec3, checkRotationQuaternion, checkReflectance, checkScale, checkShininess, isAttenuationSafe, isColorSafe, isPositionSafe, isPositiveVec3Safe, isRotationSafe, isScaleSafe } from '../../lighting/validate.js';
import { UINT32_MAX } from '../../lighting/limits.js';
import { checkMeshIndex } from '../entities.js';
import { isolate } from '../isolation.js';
import type { GhostlightWorld } from '../world.js';

export function isolateBadValuesSystem(world: GhostlightWorld): void {
  // Velocities first: a bad one has already made this frame's position bad too, and the report
  // should name the cause.
  checkPhysics(world);
  checkTransformations(world);
  checkLights(world);
  checkDrawables(world);
}

function checkPhysics(world: GhostlightWorld): void {
  const { Velocity, Collider, StaticCollider } = world.components;
  const moving = world.queries.moving();
  for (let i = 0; i < moving.length; i++) {
    const eid = moving[i]!;
    if (!isPositionSafe(Velocity.linear[eid])) isolate(world, eid, 'Velocity', 'linear', Velocity.linear[eid], checkPosition);
  }
  const colliders = world.queries.colliders();
  for (let i = 0; i < colliders.length; i++) {
    const eid = colliders[i]!;
    const radius = Collider.radius[eid]!;
    // checkPositive's rule, in numbers: > 0 and finite as float32 holds it.
    if (!(Math.fround(radius) > 0 && Math.fround(radius) < Infinity)) isolate(world, eid, 'Collider', 'radius', radius, checkPositive);
  }
  const boxes = world.queries.staticColliders();
  for (let i = 0; i < boxes.length; i++) {
    const eid = boxes[i]!;
    const half = StaticCollider.halfExtents[eid];
    if (!isPositiveVec3Safe(half)) isolate(world, eid, 'StaticCollider', 'halfExtents', half, checkPositiveVec3);
  }
}

function checkTransformations(world: GhostlightWorld): void {
  const { Transformation } = world.components;
  const placed = world.queries.placed();
  for (let i = 0; i < placed.length; i++) {
    const eid = placed[i]!;
    const position = Transformation.position[eid];
    const rotation = Transformation.rotation[eid];
    const scale = Transformation.scale[eid];
    if (!isPositionSafe(position)) isolate(world, eid, 'Transformation', 'position', position, checkPosition);
    else if (!isRotationSafe(rotation)) isolate(world, eid, 'Transformation', 'rotation', rotation, checkRotationQuaternion);
    else if (!isScaleSafe(scale)) isolate(world, eid, 'Transformation', 'scale', scale, checkScale);
  }
}

function checkLights(world: GhostlightWorld): void {
  const { Light } = world.components;
  const lights = world.queries.lights();
  for (let i = 0; i < lights.length; i++) {
    const eid = lights[i]!;
    // A light switched off reaches no upload; it is checked when it shines.
    if (!Light.enabled[eid]) continue;
    const color = Light.color[eid];
    const attenuation = Light.attenuation[eid];
    if (!isColorSafe(color)) isolate(world, eid, 'Light', 'color', color, checkColor);
    else if (attenuation == null || !isAttenuationSafe(attenuation)) isolate(world, eid, 'Light', 'attenuation', attenuation, attenuationRule);
  }
}

function checkDrawables(world: GhostlightWorld): void {
  const { ObjectMaterial: m, Emissive, MeshRef } = world.components;
  const meshCount = world.meshes.geometries.length;
  const lit = world.queries.litDrawables();
  for (let i = 0; i < lit.length; i++) {
    const eid = lit[i]!;
    const shininess = m.shininess[eid]!;
    const mesh = MeshRef.mesh[eid]!;
    if (!isColorSafe(m.diffuse[eid])) isolate(world, eid, 'ObjectMaterial', 'diffuse', m.diffuse[eid], checkColor);
    else if (!isColorSafe(m.specular[eid])) isolate(world, eid, 'ObjectMaterial', 'specular', m.specular[eid], checkColor);
    else if (!isColorSafe(m.ambient[eid])) isolate(world, eid, 'ObjectMaterial', 'ambient', m.ambient[eid], checkColor);
    else if (!(Number.isInteger(shininess) && shininess >= 0 && shininess <= UINT32_MAX)) {
      isolate(world, eid, 'ObjectMaterial', 'shininess', shininess, shininessRule);
    } else if (!(Number.isInteger(mesh) && mesh >= 0 && mesh < meshCount)) isolate(world, eid, 'MeshRef', 'mesh', mesh, meshRule);
    else if (!reflectanceInRange(m.reflectance, eid)) isolate(world, eid, 'ObjectMaterial', 'reflectance', m.reflectance[eid], reflectanceRule);
  }
  const emitters = world.queries.emissiveDrawables();
  for (let i = 0; i < emitters.length; i++) {
    const eid = emitters[i]!;
    const mesh = MeshRef.mesh[eid]!;
    if (!isColorSafe(Emissive.color[eid])) isolate(world, eid, 'Emissive', 'color', Emissive.color[eid], checkColor);
    else if (!(Number.isInteger(mesh) && mesh >= 0 && mesh < meshCount)) isolate(world, eid, 'MeshRef', 'mesh', mesh, meshRule);
  }
}

/**
 * Whether entity `eid`'s reflectance (setMaterial always writes one) is 0 to 1. Read in here, so no
 * fractional number crosses a call; and never compared with undefined, which makes V8 box it.
 */
function reflectanceInRange(reflectance: readonly number[], eid: number): boolean {
  const value = reflectance[eid]!;
  return value >= 0 && value <= 1;
}

// The checks whose arguments differ from (where, field, value), adapted once here.
function attenuationRule(where: string, _field: string, value: unknown): void {
  checkAttenuation(where, value);
}

function shininessRule(where: string, _field: string, value: unknown): void {
  checkShininess(where, value);
}

function reflectanceRule(where: string, _field: string, value: unknown): void {
  checkReflectance(where, value);
}

function meshRule(where: string, field: string, value: unknown, world: GhostlightWorld): void {
  checkMeshIndex(world, where, field, value);
}
