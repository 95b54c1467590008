// The maze's rules, once everything has moved: the player eats what lies on the cells it reached,
// a power orb makes the ghosts vulnerable for the level's time, touching a vulnerable ghost eats
// it (200, 400, 800, ... points), touching any other costs a life, and the level is complete when
// nothing is left to eat. Timers for the death, the vulnerability and the scatter/chase schedule
// run here too. Each thing that happens is added to the maze's events for the page.

import { addComponent, hasComponent, removeComponent, removeEntity } from 'bitecs';
import { vec3 } from 'gl-matrix';
import { cellIndex, columnAt, opposite, rowAt, STEP_COLUMN, STEP_ROW, tileCentreX, tileCentreZ, worldX, worldZ, type Direction } from '../grid.js';
import { GhostMode } from '../ghostPolicy.js';
import {
  addEvent, CONTACT_DISTANCE, DEATH_SECONDS, EATEN_SPEED_FACTOR, FRIGHTENED_SPEED_FACTOR, FIRST_GHOST_POINTS, GHOST_RELEASE_INTERVAL, PELLET_POINTS, PICKUP_REACH,
  POWER_POINTS, type Maze, mazeOf } from '../state.js';
import type { GhostlightWorld } from '../../ecs/world.js';

export const PickupKind = { Pellet: 0, Power: 1 } as const;

export function mazeRulesSystem(world: GhostlightWorld): void {
  const maze = mazeOf(world);
  if (!maze) return;
  maze.events.length = 0;
  const delta = world.time.delta;
  maze.phaseTime += delta;
  if (maze.phase === 'dying') {
    if (maze.phaseTime < DEATH_SECONDS) return;
    if (maze.progress.lives > 0) respawn(world, maze);
    else {
      setPhase(maze, 'over');
      addEvent(maze, 'gameOver');
    }
    return;
  }
  if (maze.phase !== 'playing') return;

  maze.playTime += delta;
  if (maze.frightenedLeft > 0) {
    maze.frightenedLeft = Math.max(0, maze.frightenedLeft - delta);
    if (maze.frightenedLeft === 0) endFrightened(world, maze);
  } else {
    maze.scheduleTime += delta;
  }

  for (let i = 0; i < maze.visitedCount; i++) eatAt(world, maze, maze.visited[i]!);
  // Also what the player is close enough to already, before reaching its centre.
  const position = maze.components.GridMover.local[maze.player]!;
  const column = columnAt(maze.grid, position[0]!);
  const row = rowAt(maze.grid, position[2]!);
  if (Math.abs(position[0]! - tileCentreX(maze.grid, column)) + Math.abs(position[2]! - tileCentreZ(maze.grid, row)) <= PICKUP_REACH) {
    eatAt(world, maze, cellIndex(maze.grid, column, row));
  }
  if (maze.pelletsLeft === 0) {
    setPhase(maze, 'cleared');
    addEvent(maze, 'levelComplete');
    return;
  }
  checkGhostContacts(world, maze);
}

function setPhase(maze: Maze, phase: Maze['phase']): void {
  maze.phase = phase;
  maze.phaseTime = 0;
}

function eatAt(world: GhostlightWorld, maze: Maze, cell: number): void {
  const eid = maze.pickupAt[cell]!;
  if (eid < 0) return;
  maze.pickupAt[cell] = -1;
  maze.pelletsLeft--;
  const power = maze.components.Pickup.kind[eid] === PickupKind.Power;
  removeEntity(world, eid);
  const points = power ? POWER_POINTS : PELLET_POINTS;
  maze.progress.score += points;
  addEvent(maze, power ? 'power' : 'pellet', points);
  if (power) startFrightened(world, maze);
}

/** Turns a mover around on the spot: it heads back for the centre it came from. */
function reverse(maze: Maze, eid: number): void {
  const m = maze.components.GridMover;
  const direction = m.direction[eid]! as Direction;
  if (direction === 0) return;
  m.column[eid]! -= STEP_COLUMN[direction]!;
  m.row[eid]! -= STEP_ROW[direction]!;
  m.direction[eid] = opposite(direction);
  m.wanted[eid] = opposite(direction);
}

function startFrightened(world: GhostlightWorld, maze: Maze): void {
  const { GhostBrain: b, GridMover: m } = maze.components;
  maze.frightenedLeft = maze.level.settings.frightenedSeconds;
  maze.combo = 0;
  if (maze.frightenedLeft === 0) return;
  for (let i = 0; i < maze.ghosts.length; i++) {
    const eid = maze.ghosts[i]!;
    if (b.mode[eid] !== GhostMode.Roaming && b.mode[eid] !== GhostMode.Frightened) continue;
    if (b.mode[eid] === GhostMode.Roaming) reverse(maze, eid);
    b.mode[eid] = GhostMode.Frightened;
    b.decidedCell[eid] = -1;
    m.speed[eid] = ghostSpeed(maze, GhostMode.Frightened);
  }
}

