// Checks the seed's UpdateLightSetup: which Lights reach the LightSetup each frame, how they are packed, which 8 are kept when more shine, and that a bad value written straight into a Light isolates that light alone, reported once naming the entity and field.

import { addComponent, addEntity } from 'bitecs';
import { vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { createNamedEntity, setLight, setTransformation } from '../../src/ecs/entities';
import { runFrame } from '../../src/ecs/pipeline';
import { updateLightSetupSystem } from '../../src/ecs/systems/updateLightSetup';
import { createGhostlightWorld, type GhostlightWorld } from '../../src/ecs/world';
import { MAX_LIGHT_COUNT, SCENE_LIGHT_LIMIT } from '../../src/lighting/limits';
import { setLightCapacity } from '../../src/lighting/lightSetup';
import type { IsolationReport } from '../../src/ecs/isolationReport';
import { DT } from './helpers';

type V3 = [number, number, number];

function lamp(world: GhostlightWorld, name: string, position: V3, color: V3, attenuation: V3 = [0, 0, 1], enabled = true): number {
  const eid = createNamedEntity(world, name);
  setTransformation(world, eid, { position });
  setLight(world, eid, { color, attenuation, enabled });
  return eid;
}

function sources(world: GhostlightWorld): number[] {
  return Array.from(world.lightSetup.source.subarray(0, world.lightSetup.count));
}

function slot(array: Float32Array | Float64Array, index: number): number[] {
  return Array.from(array.subarray(index * 3, index * 3 + 3));
}

const f32 = (values: number[]): number[] => Array.from(new Float32Array(values));

/** The seed's influence at the camera, computed here: brightest channel over attFactor at distance d. */
function influence(position: V3, color: V3, attenuation: V3, camera: V3): number {
  const d = Math.hypot(position[0] - camera[0], position[1] - camera[1], position[2] - camera[2]);
  return Math.max(...color) / (attenuation[0] * d * d + attenuation[1] * d + attenuation[2]);
}

describe('UpdateLightSetup: what it collects', () => {
  it('has the seed’s MAX_LIGHT_COUNT of 8', () => {
    expect(MAX_LIGHT_COUNT).toBe(8);
  });

  it('collects only enabled Lights that have a Transformation', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const a = lamp(world, 'a', [1, 0, 0], [1, 0, 0]);
    lamp(world, 'off', [2, 0, 0], [0, 1, 0], [0, 0, 1], false);
    const b = lamp(world, 'b', [3, 0, 0], [0, 0, 1]);
    // A Light on an entity without a Transformation: built with bitecs directly.
    const loose = addEntity(world);
    world.components.Name[loose] = 'loose';
    addComponent(world, loose, world.components.Light);
    world.components.Light.color[loose] = vec3.fromValues(5, 5, 5);
    world.components.Light.attenuation[loose] = vec3.fromValues(0, 0, 1);
    world.components.Light.enabled[loose] = true;
    // A Transformation without a Light.
    const plain = createNamedEntity(world, 'plain');
    setTransformation(world, plain, { position: [0, 0, 0] });

    updateLightSetupSystem(world);
    expect(world.lightSetup.count).toBe(2);
    expect(sources(world).sort()).toEqual([a, b].sort());
    expect(world.lightSetup.dropped).toBe(0);
    // Unused slots hold no light.
    for (let i = world.lightSetup.count; i < MAX_LIGHT_COUNT; i++) {
      expect(world.lightSetup.source[i]).toBe(-1);
      expect(slot(world.lightSetup.color, i)).toEqual([0, 0, 0]);
    }

    // Once the loose Light gets a Transformation, it is collected too.
    setTransformation(world, loose, { position: [0, 1, 0] });
    updateLightSetupSystem(world);
    expect(world.lightSetup.count).toBe(3);
    expect(sources(world)).toContain(loose);
  });

  it('packs each slot with its light’s position, colour and attenuation', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const lights = [
      { eid: 0, position: [1.5, -2, 0.25] as V3, color: [0.6, 0.3, 1.2] as V3, attenuation: [0.1, 0, 1] as V3 },
      { eid: 0, position: [-3, 4, 5] as V3, color: [1, 0.5, 0.8] as V3, attenuation: [0.25, 0.3, 1] as V3 },
      { eid: 0, position: [0, 0, -7] as V3, color: [0.2, 0.9, 1] as V3, attenuation: [3, 5, 1] as V3 },
    ];
    for (const [index, light] of lights.entries()) light.eid = lamp(world, `l${index}`, light.position, light.color, light.attenuation);
    updateLightSetupSystem(world);
    expect(world.lightSetup.count).toBe(lights.length);
    for (let i = 0; i < world.lightSetup.count; i++) {
      const light = lights.find((l) => l.eid === world.lightSetup.source[i]);
      expect(light, `slot ${i} names a light`).toBeDefined();
      // Positions are float64: exactly as given.
      expect(slot(world.lightSetup.position, i)).toEqual([...light!.position]);
      expect(slot(world.lightSetup.color, i)).toEqual(f32(light!.color));
      expect(slot(world.lightSetup.attenuation, i)).toEqual(f32(light!.attenuation));
    }
  });

  it('orders slots strongest first, by influence at the camera', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const camera: V3 = [0, 0, 0];
    vec3.set(world.view.cameraPosition, ...camera);
    const specs: Array<[V3, V3, V3]> = [
      [[4, 0, 0], [1, 1, 1], [1, 0, 1]],
      [[1, 0, 0], [0.2, 0.1, 0.1], [0, 0, 1]],
      [[0, 3, 0], [2, 0, 0], [0, 1, 1]],
      [[0, 0, 9], [1, 1, 1], [0, 0, 1]],
    ];
    const eids = specs.map(([p, c, a], i) => lamp(world, `s${i}`, p, c, a));
    updateLightSetupSystem(world);
    const expected = eids
      .map((eid, i) => ({ eid, influence: influence(specs[i]![0], specs[i]![1], specs[i]![2], camera) }))
      .sort((x, y) => y.influence - x.influence)
      .map((x) => x.eid);
    expect(sources(world)).toEqual(expected);
  });
});

