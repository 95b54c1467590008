// Every query the systems run, registered once per world. bitecs' query() builds a hash string and
// filters its terms on each call; a registered query's dense list is read directly, so running a
// query builds no strings or arrays.

import { commitRemovals, registerQuery, type World } from 'bitecs';
import type { Components } from './components';

type QueryReader = () => readonly number[];

function cachedQuery(world: World, terms: unknown[]): QueryReader {
  const registered = registerQuery(world, terms);
  return () => {
    commitRemovals(world);
    return registered.dense as readonly number[];
  };
}

export function createQueries(world: World, c: Components) {
  return {
    /** Every Light that has a Transformation: what UpdateLightSetup collects from. */
    lights: cachedQuery(world, [c.Light, c.Transformation]),
    ghosts: cachedQuery(world, [c.Ghost, c.Light]),
    players: cachedQuery(world, [c.Player, c.Steering]),
    steering: cachedQuery(world, [c.Steering, c.Velocity]),
    colliders: cachedQuery(world, [c.Collider, c.Transformation, c.Velocity]),
    staticColliders: cachedQuery(world, [c.StaticCollider, c.Transformation]),
    moving: cachedQuery(world, [c.Transformation, c.Velocity]),
    transformed: cachedQuery(world, [c.Transformation, c.TransformationMatrix]),
    litDrawables: cachedQuery(world, [c.MeshRef, c.TransformationMatrix, c.ObjectMaterial]),
    gridMovers: cachedQuery(world, [c.GridMover, c.Transformation]),
    emissiveDrawables: cachedQuery(world, [c.MeshRef, c.TransformationMatrix, c.Emissive]),
  };
}

export type Queries = ReturnType<typeof createQueries>;
