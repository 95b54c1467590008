// Reads the maze's state into its plain read-out (mazeReadout.ts): phase, score, lives, what is
// left, where the player and the ghosts are, and which lights shine.

import type { GhostlightWorld } from '../ecs/world.js';
import type { MazeReadout } from './mazeReadout.js';
import type { Maze } from './state.js';

export function readMaze(world: GhostlightWorld, maze: Maze): MazeReadout {
  const { GridMover: m, GhostBrain: b, Name, Light } = maze.components;
  const floorPosition = (eid: number) => ({ x: m.local[eid]![0]!, z: m.local[eid]![2]! });
  return {
    phase: maze.phase,
    score: maze.progress.score,
    lives: maze.progress.lives,
    pelletsLeft: maze.pelletsLeft,
    frightenedLeft: maze.frightenedLeft,
    player: { column: m.column[maze.player]!, row: m.row[maze.player]! },
    ghosts: maze.ghosts.map((eid) => ({ column: m.column[eid]!, row: m.row[eid]!, mode: b.mode[eid]! })),
    playerPosition: floorPosition(maze.player),
    ghostPositions: maze.ghosts.map(floorPosition),
    lights: world.queries.lights().map((eid) => ({ name: Name[eid] ?? `entity ${eid}`, on: Light.enabled[eid] === true })),
  };
}
