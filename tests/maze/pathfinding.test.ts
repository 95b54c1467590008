// Checks the ghosts' pathfinding (src/maze/ghostPolicy.ts): stepToward walks shortest paths on every bundled level, chooseDirection's rules, each personality's target, the scatter corners, and (through the ECS) that a ghost reaches a dead end.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import {
  cellIndex, Direction, DIRECTIONS, distanceField, isOpen, isOpenToward, opposite, STEP_COLUMN, STEP_ROW, UNREACHABLE,
  createMazeGrid, type MazeGrid,
} from '../../src/maze/grid';
import {
  chooseDirection, GhostMode, Personality, roamingTarget, scatterCorners, stepToward, type PlayerView,
} from '../../src/maze/ghostPolicy';
import type { Cell } from '../../src/maze/level';
import { REVIVED_WAIT_SECONDS } from '../../src/maze/state';
import { ghostSpeed } from '../../src/maze/systems/mazeRules';
import { bundledLevels, cellOf, gridOf, lines, modeOf, mazeWorld, runFrames } from './mazeWorld';

const LEVELS = bundledLevels().map((level) => ({ level, grid: createMazeGrid(level) }));

function openCells(grid: MazeGrid): Cell[] {
  const cells: Cell[] = [];
  for (let row = 0; row < grid.height; row++) for (let column = 0; column < grid.width; column++) if (isOpen(grid, column, row)) cells.push({ column, row });
  return cells;
}

/** Follows stepToward from `from` until it stands on `to`; returns the steps taken. */
function walk(grid: MazeGrid, from: Cell, to: Cell): number {
  const distances = new Int32Array(grid.width * grid.height);
  let { column, row } = from;
  let arriving: Direction = Direction.None;
  let steps = 0;
  while (column !== to.column || row !== to.row) {
    const direction = stepToward(grid, column, row, arriving, to, distances);
    expect(direction).not.toBe(Direction.None);
    column += STEP_COLUMN[direction]!;
    row += STEP_ROW[direction]!;
    expect(isOpen(grid, column, row)).toBe(true);
    arriving = direction;
    steps++;
    if (steps > grid.width * grid.height) throw new Error('the ghost walks in circles');
  }
  return steps;
}

describe.each(LEVELS.map(({ level, grid }) => [level.file, level, grid] as const))('%s', (_file, level, grid) => {
  const open = openCells(grid);
  const distances = new Int32Array(grid.width * grid.height);

  it('a ghost following stepToward from each house cell reaches any target in exactly the BFS distance', () => {
    // The player's start, the scatter corners and every fifth open cell.
    const targets = [level.playerStart, ...scatterCorners(grid), ...open.filter((_, i) => i % 5 === 0)];
    for (const home of level.ghostStarts) {
      for (const target of targets) {
        distanceField(grid, target, distances);
        const shortest = distances[cellIndex(grid, home.column, home.row)]!;
        expect(shortest).toBeGreaterThanOrEqual(0);
        expect(walk(grid, home, target)).toBe(shortest);
      }
    }
  });

  it('chooseDirection picks an open way, turns back only at a dead end, and flees as far as it can', () => {
    distanceField(grid, level.playerStart, distances);
    for (const { column, row } of open) {
      const here = distances[cellIndex(grid, column, row)]!;
      for (const arriving of [Direction.None, ...DIRECTIONS]) {
        const back = opposite(arriving);
        const onward = DIRECTIONS.filter((d) => d !== back && isOpenToward(grid, column, row, d));
        const allowed = onward.length > 0 ? onward : DIRECTIONS.filter((d) => isOpenToward(grid, column, row, d));
        const next = (d: Direction): number => distances[cellIndex(grid, column + STEP_COLUMN[d]!, row + STEP_ROW[d]!)]!;
        for (const flee of [false, true]) {
          const chosen = chooseDirection(grid, column, row, arriving, distances, flee);
          expect(allowed).toContain(chosen);
          if (onward.length > 0) expect(chosen).not.toBe(back);
          const best = flee ? Math.max(...allowed.map(next)) : Math.min(...allowed.map(next));
          expect(next(chosen)).toBe(best);
          // Fleeing, it never steps closer when some allowed way does not.
          if (flee && best >= here) expect(next(chosen)).toBeGreaterThanOrEqual(here);
        }
      }
    }
  });

  it('scatter corners are open cells near the grid corners, nearer than any other open cell', () => {
    const corners = scatterCorners(grid);
    const gridCorners: Cell[] = [
      { column: 0, row: 0 }, { column: grid.width - 1, row: 0 }, { column: 0, row: grid.height - 1 }, { column: grid.width - 1, row: grid.height - 1 },
    ];
    expect(corners).toHaveLength(4);
    corners.forEach((cell, i) => {
      const corner = gridCorners[i]!;
      const d = (c: Cell): number => Math.abs(c.column - corner.column) + Math.abs(c.row - corner.row);
      expect(isOpen(grid, cell.column, cell.row)).toBe(true);
      // The bundled levels are walled all round, and each corner's diagonal neighbour is open.
      expect(d(cell)).toBe(2);
      for (const other of open) expect(d(other)).toBeGreaterThanOrEqual(d(cell));
    });
  });
});