function endFrightened(world: GhostlightWorld, maze: Maze): void {
  const { GhostBrain: b, GridMover: m } = maze.components;
  maze.combo = 0;
  for (let i = 0; i < maze.ghosts.length; i++) {
    const eid = maze.ghosts[i]!;
    if (b.mode[eid] !== GhostMode.Frightened) continue;
    b.mode[eid] = GhostMode.Roaming;
    b.decidedCell[eid] = -1;
    m.speed[eid] = ghostSpeed(maze, GhostMode.Roaming);
  }
}

export function ghostSpeed(maze: Maze, mode: number): number {
  const base = maze.level.settings.ghostSpeed;
  if (mode === GhostMode.Frightened) return base * FRIGHTENED_SPEED_FACTOR;
  if (mode === GhostMode.Eaten) return base * EATEN_SPEED_FACTOR;
  return base;
}

/**
 * Whether the player and a ghost came within `reach` of each other during the frame, taking both
 * as moving in straight lines from where they were to where they are: two movers crossing in one
 * frame still touch. A yes or no rather than the distance: V8 boxes a fractional number returned
 * from a call it does not inline, a boolean it never does.
 */
function cameWithin(p0: vec3, p1: vec3, g0: vec3, g1: vec3, reach: number): boolean {
  const ax = p0[0]! - g0[0]!;
  const az = p0[2]! - g0[2]!;
  const bx = p1[0]! - g1[0]!;
  const bz = p1[2]! - g1[2]!;
  const dx = bx - ax;
  const dz = bz - az;
  const lengthSquared = dx * dx + dz * dz;
  const t = lengthSquared > 0 ? Math.min(1, Math.max(0, -(ax * dx + az * dz) / lengthSquared)) : 0;
  const x = ax + dx * t;
  const z = az + dz * t;
  // Not Math.hypot, which allocates for its arguments on every call (V8).
  return Math.sqrt(x * x + z * z) < reach;
}

function checkGhostContacts(world: GhostlightWorld, maze: Maze): void {
  const { GhostBrain: b, GridMover: m, Light } = maze.components;
  const p0 = m.previous[maze.player]!;
  const p1 = m.local[maze.player]!;
  for (let i = 0; i < maze.ghosts.length; i++) {
    const eid = maze.ghosts[i]!;
    const mode = b.mode[eid]!;
    if (mode !== GhostMode.Roaming && mode !== GhostMode.Frightened) continue;
    if (!cameWithin(p0, p1, m.previous[eid]!, m.local[eid]!, CONTACT_DISTANCE)) continue;
    if (mode === GhostMode.Frightened) {
      const points = FIRST_GHOST_POINTS * 2 ** maze.combo;
      maze.combo++;
      maze.progress.score += points;
      b.mode[eid] = GhostMode.Eaten;
      b.decidedCell[eid] = -1;
      m.speed[eid] = ghostSpeed(maze, GhostMode.Eaten);
      // Only its eyes go home: no light, and out of the GhostSystem's reach until then.
      Light.enabled[eid] = false;
      removeComponent(world, eid, maze.components.Ghost);
      addEvent(maze, 'ghostEaten', points);
      continue;
    }
    maze.progress.lives = Math.max(0, maze.progress.lives - 1);
    setPhase(maze, 'dying');
    addEvent(maze, 'death');
    return;
  }
}

/** After a death: the player back on its start, the ghosts back in the house; pellets stay eaten. */
export function respawn(world: GhostlightWorld, maze: Maze): void {
  const c = maze.components;
  const { GridMover: m, GhostBrain: b } = c;
  const start = maze.level.playerStart;
  placeOnCell(world, maze, maze.player, start.column, start.row);
  for (let index = 0; index < maze.ghosts.length; index++) {
    const eid = maze.ghosts[index]!;
    placeOnCell(world, maze, eid, b.homeColumn[eid]!, b.homeRow[eid]!);
    b.mode[eid] = GhostMode.House;
    b.releaseAt[eid] = index * GHOST_RELEASE_INTERVAL;
    b.decidedCell[eid] = -1;
    m.speed[eid] = ghostSpeed(maze, GhostMode.Roaming);
    if (!hasComponent(world, eid, c.Ghost)) addComponent(world, eid, c.Ghost);
  }
  maze.frightenedLeft = 0;
  maze.combo = 0;
  maze.playTime = 0;
  maze.scheduleTime = 0;
  maze.playerFieldCell = -1;
  setPhase(maze, 'playing');
}

function placeOnCell(world: GhostlightWorld, maze: Maze, eid: number, column: number, row: number): void {
  const { GridMover: m, Transformation } = maze.components;
  const local = m.local[eid]!;
  local[0] = tileCentreX(maze.grid, column);
  local[2] = tileCentreZ(maze.grid, row);
  vec3.copy(m.previous[eid]!, local);
  const position = Transformation.position[eid]!;
  position[0] = worldX(maze.grid, local[0]);
  position[2] = worldZ(maze.grid, local[2]);
  m.column[eid] = column;
  m.row[eid] = row;
  m.direction[eid] = 0;
  m.wanted[eid] = 0;
}
