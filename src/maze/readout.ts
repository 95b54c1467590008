// What the maze's state reads as for a test or a curious player: phase, score, lives, what is left,
// where the player and the ghosts are, and which lights shine.

import type { GhostlightWorld } from '../ecs/world';
import type { Maze } from './state';

export interface MazeReadout {
  phase: string;
  score: number;
  lives: number;
  pelletsLeft: number;
  frightenedLeft: number;
  /** The cell each heads for. */
  player: { column: number; row: number };
  ghosts: { column: number; row: number; mode: number }[];
  /** Positions on the floor (x east, z south), in tiles from the maze's centre (mazeOrigin). */
  playerPosition: { x: number; z: number };
  ghostPositions: { x: number; z: number }[];
  /** Every light of the scene by entity name, and whether it shines now. */
  lights: { name: string; on: boolean }[];
}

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