describe('chooseDirection, by hand', () => {
  // A plus: (2,2) is a crossing; the target is (2,0), north of it.
  const PLUS = gridOf(['##.##', '##.##', '.....', '##.##', '##.##']);
  const distances = distanceField(PLUS, { column: 2, row: 0 }, new Int32Array(25));

  it('heads for the target, and flees away from it', () => {
    expect(chooseDirection(PLUS, 2, 2, Direction.East, distances, false)).toBe(Direction.North);
    // Arriving southward from the target, north is straight back: the tie east/west goes to east.
    expect(chooseDirection(PLUS, 2, 2, Direction.South, distances, false)).toBe(Direction.East);
    // Arriving northward, fleeing: east and west are both 3 from the target; east comes first.
    expect(chooseDirection(PLUS, 2, 2, Direction.North, distances, true)).toBe(Direction.East);
    expect(chooseDirection(PLUS, 2, 2, Direction.West, distances, true)).toBe(Direction.South);
  });

  it('turns back at a dead end, and only there', () => {
    expect(chooseDirection(PLUS, 0, 2, Direction.West, distances, false)).toBe(Direction.East);
    expect(chooseDirection(PLUS, 2, 4, Direction.South, distances, true)).toBe(Direction.North);
    // Straight on at (1,2) leads away from the target, but back is still not allowed.
    expect(chooseDirection(PLUS, 1, 2, Direction.West, distances, false)).toBe(Direction.West);
  });
});

describe('roamingTarget', () => {
  // Width 13: two corridors (rows 1 and 3) joined at columns 1 and 11.
  const LOOP = gridOf([
    '#############',
    '#...........#',
    '#.#########.#',
    '#...........#',
    '#############',
  ]);
  const corner: Cell = { column: 11, row: 3 };

  function target(personality: Personality, chasing: boolean, player: Cell, direction: Direction, ghost: Cell): Cell {
    const view: PlayerView = { ...player, direction, distances: distanceField(LOOP, player, new Int32Array(65)) };
    const out: Cell = { column: -1, row: -1 };
    const result = roamingTarget(LOOP, personality, chasing, corner, view, ghost, out);
    expect(result).toBe(out);
    return { ...result };
  }

  const far: Cell = { column: 11, row: 1 };

  it('chaser and erratic go for the player\'s cell', () => {
    expect(target(Personality.Chaser, true, { column: 3, row: 1 }, Direction.East, far)).toEqual({ column: 3, row: 1 });
    expect(target(Personality.Erratic, true, { column: 3, row: 1 }, Direction.East, far)).toEqual({ column: 3, row: 1 });
  });

  it('ambusher goes up to four cells ahead of the player, stopping at a wall', () => {
    expect(target(Personality.Ambusher, true, { column: 3, row: 1 }, Direction.East, far)).toEqual({ column: 7, row: 1 });
    expect(target(Personality.Ambusher, true, { column: 9, row: 1 }, Direction.East, far)).toEqual({ column: 11, row: 1 });
    expect(target(Personality.Ambusher, true, { column: 3, row: 1 }, Direction.West, far)).toEqual({ column: 1, row: 1 });
    expect(target(Personality.Ambusher, true, { column: 3, row: 1 }, Direction.North, far)).toEqual({ column: 3, row: 1 });
    expect(target(Personality.Ambusher, true, { column: 3, row: 1 }, Direction.None, far)).toEqual({ column: 3, row: 1 });
  });

  it('shy chases from afar and falls back to its corner within eight steps', () => {
    const player: Cell = { column: 1, row: 1 };
    expect(target(Personality.Shy, true, player, Direction.None, { column: 9, row: 1 })).toEqual(corner); // 8 steps
    expect(target(Personality.Shy, true, player, Direction.None, { column: 10, row: 1 })).toEqual(player); // 9 steps
    expect(target(Personality.Shy, true, player, Direction.None, { column: 1, row: 3 })).toEqual(corner); // 2 steps
    expect(target(Personality.Shy, true, player, Direction.None, { column: 9, row: 3 })).toEqual(player); // 10 steps
  });

  it('every personality scatters to its corner', () => {
    for (const personality of [Personality.Chaser, Personality.Ambusher, Personality.Shy, Personality.Erratic]) {
      expect(target(personality, false, { column: 3, row: 1 }, Direction.East, { column: 4, row: 1 })).toEqual(corner);
    }
  });
});

