// Checks src/maze/grid.ts: breadth-first distances on a hand-drawn maze, the grid's edges, directions, and tile <-> world coordinates.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  Direction, DIRECTIONS, columnAt, distanceField, isOpen, isOpenToward, nearestOpenCell, opposite, rowAt, tileCentreX,
  tileCentreZ, UNREACHABLE, checkMazeOrigin, createMazeGrid, worldX, worldZ,
} from '../../src/maze/grid';
import { gridOf } from './mazeWorld';

const U = UNREACHABLE;

// Columns 0..6, rows 0..4. The pocket at column 5 (rows 1 and 2) is walled off from the rest.
const MAZE = gridOf([
  '#######',
  '#...#.#',
  '#.#.#.#',
  '#...###',
  '#######',
]);

function field(column: number, row: number): number[] {
  return Array.from(distanceField(MAZE, { column, row }, new Int32Array(MAZE.width * MAZE.height)));
}

describe('distanceField', () => {
  it('counts steps along the corridors from the target, by hand', () => {
    expect(field(1, 1)).toEqual([
      U, U, U, U, U, U, U,
      U, 0, 1, 2, U, U, U,
      U, 1, U, 3, U, U, U,
      U, 2, 3, 4, U, U, U,
      U, U, U, U, U, U, U,
    ]);
    // (1,1) is 4 both ways round the block, and the same 4 as from (1,1) to (3,3).
    expect(field(3, 3)).toEqual([
      U, U, U, U, U, U, U,
      U, 4, 3, 2, U, U, U,
      U, 3, U, 1, U, U, U,
      U, 2, 1, 0, U, U, U,
      U, U, U, U, U, U, U,
    ]);
  });

  it('reaches only the pocket from inside it', () => {
    const expected = new Array<number>(35).fill(U);
    expected[1 * 7 + 5] = 0;
    expected[2 * 7 + 5] = 1;
    expect(field(5, 1)).toEqual(expected);
  });

  it('is all UNREACHABLE from a wall or from outside the grid', () => {
    const none = new Array<number>(35).fill(U);
    expect(field(0, 0)).toEqual(none);
    expect(field(2, 2)).toEqual(none);
    expect(field(-1, 1)).toEqual(none);
    expect(field(7, 1)).toEqual(none);
  });

  it('overwrites whatever the buffer held before', () => {
    const distances = new Int32Array(35).fill(99);
    distanceField(MAZE, { column: 5, row: 2 }, distances);
    expect(distances[1 * 7 + 5]).toBe(1);
    expect(distances[1 * 7 + 1]).toBe(U);
  });

  it('is symmetric between any two open cells', () => {
    const open: Array<[number, number]> = [];
    for (let r = 0; r < MAZE.height; r++) for (let c = 0; c < MAZE.width; c++) if (isOpen(MAZE, c, r)) open.push([c, r]);
    for (const [ac, ar] of open) {
      const fromA = field(ac, ar);
      for (const [bc, br] of open) expect(field(bc, br)[ar * 7 + ac]).toBe(fromA[br * 7 + bc]);
    }
  });
});

describe('isOpen', () => {
  it('counts everything outside the grid as wall', () => {
    expect(isOpen(MAZE, 1, 1)).toBe(true);
    expect(isOpen(MAZE, -1, 1)).toBe(false);
    expect(isOpen(MAZE, 7, 1)).toBe(false);
    expect(isOpen(MAZE, 1, -1)).toBe(false);
    expect(isOpen(MAZE, 1, 5)).toBe(false);
    // Row 1's last column: not wrapped round to row 2's first.
    const open = gridOf(['...', '...', '...']);
    expect(isOpen(open, 3, 0)).toBe(false);
    expect(isOpen(open, -1, 1)).toBe(false);
    expect(isOpenToward(open, 2, 1, Direction.East)).toBe(false);
    expect(isOpenToward(open, 0, 0, Direction.North)).toBe(false);
    expect(isOpenToward(open, 1, 1, Direction.None)).toBe(false);
  });

  it('sees walls and floor in each direction', () => {
    expect(isOpenToward(MAZE, 1, 1, Direction.East)).toBe(true);
    expect(isOpenToward(MAZE, 1, 1, Direction.South)).toBe(true);
    expect(isOpenToward(MAZE, 1, 1, Direction.North)).toBe(false);
    expect(isOpenToward(MAZE, 1, 1, Direction.West)).toBe(false);
    expect(isOpenToward(MAZE, 3, 1, Direction.East)).toBe(false);
  });
});

