// Cameras: the follow camera eases toward its spot behind and above its target and looks at it;
// the free camera flies on the movement keys while active. The active camera's view, projection
// and position (the seed's camera_position) are written to the world's View.

import { mat4, vec3 } from 'gl-matrix';
import { axis } from '../input';
import type { GhostlightWorld } from '../world';

const goal = vec3.create();
const lookAt = vec3.create();
const up = vec3.fromValues(0, 1, 0);

export function cameraSystem(world: GhostlightWorld): void {
  const { components: c, cameras, view, input } = world;
  const delta = world.time.delta;

  const follow = cameras.follow;
  if (follow >= 0) {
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
  if (free >= 0 && cameras.active === free) {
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
  if (active < 0) return;
  const position = c.Transformation.position[active]!;
  if (active === follow) {
    vec3.copy(lookAt, c.Transformation.position[c.FollowCamera.target[follow]!]!);
  } else {
    const yaw = c.FreeCamera.yaw[active]!;
    const pitch = c.FreeCamera.pitch[active]!;
    vec3.set(lookAt, position[0]! - Math.sin(yaw) * Math.cos(pitch), position[1]! + Math.sin(pitch), position[2]! - Math.cos(yaw) * Math.cos(pitch));
  }
  vec3.copy(view.cameraPosition, position);
  mat4.lookAt(view.view, position, lookAt, up);
  mat4.perspective(view.projection, c.Camera.fovY[active]!, view.aspect, c.Camera.near[active]!, c.Camera.far[active]!);
  mat4.multiply(view.viewProjection, view.projection, view.view);
}
