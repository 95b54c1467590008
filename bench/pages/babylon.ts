// The Babylon.js peer of the side-by-side benchmark: the BenchScene drawn by Babylon's Engine with
// StandardMaterial and one PointLight per light (the mapping and what differs:
// bench/scenes/babylonMapping.ts). Served at /bench/pages/babylon.html, driven through
// window.peerBench (bench/pages/peerDriver.ts). Two configurations (`?config=`):
//   default  as a Babylon user leaves it, apart from what the comparison needs: linear output, no
//            antialiasing, hardware scaling 1, maxSimultaneousLights = the scene's lights, the
//            right-handed system; ghosts switched by light.setEnabled (as three.js's light.visible:
//            the light count changes, so the materials rebuild their programs).
//   frozen   what a Babylon user tunes for a scene whose meshes never move (none does here: only
//            lights switch, and the camera is fixed): material.freeze(), scene.freezeActiveMeshes()
//            (no culling or world matrices per frame), skipPointerMovePicking; ghosts switched by
//            intensity 0 / 1, since a frozen material does not rebuild for a new light count.

import {
  Color3, Color4, Engine, FreeCamera, Material, MaterialPluginBase, Mesh, PointLight, Scene, SceneInstrumentation, StandardMaterial, Vector3, VertexData,
  type AbstractMesh, type MaterialDefines,
} from '@babylonjs/core';
import { boxGeometry, planeGeometry, sphereGeometry, type Geometry } from '../../src/render/geometry';
import type { BenchScene, Vec3 } from '../scenes/benchScene';
import { babylonAmbient, babylonFalloffZ, babylonLight, babylonMaterial } from '../scenes/babylonMapping';
import { addBabylonMirrorFloor } from './babylonMirrorFloor';
import { exposePeerBench, pageConfig, type EngineScene } from './peerPage';

const config = pageConfig(['default', 'frozen'], 'default');

/** StandardMaterial's linear falloff, as it reads in Babylon 9's lightsFragmentFunctions. */
const LINEAR_FALLOFF = 'attenuation=max\\(0\\.,1\\.0-length\\(direction\\)/range\\);';

/** Replaces StandardMaterial's linear falloff by the seed's 1/(x·d² + z), range = 1/x (babylonMapping.ts). */
class SeedFalloffPlugin extends MaterialPluginBase {
  constructor(material: Material, private readonly z: number) {
    super(material, 'SeedFalloff', 200, { SEED_FALLOFF: false }, true, true);
  }

  override prepareDefines(defines: MaterialDefines): void {
    defines.SEED_FALLOFF = true;
  }

  override getClassName(): string {
    return 'SeedFalloffPlugin';
  }

  override getCustomCode(shaderType: string): { [pointName: string]: string } | null {
    if (shaderType !== 'fragment') return null;
    // A "!" key is a regular expression replaced in the shader after its includes are resolved.
    // The base constructor asks for the keys alone, before this.z is set: hence the `?? 0`.
    return { [`!${LINEAR_FALLOFF}`]: `attenuation=1.0/(dot(direction,direction)/range+${(this.z ?? 0).toExponential()});` };
  }
}

const color3 = (value: Vec3): Color3 => new Color3(value[0], value[1], value[2]);

function meshOf(geometry: Geometry, name: string, scene: Scene): Mesh {
  const mesh = new Mesh(name, scene);
  const data = new VertexData();
  data.positions = geometry.positions;
  data.normals = geometry.normals;
  data.indices = geometry.indices;
  data.applyToMesh(mesh, false);
  return mesh;
}

