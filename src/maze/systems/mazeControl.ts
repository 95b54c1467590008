// Maze control: the player's direction keys become the buffered turn of the player's grid mover
// (the last direction pressed wins and is kept until the maze lets the player take it). While
// the free camera looks around, the keys fly the camera instead.

import { Direction } from '../grid.js';
import type { Action } from '../../ecs/input.js';
import type { GhostlightWorld } from '../../ecs/world.js';
import { mazeOf } from '../state.js';

const ACTION_DIRECTIONS: Partial<Record<Action, Direction>> = {
  forward: Direction.North,
  right: Direction.East,
  back: Direction.South,
  left: Direction.West,
};

export function mazeControlSystem(world: GhostlightWorld): void {
  const maze = mazeOf(world);
  if (!maze || maze.phase !== 'playing') return;
  if (world.cameras.active === world.cameras.free) return;
  // Most frames see no press, and then no Set iterator is made.
  if (world.input.pressed.size === 0) return;
  const wanted = maze.components.GridMover.wanted;
  for (const action of world.input.pressed) {
    const direction = ACTION_DIRECTIONS[action];
    if (direction !== undefined) wanted[maze.player] = direction;
  }
}
