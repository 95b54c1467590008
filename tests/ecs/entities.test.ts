// Checks the entity-building API: its defaults, what it writes, and that every refused value throws a GhostlightInputError naming the entity and field while leaving the entity exactly as it was.

import { hasComponent } from 'bitecs';
import { mat4, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  createNamedEntity, setCamera, setCollider, setEmissive, setGhost, setLight, setMaterial, setMesh, setPlayer,
  setStaticCollider, setSteering, setTransformation, setVelocity,
} from '../../src/ecs/entities';
import { runFrame } from '../../src/ecs/pipeline';
import { buildTransformationMatrixSystem } from '../../src/ecs/systems/buildTransformationMatrix';
import { updateLightSetupSystem } from '../../src/ecs/systems/updateLightSetup';
import { createGhostlightWorld, type GhostlightWorld } from '../../src/ecs/world';
import { GhostlightInputError } from '../../src/core/errors';
import { MIN_NEAR } from '../../src/lighting/limits';
import { addGeometry, boxGeometry, planeGeometry } from '../../src/render/geometry';
import type { Vec3 } from '../../src/lighting/model';
import { fullEntity, toArray } from './helpers';

const f32 = (values: number[]): number[] => Array.from(new Float32Array(values));

/** Every component value the entity has, copied, and which components it has. */
function snapshot(world: GhostlightWorld, eid: number): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  for (const [name, store] of Object.entries(world.components)) {
    out[`has ${name}`] = hasComponent(world, eid, store);
    if (Array.isArray(store)) {
      out[name] = store[eid];
      continue;
    }
    for (const [field, values] of Object.entries(store as Record<string, unknown[]>)) {
      const value = values[eid];
      out[`${name}.${field}`] = ArrayBuffer.isView(value) ? Array.from(value as Float32Array) : value;
    }
  }
  return out;
}

function thrown(action: () => void): Error {
  try {
    action();
  } catch (error) {
    return error as Error;
  }
  throw new Error('expected the call to throw');
}

