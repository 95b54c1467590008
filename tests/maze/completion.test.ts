// Every bundled level can be played to the end through the real input, movement and rules: an
// autopilot steering for the nearest pellet clears it, and the score is exactly what was eaten.

import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { BUNDLED_LEVELS } from '../../src/maze/bundledLevels';
import { cellIndex, Direction, DIRECTIONS, distanceField, STEP_COLUMN, STEP_ROW, UNREACHABLE } from '../../src/maze/grid';
import { PELLET_POINTS, POWER_POINTS } from '../../src/maze/state';
import { pressAction, releaseAction, type Action } from '../../src/ecs/input';
import { runFrame } from '../../src/ecs/pipeline';
import { MAZE_PIPELINE } from '../../src/maze/pipeline';
import { keepHome, mazeWorld, type MazeWorld } from './mazeWorld';

const DIRECTION_ACTIONS: Record<number, Action> = {
  [Direction.North]: 'forward',
  [Direction.East]: 'right',
  [Direction.South]: 'back',
  [Direction.West]: 'left',
};

/** The way from the player's next cell one step nearer to the nearest pickup, or None when none is left. */
function autopilot(w: MazeWorld, toPickup: Int32Array): Direction {
  const { grid, pickupAt } = w.maze;
  const m = w.maze.components.GridMover;
  const column = m.column[w.player]!;
  const row = m.row[w.player]!;
  // Nearest pickup by path from the cell the player heads for.
  const fromPlayer = distanceField(grid, { column, row }, new Int32Array(grid.width * grid.height));
  let target = -1;
  for (let cell = 0; cell < pickupAt.length; cell++) {
    if (pickupAt[cell]! >= 0 && fromPlayer[cell] !== UNREACHABLE && (target < 0 || fromPlayer[cell]! < fromPlayer[target]!)) target = cell;
  }
  if (target < 0) return Direction.None;
  distanceField(grid, { column: target % grid.width, row: Math.floor(target / grid.width) }, toPickup);
  let best: Direction = Direction.None;
  for (const direction of DIRECTIONS) {
    const next = toPickup[cellIndex(grid, column + STEP_COLUMN[direction]!, row + STEP_ROW[direction]!)];
    if (next !== undefined && next !== UNREACHABLE && next < toPickup[cellIndex(grid, column, row)]!) best = direction;
  }
  return best;
}

describe('every bundled level can be cleared', () => {
  for (const { file } of BUNDLED_LEVELS) {
    it(file, () => {
      const w = mazeWorld(readFileSync(new URL(`../../public/${file}`, import.meta.url), 'utf8'));
      keepHome(w);
      const { pelletCount, powerCount } = w.level;
      const scratch = new Int32Array(w.level.width * w.level.height);
      let frames = 0;
      // Generous: every open cell twice over at the player's speed, at 60 frames a second.
      const limit = Math.ceil(((2 * w.level.width * w.level.height) / w.level.settings.playerSpeed) * 60);
      while (w.maze.phase === 'playing' && frames < limit) {
        const direction = autopilot(w, scratch);
        if (direction !== Direction.None) {
          pressAction(w.world.input, DIRECTION_ACTIONS[direction]!);
          releaseAction(w.world.input, DIRECTION_ACTIONS[direction]!);
        }
        runFrame(w.world, 1 / 60, MAZE_PIPELINE);
        frames++;
      }
      expect(w.maze.phase).toBe('cleared');
      expect(w.maze.pelletsLeft).toBe(0);
      expect(w.maze.progress.score).toBe(pelletCount * PELLET_POINTS + powerCount * POWER_POINTS);
      expect(w.maze.progress.lives).toBe(3);
    });
  }
});