describe('UpdateLightSetup: every frame', () => {
  it('follows lights switched on and off, and moved, between frames', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const a = lamp(world, 'a', [1, 0, 0], [1, 0, 0]);
    const b = lamp(world, 'b', [0, 2, 0], [0, 1, 0]);
    const { Light, Transformation } = world.components;

    runFrame(world, DT);
    expect(sources(world).sort()).toEqual([a, b].sort());

    Light.enabled[a] = false;
    runFrame(world, DT);
    expect(sources(world)).toEqual([b]);
    expect(world.lightSetup.source[1]).toBe(-1);
    expect(slot(world.lightSetup.color, 1)).toEqual([0, 0, 0]);

    vec3.set(Transformation.position[b]!, -4, 0.5, 2);
    runFrame(world, DT);
    expect(slot(world.lightSetup.position, 0)).toEqual(f32([-4, 0.5, 2]));

    Light.enabled[a] = true;
    Light.enabled[b] = false;
    runFrame(world, DT);
    expect(sources(world)).toEqual([a]);

    Light.enabled[a] = false;
    runFrame(world, DT);
    expect(world.lightSetup.count).toBe(0);
    expect(world.lightSetup.source[0]).toBe(-1);
  });

  it('measures influence from this frame’s camera position', () => {
    const world = createGhostlightWorld({ seed: 1 });
    setLightCapacity(world.lightSetup, MAX_LIGHT_COUNT);
    const eids: number[] = [];
    // Nine equal lights on a line: which eight are kept depends only on where the camera is.
    for (let i = 0; i < 9; i++) eids.push(lamp(world, `row${i}`, [i * 2, 0, 0], [1, 1, 1], [1, 0, 1]));
    vec3.set(world.view.cameraPosition, -1, 0, 0);
    updateLightSetupSystem(world);
    expect(sources(world)).not.toContain(eids[8]);
    vec3.set(world.view.cameraPosition, 17, 0, 0);
    updateLightSetupSystem(world);
    expect(sources(world)).not.toContain(eids[0]);
    expect(sources(world)).toContain(eids[8]);
  });
});

