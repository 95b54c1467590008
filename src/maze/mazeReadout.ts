// What the maze's state reads as, for a test or a curious player: plain data, with no engine type
// in it, so that the embedding API's declarations carry it without the engine's.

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
