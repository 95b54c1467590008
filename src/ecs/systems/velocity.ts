// Physics, step 1: velocities ease toward what steering asks for, so the player accelerates and
// stops smoothly instead of jumping to full speed.

import { vec3 } from 'gl-matrix';
import type { GhostlightWorld } from '../world.js';

export function velocitySystem(world: GhostlightWorld): void {
  const { Steering, Velocity } = world.components;
  const delta = world.time.delta;
  const steering = world.queries.steering();
  for (let i = 0; i < steering.length; i++) {
    const eid = steering[i]!;
    // Exponential approach: frame-rate independent, never overshoots.
    const blend = 1 - Math.exp(-Steering.responsiveness[eid]! * delta);
    const velocity = Velocity.linear[eid]!;
    vec3.lerp(velocity, velocity, Steering.desired[eid]!, blend);
  }
}