describe('UpdateLightSetup: more lights than the LightSetup\'s capacity (here 8)', () => {
  it('holds every enabled light, up to SCENE_LIGHT_LIMIT, at its default capacity', () => {
    const world = createGhostlightWorld({ seed: 1 });
    for (let i = 0; i < 70; i++) lamp(world, `l${i}`, [i + 1, 0, 0], [1, 1, 1], [1, 0, 1]);
    updateLightSetupSystem(world);
    expect([world.lightSetup.count, world.lightSetup.dropped]).toEqual([70, 0]);
    expect(world.lightSetup.capacity).toBe(SCENE_LIGHT_LIMIT);
  });

  it('keeps the 8 most influential at the camera and counts the rest as dropped', () => {
    const world = createGhostlightWorld({ seed: 1 });
    setLightCapacity(world.lightSetup, MAX_LIGHT_COUNT);
    const camera: V3 = [2, 1, -3];
    vec3.set(world.view.cameraPosition, ...camera);
    // Distances and colours chosen so that influences are all distinct; created in a scrambled order.
    const specs: Array<{ position: V3; color: V3; attenuation: V3 }> = [];
    const order = [7, 2, 11, 0, 9, 4, 12, 5, 1, 10, 3, 8, 6];
    for (const k of order) {
      specs.push({
        position: [camera[0] + (k + 1) * 0.7, camera[1] + (k % 3) * 0.4, camera[2] - (k % 2) * 0.5],
        color: [0.3 + (k % 4) * 0.2, 0.1, 0.2],
        attenuation: [0.2, 0.1 * (k % 2), 1],
      });
    }
    const eids = specs.map((s, i) => lamp(world, `many${i}`, s.position, s.color, s.attenuation));
    const ranked = specs
      .map((s, i) => ({ eid: eids[i]!, influence: influence(s.position, s.color, s.attenuation, camera) }))
      .sort((x, y) => y.influence - x.influence);
    // Sanity check on the test itself: no ties around the cut.
    expect(ranked[7]!.influence).toBeGreaterThan(ranked[8]!.influence * (1 + 1e-6));

    updateLightSetupSystem(world);
    expect(world.lightSetup.count).toBe(MAX_LIGHT_COUNT);
    expect(world.lightSetup.dropped).toBe(specs.length - MAX_LIGHT_COUNT);
    expect(sources(world)).toEqual(ranked.slice(0, MAX_LIGHT_COUNT).map((r) => r.eid));
    // Each kept slot still carries its own light's values.
    for (let i = 0; i < MAX_LIGHT_COUNT; i++) {
      const spec = specs[eids.indexOf(world.lightSetup.source[i]!)]!;
      expect(slot(world.lightSetup.position, i)).toEqual([...spec.position]);
      expect(slot(world.lightSetup.color, i)).toEqual(f32(spec.color));
      expect(slot(world.lightSetup.attenuation, i)).toEqual(f32(spec.attenuation));
    }
  });

  it('drops nothing at exactly 8, one at 9, and none again once one is switched off', () => {
    const world = createGhostlightWorld({ seed: 1 });
    setLightCapacity(world.lightSetup, MAX_LIGHT_COUNT);
    const eids: number[] = [];
    for (let i = 0; i < 9; i++) eids.push(lamp(world, `n${i}`, [i + 1, 0, 0], [1, 1, 1], [1, 0, 1], i < 8));
    updateLightSetupSystem(world);
    expect([world.lightSetup.count, world.lightSetup.dropped]).toEqual([8, 0]);
    world.components.Light.enabled[eids[8]!] = true;
    updateLightSetupSystem(world);
    expect([world.lightSetup.count, world.lightSetup.dropped]).toEqual([8, 1]);
    // The nearest eight are kept: the one at distance 9 is out.
    expect(sources(world)).not.toContain(eids[8]);
    world.components.Light.enabled[eids[0]!] = false;
    updateLightSetupSystem(world);
    expect([world.lightSetup.count, world.lightSetup.dropped]).toEqual([8, 0]);
    expect(sources(world)).toContain(eids[8]);
  });

  it('a bright far light beats a dim near one', () => {
    const world = createGhostlightWorld({ seed: 1 });
    setLightCapacity(world.lightSetup, MAX_LIGHT_COUNT);
    for (let i = 0; i < 8; i++) lamp(world, `mid${i}`, [0, 0, 3], [0.5, 0.5, 0.5], [0, 0, 1]);
    const dimNear = lamp(world, 'dim-near', [0, 0, 0.5], [0.1, 0.1, 0.1], [0, 0, 1]);
    const brightFar = lamp(world, 'bright-far', [0, 0, 30], [4, 4, 4], [0, 0, 1]);
    updateLightSetupSystem(world);
    expect(sources(world)[0]).toBe(brightFar);
    expect(sources(world)).not.toContain(dimNear);
    expect(world.lightSetup.dropped).toBe(2);
  });
});

