// Grid movement: every maze mover (the player, the ghosts) advances along the corridors at its
// speed (maze/gridSteps.ts), in the maze's own frame (GridMover.local), and is placed in the world. The cells whose centre the player reaches are kept for the rules,
// so a fast frame cannot skip a pellet.

import { vec3 } from 'gl-matrix';
import { cellIndex, worldX, worldZ, type Direction } from '../grid.js';
import { advanceMoverBy, type MoverDistance, type MoverState } from '../gridSteps.js';
import type { Maze } from '../state.js';
import type { GhostlightWorld } from '../../ecs/world.js';
import { mazeOf } from '../state.js';

// One scratch mover, filled from and written back to the components, so a frame allocates nothing.
const mover: MoverState = { x: 0, z: 0, column: 0, row: 0, direction: 0, wanted: 0 };
const step: MoverDistance = { tiles: 0 };

export function gridMovementSystem(world: GhostlightWorld): void {
  const maze = mazeOf(world);
  if (!maze) return;
  const { GridMover: m, Transformation } = maze.components;
  maze.visitedCount = 0;
  const playing = maze.phase === 'playing';
  const movers = maze.gridMovers();
  for (let i = 0; i < movers.length; i++) {
    const eid = movers[i]!;
    const local = m.local[eid]!;
    vec3.copy(m.previous[eid]!, local);
    if (!playing) continue;
    mover.x = local[0]!;
    mover.z = local[2]!;
    mover.column = m.column[eid]!;
    mover.row = m.row[eid]!;
    mover.direction = m.direction[eid]! as Direction;
    mover.wanted = m.wanted[eid]! as Direction;
    visiting = maze;
    // Only the player turns back between centres; a ghost's wanted way is for the cell ahead.
    const isPlayer = eid === maze.player;
    step.tiles = m.speed[eid]! * world.time.delta;
    advanceMoverBy(maze.grid, mover, step, isPlayer ? recordVisit : undefined, isPlayer);
    local[0] = mover.x;
    local[2] = mover.z;
    // In the world: the maze's origin plus where it is in the maze, formed from `local` each frame.
    const position = Transformation.position[eid]!;
    position[0] = worldX(maze.grid, mover.x);
    position[2] = worldZ(maze.grid, mover.z);
    m.column[eid] = mover.column;
    m.row[eid] = mover.row;
    m.direction[eid] = mover.direction;
    m.wanted[eid] = mover.wanted;
  }
}

// The maze recordVisit writes to: a module-level slot instead of a closure made per frame.
let visiting: Maze | null = null;

function recordVisit(column: number, row: number): void {
  const maze = visiting!;
  if (maze.visitedCount < maze.visited.length) maze.visited[maze.visitedCount++] = cellIndex(maze.grid, column, row);
}
