// The maze's static geometry, built once per level: all walls as one mesh and all floor tiles as
// another, so the maze costs two draws however many tiles it has. Faces between two walls are
// left out (nobody sees them). Every tile face is its own quad, so per-vertex lighting still has
// a vertex at every tile corner to work with.

import type { GeometryDescription } from '../scene/description';
import { isOpen, tileCentreX, tileCentreZ, TILE_SIZE, type MazeGrid } from './grid';

export const WALL_HEIGHT = 0.6;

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

export function wallGeometry(grid: MazeGrid): GeometryDescription {
  const mesh: MeshBuilder = { positions: [], normals: [], indices: [] };
  const h = TILE_SIZE / 2;
  const top = WALL_HEIGHT;
  for (let row = 0; row < grid.height; row++) {
    for (let column = 0; column < grid.width; column++) {
      if (isOpen(grid, column, row)) continue;
      const x = tileCentreX(grid, column);
      const z = tileCentreZ(grid, row);
      const wallAt = (c: number, r: number): boolean => c >= 0 && r >= 0 && c < grid.width && r < grid.height && !isOpen(grid, c, r);
      addQuad(mesh, [x - h, top, z + h], [x + h, top, z + h], [x + h, top, z - h], [x - h, top, z - h], [0, 1, 0]);
      if (!wallAt(column, row + 1)) addQuad(mesh, [x - h, 0, z + h], [x + h, 0, z + h], [x + h, top, z + h], [x - h, top, z + h], [0, 0, 1]);
      if (!wallAt(column, row - 1)) addQuad(mesh, [x + h, 0, z - h], [x - h, 0, z - h], [x - h, top, z - h], [x + h, top, z - h], [0, 0, -1]);
      if (!wallAt(column + 1, row)) addQuad(mesh, [x + h, 0, z + h], [x + h, 0, z - h], [x + h, top, z - h], [x + h, top, z + h], [1, 0, 0]);
      if (!wallAt(column - 1, row)) addQuad(mesh, [x - h, 0, z - h], [x - h, 0, z + h], [x - h, top, z + h], [x - h, top, z - h], [-1, 0, 0]);
    }
  }
  return { name: 'maze-walls', ...mesh };
}

export function floorGeometry(grid: MazeGrid): GeometryDescription {
  const mesh: MeshBuilder = { positions: [], normals: [], indices: [] };
  const h = TILE_SIZE / 2;
  for (let row = 0; row < grid.height; row++) {
    for (let column = 0; column < grid.width; column++) {
      if (!isOpen(grid, column, row)) continue;
      const x = tileCentreX(grid, column);
      const z = tileCentreZ(grid, row);
      addQuad(mesh, [x - h, 0, z + h], [x + h, 0, z + h], [x + h, 0, z - h], [x - h, 0, z - h], [0, 1, 0]);
    }
  }
  return { name: 'maze-floor', ...mesh };
}
