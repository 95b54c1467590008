// Every query the systems run, registered once per world. bitecs' query() builds a hash string and
// filters its terms on each call; a registered query's dense list is read directly, so running a
// query builds no strings or arrays. Every one leaves out an Isolated entity (ecs/isolation.ts):
// that is what takes it out of the frame, so no system needs to ask.

import { commitRemovals, Not, registerQuery, type World } from 'bitecs';
import type { Components } from './components.js';

type QueryReader = () => readonly number[];

/** A query registered with the world, read without building anything; a feature's own queries (maze/) use it too. */
export function cachedQuery(world: World, terms: unknown[]): QueryReader {
  const registered = registerQuery(world, terms);
  return () => {
    commitRemovals(world);
    return registered.dense as readonly number[];
  };
}

export function createQueries(world: World, c: Components) {
  const running = Not(c.Isolated);
  return {
    /** Every Light that has a Transformation: what UpdateLightSetup collects from. */
    lights: cachedQuery(world, [c.Light, c.Transformation, running]),
    ghosts: cachedQuery(world, [c.Ghost, c.Light, running]),
    players: cachedQuery(world, [c.Player, c.Steering, running]),
    steering: cachedQuery(world, [c.Steering, c.Velocity, running]),
    colliders: cachedQuery(world, [c.Collider, c.Transformation, c.Velocity, running]),
    staticColliders: cachedQuery(world, [c.StaticCollider, c.Transformation, running]),
    moving: cachedQuery(world, [c.Transformation, c.Velocity, running]),
    /** Everything placed in the world: what IsolateBadValues checks each frame. */
    placed: cachedQuery(world, [c.Transformation, running]),
    transformed: cachedQuery(world, [c.Transformation, c.TransformationMatrix, running]),
    litDrawables: cachedQuery(world, [c.MeshRef, c.TransformationMatrix, c.ObjectMaterial, running]),
    emissiveDrawables: cachedQuery(world, [c.MeshRef, c.TransformationMatrix, c.Emissive, running]),
  };
}

export type Queries = ReturnType<typeof createQueries>;
