// Physics, step 3: positions follow velocities over the frame's time step.

import { vec3 } from 'gl-matrix';
import type { GhostlightWorld } from '../world.js';

export function movementSystem(world: GhostlightWorld): void {
  const { Transformation, Velocity } = world.components;
  const delta = world.time.delta;
  const moving = world.queries.moving();
  for (let i = 0; i < moving.length; i++) {
    const eid = moving[i]!;
    const position = Transformation.position[eid]!;
    vec3.scaleAndAdd(position, position, Velocity.linear[eid]!, delta);
  }
}
