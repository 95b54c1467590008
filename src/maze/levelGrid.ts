// Reading a parsed level's grid: what stands at a cell, and whether a body can stand there.

import type { Level, Tile } from './level';

/** The tile at (column, row); everything outside the grid is wall, so no one can walk off it. */
export function tileAt(level: Pick<Level, 'width' | 'height' | 'tiles'>, column: number, row: number): Tile {
  if (!Number.isInteger(column) || !Number.isInteger(row)) return 'wall';
  if (column < 0 || row < 0 || column >= level.width || row >= level.height) return 'wall';
  return level.tiles[row * level.width + column] ?? 'wall';
}

/** Walls and lamps (a lamp is a wall with a light on it) block; every other tile is floor. */
export function isWalkable(tile: Tile): boolean {
  return tile !== 'wall' && tile !== 'lamp';
}