describe('defaults', () => {
  it('setMaterial defaults ambient to diffuse, specular to 0 and shininess to 1', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = createNamedEntity(world, 'crate');
    setMaterial(world, eid, { diffuse: [0.55, 0.36, 0.2] });
    const m = world.components.ObjectMaterial;
    expect(toArray(m.diffuse[eid]!)).toEqual(f32([0.55, 0.36, 0.2]));
    expect(toArray(m.ambient[eid]!)).toEqual(f32([0.55, 0.36, 0.2]));
    expect(toArray(m.specular[eid]!)).toEqual([0, 0, 0]);
    expect(m.shininess[eid]).toBe(1);
    // An explicit ambient is kept, and ambient is its own storage, not an alias of diffuse.
    setMaterial(world, eid, { diffuse: [0.2, 0.2, 0.2], ambient: [0.05, 0.1, 0.15], specular: [1, 1, 1], shininess: 0 });
    expect(toArray(m.ambient[eid]!)).toEqual(f32([0.05, 0.1, 0.15]));
    expect(toArray(m.specular[eid]!)).toEqual([1, 1, 1]);
    expect(m.shininess[eid]).toBe(0);
    m.diffuse[eid]![0] = 0.9;
    expect(m.ambient[eid]![0]).toBeCloseTo(0.05, 6);
  });

  it('setLight defaults attenuation to the seed’s infinite light (0, 0, 1) and enabled to true', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = createNamedEntity(world, 'lamp');
    setLight(world, eid, { color: [0.6, 0.45, 0.3] });
    const light = world.components.Light;
    expect(toArray(light.color[eid]!)).toEqual(f32([0.6, 0.45, 0.3]));
    expect(toArray(light.attenuation[eid]!)).toEqual([0, 0, 1]);
    expect(light.enabled[eid]).toBe(true);
    setLight(world, eid, { color: [1, 1, 1], attenuation: [3, 5, 1], enabled: false });
    expect(toArray(light.attenuation[eid]!)).toEqual([3, 5, 1]);
    expect(light.enabled[eid]).toBe(false);
  });

  it('setTransformation takes a uniform scale and Euler degrees applied x, then y, then z', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const box = addGeometry(world.meshes, boxGeometry());
    const eid = createNamedEntity(world, 'turned');
    setTransformation(world, eid, { position: [1, 2, 3], rotation: [90, 90, 0], scale: 2 });
    setMesh(world, eid, box);
    expect(toArray(world.components.Transformation.scale[eid]!)).toEqual([2, 2, 2]);
    buildTransformationMatrixSystem(world);
    const model = world.components.TransformationMatrix.model[eid]!;
    // x by 90° takes +y to +z; y by 90° then takes +z to +x. Scaled by 2 and moved by (1, 2, 3).
    const up = vec3.transformMat4(vec3.create(), [0, 1, 0], model);
    expect(up[0]).toBeCloseTo(3, 5);
    expect(up[1]).toBeCloseTo(2, 5);
    expect(up[2]).toBeCloseTo(3, 5);
    // With no rotation or scale given: identity rotation, scale 1.
    const plain = createNamedEntity(world, 'plain');
    setTransformation(world, plain, { position: [0, 0, 0] });
    setMesh(world, plain, box);
    buildTransformationMatrixSystem(world);
    expect(toArray(world.components.TransformationMatrix.model[plain]!)).toEqual(toArray(mat4.create()));
  });

  it('BuildTransformationMatrix gives a normal matrix that keeps normals perpendicular under uneven scale', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = createNamedEntity(world, 'squashed');
    setTransformation(world, eid, { position: [0, 0, 0], rotation: [0, 0, 45], scale: [4, 1, 1] });
    setMesh(world, eid, addGeometry(world.meshes, boxGeometry()));
    buildTransformationMatrixSystem(world);
    const model = world.components.TransformationMatrix.model[eid]!;
    const normal = world.components.TransformationMatrix.normal[eid]!;
    // A surface in the plane x + y = 0 (tangent (1, -1, 0), normal (1, 1, 0)).
    const tangent = vec3.transformMat4(vec3.create(), [1, -1, 0], model);
    const origin = vec3.transformMat4(vec3.create(), [0, 0, 0], model);
    vec3.subtract(tangent, tangent, origin);
    const n = vec3.transformMat3(vec3.create(), [1, 1, 0], normal);
    expect(Math.abs(vec3.dot(tangent, n))).toBeLessThan(1e-5);
    expect(vec3.length(n)).toBeGreaterThan(0);
  });
});

