// The first lit scene: a dark room with a floor, walls, boxes and spheres of several materials,
// the player's orb carrying the seed's light, a corner lamp, and four ghosts whose lights flicker.

import type { EntityDescription, SceneDescription } from './description.js';
import type { Vec3 } from '../lighting/model.js';

/** The seed's player light. */
export const PLAYER_LIGHT = { color: [0.6, 0.3, 1.2] as Vec3, attenuation: [0.1, 0.0, 1.0] as Vec3 };

const STONE = { diffuse: [0.5, 0.5, 0.55] as Vec3, specular: [0.08, 0.08, 0.08] as Vec3, shininess: 8 };
const PLASTER = { diffuse: [0.62, 0.58, 0.52] as Vec3, specular: [0.04, 0.04, 0.04] as Vec3, shininess: 4 };
const GHOST_SKIN = { diffuse: [0.72, 0.76, 0.82] as Vec3, specular: [0.3, 0.3, 0.35] as Vec3, shininess: 16 };

const ROOM_HALF = 6;
const WALL_HEIGHT = 3;
const WALL_THICKNESS = 0.4;

function wall(name: string, position: Vec3, scale: Vec3): EntityDescription {
  return { name, mesh: 'box', position, scale, material: PLASTER, solid: true };
}

function ghost(name: string, position: Vec3, velocity: Vec3, color: Vec3): EntityDescription {
  return {
    name,
    mesh: 'sphere',
    position,
    scale: 0.35,
    material: GHOST_SKIN,
    light: { color, attenuation: [0.25, 0.3, 1], enabled: false },
    velocity,
    collider: { radius: 0.35, bounce: true },
    ghost: true,
  };
}

export function roomScene(): SceneDescription {
  const edge = ROOM_HALF + WALL_THICKNESS / 2;
  const span = 2 * ROOM_HALF + 2 * WALL_THICKNESS;
  return {
    globalAmbient: [0.04, 0.04, 0.05],
    clearColor: [0.01, 0.01, 0.02],
    camera: {
      position: [0, 5.1, 5],
      lookAt: [0, 0.6, 0.5],
      fovY: 60,
      follow: { target: 'player', distance: 4.5, height: 4.5, yaw: 0, stiffness: 4 },
    },
    ghostFlicker: { budget: 2, minInterval: 0.08, maxInterval: 0.45 },
    entities: [
      { name: 'floor', mesh: 'plane', position: [0, 0, 0], scale: [2 * ROOM_HALF, 1, 2 * ROOM_HALF], material: STONE },
      wall('wall-north', [0, WALL_HEIGHT / 2, -edge], [span, WALL_HEIGHT, WALL_THICKNESS]),
      wall('wall-south', [0, WALL_HEIGHT / 2, edge], [span, WALL_HEIGHT, WALL_THICKNESS]),
      wall('wall-west', [-edge, WALL_HEIGHT / 2, 0], [WALL_THICKNESS, WALL_HEIGHT, span]),
      wall('wall-east', [edge, WALL_HEIGHT / 2, 0], [WALL_THICKNESS, WALL_HEIGHT, span]),
      {
        name: 'crate-lacquer', mesh: 'box', position: [-2.5, 0.5, -1.5], rotation: [0, 20, 0], solid: true,
        material: { diffuse: [0.8, 0.15, 0.1], specular: [0.6, 0.6, 0.6], shininess: 64 },
      },
      {
        name: 'crate-wood', mesh: 'box', position: [2.8, 0.75, -2.5], scale: 1.5, solid: true,
        material: { diffuse: [0.55, 0.36, 0.2], specular: [0.05, 0.04, 0.03], shininess: 6 },
      },
      {
        name: 'pillar', mesh: 'box', position: [0, 1.25, -3.5], scale: [0.8, 2.5, 0.8], solid: true,
        material: { diffuse: [0.3, 0.38, 0.6], specular: [0.25, 0.25, 0.3], shininess: 24 },
      },
      {
        name: 'block-teal', mesh: 'box', position: [3, 0.4, 2.5], scale: [1.6, 0.8, 1], solid: true,
        material: { diffuse: [0.15, 0.55, 0.5], specular: [0.3, 0.3, 0.3], shininess: 32 },
      },
      {
        name: 'sphere-metal', mesh: 'sphere', position: [-3, 0.7, 2.2], scale: 0.7, solid: true,
        material: { diffuse: [0.3, 0.3, 0.34], specular: [0.9, 0.9, 0.9], shininess: 96 },
      },
      {
        name: 'sphere-moss', mesh: 'sphere', position: [1.6, 0.5, -0.6], scale: 0.5, solid: true,
        material: { diffuse: [0.22, 0.6, 0.25], specular: [0, 0, 0], shininess: 1 },
      },
      {
        name: 'sphere-gold', mesh: 'sphere', position: [-0.9, 0.45, 3.4], scale: 0.45, solid: true,
        material: { diffuse: [0.8, 0.6, 0.2], specular: [1, 0.9, 0.6], shininess: 48 },
      },
      {
        name: 'player', mesh: 'sphere', position: [0, 0.6, 0.5], scale: 0.22,
        emissive: [0.5, 0.25, 1], light: PLAYER_LIGHT,
        collider: { radius: 0.22 }, player: { speed: 3 },
      },
      {
        name: 'lamp', mesh: 'sphere', position: [5.4, 2.2, -5.4], scale: 0.12,
        emissive: [1, 0.75, 0.45], light: { color: [0.6, 0.45, 0.3], attenuation: [0.05, 0.15, 1] },
      },
      ghost('ghost-ember', [-4, 0.8, -4], [1.2, 0, 0.7], [1, 0.25, 0.2]),
      ghost('ghost-rose', [4, 0.8, -4.6], [-0.9, 0, 1.1], [1, 0.5, 0.8]),
      ghost('ghost-frost', [-4.5, 0.8, 4.5], [0.8, 0, -1], [0.2, 0.9, 1]),
      ghost('ghost-amber', [4.6, 0.8, 0.5], [-1.1, 0, -0.6], [1, 0.65, 0.2]),
    ],
  };
}
