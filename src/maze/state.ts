// The maze game's state in a world (mazeOf(world)): the level, its grid, what is left to
// eat, the phase of play, the timers, and the events of the frame for the page (sounds, HUD).
// The rules' numbers live here too, so the tests and the systems read the same ones.

import type { GhostlightWorld } from '../ecs/world.js';
import type { MazeComponents } from './components.js';
import type { Cell, Level } from './level.js';
import type { MazeGrid } from './grid.js';

/** Points per thing eaten; each ghost eaten on one power orb is worth twice the one before. */
export const PELLET_POINTS = 10;
export const POWER_POINTS = 50;
export const FIRST_GHOST_POINTS = 200;

export const STARTING_LIVES = 3;
/** How long the death lasts before the player respawns (or the game ends). */
export const DEATH_SECONDS = 1.5;
/** Player and ghost touch when their centres come this close, in tiles, at any time in a frame. */
export const CONTACT_DISTANCE = 0.6;
/** A pickup is eaten once the player's centre is within this many tiles of it. */
export const PICKUP_REACH = 0.5;
/** Ghosts leave the house one after another, this many seconds apart. */
export const GHOST_RELEASE_INTERVAL = 2.5;
/** An eaten ghost back home waits this long in the house before it roams again. */
export const REVIVED_WAIT_SECONDS = 1;
/** Speed factors of a ghost's modes, against the level's ghost speed. */
export const FRIGHTENED_SPEED_FACTOR = 0.6;
export const EATEN_SPEED_FACTOR = 2;
/** The last seconds of vulnerability, when the ghosts flash as a warning. */
export const FRIGHTENED_WARNING_SECONDS = 2;
/**
 * Scatter and chase alternate: scatter 7 s, chase 20 s, scatter 7 s, chase 20 s, scatter 5 s,
 * then chase for good. Frightened time does not count.
 */
export const MODE_SCHEDULE: readonly number[] = [7, 20, 7, 20, 5];

export type MazePhase = 'playing' | 'dying' | 'cleared' | 'over';

export type GameEventKind = 'pellet' | 'power' | 'ghostEaten' | 'death' | 'levelComplete' | 'gameOver';

export interface GameEvent {
  kind: GameEventKind;
  /** Points it scored. */
  points: number;
}

/** What carries over from level to level. */
export interface GameProgress {
  score: number;
  lives: number;
}

export interface Maze {
  /** The world's components and the maze's own (maze/components.ts). */
  readonly components: MazeComponents;
  /** The player and the ghosts, as a registered query (not isolated, with a Transformation). */
  readonly gridMovers: () => readonly number[];
  readonly level: Level;
  readonly grid: MazeGrid;
  /** The pickup entity on each cell, or -1. */
  readonly pickupAt: Int32Array;
  /** Pellets and power orbs not yet eaten. */
  pelletsLeft: number;
  readonly progress: GameProgress;
  phase: MazePhase;
  /** Seconds in the current phase. */
  phaseTime: number;
  /** Seconds of play in this level (ghost releases count from it); reset by a respawn. */
  playTime: number;
  /** Seconds of vulnerability left; 0 when the ghosts are not vulnerable. */
  frightenedLeft: number;
  /** Ghosts eaten on the current power orb. */
  combo: number;
  /** Seconds into MODE_SCHEDULE (frightened time excluded). */
  scheduleTime: number;
  readonly player: number;
  /** The ghost entities, in the level's ghost-house order. */
  readonly ghosts: number[];
  /** The scatter corner of each personality. */
  readonly corners: readonly Cell[];
  /** What happened this frame; the page drains it. */
  readonly events: GameEvent[];
  /** Distance field from the player's cell, and which cell it was made for. */
  readonly playerDistances: Int32Array;
  playerFieldCell: number;
  /** Scratch distance field for ghost targets. */
  readonly targetDistances: Int32Array;
  /** Cells whose centre the player reached this frame (scratch, `visitedCount` long). */
  readonly visited: Int32Array;
  visitedCount: number;
}

export function addEvent(maze: Maze, kind: GameEventKind, points = 0): void {
  maze.events.push({ kind, points });
}

/** Whether the scatter/chase schedule is in a chase phase at `time` seconds. */
export function isChasing(time: number): boolean {
  let end = 0;
  for (let phase = 0; phase < MODE_SCHEDULE.length; phase++) {
    end += MODE_SCHEDULE[phase]!;
    if (time < end) return phase % 2 === 1;
  }
  return true;
}

// Keyed weakly by world: a world that is dropped takes its maze with it, and the engine's world
// carries nothing of the game.
const MAZES = new WeakMap<GhostlightWorld, Maze>();

/** The maze played in `world`, or null for a plain scene (the room, the tests' scenes). */
export function mazeOf(world: GhostlightWorld): Maze | null {
  return MAZES.get(world) ?? null;
}

export function setMaze(world: GhostlightWorld, maze: Maze): void {
  MAZES.set(world, maze);
}
