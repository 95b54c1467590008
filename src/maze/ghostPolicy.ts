// How the ghosts think. Each has a personality that picks a target cell; at every cell centre a
// ghost takes the open way (never straight back, unless it is a dead end) that is shortest to its
// target along the corridors, using a breadth-first distance field, so a ghost never cuts
// through a wall and always finds the player if any path leads there.
//
// Modes: in the house (waiting for its release), roaming (scatter to its corner or chase, on the
// level's schedule), frightened (after a power orb: it runs from the player, slower), eaten (its
// eyes hurry back to its house, where it comes back to life).

import type { RandomGenerator } from '../core/random.js';
import {
  cellIndex, Direction, DIRECTIONS, distanceField, isOpen, isOpenToward, opposite, STEP_COLUMN, STEP_ROW,
  UNREACHABLE, type MazeGrid,
} from './grid.js';
import type { Cell } from './level.js';

export const GhostMode = { House: 0, Roaming: 1, Frightened: 2, Eaten: 3 } as const;
export type GhostMode = (typeof GhostMode)[keyof typeof GhostMode];

/**
 * Chaser goes for the player's cell. Ambusher goes for the cell the player is heading into, up to
 * four ahead. Shy chases from afar but falls back to its corner within eight steps of the player.
 * Erratic chases, but takes a random turn at a third of its junctions.
 */
export const Personality = { Chaser: 0, Ambusher: 1, Shy: 2, Erratic: 3 } as const;
export type Personality = (typeof Personality)[keyof typeof Personality];
export const PERSONALITY_NAMES = ['chaser', 'ambusher', 'shy', 'erratic'] as const;
export const PERSONALITY_COUNT = 4;

export const AMBUSH_LOOKAHEAD = 4;
export const SHY_DISTANCE = 8;
export const ERRATIC_TURN_CHANCE = 1 / 3;

export interface PlayerView {
  column: number;
  row: number;
  /** The way the player is going (Direction.None when standing). */
  direction: Direction;
  /** Steps from every cell to the player's cell. */
  distances: Int32Array;
}

/** Scatter corners: the open cells nearest to the grid's NW, NE, SW and SE corners. */
export function scatterCorners(grid: MazeGrid): Cell[] {
  const corners: Array<[number, number]> = [[0, 0], [grid.width - 1, 0], [0, grid.height - 1], [grid.width - 1, grid.height - 1]];
  return corners.map(([column, row]) => {
    let best: Cell = { column, row };
    let bestDistance = Infinity;
    for (let r = 0; r < grid.height; r++) {
      for (let c = 0; c < grid.width; c++) {
        const d = Math.abs(c - column) + Math.abs(r - row);
        if (isOpen(grid, c, r) && d < bestDistance) {
          bestDistance = d;
          best = { column: c, row: r };
        }
      }
    }
    return best;
  });
}

/** Copies `from` into `target` and returns it (a function, not a closure made on every call). */
function setCell(target: Cell, from: Cell): Cell {
  target.column = from.column;
  target.row = from.row;
  return target;
}

/** The cell a roaming ghost of `personality` aims for; `target` is written and returned. */
export function roamingTarget(
  grid: MazeGrid, personality: Personality, chasing: boolean, corner: Cell, player: PlayerView, ghost: Cell, target: Cell,
): Cell {
  if (!chasing) return setCell(target, corner);
  target.column = player.column;
  target.row = player.row;
  if (personality === Personality.Ambusher && player.direction !== Direction.None) {
    for (let step = 0; step < AMBUSH_LOOKAHEAD && isOpenToward(grid, target.column, target.row, player.direction); step++) {
      target.column += STEP_COLUMN[player.direction]!;
      target.row += STEP_ROW[player.direction]!;
    }
  } else if (personality === Personality.Shy) {
    const distance = player.distances[cellIndex(grid, ghost.column, ghost.row)]!;
    if (distance !== UNREACHABLE && distance <= SHY_DISTANCE) return setCell(target, corner);
  }
  return target;
}

/** How many open ways lead on from `cell` when arriving in `arriving` (never counting straight back). */
function countOnwardWays(grid: MazeGrid, column: number, row: number, arriving: Direction): number {
  let ways = 0;
  // Indexed loops, not for…of, here and below: a ghost's decision allocates no iterator, even
  // where V8 runs it unoptimised (a rarely taken path, such as the erratic ghost's random turn).
  for (let d = 0; d < DIRECTIONS.length; d++) {
    const direction = DIRECTIONS[d]!;
    if (direction !== opposite(arriving) && isOpenToward(grid, column, row, direction)) ways++;
  }
  return ways;
}

/**
 * The way to leave `cell`, arriving in `arriving`, whose next cell is nearest to the target by
 * `distances` (a field from the target), or farthest from it when `flee`. Straight back only at
 * a dead end. Ties go to the first of north, east, south, west, or a random pick when `random`.
 */
export function chooseDirection(
  grid: MazeGrid, column: number, row: number, arriving: Direction, distances: Int32Array, flee: boolean, random?: RandomGenerator,
): Direction {
  const back = opposite(arriving);
  const ways = countOnwardWays(grid, column, row, arriving);
  let best: Direction = Direction.None;
  let bestScore = -Infinity;
  let ties = 0;
  for (let d = 0; d < DIRECTIONS.length; d++) {
    const direction = DIRECTIONS[d]!;
    if (!isOpenToward(grid, column, row, direction)) continue;
    if (direction === back && ways > 0) continue;
    const distance = distances[cellIndex(grid, column + STEP_COLUMN[direction]!, row + STEP_ROW[direction]!)]!;
    // An unreachable target scores every way alike; the ghost then keeps on moving.
    const reach = distance === UNREACHABLE ? 0 : distance;
    const score = flee ? reach : -reach;
    if (score > bestScore) {
      bestScore = score;
      best = direction;
      ties = 1;
    } else if (score === bestScore && random) {
      // Reservoir choice among equal ways: each of them equally likely.
      ties++;
      if (random.integer(ties) === 0) best = direction;
    }
  }
  return best;
}

/** A random open way on from `cell`, never straight back unless it is a dead end. */
export function randomDirection(grid: MazeGrid, column: number, row: number, arriving: Direction, random: RandomGenerator): Direction {
  const back = opposite(arriving);
  const ways = countOnwardWays(grid, column, row, arriving);
  let pick = random.integer(Math.max(ways, 1));
  for (let d = 0; d < DIRECTIONS.length; d++) {
    const direction = DIRECTIONS[d]!;
    if (!isOpenToward(grid, column, row, direction)) continue;
    if (direction === back && ways > 0) continue;
    if (pick-- === 0) return direction;
  }
  return Direction.None;
}

/** Fills `distances` from `target` and returns the shortest way on from the ghost's cell. */
export function stepToward(grid: MazeGrid, column: number, row: number, arriving: Direction, target: Cell, distances: Int32Array): Direction {
  distanceField(grid, target, distances);
  return chooseDirection(grid, column, row, arriving, distances, false);
}