describe('entity ranges that keep the shader finite', () => {
  it('refuses scales outside [1e-6, 1e6], whose inverse (the normal matrix) would leave float32', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = createNamedEntity(world, 'speck');
    for (const scale of [1e-39, 1e-7, 1e7]) {
      expect(() => setTransformation(world, eid, { position: [0, 0, 0], scale })).toThrow(
        `Transformation of entity ${eid} ("speck"): scale[0] is ${scale}; expected a number from 0.000001 to 1000000`,
      );
    }
    expect(() => setTransformation(world, eid, { position: [0, 0, 0], scale: [1, 1e-6, 1e6] })).not.toThrow();
  });

  it('refuses positions beyond MAX_COORDINATE (1e12) and a mesh on an entity with no Transformation', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = createNamedEntity(world, 'far');
    expect(() => setTransformation(world, eid, { position: [0, 1e12 * (1 + 2 ** -52), 0] })).toThrow(
      'position[1] is 1000000000000.0002; expected a coordinate from -1000000000000 to 1000000000000',
    );
    // The limit itself is held exactly (positions are float64).
    const atLimit = createNamedEntity(world, 'at the limit');
    setTransformation(world, atLimit, { position: [-1e12, 1e12, 0] });
    expect(Array.from(world.components.Transformation.position[atLimit]!)).toEqual([-1e12, 1e12, 0]);
    expect(() => setMesh(world, eid, addGeometry(world.meshes, boxGeometry()))).toThrow(
      `MeshRef of entity ${eid} ("far"): needs a Transformation first`,
    );
  });

  it('a scale written to 0 directly isolates the entity, naming it: the frame check by the field, BuildTransformationMatrix alone by the matrix', () => {
    const world = createGhostlightWorld({ seed: 1 });
    world.onIsolated = () => {};
    const box = addGeometry(world.meshes, boxGeometry());
    const flattened = createNamedEntity(world, 'flattened');
    const squashed = createNamedEntity(world, 'squashed');
    for (const eid of [flattened, squashed]) {
      setTransformation(world, eid, { position: [0, 0, 0] });
      setMesh(world, eid, box);
      world.components.Transformation.scale[eid]![1] = 0;
    }
    // Run on its own (no frame check before it), the matrix step still catches the inverse it cannot take.
    buildTransformationMatrixSystem(world);
    expect(world.isolated.map((r) => r.entity)).toEqual([flattened, squashed]);
    expect(world.isolated[0]!.message).toContain(`Transformation of entity ${flattened} ("flattened"): its matrix has no inverse`);
    expect(world.isolated[0]!.field).toBe('matrix');

    const world2 = createGhostlightWorld({ seed: 1 });
    world2.onIsolated = () => {};
    const eid = createNamedEntity(world2, 'flattened');
    setTransformation(world2, eid, { position: [0, 0, 0] });
    setMesh(world2, eid, addGeometry(world2.meshes, boxGeometry()));
    world2.components.Transformation.scale[eid]![1] = 0;
    runFrame(world2, 1 / 60);
    expect(world2.isolated).toHaveLength(1);
    expect(world2.isolated[0]).toMatchObject({ entity: eid, component: 'Transformation', field: 'scale[1]', value: 0 });
    expect(world2.isolated[0]!.message).toContain(`Transformation of entity ${eid} ("flattened"): scale[1] is 0; expected a number from 0.000001 to 1000000`);
  });
});

interface Refusal {
  what: string;
  component: string;
  field: RegExp;
  act: (world: GhostlightWorld, eid: number) => void;
}

