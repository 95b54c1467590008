// The maze as a graph: which cells can be walked, how far every cell is from a target along the
// corridors (breadth-first search), and where the tiles sit in the world. Everything the ghosts'
// pathfinding and the grid movement need, with scratch buffers made once per maze so a search in
// the frame loop allocates nothing.

import type { Cell, Level } from './level.js';
import { MAX_COORDINATE } from '../lighting/limits.js';
import { describeValue } from '../core/describe.js';
import { GhostlightInputError } from '../core/errors.js';

/** None, then north (-z, up on screen), east (+x), south (+z), west (-x). */
// A plain object, not an enum: const enums do not survive per-file transpiling (Vite, vitest).
export const Direction = { None: 0, North: 1, East: 2, South: 3, West: 4 } as const;
export type Direction = (typeof Direction)[keyof typeof Direction];

export const DIRECTIONS: readonly Direction[] = [Direction.North, Direction.East, Direction.South, Direction.West];

/** Column and row steps per direction, indexed by Direction. */
export const STEP_COLUMN: readonly number[] = [0, 0, 1, 0, -1];
export const STEP_ROW: readonly number[] = [0, -1, 0, 1, 0];

export function opposite(direction: Direction): Direction {
  return direction === Direction.None ? Direction.None : ((((direction - 1) + 2) % 4) + 1) as Direction;
}

/** Distances in the field for a cell no path reaches. */
export const UNREACHABLE = -1;

export interface MazeGrid {
  readonly width: number;
  readonly height: number;
  /** 1 where a cell can be walked, row-major. */
  readonly walkable: Uint8Array;
  /** Scratch for searches: the frontier of a breadth-first search. */
  readonly queue: Int32Array;
  /** Where the maze's centre lies on the xz plane (world units; float64, see docs/precision.md). */
  readonly originX: number;
  readonly originZ: number;
}

/** Where a maze is laid: its centre's x and z. */
export interface MazeOrigin {
  readonly x: number;
  readonly z: number;
}

/** An origin as given (undefined: the world's), each of x and z a number within MAX_COORDINATE; anything else is refused naming `where`. */
export function checkMazeOrigin(where: string, origin: unknown): MazeOrigin {
  if (origin === undefined) return { x: 0, z: 0 };
  const at = (field: 'x' | 'z'): number => {
    const value = (origin as Record<string, unknown> | null)?.[field];
    if (typeof value !== 'number' || !(Math.abs(value) <= MAX_COORDINATE)) {
      throw new GhostlightInputError(`${where}.${field} is ${describeValue(value)}; expected a number from -${MAX_COORDINATE} to ${MAX_COORDINATE} (MAX_COORDINATE)`);
    }
    return value;
  };
  return { x: at('x'), z: at('z') };
}

export function createMazeGrid(level: Pick<Level, 'width' | 'height' | 'tiles'>, origin: MazeOrigin = { x: 0, z: 0 }): MazeGrid {
  const { width, height, tiles } = level;
  const walkable = new Uint8Array(width * height);
  for (let i = 0; i < walkable.length; i++) walkable[i] = tiles[i] === 'wall' || tiles[i] === 'lamp' ? 0 : 1;
  return { width, height, walkable, queue: new Int32Array(width * height), originX: origin.x, originZ: origin.z };
}

export function cellIndex(grid: MazeGrid, column: number, row: number): number {
  return row * grid.width + column;
}

/** Outside the grid counts as wall. */
export function isOpen(grid: MazeGrid, column: number, row: number): boolean {
  return column >= 0 && row >= 0 && column < grid.width && row < grid.height && grid.walkable[row * grid.width + column] === 1;
}

export function isOpenToward(grid: MazeGrid, column: number, row: number, direction: Direction): boolean {
  return direction !== Direction.None && isOpen(grid, column + STEP_COLUMN[direction]!, row + STEP_ROW[direction]!);
}

/**
 * Fills `distances` with the number of steps from every cell to `target` along open cells
 * (UNREACHABLE for walls and cut-off cells). Distances are symmetric, so this is also how far
 * `target` is from every cell.
 */
export function distanceField(grid: MazeGrid, target: Cell, distances: Int32Array): Int32Array {
  distances.fill(UNREACHABLE);
  if (!isOpen(grid, target.column, target.row)) return distances;
  const { queue, width, height } = grid;
  let head = 0;
  let tail = 0;
  const start = cellIndex(grid, target.column, target.row);
  distances[start] = 0;
  queue[tail++] = start;
  while (head < tail) {
    const index = queue[head++]!;
    const column = index % width;
    const row = (index - column) / width;
    const next = distances[index]! + 1;
    // Indexed, not for…of: the frame loop allocates no iterator (see ghostBrain.ts).
    for (let d = 0; d < DIRECTIONS.length; d++) {
      const direction = DIRECTIONS[d]!;
      const c = column + STEP_COLUMN[direction]!;
      const r = row + STEP_ROW[direction]!;
      if (c < 0 || r < 0 || c >= width || r >= height) continue;
      const neighbour = r * width + c;
      if (grid.walkable[neighbour] !== 1 || distances[neighbour] !== UNREACHABLE) continue;
      distances[neighbour] = next;
      queue[tail++] = neighbour;
    }
  }
  return distances;
}

/** The open cell nearest to (column, row) by straight-line distance, first in reading order on ties. */
export function nearestOpenCell(grid: MazeGrid, column: number, row: number): Cell {
  let best: Cell = { column: -1, row: -1 };
  let bestDistance = Infinity;
  for (let r = 0; r < grid.height; r++) {
    for (let c = 0; c < grid.width; c++) {
      if (!isOpen(grid, c, r)) continue;
      const d = (c - column) ** 2 + (r - row) ** 2;
      if (d < bestDistance) {
        bestDistance = d;
        best = { column: c, row: r };
      }
    }
  }
  return best;
}

/**
 * World units per tile. The maze is laid out on the xz plane, one unit per tile, in its own frame:
 * x and z from its centre. The movement and the rules work in that frame (GridMover.local), so a
 * maze plays exactly alike wherever it lies; only placing things in the world adds its origin.
 */
export const TILE_SIZE = 1;

/** A tile's centre in the maze's frame. */
export function tileCentreX(grid: Pick<MazeGrid, 'width'>, column: number): number {
  return (column - (grid.width - 1) / 2) * TILE_SIZE;
}

export function tileCentreZ(grid: Pick<MazeGrid, 'height'>, row: number): number {
  return (row - (grid.height - 1) / 2) * TILE_SIZE;
}

/** The column whose tile contains maze x (may lie outside the grid). */
export function columnAt(grid: Pick<MazeGrid, 'width'>, x: number): number {
  return Math.round(x / TILE_SIZE + (grid.width - 1) / 2);
}

export function rowAt(grid: Pick<MazeGrid, 'height'>, z: number): number {
  return Math.round(z / TILE_SIZE + (grid.height - 1) / 2);
}

/** A maze x or z as the world's (float64: exact for tile centres and corners within MAX_COORDINATE). */
export function worldX(grid: Pick<MazeGrid, 'originX'>, x: number): number {
  return grid.originX + x;
}

export function worldZ(grid: Pick<MazeGrid, 'originZ'>, z: number): number {
  return grid.originZ + z;
}
