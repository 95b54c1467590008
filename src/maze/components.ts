// The maze game's own components, beside the engine's (ecs/components.ts): made per world when a
// maze is attached to it, so the engine's world knows nothing of mazes.

import type { vec3 } from 'gl-matrix';
import type { Components } from '../ecs/components.js';

export function createMazeComponents() {
  return {
    /**
     * Moves from tile centre to tile centre of the world's maze: heading for `column`, `row` in
     * `direction` (grid/Direction), turning into `wanted` at the next centre where it is open.
     * `local` is where it is in the maze's own frame (x and z from the maze's centre, y as in the
     * world): the movement and the rules work on it, so a maze plays exactly alike wherever it lies,
     * and GridMovement sets Transformation.position to the maze's origin plus it. `previous` is
     * `local` before this frame's move (for contact along the path).
     */
    GridMover: {
      column: [] as number[],
      row: [] as number[],
      direction: [] as number[],
      wanted: [] as number[],
      /** Tiles per second. */
      speed: [] as number[],
      local: [] as vec3[],
      previous: [] as vec3[],
    },
    /** A maze ghost's mind: see maze/ghostPolicy.ts for the personalities and modes. */
    GhostBrain: {
      personality: [] as number[],
      mode: [] as number[],
      /** Seconds into the level when it leaves the house. */
      releaseAt: [] as number[],
      /** The cell it starts on and returns to when eaten. */
      homeColumn: [] as number[],
      homeRow: [] as number[],
      /** The cell index its last decision was made for; -1 forces a new one. */
      decidedCell: [] as number[],
      /** Its light's own colour (the light turns blue while it is vulnerable). */
      color: [] as vec3[],
    },
    /** Something the player picks up in the maze: 0 a pellet, 1 a power orb. */
    Pickup: { kind: [] as number[] },
  };
}

/** The engine's components and the maze's, in one object: the maze systems read both through it. */
export type MazeComponents = Components & ReturnType<typeof createMazeComponents>;
