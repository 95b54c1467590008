// A level as a scene: the walls and floor, a pellet or power orb on each cell that has one, the
// wall lamps, the ghosts in their house and the player's orb carrying the seed's light, seen by a
// third-person camera from behind and above. The maze rules are attached afterwards
// (attachMaze.ts); this file only says what the level looks like.

import type { Vec3 } from '../lighting/model.js';
import type { EntityDescription, GeometryDescription, SceneDescription } from '../scene/description.js';
import { PLAYER_LIGHT } from '../scene/room.js';
import { sphereGeometry } from '../render/geometry.js';
import { createMazeGrid, tileCentreX, tileCentreZ, worldX, worldZ, type MazeGrid } from './grid.js';
import type { Level } from './level.js';
import { mazeChunks } from './geometry.js';

export const PLAYER_HEIGHT = 0.7;
export const PLAYER_RADIUS = 0.25;
export const GHOST_HEIGHT = 0.45;
export const GHOST_RADIUS = 0.34;
const PELLET_HEIGHT = 0.3;
const LAMP_HEIGHT = 0.45;

export const WALL_MATERIAL = { diffuse: [0.5, 0.47, 0.58] as Vec3, specular: [0.1, 0.1, 0.12] as Vec3, shininess: 12 };
/** Polished dark stone: it mirrors the ghosts' glow and the lamps (the presets choose how finely: settings/quality.ts). */
export const FLOOR_REFLECTANCE = 0.3;
const FLOOR_MATERIAL = { diffuse: [0.36, 0.34, 0.4] as Vec3, specular: [0.05, 0.05, 0.06] as Vec3, shininess: 8, reflectance: FLOOR_REFLECTANCE };
export const GHOST_MATERIAL = { diffuse: [0.72, 0.76, 0.82] as Vec3, specular: [0.3, 0.3, 0.35] as Vec3, shininess: 16 };
const PELLET_MATERIAL = { diffuse: [0.95, 0.85, 0.55] as Vec3, specular: [0.6, 0.55, 0.4] as Vec3, shininess: 24 };
const POWER_EMISSION: Vec3 = [0.55, 0.95, 1];
const PLAYER_EMISSION: Vec3 = [0.55, 0.3, 1];
const LAMP_EMISSION: Vec3 = [1, 0.8, 0.5];
export const LAMP_COLOR: Vec3 = [0.9, 0.62, 0.35];
/** A lamp's attenuation: the level's lamp-falloff as the d² term (0.3 unless the header says). */
export const lampAttenuation = (falloff: number): Vec3 => [falloff, 0.25, 1];
export const GHOST_LIGHT_ATTENUATION: Vec3 = [0.25, 0.3, 1];

/** The ghosts' light colours, in house order; more ghosts than colours reuse them. */
export const GHOST_COLORS: readonly Vec3[] = [
  [1, 0.25, 0.2], [1, 0.5, 0.8], [0.2, 0.9, 1], [1, 0.65, 0.2], [0.5, 1, 0.4], [0.8, 0.6, 1], [1, 1, 0.6], [0.6, 0.8, 1],
];

export const FOLLOW_CAMERA = { distance: 4, height: 8, yaw: 0, stiffness: 5 };

/** Pellets are small: a coarse sphere looks the same and costs a tenth of the vertices. */
function pelletGeometry(): GeometryDescription {
  const sphere = sphereGeometry(6, 8);
  return { name: 'pellet', positions: Array.from(sphere.positions), normals: Array.from(sphere.normals), indices: Array.from(sphere.indices) };
}

export function pickupName(column: number, row: number): string {
  return `pickup-${column}-${row}`;
}

export function ghostName(index: number): string {
  return `ghost-${index + 1}`;
}

export function mazeScene(level: Level, grid: MazeGrid = createMazeGrid(level)): SceneDescription {
  const at = (column: number, row: number, height: number): Vec3 => [worldX(grid, tileCentreX(grid, column)), height, worldZ(grid, tileCentreZ(grid, row))];
  const pellet = pelletGeometry();
  const entities: EntityDescription[] = [
    ...mazeChunks(grid).map(({ name, mesh, position }): EntityDescription => ({
      name, mesh, position, material: name.startsWith('maze-walls') ? WALL_MATERIAL : FLOOR_MATERIAL,
    })),
  ];
  level.tiles.forEach((tile, index) => {
    const column = index % level.width;
    const row = (index - column) / level.width;
    if (tile === 'pellet') {
      entities.push({ name: pickupName(column, row), mesh: pellet, position: at(column, row, PELLET_HEIGHT), scale: 0.09, material: PELLET_MATERIAL });
    } else if (tile === 'power') {
      entities.push({ name: pickupName(column, row), mesh: 'sphere', position: at(column, row, PELLET_HEIGHT + 0.05), scale: 0.2, emissive: POWER_EMISSION });
    }
  });
  const lampLight = { color: LAMP_COLOR, attenuation: lampAttenuation(level.settings.lampFalloff) };
  level.lamps.forEach(({ cell, facing }, index) => {
    // On the wall's face toward the open cell, a little out from it, so it lights the corridor.
    const wall = at(cell.column, cell.row, LAMP_HEIGHT);
    const open = at(facing.column, facing.row, LAMP_HEIGHT);
    const reach = 0.5 + 0.08;
    const position: Vec3 = [wall[0] + (open[0] - wall[0]) * reach, LAMP_HEIGHT, wall[2] + (open[2] - wall[2]) * reach];
    entities.push({ name: `lamp-${index + 1}`, mesh: 'sphere', position, scale: 0.08, emissive: LAMP_EMISSION, light: lampLight });
  });
  level.ghostStarts.forEach((cell, index) => {
    entities.push({
      name: ghostName(index),
      mesh: 'sphere',
      position: at(cell.column, cell.row, GHOST_HEIGHT),
      scale: GHOST_RADIUS,
      material: GHOST_MATERIAL,
      light: { color: GHOST_COLORS[index % GHOST_COLORS.length]!, attenuation: GHOST_LIGHT_ATTENUATION, enabled: false },
      ghost: true,
    });
  });
  const start = at(level.playerStart.column, level.playerStart.row, PLAYER_HEIGHT);
  entities.push({ name: 'player', mesh: 'sphere', position: start, scale: PLAYER_RADIUS, emissive: PLAYER_EMISSION, light: PLAYER_LIGHT });
  return {
    globalAmbient: [0.025, 0.025, 0.035],
    clearColor: [0.005, 0.004, 0.01],
    camera: {
      position: [start[0], start[1] + FOLLOW_CAMERA.height, start[2] + FOLLOW_CAMERA.distance],
      lookAt: start,
      fovY: 55,
      far: 100,
      follow: { target: 'player', ...FOLLOW_CAMERA },
    },
    ghostFlicker: { budget: level.settings.ghostLights, minInterval: 0.08, maxInterval: 0.45 },
    entities,
  };
}