function build(canvas: HTMLCanvasElement, description: BenchScene, size: { width: number; height: number }): EngineScene {
  const engine = new Engine(canvas, false, { preserveDrawingBuffer: false, stencil: false, antialias: false, doNotHandleContextLost: true }, false);
  engine.setHardwareScalingLevel(1);
  const gl = engine._gl as WebGL2RenderingContext;
  const scene = new Scene(engine);
  scene.useRightHandedSystem = true;
  scene.imageProcessingConfiguration.isEnabled = false;
  scene.clearColor = new Color4(...description.clearColor, 1);
  scene.ambientColor = color3(babylonAmbient(description.globalAmbient));
  const instrumentation = new SceneInstrumentation(scene);
  if (config === 'frozen') scene.skipPointerMovePicking = true;

  const lightCount = description.lights.length;
  const z = babylonFalloffZ(description.lights);
  const materials = new Map<string, StandardMaterial>();
  // What every material of the page gets, the mirror floor's too.
  const prepareMaterial = (material: StandardMaterial): void => {
    material.maxSimultaneousLights = lightCount;
    // Ghostlight's triangles are counter-clockwise from the front; Babylon's default is clockwise
    // (it culled the front faces, showing the boxes' insides).
    material.sideOrientation = Material.CounterClockWiseSideOrientation;
    new SeedFalloffPlugin(material, z);
    if (config === 'frozen') material.freeze();
  };
  const materialOf = (key: string, values: ReturnType<typeof babylonMaterial>): StandardMaterial => {
    let material = materials.get(key);
    if (material) return material;
    material = new StandardMaterial(`material-${materials.size}`, scene);
    material.diffuseColor = color3(values.diffuse);
    material.specularColor = color3(values.specular);
    material.ambientColor = color3(values.ambient);
    material.specularPower = values.specularPower;
    prepareMaterial(material);
    materials.set(key, material);
    return material;
  };

  // Ghostlight's own meshes; the sources stay disabled, their clones share the vertex buffers.
  const sources = { box: meshOf(boxGeometry(), 'box', scene), sphere: meshOf(sphereGeometry(16, 24), 'sphere', scene) };
  for (const source of Object.values(sources)) source.setEnabled(false);
  const meshes: AbstractMesh[] = description.objects.map((object, i) => {
    const mesh = sources[object.kind].clone(`object-${i}`);
    mesh.setEnabled(true);
    mesh.position.set(...object.position);
    mesh.rotation.y = (object.rotationY * Math.PI) / 180;
    mesh.scaling.setAll(object.scale);
    // Limited lights (the same-picture row), frozen: one material per light set too, since a frozen
    // material keeps the program (light count and slots) of the first mesh it was drawn with.
    const lightSet = description.objectLights && config === 'frozen' ? `|${description.objectLights[i]!.join(',')}` : '';
    mesh.material = materialOf(JSON.stringify(object.material) + lightSet, babylonMaterial(object.material));
    return mesh;
  });

  const floor = description.mirrorFloor
    ? addBabylonMirrorFloor(scene, meshOf(planeGeometry(), 'mirror-floor', scene), description.mirrorFloor, meshes, size, prepareMaterial)
    : null;
  // The floor is drawn and its program checked as the objects' are.
  const drawn = floor ? [...meshes, floor.mesh] : meshes;

  const ghostIndices = description.flicker?.lights ?? [];
  const lights = description.lights.map((light, i) => {
    const values = babylonLight(light);
    const point = new PointLight(`light-${i}`, new Vector3(...light.position), scene);
    point.diffuse = color3(values.diffuse);
    point.specular = color3(values.specular);
    point.intensity = values.intensity;
    point.range = values.range;
    return point;
  });
  const ghosts = ghostIndices.map((i) => lights[i]!);
  const lightCountOf = limitLights(description, meshes, lights);

  const { position, lookAt, fovY, near, far } = description.camera;
  const camera = new FreeCamera('camera', new Vector3(...position), scene);
  camera.setTarget(new Vector3(...lookAt));
  camera.fov = (fovY * Math.PI) / 180;
  camera.minZ = near;
  camera.maxZ = far;
  scene.activeCamera = camera;

  return {
    gl,
    ghostCount: ghosts.length,
    setGhost(k, shining) {
      const light = ghosts[k]!;
      if (config === 'frozen') light.intensity = shining ? 1 : 0;
      else if (light.isEnabled() !== shining) light.setEnabled(shining);
    },
    render() {
      scene.render();
    },
    counts() {
      const drawCalls = instrumentation.drawCallsCounter.current;
      // Each draw evaluates the lights its mesh holds (up to maxSimultaneousLights), a dark one too.
      let lightsEvaluated = 0;
      for (const mesh of scene.getActiveMeshes().data.slice(0, scene.getActiveMeshes().length)) {
        lightsEvaluated += Math.min(mesh.lightSources.length, lightCount);
      }
      return { drawCalls, lightsEvaluated };
    },
    async prepare() {
      // Babylon compiles in the background and skips a mesh whose program is not ready: without
      // this the warm-up frame would draw nothing and the first timed frames would build programs.
      await scene.whenReadyAsync();
    },
    async settle() {
      // The lights shining after the warm-up frame (its flicker step may have switched ghosts off).
      const activeMeshes = scene.getActiveMeshes();
      const shining = lights.filter((light) => light.isEnabled());
      checkCompiled(drawn, new Set(activeMeshes.data.slice(0, activeMeshes.length)), (mesh) => lightCountOf(mesh, shining));
      if (config !== 'frozen') return;
      await new Promise<void>((resolve, reject) => {
        scene.freezeActiveMeshes(false, resolve, (message) => reject(new Error(`Babylon.js freezeActiveMeshes: ${message}`)));
      });
    },
    dispose() {
      instrumentation.dispose();
      scene.dispose();
      engine.dispose();
    },
  };
}

