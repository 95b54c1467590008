// The Babylon.js page's mirror floor: a StandardMaterial floor whose reflectionTexture is a
// MirrorTexture of the objects, level r, its lit colours scaled by (1 − r) because Babylon adds the
// reflection (bench/scenes/mirrorFloor.ts).

import { Color3, MirrorTexture, Plane, StandardMaterial, type AbstractMesh, type Mesh, type Scene } from '@babylonjs/core';
import { babylonMaterial } from '../scenes/babylonMapping';
import { litShareOf, type BenchMirrorFloor } from '../scenes/mirrorFloor';

export interface BabylonMirrorFloor {
  mesh: Mesh;
  mirror: MirrorTexture;
}

/**
 * `plane` is Ghostlight's unit plane as a Babylon mesh; `prepare` gives the floor's material what
 * the page gives every material (the falloff plugin, the light count, the winding, freezing).
 */
export function addBabylonMirrorFloor(
  scene: Scene, plane: Mesh, floor: BenchMirrorFloor, objects: readonly AbstractMesh[], size: { width: number; height: number }, prepare: (material: StandardMaterial) => void,
): BabylonMirrorFloor {
  plane.position.set(...floor.position);
  plane.scaling.set(floor.size[0], 1, floor.size[1]);
  const values = babylonMaterial(floor.material);
  const k = litShareOf(floor);
  const scaled = (value: readonly number[]): Color3 => new Color3(value[0]! * k, value[1]! * k, value[2]! * k);
  const material = new StandardMaterial('mirror-floor', scene);
  material.diffuseColor = scaled(values.diffuse);
  material.specularColor = scaled(values.specular);
  material.ambientColor = scaled(values.ambient);
  material.specularPower = values.specularPower;

  // The canvas's size, bytes (clamped as Ghostlight's RGBA8 picture), bilinear, no mipmaps.
  const mirror = new MirrorTexture('mirror-floor', { width: size.width, height: size.height }, scene, false);
  // a·x + b·y + c·z + d = 0 with (0, −1, 0, h): the plane y = h, Babylon clipping what lies below it.
  mirror.mirrorPlane = new Plane(0, -1, 0, floor.position[1]);
  mirror.renderList = [...objects];
  mirror.level = floor.reflectance;
  material.reflectionTexture = mirror;
  prepare(material);
  plane.material = material;
  return { mesh: plane, mirror };
}
