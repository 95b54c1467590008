// Game control: turns the player's input into intentions (where the player wants to go, which
// camera to look through). It moves nothing itself; physics does.

import { vec3 } from 'gl-matrix';
import { axis } from '../input.js';
import type { GhostlightWorld } from '../world.js';

export function gameControlSystem(world: GhostlightWorld): void {
  const { input, cameras, components: c } = world;
  if (input.pressed.has('toggleCamera') && cameras.free >= 0 && cameras.follow >= 0) {
    cameras.active = cameras.active === cameras.free ? cameras.follow : cameras.free;
  }
  // While the free camera looks around, the movement keys fly it, and the player stands still.
  const steering = cameras.active !== cameras.free;
  const forward = steering ? axis(input, 'back', 'forward') : 0;
  const right = steering ? axis(input, 'left', 'right') : 0;
  const follow = cameras.follow;
  // Movement is relative to where the follow camera looks from (yaw 0: looking toward -z).
  const yaw = follow >= 0 ? c.FollowCamera.yaw[follow]! : 0;
  const sin = Math.sin(yaw);
  const cos = Math.cos(yaw);
  const players = world.queries.players();
  for (let i = 0; i < players.length; i++) {
    const eid = players[i]!;
    const desired = c.Steering.desired[eid]!;
    vec3.set(desired, right * cos - forward * sin, 0, -right * sin - forward * cos);
    const length = vec3.length(desired);
    if (length > 1) vec3.scale(desired, desired, 1 / length);
    vec3.scale(desired, desired, c.Player.speed[eid]!);
  }
}
