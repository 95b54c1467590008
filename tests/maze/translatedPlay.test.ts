// The maze played far from the origin: level 1 laid at (1e7, 1e7) and at the position limit, driven
// by the same rule as at the origin (head for the nearest pellet), must play the same game: the same score, lives,
// phase, cells and ghost modes frame after frame, and positions that differ from the origin's by no
// more than float64's spacing out there (positions are float64, docs/precision.md).

import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { runFrame } from '../../src/ecs/pipeline';
import { MAZE_PIPELINE } from '../../src/maze/pipeline';
import { pressAction, releaseAction, type Action } from '../../src/ecs/input';
import { MAX_COORDINATE } from '../../src/lighting/limits';
import { cellIndex, Direction, DIRECTIONS, isOpenToward, STEP_COLUMN, STEP_ROW } from '../../src/maze/grid';
import { mazeWorld, type MazeWorld } from './mazeWorld';

const LEVEL_1 = readFileSync(new URL('../../public/levels/level1.txt', import.meta.url), 'utf8');
const DT = 1 / 60;
const FRAMES = 3_600;
const ACTION_OF: Record<number, Action> = { [Direction.North]: 'forward', [Direction.East]: 'right', [Direction.South]: 'back', [Direction.West]: 'left' };

/** The first step from the player's cell toward the nearest pellet, by breadth-first search (the script's one rule). */
function towardNearestPellet(w: MazeWorld): Direction {
  const { grid, pickupAt } = w.maze;
  const m = w.maze.components.GridMover;
  const start = cellIndex(grid, m.column[w.player]!, m.row[w.player]!);
  const firstStep = new Map<number, Direction>([[start, Direction.None]]);
  const queue = [start];
  for (let head = 0; head < queue.length; head++) {
    const cell = queue[head]!;
    if (cell !== start && pickupAt[cell]! >= 0) return firstStep.get(cell)!;
    const column = cell % grid.width;
    const row = (cell - column) / grid.width;
    for (const direction of DIRECTIONS) {
      if (!isOpenToward(grid, column, row, direction)) continue;
      const next = cellIndex(grid, column + STEP_COLUMN[direction]!, row + STEP_ROW[direction]!);
      if (firstStep.has(next)) continue;
      firstStep.set(next, cell === start ? direction : firstStep.get(cell)!);
      queue.push(next);
    }
  }
  return Direction.None;
}

function snapshot(w: MazeWorld, originX: number, originZ: number) {
  const { Transformation, GridMover, GhostBrain, Light } = w.maze.components;
  const at = (eid: number) => [Transformation.position[eid]![0]! - originX, Transformation.position[eid]![1]!, Transformation.position[eid]![2]! - originZ];
  return {
    state: {
      phase: w.maze.phase, score: w.maze.progress.score, lives: w.maze.progress.lives, pellets: w.maze.pelletsLeft,
      player: [GridMover.column[w.player], GridMover.row[w.player]],
      ghosts: w.ghosts.map((eid) => [GridMover.column[eid], GridMover.row[eid], GhostBrain.mode[eid]]),
      lights: w.world.queries.lights().map((eid) => Light.enabled[eid]),
    },
    positions: [w.player, ...w.ghosts].map(at),
  };
}

function play(originX: number, originZ: number): { frames: ReturnType<typeof snapshot>[] } {
  const w = mazeWorld(LEVEL_1, { seed: 3, origin: { x: originX, z: originZ } });
  const frames: ReturnType<typeof snapshot>[] = [];
  for (let frame = 0; frame < FRAMES; frame++) {
    // The same rule in both worlds, from their own state: a game that diverged would steer apart.
    const way = towardNearestPellet(w);
    if (way !== Direction.None) {
      pressAction(w.world.input, ACTION_OF[way]!);
      releaseAction(w.world.input, ACTION_OF[way]!);
    }
    runFrame(w.world, DT, MAZE_PIPELINE);
    frames.push(snapshot(w, originX, originZ));
  }
  return { frames };
}

describe('level 1 played far from the origin', () => {
  const origin = play(0, 0);

  it('is a real game: pellets are eaten and ghosts leave home', () => {
    const last = origin.frames.at(-1)!.state;
    expect(last.score).toBeGreaterThan(100);
    expect(new Set(origin.frames.map((f) => f.state.ghosts.map((g) => g[2]).join())).size).toBeGreaterThan(1);
  });

  it.each([
    [1e7, 1e7, 1e-6],
    [MAX_COORDINATE - 100, -(MAX_COORDINATE - 100), 1e-3],
  ])('at (%d, %d) plays the same game, positions within %d', (x, z, tolerance) => {
    const far = play(x, z);
    let worst = 0;
    for (let frame = 0; frame < FRAMES; frame++) {
      expect(far.frames[frame]!.state, `frame ${frame}`).toEqual(origin.frames[frame]!.state);
      far.frames[frame]!.positions.forEach((position, entity) =>
        position.forEach((value, k) => (worst = Math.max(worst, Math.abs(value - origin.frames[frame]!.positions[entity]![k]!)))),
      );
    }
    console.log(`level 1 at (${x}, ${z}): the same state for ${FRAMES} frames; positions within ${worst.toExponential(1)} of the origin's`);
    expect(worst).toBeLessThanOrEqual(tolerance);
  }, 60_000);
});
