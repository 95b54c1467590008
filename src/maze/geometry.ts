// The maze's static geometry, built once per level: the walls and the floor tiles of each block of
// CHUNK_TILES × CHUNK_TILES cells as one mesh each, centred on the block. Blocks rather than one mesh
// for the whole maze because each object gets the lights that reach it (render/lightSelection.ts):
// a block is lit by the lamps near it, where one maze-wide floor would have to share eight lights
// among every lamp of the level. A 27×21 maze is 42 blocks, 84 draws at most. Faces between two
// walls are left out (nobody sees them). Every tile face is its own quad, so per-vertex lighting
// still has a vertex at every tile corner to work with. Corners sit on multiples of half a tile,
// exact in float32 relative to the block and in the world, so the blocks rasterise exactly as one
// mesh would.

import type { Vec3 } from '../lighting/model.js';
import type { GeometryDescription } from '../scene/description.js';
import { isOpen, tileCentreX, tileCentreZ, TILE_SIZE, worldX, worldZ, type MazeGrid } from './grid.js';

export const WALL_HEIGHT = 0.6;

/** The side of a block of the maze's geometry, in tiles. */
export const CHUNK_TILES = 4;

export interface MazeChunk {
  /** "maze-walls-2-1" / "maze-floor-2-1": the block's column and row (in blocks). */
  name: string;
  mesh: GeometryDescription;
  /** The block's centre on the ground, in the world: the mesh's origin. */
  position: Vec3;
}

interface MeshBuilder {
  positions: number[];
  normals: number[];
  indices: number[];
}

/** Adds a quad with corners a, b, c, d counter-clockwise seen from the side `normal` points to. */
function addQuad(mesh: MeshBuilder, a: number[], b: number[], c: number[], d: number[], normal: number[]): void {
  const first = mesh.positions.length / 3;
  for (const corner of [a, b, c, d]) {
    mesh.positions.push(...corner);
    mesh.normals.push(...normal);
  }
  mesh.indices.push(first, first + 1, first + 2, first, first + 2, first + 3);
}

interface TileRange {
  firstColumn: number;
  firstRow: number;
  columns: number;
  rows: number;
}

function addWalls(mesh: MeshBuilder, grid: MazeGrid, range: TileRange, origin: Vec3): void {
  const h = TILE_SIZE / 2;
  const top = WALL_HEIGHT;
  const wallAt = (c: number, r: number): boolean => c >= 0 && r >= 0 && c < grid.width && r < grid.height && !isOpen(grid, c, r);
  for (let row = range.firstRow; row < range.firstRow + range.rows; row++) {
    for (let column = range.firstColumn; column < range.firstColumn + range.columns; column++) {
      if (isOpen(grid, column, row)) continue;
      const x = tileCentreX(grid, column) - origin[0];
      const z = tileCentreZ(grid, row) - origin[2];
      addQuad(mesh, [x - h, top, z + h], [x + h, top, z + h], [x + h, top, z - h], [x - h, top, z - h], [0, 1, 0]);
      if (!wallAt(column, row + 1)) addQuad(mesh, [x - h, 0, z + h], [x + h, 0, z + h], [x + h, top, z + h], [x - h, top, z + h], [0, 0, 1]);
      if (!wallAt(column, row - 1)) addQuad(mesh, [x + h, 0, z - h], [x - h, 0, z - h], [x - h, top, z - h], [x + h, top, z - h], [0, 0, -1]);
      if (!wallAt(column + 1, row)) addQuad(mesh, [x + h, 0, z + h], [x + h, 0, z - h], [x + h, top, z - h], [x + h, top, z + h], [1, 0, 0]);
      if (!wallAt(column - 1, row)) addQuad(mesh, [x - h, 0, z - h], [x - h, 0, z + h], [x - h, top, z + h], [x - h, top, z - h], [-1, 0, 0]);
    }
  }
}

function addFloor(mesh: MeshBuilder, grid: MazeGrid, range: TileRange, origin: Vec3): void {
  const h = TILE_SIZE / 2;
  for (let row = range.firstRow; row < range.firstRow + range.rows; row++) {
    for (let column = range.firstColumn; column < range.firstColumn + range.columns; column++) {
      if (!isOpen(grid, column, row)) continue;
      const x = tileCentreX(grid, column) - origin[0];
      const z = tileCentreZ(grid, row) - origin[2];
      addQuad(mesh, [x - h, 0, z + h], [x + h, 0, z + h], [x + h, 0, z - h], [x - h, 0, z - h], [0, 1, 0]);
    }
  }
}

/** The maze's walls and floor, block by block; blocks with nothing of one kind have no mesh of it. */
export function mazeChunks(grid: MazeGrid): MazeChunk[] {
  const chunks: MazeChunk[] = [];
  for (const [kind, add] of [['walls', addWalls], ['floor', addFloor]] as const) {
    for (let blockRow = 0; blockRow * CHUNK_TILES < grid.height; blockRow++) {
      for (let blockColumn = 0; blockColumn * CHUNK_TILES < grid.width; blockColumn++) {
        const range: TileRange = {
          firstColumn: blockColumn * CHUNK_TILES,
          firstRow: blockRow * CHUNK_TILES,
          columns: Math.min(CHUNK_TILES, grid.width - blockColumn * CHUNK_TILES),
          rows: Math.min(CHUNK_TILES, grid.height - blockRow * CHUNK_TILES),
        };
        // The block's centre: halfway between its first and last tile centres.
        const origin: Vec3 = [
          (tileCentreX(grid, range.firstColumn) + tileCentreX(grid, range.firstColumn + range.columns - 1)) / 2,
          0,
          (tileCentreZ(grid, range.firstRow) + tileCentreZ(grid, range.firstRow + range.rows - 1)) / 2,
        ];
        const mesh: MeshBuilder = { positions: [], normals: [], indices: [] };
        add(mesh, grid, range, origin);
        if (mesh.indices.length === 0) continue;
        const name = `maze-${kind}-${blockColumn}-${blockRow}`;
        chunks.push({ name, mesh: { name, ...mesh }, position: [worldX(grid, origin[0]), 0, worldZ(grid, origin[2])] });
      }
    }
  }
  return chunks;
}