const REFUSALS: Refusal[] = [
  { what: 'a reflectance of 1.5', component: 'ObjectMaterial', field: /reflectance is 1\.5; expected a number from 0 \(no reflection\) to 1/, act: (w, e) => setMaterial(w, e, { diffuse: [1, 1, 1], reflectance: 1.5 }) },
  { what: 'a NaN reflectance', component: 'ObjectMaterial', field: /reflectance/, act: (w, e) => setMaterial(w, e, { diffuse: [1, 1, 1], reflectance: Number.NaN }) },
  { what: 'a reflective box (not flat)', component: 'ObjectMaterial', field: /reflectance is for flat meshes \(a plane mirrors\), and mesh "box" is not flat/, act: (w, e) => setMaterial(w, e, { diffuse: [1, 1, 1], reflectance: 0.5 }) },
  { what: 'a negative light colour', component: 'Light', field: /color\[1\]/, act: (w, e) => setLight(w, e, { color: [1, -0.1, 0] }) },
  { what: 'a NaN light colour', component: 'Light', field: /color\[0\]/, act: (w, e) => setLight(w, e, { color: [Number.NaN, 0, 0] }) },
  { what: 'a colour beyond float32', component: 'Light', field: /color\[2\]/, act: (w, e) => setLight(w, e, { color: [1, 1, 1e39] }) },
  { what: 'attenuation (0, -1, 1)', component: 'Light', field: /attenuation/, act: (w, e) => setLight(w, e, { color: [1, 1, 1], attenuation: [0, -1, 1] }) },
  { what: 'attenuation (0, 0, 0)', component: 'Light', field: /attenuation/, act: (w, e) => setLight(w, e, { color: [1, 1, 1], attenuation: [0, 0, 0] }) },
  { what: 'attenuation (-1, 0, 1)', component: 'Light', field: /attenuation/, act: (w, e) => setLight(w, e, { color: [1, 1, 1], attenuation: [-1, 0, 1] }) },
  {
    what: 'a non-boolean enabled',
    component: 'Light',
    field: /enabled/,
    act: (w, e) => setLight(w, e, { color: [1, 1, 1], enabled: 'yes' as unknown as boolean }),
  },
  { what: 'a NaN position', component: 'Transformation', field: /position\[0\]/, act: (w, e) => setTransformation(w, e, { position: [Number.NaN, 0, 0] }) },
  { what: 'a zero scale', component: 'Transformation', field: /scale\[0\]/, act: (w, e) => setTransformation(w, e, { position: [0, 0, 0], scale: 0 }) },
  {
    what: 'a negative scale axis',
    component: 'Transformation',
    field: /scale\[1\]/,
    act: (w, e) => setTransformation(w, e, { position: [0, 0, 0], scale: [1, -2, 1] }),
  },
  {
    what: 'an infinite rotation',
    component: 'Transformation',
    field: /rotation\[2\]/,
    act: (w, e) => setTransformation(w, e, { position: [0, 0, 0], rotation: [0, 0, Number.POSITIVE_INFINITY] }),
  },
  { what: 'shininess 0.5', component: 'ObjectMaterial', field: /shininess/, act: (w, e) => setMaterial(w, e, { diffuse: [1, 1, 1], shininess: 0.5 }) },
  { what: 'shininess -1', component: 'ObjectMaterial', field: /shininess/, act: (w, e) => setMaterial(w, e, { diffuse: [1, 1, 1], shininess: -1 }) },
  { what: 'a negative specular', component: 'ObjectMaterial', field: /specular\[2\]/, act: (w, e) => setMaterial(w, e, { diffuse: [1, 1, 1], specular: [0, 0, -1] }) },
  {
    what: 'a diffuse of two numbers',
    component: 'ObjectMaterial',
    field: /diffuse/,
    act: (w, e) => setMaterial(w, e, { diffuse: [1, 1] as unknown as Vec3 }),
  },
  { what: 'a negative ambient', component: 'ObjectMaterial', field: /ambient\[0\]/, act: (w, e) => setMaterial(w, e, { diffuse: [1, 1, 1], ambient: [-1, 0, 0] }) },
  { what: 'a NaN emissive colour', component: 'Emissive', field: /color\[1\]/, act: (w, e) => setEmissive(w, e, [0, Number.NaN, 0]) },
  { what: 'a mesh outside the library', component: 'MeshRef', field: /mesh is 99/, act: (w, e) => setMesh(w, e, 99) },
  { what: 'an infinite velocity', component: 'Velocity', field: /linear\[0\]/, act: (w, e) => setVelocity(w, e, [Number.POSITIVE_INFINITY, 0, 0]) },
  { what: 'zero responsiveness', component: 'Steering', field: /responsiveness/, act: (w, e) => setSteering(w, e, 0) },
  { what: 'a zero collider radius', component: 'Collider', field: /radius/, act: (w, e) => setCollider(w, e, 0, true) },
  { what: 'a flat static collider', component: 'StaticCollider', field: /halfExtents\[1\]/, act: (w, e) => setStaticCollider(w, e, [1, 0, 1]) },
  { what: 'a negative player speed', component: 'Player', field: /speed/, act: (w, e) => setPlayer(w, e, -1) },
  { what: 'a field of view of 0°', component: 'Camera', field: /fovY/, act: (w, e) => setCamera(w, e, { fovY: 0 }) },
  { what: 'far before near', component: 'Camera', field: /far/, act: (w, e) => setCamera(w, e, { near: 10, far: 5 }) },
  { what: 'a near plane closer than MIN_NEAR', component: 'Camera', field: /near is 9\.99e-7; expected at least 0\.000001 \(MIN_NEAR\)/, act: (w, e) => setCamera(w, e, { near: 9.99e-7 }) },
];

describe('camera clip distances', () => {
  it('take the nearest accepted near plane, and Infinity for no far plane (hostileComponents.test.ts holds the frame\'s own check to the same)', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = fullEntity(world, 'eye');
    setCamera(world, eid, { near: MIN_NEAR, far: Infinity });
    expect([world.components.Camera.near[eid], world.components.Camera.far[eid]]).toEqual([MIN_NEAR, Infinity]);
  });
});

