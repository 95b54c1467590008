// Checks maze control (src/ecs/systems/mazeControl.ts) through runFrame: direction presses become the player's buffered turn, the last press wins, the turn outlives the key and waits for an open junction, and the free camera takes the keys.

import { describe, expect, it } from 'vitest';
import { pressAction, releaseAction, type Action } from '../../src/ecs/input';
import { runFrame } from '../../src/ecs/pipeline';
import { MAZE_PIPELINE } from '../../src/maze/pipeline';
import { Direction, tileCentreX, tileCentreZ } from '../../src/maze/grid';
import { keepHome, lines, mazeWorld, positionOf, type MazeWorld } from './mazeWorld';

// Width 7: the player starts at (1,1); from row 1 only columns 1 and 4 lead south.
const JUNCTIONS = lines(
  '---',
  '#######',
  '#P....#',
  '#.##.##',
  '#....G#',
  '#######',
);

/** A quarter second at the default 4 tiles a second: exactly one tile a frame. */
const QUARTER = 0.25;

function world(): MazeWorld {
  const w = mazeWorld(JUNCTIONS);
  keepHome(w);
  return w;
}

function tap(w: MazeWorld, action: Action): void {
  pressAction(w.world.input, action);
  releaseAction(w.world.input, action);
}

const wanted = (w: MazeWorld): number => w.maze.components.GridMover.wanted[w.player]!;
const heading = (w: MazeWorld): number => w.maze.components.GridMover.direction[w.player]!;
const at = (w: MazeWorld, column: number, row: number): [number, number] => [tileCentreX(w.maze.grid, column), tileCentreZ(w.maze.grid, row)];

describe('maze control', () => {
  it('a direction press becomes the player\'s wanted turn, and the player sets off', () => {
    const w = world();
    const cases: Array<[Action, Direction]> = [['right', Direction.East], ['back', Direction.South], ['left', Direction.West], ['forward', Direction.North]];
    for (const [action, direction] of cases) {
      pressAction(w.world.input, action);
      runFrame(w.world, 0, MAZE_PIPELINE);
      releaseAction(w.world.input, action);
      expect(wanted(w)).toBe(direction);
    }
    const fresh = world();
    pressAction(fresh.world.input, 'right');
    runFrame(fresh.world, QUARTER, MAZE_PIPELINE);
    expect(positionOf(fresh, fresh.player)).toEqual(at(fresh, 2, 1));
  });

  it('the last direction pressed in a frame wins', () => {
    const w = world();
    tap(w, 'back');
    tap(w, 'right');
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(wanted(w)).toBe(Direction.East);
    expect(positionOf(w, w.player)).toEqual(at(w, 2, 1));
    tap(w, 'left');
    tap(w, 'forward');
    tap(w, 'back');
    runFrame(w.world, 0, MAZE_PIPELINE);
    expect(wanted(w)).toBe(Direction.South);
  });

  it('non-direction keys leave the turn alone', () => {
    const w = world();
    tap(w, 'right');
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    tap(w, 'up');
    tap(w, 'down');
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(wanted(w)).toBe(Direction.East);
  });

  it('the turn outlives the key and is taken at the next junction where it is open', () => {
    const w = world();
    tap(w, 'right');
    runFrame(w.world, QUARTER, MAZE_PIPELINE); // (2,1)
    tap(w, 'back'); // (2,2) and (3,2) are wall; (4,2) is open
    runFrame(w.world, QUARTER, MAZE_PIPELINE); // (3,1)
    expect(heading(w)).toBe(Direction.East);
    expect(wanted(w)).toBe(Direction.South);
    runFrame(w.world, QUARTER, MAZE_PIPELINE); // (4,1), exactly on the centre, where it turns
    expect(positionOf(w, w.player)).toEqual(at(w, 4, 1));
    expect(heading(w)).toBe(Direction.South);
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(positionOf(w, w.player)).toEqual(at(w, 4, 2));
    expect(heading(w)).toBe(Direction.South);
    expect(w.world.input.held.size).toBe(0);
  });

  it('a press between centres turns the player round at once', () => {
    const w = world();
    tap(w, 'right');
    runFrame(w.world, QUARTER / 2, MAZE_PIPELINE); // halfway to (2,1)
    tap(w, 'left');
    runFrame(w.world, QUARTER / 2, MAZE_PIPELINE);
    expect(positionOf(w, w.player)).toEqual(at(w, 1, 1));
  });

  it('while the free camera is active the keys do not steer the player', () => {
    const w = world();
    const { cameras } = w.world;
    expect(cameras.free).toBeGreaterThanOrEqual(0);
    cameras.active = cameras.free;
    tap(w, 'right');
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(wanted(w)).toBe(Direction.None);
    expect(positionOf(w, w.player)).toEqual(at(w, 1, 1));
    // Toggling to the free camera in the same frame as a direction press: the camera gets it.
    cameras.active = cameras.follow;
    tap(w, 'toggleCamera');
    tap(w, 'back');
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(cameras.active).toBe(cameras.free);
    expect(wanted(w)).toBe(Direction.None);
    // Back on the follow camera, the keys steer again.
    tap(w, 'toggleCamera');
    runFrame(w.world, 0, MAZE_PIPELINE);
    tap(w, 'back');
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(wanted(w)).toBe(Direction.South);
    expect(positionOf(w, w.player)).toEqual(at(w, 1, 2));
  });
});
