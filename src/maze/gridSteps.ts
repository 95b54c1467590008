// Movement along the maze's corridors, for the player and the ghosts alike. A mover always heads
// for the centre of one cell; at each centre it turns into the direction it wants if that way is
// open (a buffered turn: asked for early, taken exactly at the junction, with no distance lost),
// goes on straight otherwise, and stops in front of a wall. Reversing is allowed at any point.
// Because it only ever moves along a corridor's centre line, it cannot clip a corner, get stuck
// on one, or pass through a wall, whatever the speed or time step.

import {
  Direction, isOpenToward, opposite, STEP_COLUMN, STEP_ROW, tileCentreX, tileCentreZ, type MazeGrid,
} from './grid.js';

export interface MoverState {
  /** World position on the xz plane. */
  x: number;
  z: number;
  /** The cell whose centre it is at or heading for. */
  column: number;
  row: number;
  direction: Direction;
  /** The buffered turn: taken at the next centre where it is open. */
  wanted: Direction;
}

/** Closer than this to a centre counts as on it (float rounding of many small steps). */
const ON_CENTRE = 1e-9;

/**
 * Moves `distance` tiles along the corridors. `onCentre` is told every cell whose centre is
 * reached, in order (the player eats what lies there). With `turnBackAnywhere` false, a wanted
 * way straight back is taken only at the next centre, like any other turn: a ghost's wanted
 * way is its choice for the cell it heads for, and at a dead end that choice is "back", which
 * must not turn it round before it gets there.
 */
export function advanceMover(
  grid: MazeGrid, mover: MoverState, distance: number, onCentre?: (column: number, row: number) => void, turnBackAnywhere = true,
): void {
  oneStep.tiles = distance;
  advanceMoverBy(grid, mover, oneStep, onCentre, turnBackAnywhere);
}

/** How far a mover is to go, in tiles, as a field: see advanceMoverBy. */
export interface MoverDistance {
  tiles: number;
}

const oneStep: MoverDistance = { tiles: 0 };

/**
 * advanceMover with the distance passed in an object: the frame loop's way. V8 boxes a fractional
 * number passed to a call it does not inline (a 16-byte heap object each time, and this function
 * is too large to inline), while a number field of a reused object is written in place.
 */
export function advanceMoverBy(
  grid: MazeGrid, mover: MoverState, travel: MoverDistance, onCentre?: (column: number, row: number) => void, turnBackAnywhere = true,
): void {
  const distance = travel.tiles;
  let left = distance;
  // Each pass either reaches a centre or spends all that is left, so a pass count bounded by the
  // cells crossed (plus the turns at them) ends the loop; the bound guards against a bad speed.
  for (let pass = 0; pass < 4 * (distance + 2); pass++) {
    let dx = tileCentreX(grid, mover.column) - mover.x;
    let dz = tileCentreZ(grid, mover.row) - mover.z;
    let toCentre = Math.abs(dx) + Math.abs(dz); // one of the two is zero: movers stay on centre lines
    if (turnBackAnywhere && toCentre > ON_CENTRE && mover.wanted !== Direction.None && mover.wanted === opposite(mover.direction)) {
      // Turning back between centres: the centre behind, where it came from, becomes the goal.
      mover.column -= STEP_COLUMN[mover.direction]!;
      mover.row -= STEP_ROW[mover.direction]!;
      mover.direction = mover.wanted;
      dx = tileCentreX(grid, mover.column) - mover.x;
      dz = tileCentreZ(grid, mover.row) - mover.z;
      toCentre = Math.abs(dx) + Math.abs(dz);
    }
    if (toCentre > ON_CENTRE) {
      if (left <= 0) return;
      const step = Math.min(toCentre, left);
      mover.x += (dx / toCentre) * step;
      mover.z += (dz / toCentre) * step;
      left -= step;
      if (step < toCentre) return;
      onCentre?.(mover.column, mover.row);
    }
    // On a centre: turn if the buffered way is open, stop if the way ahead is not.
    mover.x = tileCentreX(grid, mover.column);
    mover.z = tileCentreZ(grid, mover.row);
    if (mover.wanted !== Direction.None && isOpenToward(grid, mover.column, mover.row, mover.wanted)) {
      mover.direction = mover.wanted;
    }
    if (!isOpenToward(grid, mover.column, mover.row, mover.direction)) {
      mover.direction = Direction.None;
      return;
    }
    if (left <= 0) return;
    mover.column += STEP_COLUMN[mover.direction]!;
    mover.row += STEP_ROW[mover.direction]!;
  }
}

/** Puts a mover on a cell's centre, standing still. */
export function placeMover(grid: MazeGrid, mover: MoverState, column: number, row: number): void {
  mover.x = tileCentreX(grid, column);
  mover.z = tileCentreZ(grid, row);
  mover.column = column;
  mover.row = row;
  mover.direction = Direction.None;
  mover.wanted = Direction.None;
}
