// The PlayCanvas page's mirror floor: a second camera mirrored in the floor renders the world layer
// into an sRGB8 texture of the canvas's size, which the floor's StandardMaterial reflects as its
// planarReflectionMap; the floor sits in a layer of its own, which only the main camera draws
// (bench/scenes/mirrorFloor.ts says why each setting).

import * as pc from 'playcanvas/build/playcanvas.mjs';
import { playcanvasMaterial } from '../scenes/playcanvasMapping';
import { litShareOf, type BenchMirrorFloor } from '../scenes/mirrorFloor';

export interface PlaycanvasMirrorFloor {
  /** Mirrors the reflection camera in the floor and hands the floor its view-projection: before every frame. */
  update(): void;
  destroy(): void;
}

export function addPlaycanvasMirrorFloor(
  app: pc.Application, device: pc.GraphicsDevice, plane: pc.Mesh, floor: BenchMirrorFloor, camera: pc.Entity, lights: readonly pc.Entity[],
  size: { width: number; height: number }, clearColor: pc.Color,
): PlaycanvasMirrorFloor {
  // The floor's own layer, right after the world's opaque part, so the reflection camera can leave it out.
  const layers = app.scene.layers;
  const world = layers.getLayerById(pc.LAYERID_WORLD)!;
  const floorLayer = new pc.Layer({ name: 'Mirror floor' });
  layers.insert(floorLayer, layers.getOpaqueIndex(world) + 1);
  camera.camera!.layers = [...camera.camera!.layers, floorLayer.id];
  // A light lights only the layers it lists: without this the floor would get the ambient alone.
  for (const light of lights) light.light!.layers = [...light.light!.layers, floorLayer.id];

  // SRGBA8, as PlayCanvas's PlanarRenderer makes it: the camera writes linear values, the hardware
  // stores them sRGB-encoded and decodes them when sampled. An RGBA8 texture would be decoded as
  // sRGB by the floor's shader (Texture.encoding), darkening the reflection.
  const texture = new pc.Texture(device, {
    name: 'mirror-floor', width: size.width, height: size.height, format: pc.PIXELFORMAT_SRGBA8, mipmaps: false,
    minFilter: pc.FILTER_LINEAR, magFilter: pc.FILTER_LINEAR, addressU: pc.ADDRESS_CLAMP_TO_EDGE, addressV: pc.ADDRESS_CLAMP_TO_EDGE,
  });
  const target = new pc.RenderTarget({ colorBuffer: texture, depth: true });
  const main = camera.camera!;
  const reflection = new pc.Entity('mirror-floor-camera');
  reflection.addComponent('camera', {
    layers: [pc.LAYERID_WORLD], priority: main.priority - 1, renderTarget: target, clearColor,
    fov: main.fov, nearClip: main.nearClip, farClip: main.farClip, aspectRatioMode: pc.ASPECT_MANUAL, aspectRatio: size.width / size.height,
    gammaCorrection: pc.GAMMA_NONE, toneMapping: pc.TONEMAP_LINEAR,
  });
  app.root.addChild(reflection);

  // Lit colours × (1 − r), and reflectivity r / specular', since the reflection is added × specularity × reflectivity.
  const k = litShareOf(floor);
  const scale = (value: readonly number[]): [number, number, number] => [value[0]! * k, value[1]! * k, value[2]! * k];
  const values = playcanvasMaterial({ diffuse: scale(floor.material.diffuse), specular: scale(floor.material.specular), shininess: floor.material.shininess });
  const linearSpecular = (floor.material.specular[0] * k * 8) / (floor.material.shininess + 2);
  if (!floor.material.specular.every((channel) => channel === floor.material.specular[0]) || !(linearSpecular > 0)) {
    throw new RangeError('PlayCanvas mirror floor: the reflection is scaled by the specular colour, so the floor needs a grey specular above 0');
  }
  const material = new pc.StandardMaterial();
  material.useMetalness = false;
  material.diffuse = new pc.Color(...values.diffuse);
  material.specular = new pc.Color(...values.specular);
  material.ambient = new pc.Color(...values.ambient);
  material.gloss = values.gloss;
  material.fresnelModel = pc.FRESNEL_NONE;
  material.reflectivity = floor.reflectance / linearSpecular;
  material.planarReflectionMap = texture;
  material.update();

  const entity = new pc.Entity('mirror-floor');
  entity.addComponent('render', { meshInstances: [new pc.MeshInstance(plane, material)], layers: [floorLayer.id] });
  entity.setLocalPosition(...floor.position);
  entity.setLocalScale(floor.size[0], 1, floor.size[1]);
  app.root.addChild(entity);

  const h = floor.position[1];
  const mirrored = new pc.Vec3();
  const target3 = new pc.Vec3();
  const view = new pc.Mat4();
  const viewProjection = new pc.Mat4();
  return {
    update() {
      // The camera mirrored in y = h, looking at the mirrored point ahead of it (its up is +y, so the
      // picture is the mirror image upright: the floor samples it by projection, not by pixel).
      const position = camera.getPosition();
      mirrored.set(position.x, 2 * h - position.y, position.z);
      target3.copy(position).add(camera.forward);
      target3.y = 2 * h - target3.y;
      reflection.setPosition(mirrored);
      reflection.lookAt(target3);
      // The view from the transform just set: the camera's own viewMatrix is refreshed only as the frame starts.
      view.copy(reflection.getWorldTransform()).invert();
      viewProjection.mul2(reflection.camera!.projectionMatrix, view);
      material.planarReflectionMatrix = viewProjection;
      material.update();
    },
    destroy() {
      target.destroy();
      texture.destroy();
    },
  };
}
