// Cameras: the follow camera eases toward its spot behind and above its target and looks at it;
// the free camera flies on the movement keys while active. The active camera's view, projection
// and position (the seed's camera_position) are written to the world's View.
//
// The view goes up to the GPU with every draw, and this step runs after IsolateBadValues, so it
// checks what it computes itself: a camera whose settings or new position would make the view
// non-finite is isolated, and the view stays as the last good frame left it. A follow camera
// whose target was isolated holds still rather than follow it out of the world.

import { mat4, vec3 } from 'gl-matrix';
import { FLOAT32_MAX, MAX_FOV_Y_DEGREES, MIN_FOV_Y_DEGREES, MIN_NEAR } from '../../lighting/limits.js';
import { checkPosition, isPositionSafe } from '../../lighting/validate.js';
import { GhostlightInputError } from '../../core/errors.js';
import { createPosition, createWorldMatrix } from '../components.js';
import { axis } from '../input.js';
import { isIsolated, isolate } from '../isolation.js';
import type { GhostlightWorld } from '../world.js';

// float64 throughout: a view direction formed from float32 points snaps to their steps far from
// the origin (docs/precision.md).
const goal = createPosition();
const direction = createPosition();
const origin = createPosition();
const up = createPosition([0, 1, 0]);
// The view is built here first and copied into the world's only once it is known to be finite.
const nextView = createWorldMatrix();
const nextProjection = createWorldMatrix();
const nextViewProjection = createWorldMatrix();

/** The setter's limits on fovY, in the radians the component holds. */
const MIN_FOV_Y = (MIN_FOV_Y_DEGREES * Math.PI) / 180;
const MAX_FOV_Y = (MAX_FOV_Y_DEGREES * Math.PI) / 180;

export function cameraSystem(world: GhostlightWorld): void {
  const { components: c, cameras, view, input } = world;
  const delta = world.time.delta;

  const follow = cameras.follow;
  const following = follow >= 0 && !isIsolated(world, follow) && !isIsolated(world, c.FollowCamera.target[follow]!);
  if (following) {
    const target = c.Transformation.position[c.FollowCamera.target[follow]!]!;
    const yaw = c.FollowCamera.yaw[follow]!;
    const distance = c.FollowCamera.distance[follow]!;
    vec3.set(goal, target[0]! + Math.sin(yaw) * distance, target[1]! + c.FollowCamera.height[follow]!, target[2]! + Math.cos(yaw) * distance);
    const position = c.Transformation.position[follow]!;
    // The first frame starts in place; later frames ease in, frame-rate independently.
    const blend = world.time.frame === 0 ? 1 : 1 - Math.exp(-c.FollowCamera.stiffness[follow]! * delta);
    vec3.lerp(position, position, goal, blend);
  }

  const free = cameras.free;
  if (free >= 0 && cameras.active === free && !isIsolated(world, free)) {
    const FreeCamera = c.FreeCamera;
    FreeCamera.yaw[free]! -= axis(input, 'left', 'right') * FreeCamera.turnSpeed[free]! * delta;
    const yaw = FreeCamera.yaw[free]!;
    const pitch = FreeCamera.pitch[free]!;
    const step = FreeCamera.speed[free]! * delta;
    const position = c.Transformation.position[free]!;
    const forward = axis(input, 'back', 'forward');
    position[0] -= Math.sin(yaw) * Math.cos(pitch) * forward * step;
    position[1] += Math.sin(pitch) * forward * step + axis(input, 'down', 'up') * step;
    position[2] -= Math.cos(yaw) * Math.cos(pitch) * forward * step;
  }

  const active = cameras.active;
  // An isolated camera, or a follow camera holding still, leaves last frame's view as it is.
  if (active < 0 || isIsolated(world, active) || (active === follow && !following)) return;
  if (isolatedForSettings(world, active)) return;
  aimView(world, active);
}

/**
 * The active camera's view, built aside and copied into the world's View only if it is finite: the
 * rotation alone, looking along the direction from the camera (the frame is drawn relative to it).
 * Every helper here takes entities and objects, never a fractional number: V8 boxes one passed to
 * a call it does not inline, and how much it inlines into one function is limited.
 */
