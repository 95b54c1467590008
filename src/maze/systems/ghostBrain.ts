// Ghost brains: release ghosts from the house on their schedule, bring eaten ghosts back to life
// at home, and at each cell pick the way the ghost's mode and personality ask for
// (maze/ghostPolicy.ts). Decisions are made once per cell, when the ghost starts heading for it.

import { addComponent } from 'bitecs';
import { cellIndex, columnAt, distanceField, rowAt, type Direction } from '../grid.js';
import {
  chooseDirection, ERRATIC_TURN_CHANCE, GhostMode, Personality, randomDirection, roamingTarget, stepToward, type PlayerView,
} from '../ghostPolicy.js';
import { isChasing, REVIVED_WAIT_SECONDS, mazeOf } from '../state.js';
import { ghostSpeed } from './mazeRules.js';
import type { Cell } from '../level.js';
import type { GhostlightWorld } from '../../ecs/world.js';

const player: PlayerView = { column: 0, row: 0, direction: 0, distances: new Int32Array(0) };
const ghostCell: Cell = { column: 0, row: 0 };
const target: Cell = { column: 0, row: 0 };

export function ghostBrainSystem(world: GhostlightWorld): void {
  const maze = mazeOf(world);
  if (!maze || maze.phase !== 'playing') return;
  const c = maze.components;
  const { GridMover: m, GhostBrain: b } = c;
  const { grid } = maze;

  // The player's cell is where it is now, not the centre it heads for.
  const position = m.local[maze.player]!;
  player.column = columnAt(grid, position[0]!);
  player.row = rowAt(grid, position[2]!);
  player.direction = m.direction[maze.player]! as Direction;
  player.distances = maze.playerDistances;
  const playerCell = cellIndex(grid, player.column, player.row);
  if (playerCell !== maze.playerFieldCell) {
    distanceField(grid, player, maze.playerDistances);
    maze.playerFieldCell = playerCell;
  }
  const chasing = isChasing(maze.scheduleTime);

  for (let i = 0; i < maze.ghosts.length; i++) {
    const eid = maze.ghosts[i]!;
    let mode = b.mode[eid]!;
    if (mode === GhostMode.House) {
      if (maze.playTime < b.releaseAt[eid]!) continue;
      mode = b.mode[eid] = GhostMode.Roaming;
      b.decidedCell[eid] = -1;
      m.speed[eid] = ghostSpeed(maze, GhostMode.Roaming);
    }
    const column = m.column[eid]!;
    const row = m.row[eid]!;
    const at = m.local[eid]!;
    if (mode === GhostMode.Eaten && columnAt(grid, at[0]!) === b.homeColumn[eid] && rowAt(grid, at[2]!) === b.homeRow[eid]) {
      // Home (within half a tile of its own cell): alive again, its light back under the GhostSystem,
      // waiting in the house a moment first, so a player standing there is not caught at once.
      b.mode[eid] = GhostMode.House;
      b.releaseAt[eid] = maze.playTime + REVIVED_WAIT_SECONDS;
      b.decidedCell[eid] = -1;
      m.speed[eid] = 0; // it stays where it came back to life until its release
      addComponent(world, eid, c.Ghost);
      continue;
    }
    const cell = cellIndex(grid, column, row);
    if (cell === b.decidedCell[eid]) continue;
    b.decidedCell[eid] = cell;
    const arriving = m.direction[eid]! as Direction;
    m.wanted[eid] = decide(world, eid, mode, column, row, arriving, chasing);
  }
}

function decide(world: GhostlightWorld, eid: number, mode: number, column: number, row: number, arriving: Direction, chasing: boolean): Direction {
  const maze = mazeOf(world)!;
  const { grid } = maze;
  const b = maze.components.GhostBrain;
  if (mode === GhostMode.Frightened) return chooseDirection(grid, column, row, arriving, maze.playerDistances, true, world.random);
  if (mode === GhostMode.Eaten) {
    target.column = b.homeColumn[eid]!;
    target.row = b.homeRow[eid]!;
    return stepToward(grid, column, row, arriving, target, maze.targetDistances);
  }
  const personality = b.personality[eid]! as Personality;
  if (personality === Personality.Erratic && chasing && world.random.next() < ERRATIC_TURN_CHANCE) {
    return randomDirection(grid, column, row, arriving, world.random);
  }
  ghostCell.column = column;
  ghostCell.row = row;
  roamingTarget(grid, personality, chasing, maze.corners[personality]!, player, ghostCell, target);
  return stepToward(grid, column, row, arriving, target, maze.targetDistances);
}