describe('UpdateLightSetup: values written directly into a Light', () => {
  const cases: Array<{ what: string; write: (world: GhostlightWorld, eid: number) => void; field: string; message: RegExp }> = [
    { what: 'a NaN colour', write: (w, e) => (w.components.Light.color[e]![0] = Number.NaN), field: 'color[0]', message: /color\[0\] is NaN/ },
    { what: 'a negative colour', write: (w, e) => (w.components.Light.color[e]![1] = -0.5), field: 'color[1]', message: /color\[1\] is -0\.5; a colour must be >= 0/ },
    { what: 'an infinite colour', write: (w, e) => (w.components.Light.color[e]![2] = Number.POSITIVE_INFINITY), field: 'color[2]', message: /color\[2\] is Infinity/ },
    {
      what: 'an attenuation that reaches zero',
      write: (w, e) => vec3.set(w.components.Light.attenuation[e]!, 0, -1, 1),
      field: 'attenuation',
      message: /attenuation is \(0, -1, 1\)/,
    },
    {
      what: 'a NaN position',
      write: (w, e) => (w.components.Transformation.position[e]![2] = Number.NaN),
      field: 'position[2]',
      message: /position\[2\] is NaN/,
    },
  ];

  it.each(cases)('$what: the light is isolated and reported once, naming the entity and field; the other light still shines', ({ write, field, message }) => {
    const world = createGhostlightWorld({ seed: 1 });
    const reports: IsolationReport[] = [];
    world.onIsolated = (report) => reports.push(report);
    const fine = lamp(world, 'fine', [0, 1, 0], [1, 1, 1]);
    const eid = lamp(world, 'ghost-2', [1, 1, 1], [0.5, 0.5, 0.5], [0.25, 0.3, 1]);
    runFrame(world, DT);
    expect(sources(world).sort()).toEqual([fine, eid].sort());
    write(world, eid);
    for (let i = 0; i < 3; i++) runFrame(world, DT);
    expect(world.time.frame, 'the world runs on').toBe(4);
    expect(world.failure).toBeNull();
    expect(sources(world)).toEqual([fine]);
    expect(reports).toHaveLength(1);
    expect(reports[0]).toMatchObject({ entity: eid, name: 'ghost-2', field, frame: 1 });
    expect(reports[0]!.message).toContain(`entity ${eid} ("ghost-2")`);
    expect(reports[0]!.message).toMatch(message);
    expect(world.isolated).toEqual(reports);
    // Only finite numbers in what goes to the GPU.
    for (const array of [world.lightSetup.position, world.lightSetup.color, world.lightSetup.attenuation]) {
      expect(Array.from(array.subarray(0, world.lightSetup.count * 3)).every(Number.isFinite)).toBe(true);
    }
  });

  it('a light switched off is not checked until it shines', () => {
    const world = createGhostlightWorld({ seed: 1 });
    world.onIsolated = () => {};
    const dark = lamp(world, 'dark', [0, 1, 0], [1, 1, 1], [0, 0, 1], false);
    world.components.Light.color[dark]![0] = Number.NaN;
    runFrame(world, DT);
    expect(world.isolated).toEqual([]);
    world.components.Light.enabled[dark] = true;
    runFrame(world, DT);
    expect(world.isolated.map((r) => [r.entity, r.field])).toEqual([[dark, 'color[0]']]);
    expect(world.lightSetup.count).toBe(0);
  });
});
