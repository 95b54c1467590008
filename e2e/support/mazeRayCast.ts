// The maze as exact ray-cast shapes. The maze's walls and floor are custom chunk meshes (one per
// block of CHUNK_TILES × CHUNK_TILES tiles, src/maze/geometry.ts), which rayCastSceneFromDescription
// refuses; every face of them is a face of a unit tile, so each wall tile is cast as a box and each
// open tile as a plane, labelled with its chunk's entity id and drawn with its chunk's material
// (reflectance included). Pellets are a coarse 6×8 sphere mesh on the GPU; here they are exact
// spheres, so their ids are returned apart for a comparison to leave out or report on its own.
// Pure functions, no Playwright or DOM import, like rayCastReference.ts.

import type { EntityDescription, SceneDescription } from '../../src/scene/description';
import { isOpen, tileCentreX, tileCentreZ, TILE_SIZE, worldX, worldZ, type MazeGrid } from '../../src/maze/grid';
import { CHUNK_TILES, WALL_HEIGHT } from '../../src/maze/geometry';
import { materialOfDescription, rayCastSceneFromDescription, type FromDescriptionOptions, type RayCastScene, type RayCastShape } from './rayCastReference';

/** The mesh name mazeScene gives its pellets (src/maze/scene.ts). */
export const PELLET_MESH = 'pellet';

export interface MazeRayCastScene extends RayCastScene {
  /** The pellets' entity ids: exact spheres here, 6×8 facets on the GPU, so off by up to a few pixels at their rims. */
  pelletEntities: ReadonlySet<number>;
}

const CHUNK_NAME = /^maze-(walls|floor)-(\d+)-(\d+)$/;

/** The chunk entity's name for the tile at (column, row), as mazeChunks names its block. */
function chunkNameOf(open: boolean, column: number, row: number): string {
  return `maze-${open ? 'floor' : 'walls'}-${Math.floor(column / CHUNK_TILES)}-${Math.floor(row / CHUNK_TILES)}`;
}

/**
 * The ray-cast scene of a maze description (mazeScene(level, grid)): every wall tile a box
 * TILE_SIZE × WALL_HEIGHT × TILE_SIZE standing on y = 0, every open tile a plane of side TILE_SIZE
 * at y = 0, each with its chunk's entity id and material; pellets as spheres; everything else as
 * rayCastSceneFromDescription builds it. `grid` must be the one the description was laid out with
 * (createMazeGrid(level) unless an origin was given): a chunk the grid does not put where the
 * description does is refused. Entity ids are those of `options.entityIds` by name, else each
 * entity's index in the description. Like rayCastSceneFromDescription, every shape is shaded by
 * all the scene's lights, not the 8 the renderer selects per object (render/lightSelection.ts).
 */
export function mazeRayCastScene(scene: SceneDescription, grid: MazeGrid, width: number, height: number, options: FromDescriptionOptions = {}): MazeRayCastScene {
  const ids = new Map<string, number>();
  scene.entities.forEach((entity, index) => ids.set(entity.name, options.entityIds?.get(entity.name) ?? index));
  const chunks = new Map<string, EntityDescription>();
  const rest: EntityDescription[] = [];
  const pelletEntities = new Set<number>();
  for (const entity of scene.entities) {
    if (CHUNK_NAME.test(entity.name)) {
      chunks.set(entity.name, entity);
    } else if (typeof entity.mesh === 'object' && entity.mesh.name === PELLET_MESH) {
      pelletEntities.add(ids.get(entity.name)!);
      rest.push({ ...entity, mesh: 'sphere' });
    } else {
      rest.push(entity);
    }
  }
  if (chunks.size === 0) throw new Error('mazeRayCastScene: the description has no maze-walls-… or maze-floor-… entity; is it a maze scene?');

  const shapes: RayCastShape[] = [];
  const used = new Set<string>();
  for (let row = 0; row < grid.height; row++) {
    for (let column = 0; column < grid.width; column++) {
      const open = isOpen(grid, column, row);
      const name = chunkNameOf(open, column, row);
      const chunk = chunks.get(name);
      if (!chunk) throw new Error(`mazeRayCastScene: the ${open ? 'open' : 'wall'} tile (${column}, ${row}) belongs to "${name}", which the description lacks; was it built from this grid?`);
      if (!chunk.material) throw new Error(`mazeRayCastScene: "${name}" has no material`);
      used.add(name);
      const x = worldX(grid, tileCentreX(grid, column));
      const z = worldZ(grid, tileCentreZ(grid, row));
      shapes.push({
        entity: ids.get(name)!,
        name,
        kind: open ? 'plane' : 'box',
        position: open ? [x, 0, z] : [x, WALL_HEIGHT / 2, z],
        rotation: [0, 0, 0, 1],
        scale: open ? [TILE_SIZE, 1, TILE_SIZE] : [TILE_SIZE, WALL_HEIGHT, TILE_SIZE],
        material: materialOfDescription(chunk.material),
      });
    }
  }
  for (const [name, chunk] of chunks) {
    if (!used.has(name)) throw new Error(`mazeRayCastScene: "${name}" holds no tile of this ${grid.width}×${grid.height} grid; was the description built from it?`);
    // Where mazeChunks puts the block: halfway between its first and last tile centres. A grid
    // laid at another origin than the description's would put every tile elsewhere.
    const [, , blockColumn, blockRow] = CHUNK_NAME.exec(name)!;
    const first = [Number(blockColumn) * CHUNK_TILES, Number(blockRow) * CHUNK_TILES];
    const last = [Math.min(first[0]! + CHUNK_TILES, grid.width) - 1, Math.min(first[1]! + CHUNK_TILES, grid.height) - 1];
    const x = worldX(grid, (tileCentreX(grid, first[0]!) + tileCentreX(grid, last[0]!)) / 2);
    const z = worldZ(grid, (tileCentreZ(grid, first[1]!) + tileCentreZ(grid, last[1]!)) / 2);
    if (chunk.position[0] !== x || chunk.position[1] !== 0 || chunk.position[2] !== z) {
      throw new Error(`mazeRayCastScene: "${name}" is at (${chunk.position.join(', ')}) where this grid puts its block at (${x}, 0, ${z}); was the description built from it?`);
    }
  }

  const built = rayCastSceneFromDescription({ ...scene, entities: rest }, width, height, { entityIds: ids });
  return { ...built, shapes: [...shapes, ...built.shapes], pelletEntities };
}