/**
 * Fails loudly where Babylon would draw something else than the mapping says: a program that did
 * not link, one that fell back to fewer lights (Babylon's EffectFallbacks drop lights one by one
 * when a program fails), or a shader without the seed's falloff.
 */
function checkCompiled(meshes: readonly AbstractMesh[], active: ReadonlySet<AbstractMesh>, lightCountOf: (mesh: AbstractMesh) => number): void {
  // Per mesh, not per material: with lights limited per mesh each mesh has a program of its own.
  // Only the meshes the warm-up frame drew: one outside the view has no program yet.
  const checked = new Map<unknown, number>();
  for (const mesh of meshes) {
    if (!active.has(mesh)) continue;
    const lightCount = lightCountOf(mesh);
    const effect = mesh.subMeshes[0]?.effect;
    if (effect && checked.get(effect) === lightCount) continue;
    if (effect) checked.set(effect, lightCount);
    if (!effect || !effect.isReady()) {
      throw new Error(`Babylon.js could not build its program for ${lightCount} point lights: ${effect?.getCompilationError() || 'not ready after the warm-up frame'}`);
    }
    const lastLight = `#define LIGHT${lightCount - 1}\n`;
    if (lightCount > 0 && !effect.defines.includes(lastLight)) throw new Error(`Babylon.js fell back to fewer than ${lightCount} lights (no ${lastLight.trim()} in its program for ${mesh.name})`);
    if (lightCount > 0 && !effect.fragmentSourceCode.includes('attenuation=1.0/(dot(direction,direction)/range+')) {
      throw new Error('Babylon.js: the seed-falloff plugin found no linear falloff to replace; Babylon\'s lightsFragmentFunctions changed (see bench/scenes/babylonMapping.ts)');
    }
  }
}

/**
 * The same-picture row: each object lit by Ghostlight's selection for it (description.objectLights)
 * through light.includedOnlyMeshes. Returns, per mesh, how many of the given shining lights reach it.
 */
function limitLights(description: BenchScene, meshes: readonly AbstractMesh[], lights: readonly PointLight[]): (mesh: AbstractMesh, shining: readonly PointLight[]) => number {
  const perObject = description.objectLights;
  if (!perObject) return (_mesh, shining) => shining.length;
  if (perObject.length !== meshes.length) throw new RangeError(`objectLights has ${perObject.length} entries for ${meshes.length} objects`);
  // The floor is no object: limiting the lights to objects would leave it unlit.
  if (description.mirrorFloor) throw new RangeError('objectLights with a mirror floor: the floor has no selection of its own');
  const reaching = new Map<AbstractMesh, Set<PointLight>>();
  lights.forEach((light, i) => {
    const lit = meshes.filter((_, object) => perObject[object]!.includes(i));
    // An empty includedOnlyMeshes means every mesh to Babylon: a light no object keeps is excluded from all.
    if (lit.length > 0) light.includedOnlyMeshes = lit;
    else light.excludedMeshes = [...meshes];
    for (const mesh of lit) {
      const set = reaching.get(mesh) ?? new Set<PointLight>();
      set.add(light);
      reaching.set(mesh, set);
    }
  });
  return (mesh, shining) => shining.filter((light) => reaching.get(mesh)?.has(light) ?? false).length;
}

exposePeerBench(config === 'frozen' ? 'Babylon.js (frozen)' : 'Babylon.js', build);
