// The PlayCanvas peer of the side-by-side benchmark: the BenchScene drawn by a PlayCanvas
// Application with StandardMaterial (specular workflow) and one omni light per light (the mapping
// and what differs: bench/scenes/playcanvasMapping.ts). Served at /bench/pages/playcanvas.html,
// driven through window.peerBench (bench/pages/peerDriver.ts). Two configurations (`?config=`):
//   forward    clustered lighting off: every material's program has the lights compiled in, so a
//              change in how many shine rebuilds programs (as three.js's does).
//   clustered  clustered lighting on (PlayCanvas 2's default), shadows, cookies and area lights
//              off: the lights live in a texture and no program depends on their number.
// Both as a PlayCanvas user leaves them apart from what the comparison needs: linear output
// (GAMMA_NONE, TONEMAP_LINEAR), no antialiasing, pixel ratio 1. A frame is app.tick(), the
// engine's own frame (update, then render), with the browser's frame loop taken away so that only
// the benchmark draws.
//
// The release build, not `playcanvas`: under the dev server's "development" export condition that
// name resolves to the debug build, whose asserts would be timed.

import * as pc from 'playcanvas/build/playcanvas.mjs';
import { boxGeometry, planeGeometry, sphereGeometry, type Geometry } from '../../src/render/geometry';
import type { BenchScene, Vec3 } from '../scenes/benchScene';
import { playcanvasAmbient, playcanvasLight, playcanvasMaterial } from '../scenes/playcanvasMapping';
import { exposePeerBench, pageConfig, type EngineScene } from './peerPage';
import { addPlaycanvasMirrorFloor } from './playcanvasMirrorFloor';

const config = pageConfig(['forward', 'clustered'], 'forward');

const colorOf = (value: Vec3): pc.Color => new pc.Color(value[0], value[1], value[2]);

function meshOf(device: pc.GraphicsDevice, geometry: Geometry): pc.Mesh {
  const mesh = new pc.Mesh(device);
  mesh.setPositions(geometry.positions);
  mesh.setNormals(geometry.normals);
  mesh.setIndices(geometry.indices);
  mesh.update(pc.PRIMITIVE_TRIANGLES);
  return mesh;
}

function build(canvas: HTMLCanvasElement, description: BenchScene, size: { width: number; height: number }): EngineScene {
  const app = new pc.Application(canvas, {
    graphicsDeviceOptions: { deviceTypes: ['webgl2'], antialias: false, alpha: false, preserveDrawingBuffer: false, depth: true, stencil: false },
  });
  const device = app.graphicsDevice as pc.WebglGraphicsDevice;
  device.maxPixelRatio = 1;
  app.setCanvasFillMode(pc.FILLMODE_NONE, size.width, size.height);
  app.setCanvasResolution(pc.RESOLUTION_FIXED, size.width, size.height);
  // Only the benchmark draws: the tick must not queue itself on the browser's frame loop.
  app.requestAnimationFrame = () => undefined;

  app.scene.clusteredLightingEnabled = config === 'clustered';
  if (config === 'clustered') {
    const lighting = app.scene.lighting;
    lighting.shadowsEnabled = false;
    lighting.cookiesEnabled = false;
    lighting.areaLightsEnabled = false;
    lighting.maxLightsPerCell = Math.min(255, description.lights.length);
  }
  app.scene.ambientLight = colorOf(playcanvasAmbient(description.globalAmbient));

  const meshes = { box: meshOf(device, boxGeometry()), sphere: meshOf(device, sphereGeometry(16, 24)) };
  const materials = new Map<string, pc.StandardMaterial>();
  for (const [i, object] of description.objects.entries()) {
    const key = JSON.stringify(object.material);
    let material = materials.get(key);
    if (!material) {
      const values = playcanvasMaterial(object.material);
      material = new pc.StandardMaterial();
      material.useMetalness = false;
      material.diffuse = colorOf(values.diffuse);
      material.specular = colorOf(values.specular);
      material.ambient = colorOf(values.ambient);
      material.gloss = values.gloss;
      material.update();
      materials.set(key, material);
    }
    const entity = new pc.Entity(`object-${i}`);
    entity.addComponent('render', { meshInstances: [new pc.MeshInstance(meshes[object.kind], material)] });
    entity.setLocalPosition(...object.position);
    entity.setLocalEulerAngles(0, object.rotationY, 0);
    entity.setLocalScale(object.scale, object.scale, object.scale);
    app.root.addChild(entity);
  }

  const lights = description.lights.map((light, i) => {
    const values = playcanvasLight(light);
    const entity = new pc.Entity(`light-${i}`);
    entity.addComponent('light', {
      type: 'omni', color: colorOf(values.color), intensity: values.intensity, range: values.range,
      falloffMode: pc.LIGHTFALLOFF_INVERSESQUARED, castShadows: false,
    });
    entity.setLocalPosition(...light.position);
    app.root.addChild(entity);
    return entity;
  });
  const ghosts = (description.flicker?.lights ?? []).map((i) => lights[i]!);

  const { position, lookAt, fovY, near, far } = description.camera;
  const camera = new pc.Entity('camera');
  camera.addComponent('camera', {
    clearColor: new pc.Color(...description.clearColor, 1), fov: fovY, nearClip: near, farClip: far,
    gammaCorrection: pc.GAMMA_NONE, toneMapping: pc.TONEMAP_LINEAR,
  });
  app.root.addChild(camera);
  camera.setPosition(...position);
  camera.lookAt(...lookAt);
  const mirrorFloor = description.mirrorFloor
    ? addPlaycanvasMirrorFloor(app, device, meshOf(device, planeGeometry()), description.mirrorFloor, camera, lights, size, new pc.Color(...description.clearColor, 1))
    : null;
  app.start();

  let pointLightsShining = lights.length;
  return {
    gl: device.gl,
    ghostCount: ghosts.length,
    setGhost(k, shining) {
      const light = ghosts[k]!.light!;
      if (light.enabled === shining) return;
      light.enabled = shining;
      pointLightsShining += shining ? 1 : -1;
    },
    render() {
      mirrorFloor?.update();
      app.tick(performance.now());
    },
    counts() {
      // The device's count of the frame, reset when the next tick starts.
      const drawCalls = device._drawCallsPerFrame;
      return { drawCalls, lightsEvaluated: drawCalls * pointLightsShining };
    },
    dispose() {
      mirrorFloor?.destroy();
      app.destroy();
    },
  };
}

exposePeerBench(config === 'clustered' ? 'PlayCanvas (clustered)' : 'PlayCanvas', build);
