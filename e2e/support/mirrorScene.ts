// The scene the reflection checks and the reflection benchmark share: a mirror floor under a crate
// standing on it, a block floating above, a box sunk halfway through it, a pearl resting on it, a
// glowing bead and a lamp. Lit objects are boxes: a sphere's mesh (and its coarser levels) shades
// up to 5/255 off the exact sphere with no mirror at all, which bench/results/speed-accuracy.md
// measures apart.

import type { Vec3 } from '../../src/lighting/model';
import type { SceneDescription } from '../../src/scene/description';

export const GLOW: Vec3 = [0.2, 1, 0.45];
export const GLOW_CENTRE: Vec3 = [-0.2, 0.75, 0.2];

const CAMERA: SceneDescription['camera'] = { position: [0.3, 1.7, 4.2], lookAt: [0, 0.3, 0], fovY: 55, near: 0.05, far: 100 };

export function mirrorScene(reflectance = 0.5, camera: SceneDescription['camera'] = CAMERA): SceneDescription {

  return {
    globalAmbient: [0.04, 0.04, 0.05],
    clearColor: [0.02, 0.02, 0.04],
    camera,
    entities: [
      { name: 'floor', mesh: 'plane', scale: [6, 1, 6], position: [0, 0, 0], material: { diffuse: [0.32, 0.3, 0.36], specular: [0.2, 0.2, 0.2], shininess: 16, reflectance } },
      { name: 'crate', mesh: 'box', position: [-1.1, 0.5, -0.4], rotation: [0, 25, 0], material: { diffuse: [0.7, 0.4, 0.2], specular: [0.3, 0.3, 0.3], shininess: 8 } },
      { name: 'block', mesh: 'box', scale: [0.5, 0.35, 0.7], position: [1.0, 0.9, -0.5], rotation: [10, -30, 5], material: { diffuse: [0.2, 0.5, 0.8], specular: [0.6, 0.6, 0.6], shininess: 24 } },
      // Touching the mirror: resting on it at one point.
      { name: 'pearl', mesh: 'sphere', scale: 0.1, position: [0.9, 0.1, 0.6], emissive: [1, 0.35, 0.6] },
      // Through the mirror: its lower half must not show in the reflection.
      { name: 'sunk', mesh: 'box', scale: 0.6, position: [0.35, 0, 0.9], rotation: [0, 40, 0], material: { diffuse: [0.85, 0.8, 0.25], specular: [0.1, 0.1, 0.1], shininess: 4 } },
      { name: 'glow', mesh: 'sphere', scale: 0.12, position: GLOW_CENTRE, emissive: GLOW },
      { name: 'lamp', mesh: 'sphere', scale: 0.07, position: [0.4, 1.5, 0.7], emissive: [1, 0.9, 0.7], light: { color: [1, 0.9, 0.7], attenuation: [0.15, 0.05, 1] } },
      { name: 'sky', position: [-20, 30, 12], light: { color: [0.25, 0.25, 0.35] } },
    ],
  };
}
