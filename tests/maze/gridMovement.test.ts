// Checks src/maze/gridSteps.ts: buffered turns taken exactly at junctions, stops on centres, reversal, the centres reported, and (fast-check) that no sequence of moves leaves the corridors' centre lines or travels further than asked.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  columnAt, createMazeGrid, Direction, isOpen, rowAt, tileCentreX, tileCentreZ, type MazeGrid,
} from '../../src/maze/grid';
import { advanceMover, placeMover, type MoverState } from '../../src/maze/gridSteps';
import type { Tile } from '../../src/maze/level';
import { bundledLevels, gridOf } from './mazeWorld';

// Width 7, height 5: x = column - 3, z = row - 2. A ring with a spur down the middle (column 3)
// joining the two long corridors; (3,1) and (3,3) are T junctions.
const RING = gridOf([
  '#######',
  '#.....#',
  '#.#.#.#',
  '#.....#',
  '#######',
]);

function moverAt(grid: MazeGrid, column: number, row: number, wanted: Direction = Direction.None): MoverState {
  const mover: MoverState = { x: 0, z: 0, column: 0, row: 0, direction: Direction.None, wanted: Direction.None };
  placeMover(grid, mover, column, row);
  mover.wanted = wanted;
  return mover;
}

const EXACT = 12;

describe('advanceMover', () => {
  it('starts a standing mover in its wanted direction', () => {
    const mover = moverAt(RING, 1, 1, Direction.East);
    advanceMover(RING, mover, 0.25);
    expect(mover.x).toBeCloseTo(-1.75, EXACT);
    expect(mover.z).toBe(-1);
    expect([mover.column, mover.row, mover.direction]).toEqual([2, 1, Direction.East]);
  });

  it('takes a turn asked for early exactly at the junction, losing no distance', () => {
    const mover = moverAt(RING, 1, 1, Direction.East);
    advanceMover(RING, mover, 1.5); // halfway between (2,1) and (3,1): x = -0.5
    mover.wanted = Direction.South;
    advanceMover(RING, mover, 1); // 0.5 on to (3,1), then 0.5 south
    expect(mover.x).toBe(0);
    expect(mover.z).toBeCloseTo(-0.5, EXACT);
    expect([mover.column, mover.row, mover.direction]).toEqual([3, 2, Direction.South]);
  });

  it('keeps a turn into a wall buffered and takes it at the next junction where it is open', () => {
    const mover = moverAt(RING, 1, 1, Direction.South);
    mover.wanted = Direction.East;
    advanceMover(RING, mover, 0.5); // x = -1.5, heading for (2,1)
    mover.wanted = Direction.South; // (2,2) is wall
    advanceMover(RING, mover, 0.7); // past (2,1): still east, the turn still wanted
    expect(mover.x).toBeCloseTo(-0.8, EXACT);
    expect(mover.z).toBe(-1);
    expect([mover.column, mover.direction, mover.wanted]).toEqual([3, Direction.East, Direction.South]);
    advanceMover(RING, mover, 1.0); // 0.8 to (3,1), turn, 0.2 south
    expect(mover.x).toBe(0);
    expect(mover.z).toBeCloseTo(-0.8, EXACT);
    expect([mover.column, mover.row, mover.direction]).toEqual([3, 2, Direction.South]);
  });

  it('stops in front of a wall exactly on the cell centre', () => {
    const mover = moverAt(RING, 1, 1, Direction.East);
    advanceMover(RING, mover, 0.3);
    advanceMover(RING, mover, 10);
    expect(mover.x).toBe(2);
    expect(mover.z).toBe(-1);
    expect([mover.column, mover.row, mover.direction]).toEqual([5, 1, Direction.None]);
    // Still wanting east, it stays put.
    advanceMover(RING, mover, 1);
    expect([mover.x, mover.z, mover.direction]).toEqual([2, -1, Direction.None]);
  });

  it('stops at a T junction whose way ahead is a wall when no open way is wanted', () => {
    const mover = moverAt(RING, 3, 1, Direction.South);
    advanceMover(RING, mover, 0.5);
    advanceMover(RING, mover, 5); // (3,2), (3,3); (3,4) is wall, east and west are open but not wanted
    expect(mover.x).toBe(0);
    expect(mover.z).toBe(1);
    expect([mover.column, mover.row, mover.direction]).toEqual([3, 3, Direction.None]);
  });

  it('reverses between centres at once', () => {
    const mover = moverAt(RING, 1, 1, Direction.East);
    advanceMover(RING, mover, 1.5); // x = -0.5, heading for (3,1)
    mover.wanted = Direction.West;
    advanceMover(RING, mover, 0.2);
    expect(mover.x).toBeCloseTo(-0.7, EXACT);
    expect([mover.column, mover.row, mover.direction]).toEqual([2, 1, Direction.West]);
    // Reversing with no distance to go turns it round on the spot.
    mover.wanted = Direction.East;
    advanceMover(RING, mover, 0);
    expect(mover.x).toBeCloseTo(-0.7, EXACT);
    expect([mover.column, mover.direction]).toEqual([3, Direction.East]);
  });

  it('reports every centre crossed, in order, however far one call goes', () => {
    const seen: string[] = [];
    const mover = moverAt(RING, 1, 1, Direction.East);
    advanceMover(RING, mover, 3.5, (c, r) => seen.push(`${c},${r}`));
    expect(seen).toEqual(['2,1', '3,1', '4,1']);
    expect(mover.x).toBeCloseTo(1.5, EXACT);

    seen.length = 0;
    const turning = moverAt(RING, 1, 1, Direction.East);
    advanceMover(RING, turning, 0.5);
    turning.wanted = Direction.South;
    // 0.5 to (2,1), 1 to (3,1) and the turn, 1 to (3,2), 1 to (3,3), then the wall: 3.5 of 6 used.
    advanceMover(RING, turning, 6, (c, r) => seen.push(`${c},${r}`));
    expect(seen).toEqual(['2,1', '3,1', '3,2', '3,3']);
    expect([turning.x, turning.z, turning.direction]).toEqual([0, 1, Direction.None]);
  });

  it('does not report the centre it starts on, and reports a centre reached exactly once', () => {
    const seen: string[] = [];
    const mover = moverAt(RING, 1, 1, Direction.East);
    advanceMover(RING, mover, 1, (c, r) => seen.push(`${c},${r}`));
    advanceMover(RING, mover, 0.5, (c, r) => seen.push(`${c},${r}`));
    expect(seen).toEqual(['2,1']);
    expect(mover.x).toBeCloseTo(-0.5, EXACT);
  });
});