describe('reflectance', () => {
  it('defaults to 0, and a flat mesh takes any value from 0 to 1', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = createNamedEntity(world, 'floor');
    setTransformation(world, eid, { position: [0, 0, 0] });
    setMesh(world, eid, addGeometry(world.meshes, planeGeometry()));
    setMaterial(world, eid, { diffuse: [0.3, 0.3, 0.3] });
    expect(world.components.ObjectMaterial.reflectance[eid]).toBe(0);
    for (const reflectance of [0, 1e-9, 0.35, 1]) {
      setMaterial(world, eid, { diffuse: [0.3, 0.3, 0.3], reflectance });
      expect(world.components.ObjectMaterial.reflectance[eid]).toBe(reflectance);
    }
  });

  it('a mesh-less entity is told to get its mesh first', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = createNamedEntity(world, 'floor');
    expect(() => setMaterial(world, eid, { diffuse: [1, 1, 1], reflectance: 0.2 })).toThrow('reflectance needs a mesh to mirror in; give the entity its mesh (a plane) first');
  });
});

describe('refused values', () => {
  it.each(REFUSALS)('$what: throws naming the entity and field, and changes nothing on an entity that has values', ({ component, field, act }) => {
    const world = createGhostlightWorld({ seed: 1 });
    createNamedEntity(world, 'other');
    const eid = fullEntity(world, 'ghost-2');
    const before = snapshot(world, eid);
    const error = thrown(() => act(world, eid));
    expect(error).toBeInstanceOf(GhostlightInputError);
    expect(error.message).toContain(`${component} of entity ${eid} ("ghost-2")`);
    expect(error.message).toMatch(field);
    expect(snapshot(world, eid)).toEqual(before);
  });

  it.each(REFUSALS)('$what: adds no component to a fresh entity', ({ act }) => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = createNamedEntity(world, 'fresh');
    const before = snapshot(world, eid);
    expect(() => act(world, eid)).toThrow(GhostlightInputError);
    expect(snapshot(world, eid)).toEqual(before);
  });

  it('a refused light never reaches the LightSetup', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = createNamedEntity(world, 'bad-lamp');
    setTransformation(world, eid, { position: [0, 1, 0] });
    expect(() => setLight(world, eid, { color: [-1, 0, 0] })).toThrow(GhostlightInputError);
    updateLightSetupSystem(world);
    expect(world.lightSetup.count).toBe(0);
  });

  it('names an unnamed entity by its id alone', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = createNamedEntity(world, '');
    const error = thrown(() => setLight(world, eid, { color: [0, 0, -1] }));
    expect(error.message).toContain(`Light of entity ${eid}:`);
  });

  it('setGhost refuses an entity without a Light, naming it', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = createNamedEntity(world, 'ghost-dark');
    setTransformation(world, eid, { position: [0, 0, 0] });
    const error = thrown(() => setGhost(world, eid));
    expect(error).toBeInstanceOf(GhostlightInputError);
    expect(error.message).toContain(`entity ${eid} ("ghost-dark")`);
    expect(error.message).toMatch(/Light/);
    expect(hasComponent(world, eid, world.components.Ghost)).toBe(false);
    setLight(world, eid, { color: [1, 1, 1] });
    setGhost(world, eid);
    expect(hasComponent(world, eid, world.components.Ghost)).toBe(true);
  });
});

describe('component storage', () => {
  it('gives each entity its own vectors, and each world its own stores', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const a = createNamedEntity(world, 'a');
    const b = createNamedEntity(world, 'b');
    setLight(world, a, { color: [1, 0, 0] });
    setLight(world, b, { color: [0, 1, 0] });
    expect(world.components.Light.color[a]).not.toBe(world.components.Light.color[b]);
    world.components.Light.color[a]![1] = 0.5;
    expect(toArray(world.components.Light.color[b]!)).toEqual([0, 1, 0]);

    const other = createGhostlightWorld({ seed: 1 });
    expect(other.components).not.toBe(world.components);
    expect(other.components.Light.color[a]).toBeUndefined();
  });
});