function aimView(world: GhostlightWorld, active: number): void {
  const { components: c, cameras, view } = world;
  const position = c.Transformation.position[active]!;
  if (active === cameras.follow) {
    vec3.subtract(direction, c.Transformation.position[c.FollowCamera.target[active]!]!, position);
  } else {
    const yaw = c.FreeCamera.yaw[active]!;
    const pitch = c.FreeCamera.pitch[active]!;
    vec3.set(direction, -Math.sin(yaw) * Math.cos(pitch), Math.sin(pitch), -Math.cos(yaw) * Math.cos(pitch));
  }
  mat4.lookAt(nextView, origin, direction, up);
  writeProjection(world, active);
  mat4.multiply(nextViewProjection, nextProjection, nextView);
  if (!nextViewIsFinite()) {
    isolate(world, active, 'Camera', 'view', nextViewProjection, viewRule);
    return;
  }
  vec3.copy(view.cameraPosition, position);
  view.near = c.Camera.near[active]!;
  view.far = c.Camera.far[active]!;
  mat4.copy(view.view, nextView);
  mat4.copy(view.projection, nextProjection);
  mat4.copy(view.viewProjection, nextViewProjection);
}

/**
 * The perspective projection into nextProjection, for the renderer's depth (render/depth.ts):
 * reversed-Z, clip depth near/d·(far − d)/(far − near) in [0, 1] (near/d with an infinite far
 * plane), or the standard one, OpenGL's clip depth in [-1, 1]. A world without a renderer projects
 * reversed. Written out so that the camera's numbers are read here instead of passed: a call V8
 * does not inline would box each of them.
 */
function writeProjection(world: GhostlightWorld, active: number): void {
  const { Camera } = world.components;
  const near = Camera.near[active]!;
  const far = Camera.far[active]!;
  const f = 1 / Math.tan(Camera.fovY[active]! / 2);
  for (let k = 0; k < 16; k++) nextProjection[k] = 0;
  nextProjection[0] = f / world.view.aspect;
  nextProjection[5] = f;
  nextProjection[11] = -1;
  const infinite = far === Infinity;
  if (!world.renderer || world.renderer.depth.reversed) {
    nextProjection[10] = infinite ? 0 : near / (far - near);
    nextProjection[14] = infinite ? near : (far * near) / (far - near);
  } else {
    nextProjection[10] = infinite ? -1 : (far + near) / (near - far);
    nextProjection[14] = infinite ? -2 * near : (2 * far * near) / (near - far);
  }
}

/** Whether every number of the view built aside stays finite once the GPU holds it as float32. */
function nextViewIsFinite(): boolean {
  for (let k = 0; k < 16; k++) {
    if (!(Math.abs(nextView[k]!) <= FLOAT32_MAX && Math.abs(nextProjection[k]!) <= FLOAT32_MAX && Math.abs(nextViewProjection[k]!) <= FLOAT32_MAX)) {
      return false;
    }
  }
  return true;
}

/**
 * Whether the active camera's position or settings are out of the entity API's limits, isolating
 * it if so. Its own function, returning a yes or no: the numbers it reads stay inside it (V8 boxes
 * a fractional number passed to a call it does not inline, such as mat4.perspective in a larger
 * caller).
 */
function isolatedForSettings(world: GhostlightWorld, active: number): boolean {
  const { Camera, Transformation } = world.components;
  const position = Transformation.position[active]!;
  const fovY = Camera.fovY[active]!;
  const near = Camera.near[active]!;
  const far = Camera.far[active]!;
  if (!isPositionSafe(position)) isolate(world, active, 'Transformation', 'position', position, checkPosition);
  else if (!(fovY >= MIN_FOV_Y && fovY <= MAX_FOV_Y)) isolate(world, active, 'Camera', 'fovY', fovY, fovYRule);
  else if (!(near >= MIN_NEAR && Math.fround(near) < Infinity)) isolate(world, active, 'Camera', 'near', near, nearRule);
  else if (!(far > near && (far === Infinity || Math.fround(far) < Infinity))) isolate(world, active, 'Camera', 'far', far, farRule);
  else return false;
  return true;
}

function fovYRule(where: string, field: string, value: unknown): never {
  throw new GhostlightInputError(`${where}: ${field} is ${String(value)} radians; expected ${MIN_FOV_Y_DEGREES}° to ${MAX_FOV_Y_DEGREES}° (${MIN_FOV_Y} to ${MAX_FOV_Y} radians)`, field, value);
}

function nearRule(where: string, field: string, value: unknown): never {
  throw new GhostlightInputError(`${where}: ${field} is ${String(value)}; expected a finite distance of at least ${MIN_NEAR} (MIN_NEAR)`, field, value);
}

function farRule(where: string, field: string, value: unknown): never {
  throw new GhostlightInputError(`${where}: ${field} is ${String(value)}; expected a distance beyond the camera's near one (or Infinity, no far plane)`, field, value);
}

function viewRule(where: string, field: string, value: unknown): never {
  throw new GhostlightInputError(
    `${where}: its ${field} matrix came out beyond float32 (its follow or free-look settings, or its aspect?); expected finite numbers`,
    field,
    value,
  );
}
