// Shared helpers for the maze game tests: small grids from strings, maze worlds built the way the
// page builds them (parse, scene, spawn, attach), and frame stepping that keeps every event.
// Not a test file itself.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { runFrame } from '../../src/ecs/pipeline';
import { MAZE_PIPELINE } from '../../src/maze/pipeline';
import { createGhostlightWorld, type GhostlightWorld } from '../../src/ecs/world';
import { attachMaze } from '../../src/maze/attach';
import { BUNDLED_LEVELS } from '../../src/maze/bundledLevels';
import { columnAt, createMazeGrid, rowAt, type MazeGrid, type MazeOrigin } from '../../src/maze/grid';
import { parseLevel, type Level, type Tile } from '../../src/maze/level';
import type { GameEvent, GameProgress, Maze } from '../../src/maze/state';
import { mazeScene } from '../../src/maze/scene';
import { spawnScene } from '../../src/scene/spawn';

export const lines = (...rows: string[]): string => rows.join('\n');

/** A bare grid from rows of characters: `#` is wall, anything else is floor. */
export function gridOf(rows: readonly string[]): MazeGrid {
  const width = rows[0]!.length;
  const tiles: Tile[] = [];
  for (const row of rows) {
    if (row.length !== width) throw new Error(`test grid rows differ in length: "${row}"`);
    for (const character of row) tiles.push(character === '#' ? 'wall' : 'empty');
  }
  return createMazeGrid({ width, height: rows.length, tiles });
}

const PUBLIC = fileURLToPath(new URL('../../public/', import.meta.url));

/** Every bundled level, parsed from public/ as the page would fetch it. */
export function bundledLevels(): Level[] {
  return BUNDLED_LEVELS.map(({ file }) => parseLevel(readFileSync(PUBLIC + file, 'utf8'), file));
}

export interface MazeWorld {
  level: Level;
  world: GhostlightWorld;
  names: Map<string, number>;
  maze: Maze;
  player: number;
  ghosts: number[];
}

export function mazeWorld(text: string, options: { seed?: number; progress?: GameProgress; origin?: MazeOrigin } = {}): MazeWorld {
  const level = parseLevel(text, 'levels/test.txt');
  const world = createGhostlightWorld({ seed: options.seed ?? 1 });
  const grid = createMazeGrid(level, options.origin);
  const names = spawnScene(world, mazeScene(level, grid));
  const maze = attachMaze(world, names, level, options.progress ?? { score: 0, lives: 3 }, grid);
  return { level, world, names, maze, player: maze.player, ghosts: maze.ghosts };
}

/** Runs `count` frames of `delta` seconds and returns every event they raised, in order. */
export function runFrames(w: MazeWorld, count: number, delta: number): GameEvent[] {
  const events: GameEvent[] = [];
  for (let i = 0; i < count; i++) {
    runFrame(w.world, delta, MAZE_PIPELINE);
    events.push(...w.maze.events);
  }
  return events;
}

/** Keeps ghosts in the house for good, so a test of other rules is not cut short by a death. */
export function keepHome(w: MazeWorld, ghosts: readonly number[] = w.ghosts): void {
  for (const eid of ghosts) w.maze.components.GhostBrain.releaseAt[eid] = Infinity;
}

/** World x and z of an entity. */
export function positionOf(w: MazeWorld, eid: number): [number, number] {
  const p = w.maze.components.Transformation.position[eid]!;
  return [p[0]!, p[2]!];
}

/** The cell an entity stands in now. */
export function cellOf(w: MazeWorld, eid: number): { column: number; row: number } {
  const [x, z] = positionOf(w, eid);
  return { column: columnAt(w.maze.grid, x), row: rowAt(w.maze.grid, z) };
}

export function modeOf(w: MazeWorld, eid: number): number {
  return w.maze.components.GhostBrain.mode[eid]!;
}