// Property: random mazes and the bundled levels, random wanted turns and distances.

function gridFromBits(width: number, height: number, bits: readonly boolean[]): MazeGrid {
  const tiles: Tile[] = bits.slice(0, width * height).map((open) => (open ? 'empty' : 'wall'));
  return createMazeGrid({ width, height, tiles });
}

const randomMaze = fc.record({ width: fc.integer({ min: 3, max: 9 }), height: fc.integer({ min: 3, max: 9 }) }).chain(({ width, height }) =>
  fc.array(fc.boolean(), { minLength: width * height, maxLength: width * height }).map((bits) => gridFromBits(width, height, bits)));

const levelGrids = bundledLevels().map((level) => createMazeGrid(level));
const anyGrid = fc.oneof(randomMaze, fc.constantFrom(...levelGrids)).filter((grid) => grid.walkable.includes(1));

const moves = fc.array(
  fc.record({ wanted: fc.constantFrom<Direction>(0, 1, 2, 3, 4), distance: fc.oneof(fc.double({ min: 0, max: 3, noNaN: true }), fc.constantFrom(0, 0.5, 1, 2, 3)) }),
  { minLength: 1, maxLength: 40 },
);

const NEAR = 1e-9;

function onLineCentre(value: number, centre: number): boolean {
  return Math.abs(value - centre) <= NEAR;
}

describe('advanceMover, any maze and any input', () => {
  it('stays on open corridors\' centre lines and never goes further than asked', () => {
    fc.assert(fc.property(anyGrid, fc.nat(), moves, (grid, startPick, sequence) => {
      const open: number[] = [];
      grid.walkable.forEach((w, i) => { if (w === 1) open.push(i); });
      const start = open[startPick % open.length]!;
      const mover = moverAt(grid, start % grid.width, Math.floor(start / grid.width));
      for (const { wanted, distance } of sequence) {
        mover.wanted = wanted;
        const points: Array<[number, number]> = [[mover.x, mover.z]];
        advanceMover(grid, mover, distance, (c, r) => points.push([tileCentreX(grid, c), tileCentreZ(grid, r)]));
        points.push([mover.x, mover.z]);

        // Its path is start, every centre reported, end: straight legs along the axes.
        let travelled = 0;
        for (let i = 1; i < points.length; i++) {
          const [ax, az] = points[i - 1]!;
          const [bx, bz] = points[i]!;
          expect(Math.abs(ax - bx) <= NEAR || Math.abs(az - bz) <= NEAR).toBe(true);
          travelled += Math.abs(ax - bx) + Math.abs(az - bz);
        }
        expect(travelled).toBeLessThanOrEqual(distance + 1e-6);
        // Only a wall ahead stops it short.
        if (mover.direction !== Direction.None) expect(travelled).toBeCloseTo(distance, 6);

        const column = columnAt(grid, mover.x);
        const row = rowAt(grid, mover.z);
        const onX = onLineCentre(mover.x, tileCentreX(grid, column));
        const onZ = onLineCentre(mover.z, tileCentreZ(grid, row));
        expect(onX || onZ).toBe(true);
        expect(isOpen(grid, column, row)).toBe(true);
        // Between two centres, both cells of the leg are open: it is never partly inside a wall.
        const low = { column: Math.floor(mover.x - tileCentreX(grid, 0) + NEAR), row: Math.floor(mover.z - tileCentreZ(grid, 0) + NEAR) };
        expect(isOpen(grid, low.column, low.row)).toBe(true);
        if (!onX) expect(isOpen(grid, low.column + 1, low.row)).toBe(true);
        if (!onZ) expect(isOpen(grid, low.column, low.row + 1)).toBe(true);
        // The cell it heads for is open and next to (or the same as) the one it is in.
        expect(isOpen(grid, mover.column, mover.row)).toBe(true);
        expect(Math.abs(mover.column - column) + Math.abs(mover.row - row)).toBeLessThanOrEqual(1);
        if (mover.direction === Direction.None) expect([mover.x, mover.z]).toEqual([tileCentreX(grid, mover.column), tileCentreZ(grid, mover.row)]);
      }
    }), { numRuns: 300 });
  });
});