describe('opposite', () => {
  it('turns each direction round', () => {
    expect(opposite(Direction.North)).toBe(Direction.South);
    expect(opposite(Direction.South)).toBe(Direction.North);
    expect(opposite(Direction.East)).toBe(Direction.West);
    expect(opposite(Direction.West)).toBe(Direction.East);
    expect(opposite(Direction.None)).toBe(Direction.None);
    for (const d of DIRECTIONS) expect(opposite(opposite(d))).toBe(d);
  });
});

describe('tile centres and world coordinates', () => {
  it('centres the maze on the origin, one unit per tile', () => {
    // Odd width: the middle column is at 0; even: the middle falls between two columns.
    expect([0, 3, 6].map((c) => tileCentreX({ width: 7 }, c))).toEqual([-3, 0, 3]);
    expect([0, 2, 5].map((c) => tileCentreX({ width: 6 }, c))).toEqual([-2.5, -0.5, 2.5]);
    expect([0, 2, 4].map((r) => tileCentreZ({ height: 5 }, r))).toEqual([-2, 0, 2]);
    expect([0, 3].map((r) => tileCentreZ({ height: 4 }, r))).toEqual([-1.5, 1.5]);
  });

  it('places the maze\'s frame in the world at its origin, exactly for tile centres out to the position limit', () => {
    const grid = createMazeGrid({ width: 7, height: 5, tiles: new Array(35).fill('empty') }, { x: 1e12 - 100, z: -1e7 });
    expect([0, 3, 6].map((c) => worldX(grid, tileCentreX(grid, c)))).toEqual([1e12 - 103, 1e12 - 100, 1e12 - 97]);
    expect(worldZ(grid, tileCentreZ(grid, 0))).toBe(-1e7 - 2);
    // And back: the maze's frame again, to the bit.
    expect(worldX(grid, -2.5) - grid.originX).toBe(-2.5);
  });

  it('takes an origin within MAX_COORDINATE and refuses anything else, naming the field', () => {
    expect(checkMazeOrigin('mazeOrigin', undefined)).toEqual({ x: 0, z: 0 });
    expect(checkMazeOrigin('mazeOrigin', { x: -1e12, z: 1e12 })).toEqual({ x: -1e12, z: 1e12 });
    expect(() => checkMazeOrigin('mazeOrigin', { x: 2e12, z: 0 })).toThrow('mazeOrigin.x is 2000000000000; expected a number from -1000000000000 to 1000000000000 (MAX_COORDINATE)');
    expect(() => checkMazeOrigin('mazeOrigin', { x: 0, z: '5' })).toThrow('mazeOrigin.z is "5"; expected a number');
    expect(() => checkMazeOrigin('mazeOrigin', { x: Number.NaN, z: 0 })).toThrow('mazeOrigin.x is NaN');
    expect(() => checkMazeOrigin('mazeOrigin', null)).toThrow('mazeOrigin.x is');
  });

  it('finds the tile again from its centre and from anywhere inside it', () => {
    fc.assert(fc.property(
      fc.integer({ min: 3, max: 40 }), fc.integer({ min: 3, max: 40 }), fc.nat(39), fc.nat(39), fc.double({ min: -0.49, max: 0.49, noNaN: true }),
      (width, height, c, r, offset) => {
        const column = c % width;
        const row = r % height;
        expect(columnAt({ width }, tileCentreX({ width }, column))).toBe(column);
        expect(rowAt({ height }, tileCentreZ({ height }, row))).toBe(row);
        // `+ 0`: Math.round gives -0 just left of the middle; as a cell number it is 0 all the same.
        expect(columnAt({ width }, tileCentreX({ width }, column) + offset) + 0).toBe(column);
        expect(rowAt({ height }, tileCentreZ({ height }, row) + offset) + 0).toBe(row);
      },
    ));
  });

  it('names cells outside the grid too', () => {
    expect(columnAt({ width: 7 }, -4)).toBe(-1);
    expect(columnAt({ width: 7 }, 4)).toBe(7);
    expect(rowAt({ height: 5 }, -3)).toBe(-1);
  });
});

describe('nearestOpenCell', () => {
  it('finds the open cell closest in a straight line', () => {
    expect(nearestOpenCell(MAZE, 0, 0)).toEqual({ column: 1, row: 1 });
    expect(nearestOpenCell(MAZE, 6, 0)).toEqual({ column: 5, row: 1 });
    expect(nearestOpenCell(MAZE, 6, 4)).toEqual({ column: 5, row: 2 });
    expect(nearestOpenCell(MAZE, 3, 3)).toEqual({ column: 3, row: 3 });
  });
});
