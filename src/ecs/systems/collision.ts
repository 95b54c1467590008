// Physics, step 2: a moving sphere that would overlap a static box at the end of this step loses
// the part of its velocity that points into the box (it slides along the wall) or has it mirrored
// (it bounces); what overlap remains is taken out of the step, so the sphere ends it touching the
// box. A sphere already overlapping a box is first pushed out of it.

import { vec3 } from 'gl-matrix';
import { createPosition } from '../components.js';
import { MAX_COORDINATE } from '../../lighting/limits.js';
import type { GhostlightWorld } from '../world.js';

// float64 like the positions they are formed from (components.ts, createPosition).
const next = createPosition();
const closest = createPosition();
const away = createPosition();

function closestPointOnBox(out: vec3, point: vec3, center: vec3, half: vec3): vec3 {
  for (let k = 0; k < 3; k++) out[k] = Math.min(Math.max(point[k]!, center[k]! - half[k]!), center[k]! + half[k]!);
  return out;
}

/** Distance from `point` to the box, with `away` set to the unit direction from the box to it. */
function separation(point: vec3, center: vec3, half: vec3): number {
  vec3.subtract(away, point, closestPointOnBox(closest, point, center, half));
  const distance = vec3.length(away);
  if (distance > 0) vec3.scale(away, away, 1 / distance);
  return distance;
}

/**
 * Sliding off one box can turn a sphere back into a box already handled (in a corner between
 * two), so the boxes are visited again until none is touched, a few passes at most.
 */
const MAX_PASSES = 8;

export function collisionSystem(world: GhostlightWorld): void {
  const { Collider, Transformation, Velocity, StaticCollider } = world.components;
  const delta = world.time.delta;
  const boxes = world.queries.staticColliders();
  const colliders = world.queries.colliders();
  for (let i = 0; i < colliders.length; i++) {
    const eid = colliders[i]!;
    const position = Transformation.position[eid]!;
    const velocity = Velocity.linear[eid]!;
    const radius = Collider.radius[eid]!;
    const response = Collider.bounce[eid] ? -2 : -1;
    for (let pass = 0; pass < MAX_PASSES; pass++) {
      let touched = false;
      for (let b = 0; b < boxes.length; b++) {
        const box = boxes[b]!;
        if (box === eid) continue;
        const center = Transformation.position[box]!;
        const half = StaticCollider.halfExtents[box]!;
        const now = separation(position, center, half);
        if (now === 0) {
          pushOutOfBox(position, center, half, radius, away);
        } else if (now < radius) {
          vec3.scaleAndAdd(position, position, away, radius - now);
        } else {
          // Clear now: look at where this step would end, and at the box's normal there.
          vec3.scaleAndAdd(next, position, velocity, delta);
          const then = separation(next, center, half);
          if (then >= radius) continue;
          // Ending inside the box (a fast step): the normal seen from here is the best guess.
          if (then === 0) separation(position, center, half);
        }
        touched = true;
        const into = vec3.dot(velocity, away);
        if (into < 0) vec3.scaleAndAdd(velocity, velocity, away, response * into);
        if (delta > 0) {
          vec3.scaleAndAdd(next, position, velocity, delta);
          const remaining = radius - vec3.distance(next, closestPointOnBox(closest, next, center, half));
          if (remaining > 0) vec3.scaleAndAdd(velocity, velocity, away, remaining / delta);
        }
      }
      if (!touched) break;
    }
  }
}

/**
 * The centre is inside the box: leave through the nearest face; normalOut gets that face's normal.
 * Where that face lies out of the world (a box written this frame with an infinite or enormous
 * size, not yet isolated), the sphere stays put and normalOut is zero: a bad box must not carry
 * its bad value into the sphere.
 */
function pushOutOfBox(position: vec3, center: vec3, half: vec3, radius: number, normalOut: vec3): void {
  let bestAxis = 0;
  let bestGap = Infinity;
  for (let k = 0; k < 3; k++) {
    const gap = half[k]! - Math.abs(position[k]! - center[k]!);
    if (gap < bestGap) {
      bestGap = gap;
      bestAxis = k;
    }
  }
  const sign = position[bestAxis]! >= center[bestAxis]! ? 1 : -1;
  vec3.set(normalOut, 0, 0, 0);
  const outside = center[bestAxis]! + sign * (half[bestAxis]! + radius);
  if (!(Math.abs(outside) <= MAX_COORDINATE)) return;
  normalOut[bestAxis] = sign;
  position[bestAxis] = outside;
}