describe('scatterCorners, by hand', () => {
  it('finds the open cell nearest each corner, first in reading order on a tie', () => {
    const grid = gridOf(['#######', '##...##', '#..#..#', '##...##', '#######']);
    expect(scatterCorners(grid)).toEqual([
      { column: 2, row: 1 }, { column: 4, row: 1 }, { column: 1, row: 2 }, { column: 5, row: 2 },
    ]);
  });
});

describe('ghosts through the ECS', () => {
  // The player stands in a dead end at the north-west corner, which is the chaser's scatter
  // corner; the ghost's house (1,3) is a dead end too.
  const DEAD_ENDS = lines(
    'ghost-speed: 3',
    '---',
    '#########',
    '#P......#',
    '#######.#',
    '#G......#',
    '#########',
  );

  it('a chaser scattering to a dead end goes all the way in and catches the player there', () => {
    const w = mazeWorld(DEAD_ENDS);
    // 14 steps at 3 tiles a second: well inside the first 7 s of scatter.
    const events = runFrames(w, 6 * 60, 1 / 60);
    expect(events.map((e) => e.kind)).toContain('death');
  });

  it('an eaten ghost whose home is a dead end gets home and comes back to life', () => {
    const w = mazeWorld(DEAD_ENDS);
    const [ghost] = w.ghosts as [number];
    runFrames(w, 2 * 60, 1 / 60); // out along row 3
    expect(modeOf(w, ghost)).toBe(GhostMode.Roaming);
    // Eaten as the rules would eat it; it cannot turn back, so it goes round by the player's dead
    // end: about 21 tiles at twice the ghost speed.
    const b = w.maze.components.GhostBrain;
    b.mode[ghost] = GhostMode.Eaten;
    b.decidedCell[ghost] = -1;
    w.maze.components.GridMover.speed[ghost] = ghostSpeed(w.maze, GhostMode.Eaten);
    let home = -1;
    let out = -1;
    for (let frame = 0; frame < 8 * 60 && out < 0; frame++) {
      runFrames(w, 1, 1 / 60);
      if (home < 0 && modeOf(w, ghost) === GhostMode.House) {
        home = frame;
        expect(cellOf(w, ghost)).toEqual({ column: 1, row: 3 });
      }
      if (home >= 0 && modeOf(w, ghost) === GhostMode.Roaming) out = frame;
    }
    // Back to life at home, then a wait in the house before it roams again.
    expect(home).toBeGreaterThanOrEqual(0);
    // 60 frames of 1/60 s, or one more where the summed float time falls just short of the second.
    expect(out - home).toBeGreaterThanOrEqual(REVIVED_WAIT_SECONDS * 60);
    expect(out - home).toBeLessThanOrEqual(REVIVED_WAIT_SECONDS * 60 + 1);
  });

  it('on level 2, the ghosts whose homes are the house\'s dead-end ends get home when eaten', () => {
    const level2 = readFileSync(fileURLToPath(new URL('../../public/levels/level2.txt', import.meta.url)), 'utf8');
    const w = mazeWorld(level2);
    const ends = w.ghosts.filter((_, i) => [0, 4].includes(i));
    expect(ends.map((eid) => cellOf(w, eid))).toEqual([{ column: 9, row: 9 }, { column: 13, row: 9 }]);
    for (const eid of w.ghosts) w.maze.components.GhostBrain.releaseAt[eid] = ends.includes(eid) ? 0 : Infinity;
    runFrames(w, 3 * 60, 1 / 60); // out of the house
    const b = w.maze.components.GhostBrain;
    for (const eid of ends) {
      expect(cellOf(w, eid).row).toBeLessThan(9);
      b.mode[eid] = GhostMode.Eaten;
      b.decidedCell[eid] = -1;
      w.maze.components.GridMover.speed[eid] = ghostSpeed(w.maze, GhostMode.Eaten);
    }
    // About 3.8 s home at twice the speed, REVIVED_WAIT_SECONDS in the house, then out again.
    runFrames(w, 6 * 60, 1 / 60);
    expect(w.maze.phase).toBe('playing');
    for (const eid of ends) expect(modeOf(w, eid)).toBe(GhostMode.Roaming);
  });

  it('every distance the ghosts use is a real path length (no field is left stale)', () => {
    const w = mazeWorld(DEAD_ENDS);
    runFrames(w, 30, 1 / 60);
    const fresh = distanceField(w.maze.grid, w.level.playerStart, new Int32Array(w.maze.playerDistances.length));
    expect(Array.from(w.maze.playerDistances)).toEqual(Array.from(fresh));
    expect(fresh[cellIndex(w.maze.grid, 0, 0)]).toBe(UNREACHABLE);
  });
});
