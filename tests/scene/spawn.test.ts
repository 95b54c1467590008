// Checks spawning scenes: the room has everything the first lit scene promises (the seed's player light included), bad descriptions are refused naming the entity and field, and solids get the right collision boxes.

import { hasComponent } from 'bitecs';
import { describe, expect, it } from 'vitest';
import { runFrame } from '../../src/ecs/pipeline';
import { createGhostlightWorld, type GhostlightWorld } from '../../src/ecs/world';
import { GhostlightInputError } from '../../src/core/errors';
import type { EntityDescription, SceneDescription } from '../../src/scene/description';
import { PLAYER_LIGHT, roomScene } from '../../src/scene/room';
import { spawnScene } from '../../src/scene/spawn';
import { DT, GREY, PLAIN_CAMERA, distanceToBox, spawn, toArray } from '../ecs/helpers';

const f32 = (values: number[]): number[] => Array.from(new Float32Array(values));

function spawnRoom(seed = 1): { world: GhostlightWorld; ids: Map<string, number> } {
  const world = createGhostlightWorld({ seed });
  return { world, ids: spawnScene(world, roomScene()) };
}

function meshName(world: GhostlightWorld, eid: number): string | undefined {
  if (!hasComponent(world, eid, world.components.MeshRef)) return undefined;
  return world.meshes.geometries[world.components.MeshRef.mesh[eid]!]?.name;
}

function refusal(scene: SceneDescription): Error {
  const world = createGhostlightWorld({ seed: 1 });
  try {
    spawnScene(world, scene);
  } catch (error) {
    return error as Error;
  }
  throw new Error('expected spawnScene to refuse the scene');
}

function withEntities(...entities: EntityDescription[]): SceneDescription {
  return { camera: PLAIN_CAMERA, entities };
}

describe('the room', () => {
  it('has a floor, walls on four sides, boxes and spheres, in at least 4 distinct materials', () => {
    const { world, ids } = spawnRoom();
    const c = world.components;
    const floor = ids.get('floor');
    expect(floor).toBeDefined();
    expect(meshName(world, floor!)).toBe('plane');
    expect(hasComponent(world, floor!, c.ObjectMaterial)).toBe(true);

    const player = ids.get('player')!;
    const start = c.Transformation.position[player]!;
    const solids = [...world.queries.staticColliders()];
    const boxes = solids.filter((eid) => meshName(world, eid) === 'box');
    // A wall on each side of the player: a solid box beyond it on that side, spanning across its path.
    for (const [axis, side] of [[0, 1], [0, -1], [2, 1], [2, -1]] as const) {
      const across = axis === 0 ? 2 : 0;
      const wall = boxes.find((eid) => {
        const p = c.Transformation.position[eid]!;
        const h = c.StaticCollider.halfExtents[eid]!;
        const beyond = side * (p[axis]! - start[axis]!) > h[axis]!;
        const spans = Math.abs(p[across]! - start[across]!) < h[across]!;
        return beyond && spans && h[across]! > 4 * h[axis]!;
      });
      expect(wall, `a wall on the ${side > 0 ? '+' : '-'}${'xyz'[axis]} side`).toBeDefined();
    }
    const walls = boxes.filter((eid) => {
      const h = c.StaticCollider.halfExtents[eid]!;
      return Math.max(h[0]!, h[2]!) > 4 * Math.min(h[0]!, h[2]!);
    });
    expect(walls.length).toBeGreaterThanOrEqual(4);
    expect(boxes.length - walls.length).toBeGreaterThanOrEqual(1);

    const litSpheres = [...world.queries.litDrawables()].filter(
      (eid) => meshName(world, eid)?.startsWith('sphere') && !hasComponent(world, eid, c.Ghost) && !hasComponent(world, eid, c.Player),
    );
    expect(litSpheres.length).toBeGreaterThanOrEqual(1);

    const materials = new Set(
      [...world.queries.litDrawables()].map((eid) =>
        JSON.stringify([toArray(c.ObjectMaterial.diffuse[eid]!), toArray(c.ObjectMaterial.specular[eid]!), c.ObjectMaterial.shininess[eid]]),
      ),
    );
    expect(materials.size).toBeGreaterThanOrEqual(4);
  });

  it('gives the player the seed’s light: colour (0.6, 0.3, 1.2), attenuation (0.1, 0.0, 1.0), enabled', () => {
    const { world, ids } = spawnRoom();
    const player = ids.get('player')!;
    const light = world.components.Light;
    expect(hasComponent(world, player, world.components.Player)).toBe(true);
    expect(toArray(light.color[player]!)).toEqual(f32([0.6, 0.3, 1.2]));
    expect(toArray(light.attenuation[player]!)).toEqual(f32([0.1, 0.0, 1.0]));
    expect(light.enabled[player]).toBe(true);
    expect(PLAYER_LIGHT.color).toEqual([0.6, 0.3, 1.2]);
    expect(PLAYER_LIGHT.attenuation).toEqual([0.1, 0.0, 1.0]);
    // It has a body to see it by, a collider and a steering.
    expect(hasComponent(world, player, world.components.Emissive)).toBe(true);
    expect(hasComponent(world, player, world.components.Collider)).toBe(true);
    expect(hasComponent(world, player, world.components.Steering)).toBe(true);
  });

  it('has at least 4 ghosts with lights and colliders', () => {
    const { world } = spawnRoom();
    const ghosts = [...world.queries.ghosts()];
    expect(ghosts.length).toBeGreaterThanOrEqual(4);
    for (const ghost of ghosts) {
      expect(hasComponent(world, ghost, world.components.Light)).toBe(true);
      expect(hasComponent(world, ghost, world.components.Transformation)).toBe(true);
      expect(hasComponent(world, ghost, world.components.Collider)).toBe(true);
      expect(toArray(world.components.Light.color[ghost]!).some((channel) => channel > 0)).toBe(true);
    }
  });

  it('makes the follow camera, following the player, the active camera', () => {
    const { world, ids } = spawnRoom();
    const { cameras, components: c } = world;
    expect(cameras.follow).toBeGreaterThanOrEqual(0);
    expect(cameras.active).toBe(cameras.follow);
    expect(c.FollowCamera.target[cameras.follow]).toBe(ids.get('player'));
    expect(hasComponent(world, cameras.follow, c.Camera)).toBe(true);
    expect(hasComponent(world, cameras.free, c.FreeCamera)).toBe(true);
  });

  it('starts with nothing moving inside a solid', () => {
    const { world } = spawnRoom();
    const { Transformation, StaticCollider, Collider } = world.components;
    for (const mover of world.queries.colliders()) {
      for (const solid of world.queries.staticColliders()) {
        const d = distanceToBox(Transformation.position[mover]!, Transformation.position[solid]!, StaticCollider.halfExtents[solid]!);
        expect(d, `${world.components.Name[mover]} against ${world.components.Name[solid]}`).toBeGreaterThanOrEqual(Collider.radius[mover]!);
      }
    }
  });

  it('runs for ten seconds, the player’s light in the LightSetup every frame, within MAX_LIGHT_COUNT', () => {
    const { world, ids } = spawnRoom(9);
    const player = ids.get('player')!;
    for (let frame = 0; frame < 600; frame++) {
      runFrame(world, DT);
      const sources = Array.from(world.lightSetup.source.subarray(0, world.lightSetup.count));
      expect(sources).toContain(player);
      expect(world.lightSetup.count).toBeLessThanOrEqual(8);
      expect(world.lightSetup.dropped).toBe(0);
    }
  });

  it('applies the scene’s global ambient, clear colour and ghost flicker settings', () => {
    const { world } = spawnRoom();
    const room = roomScene();
    expect(toArray(world.globalAmbient)).toEqual(f32([...room.globalAmbient!]));
    expect(toArray(world.clearColor)).toEqual(f32([...room.clearColor!]));
    expect(world.ghostFlicker).toMatchObject(room.ghostFlicker!);
  });
});

describe('spawnScene', () => {
  it('returns each entity’s id by name, and names the entities', () => {
    const { world, ids } = spawn([
      { name: 'one', position: [0, 0, 0] },
      { name: 'two', position: [1, 0, 0], light: { color: [1, 1, 1] } },
    ]);
    expect([...ids.keys()]).toEqual(['one', 'two']);
    expect(world.components.Name[ids.get('one')!]).toBe('one');
    expect(world.components.Name[ids.get('two')!]).toBe('two');
    expect(ids.get('one')).not.toBe(ids.get('two'));
  });

  it('gives a solid sphere of radius r half extents r', () => {
    for (const r of [0.45, 0.7, 2]) {
      const s = spawn([{ name: 'ball', mesh: 'sphere', position: [1, 2, 3], scale: r, solid: true, material: GREY }]);
      const half = toArray(s.world.components.StaticCollider.halfExtents[s.id('ball')]!);
      for (const h of half) expect(h).toBeCloseTo(r, 5);
    }
  });

  it('gives a solid box its scaled half size, and the box around it when rotated', () => {
    const s = spawn([
      { name: 'slab', mesh: 'box', position: [0, 0, 0], scale: [2, 1, 4], solid: true, material: GREY },
      { name: 'quarter', mesh: 'box', position: [0, 0, 0], scale: [2, 1, 4], rotation: [0, 90, 0], solid: true, material: GREY },
      { name: 'diamond', mesh: 'box', position: [0, 0, 0], rotation: [0, 45, 0], solid: true, material: GREY },
    ]);
    const half = (name: string): number[] => toArray(s.world.components.StaticCollider.halfExtents[s.id(name)]!);
    const close = (actual: number[], expected: number[]): void => expected.forEach((e, k) => expect(actual[k]).toBeCloseTo(e, 5));
    close(half('slab'), [1, 0.5, 2]);
    close(half('quarter'), [2, 0.5, 1]);
    close(half('diamond'), [Math.SQRT1_2, 0.5, Math.SQRT1_2]);
  });

  it('gives a collider a resting velocity when none is given, and a light its default attenuation', () => {
    const s = spawn([{ name: 'orb', position: [0, 1, 0], collider: { radius: 0.2 }, light: { color: [1, 0.5, 0] } }]);
    const orb = s.id('orb');
    expect(toArray(s.world.components.Velocity.linear[orb]!)).toEqual([0, 0, 0]);
    expect(s.world.components.Collider.bounce[orb]).toBe(false);
    expect(toArray(s.world.components.Light.attenuation[orb]!)).toEqual([0, 0, 1]);
  });

  it('without a follow camera, makes the free camera active, looking at lookAt', () => {
    const s = spawn([{ name: 'thing', position: [0, 0, 0] }], { camera: { position: [3, 4, 5], lookAt: [0, 0, 0] } });
    const { cameras } = s.world;
    expect(cameras.follow).toBe(-1);
    expect(cameras.active).toBe(cameras.free);
    runFrame(s.world, DT);
    expect(toArray(s.world.view.cameraPosition)).toEqual([3, 4, 5]);
  });
});

describe('spawnScene refuses', () => {
  const expectRefused = (scene: SceneDescription, ...parts: Array<string | RegExp>): void => {
    const error = refusal(scene);
    expect(error).toBeInstanceOf(GhostlightInputError);
    for (const part of parts) {
      if (typeof part === 'string') expect(error.message).toContain(part);
      else expect(error.message).toMatch(part);
    }
  };

  it('a duplicate name, naming it and where', () => {
    expectRefused(withEntities({ name: 'twin', position: [0, 0, 0] }, { name: 'twin', position: [1, 0, 0] }), 'scene.entities[1]', '"twin"', /twice/);
  });

  it('a missing or empty name', () => {
    expectRefused(withEntities({ name: 'ok', position: [0, 0, 0] }, { name: '', position: [0, 0, 0] }), 'scene.entities[1]', 'name');
  });

  it('an unknown mesh, naming the entity and the mesh', () => {
    expectRefused(
      withEntities({ name: 'odd', position: [0, 0, 0], mesh: 'cube' as unknown as 'box', material: GREY }),
      'entity "odd"',
      'mesh',
      '"cube"',
    );
  });

  it.each(['constructor', 'toString', 'hasOwnProperty', '__proto__'])(
    'a mesh named like an Object property ("%s"), as an unknown mesh',
    (mesh) => {
      expectRefused(withEntities({ name: 'odd', position: [0, 0, 0], mesh: mesh as 'box', material: GREY }), 'entity "odd"', 'mesh');
    },
  );

  it('an unknown follow target, naming it', () => {
    expectRefused(
      { camera: { ...PLAIN_CAMERA, follow: { target: 'nobody', distance: 4, height: 3 } }, entities: [{ name: 'player', position: [0, 0, 0] }] },
      'scene.camera.follow',
      '"nobody"',
    );
  });

  it('a camera whose lookAt equals its position', () => {
    expectRefused({ camera: { position: [1, 2, 3], lookAt: [1, 2, 3] }, entities: [] }, 'scene.camera', 'lookAt');
  });

  it('a camera with a bad position or field of view', () => {
    expectRefused({ camera: { position: [0, Number.NaN, 0], lookAt: [0, 0, -1] }, entities: [] }, 'scene.camera', 'position[1]');
    expectRefused({ camera: { position: [0, 0, 0], lookAt: [0, 0, -1], fovY: 180 }, entities: [] }, 'fovY');
  });

  it('a mesh with neither material nor emissive, naming the entity', () => {
    expectRefused(withEntities({ name: 'invisible', position: [0, 0, 0], mesh: 'box' }), 'entity "invisible"', 'material', 'emissive');
  });

  it('a solid without a mesh to size it, naming the entity', () => {
    expectRefused(withEntities({ name: 'phantom', position: [0, 0, 0], solid: true }), 'entity "phantom"', 'solid');
  });

  it('a ghost without a light, naming the entity', () => {
    expectRefused(withEntities({ name: 'ghost-dark', position: [0, 0, 0], ghost: true }), '("ghost-dark")', 'Light');
  });

  it('bad values inside an entity, naming the entity by id and name, and the field', () => {
    const scene = withEntities(
      { name: 'fine', position: [0, 0, 0] },
      { name: 'lamp', position: [0, 1, 0], light: { color: [0.5, -0.2, 0.1] } },
    );
    const error = refusal(scene);
    expect(error).toBeInstanceOf(GhostlightInputError);
    expect(error.message).toMatch(/Light of entity \d+ \("lamp"\): color\[1\]/);
    expectRefused(withEntities({ name: 'flat', position: [0, 0, 0], scale: [1, 0, 1] }), '("flat")', 'scale[1]');
    expectRefused(withEntities({ name: 'dull', position: [0, 0, 0], mesh: 'box', material: { diffuse: [1, 1, 1], shininess: 0.5 } }), '("dull")', 'shininess');
    expectRefused(withEntities({ name: 'slow', position: [0, 0, 0], player: { speed: 0 } }), '("slow")', 'speed');
  });

  it('bad ghost flicker settings, naming the field', () => {
    expectRefused({ ...withEntities(), ghostFlicker: { budget: -1 } }, 'scene.ghostFlicker', 'budget');
    expectRefused({ ...withEntities(), ghostFlicker: { budget: 1.5 } }, 'scene.ghostFlicker', 'budget');
    expectRefused({ ...withEntities(), ghostFlicker: { minInterval: 0 } }, 'scene.ghostFlicker', /interval/);
    expectRefused({ ...withEntities(), ghostFlicker: { minInterval: 0.5, maxInterval: 0.1 } }, 'scene.ghostFlicker', /interval/);
  });

  it('a bad global ambient or clear colour', () => {
    expectRefused({ ...withEntities(), globalAmbient: [0, -1, 0] }, 'globalAmbient[1]');
    expectRefused({ ...withEntities(), clearColor: [Number.NaN, 0, 0] }, 'clearColor[0]');
  });

  it('a follow camera with a negative stiffness (it would fly away from its target)', () => {
    expectRefused(
      {
        camera: { ...PLAIN_CAMERA, follow: { target: 'player', distance: 4, height: 3, stiffness: -4 } },
        entities: [{ name: 'player', position: [0, 0, 0] }],
      },
      'scene.camera.follow',
      'stiffness',
    );
  });

  it('a misspelt field at any level, instead of dropping it silently', () => {
    expectRefused(
      withEntities({ name: 'lamp', position: [0, 0, 0], lihgt: { color: [1, 1, 1] } } as unknown as EntityDescription),
      'entity "lamp": unknown field "lihgt"; expected one of name, position,',
    );
    expectRefused(
      withEntities({ name: 'lamp', position: [0, 0, 0], light: { colour: [1, 1, 1] } } as unknown as EntityDescription),
      'entity "lamp": light: unknown field "colour"; expected one of color, attenuation, enabled',
    );
    expectRefused({ camera: { ...PLAIN_CAMERA, fov: 50 }, entities: [] } as unknown as SceneDescription, 'scene.camera: unknown field "fov"');
    expectRefused({ camera: PLAIN_CAMERA, entities: [], ambient: [1, 1, 1] } as unknown as SceneDescription, 'scene: unknown field "ambient"');
  });

  it('flags that are not booleans, which would otherwise count as true', () => {
    expectRefused(withEntities({ name: 'crate', position: [0, 0, 0], mesh: 'box', material: GREY, solid: 'false' as unknown as boolean }), 'entity "crate": solid is "false"; expected true or false');
    expectRefused(
      withEntities({ name: 'orb', position: [0, 0, 0], collider: { radius: 1, bounce: 'no' as unknown as boolean } }),
      'bounce is "no"; expected true or false',
    );
  });

  it('a mesh with both a material and an emissive colour, or either without a mesh', () => {
    expectRefused(withEntities({ name: 'both', position: [0, 0, 0], mesh: 'box', material: GREY, emissive: [1, 1, 1] }), 'entity "both": has a mesh and both material and emissive');
    expectRefused(withEntities({ name: 'paint', position: [0, 0, 0], material: GREY }), 'entity "paint": has a material but no mesh');
    expectRefused(withEntities({ name: 'glow', position: [0, 0, 0], emissive: [1, 0, 0] }), 'entity "glow": has an emissive colour but no mesh');
  });

  it('custom geometry values as given, and one name used for two shapes', () => {
    const quad = { name: 'q', positions: [0, 0, 0, 1, 0, 0, 1, 0, 1], normals: [0, 1, 0, 0, 1, 0, 0, 1, 0], indices: [0, 2, 1] };
    expectRefused(withEntities({ name: 'bad', position: [0, 0, 0], material: GREY, mesh: { ...quad, positions: ['a', 0, 0, 1, 0, 0, 1, 0, 1] as unknown as number[] } }), 'entity "bad": mesh: positions[0] is a; expected a finite number');
    expectRefused(withEntities({ name: 'huge', position: [0, 0, 0], material: GREY, mesh: { ...quad, positions: [1e39, 0, 0, 1, 0, 0, 1, 0, 1] } }), 'entity "huge": mesh: positions[0] is 1e+39');
    expectRefused(
      withEntities(
        { name: 'first', position: [0, 0, 0], material: GREY, mesh: quad },
        { name: 'second', position: [0, 0, 0], material: GREY, mesh: { ...quad, positions: [0, 0, 0, 2, 0, 0, 2, 0, 2] } },
      ),
      'entity "second": geometry "custom:q": a different geometry already has this name',
    );
  });

  it('a follow camera at distance 0, which would have no direction to look in', () => {
    expectRefused(
      { camera: { ...PLAIN_CAMERA, follow: { target: 'player', distance: 0, height: 3 } }, entities: [{ name: 'player', position: [0, 0, 0] }] },
      'scene.camera.follow: distance is 0; expected a number > 0',
    );
  });

  it('something that is not a scene', () => {
    expectRefused(null as unknown as SceneDescription, 'scene');
    expectRefused({ camera: PLAIN_CAMERA } as unknown as SceneDescription, 'entities');
    expectRefused({ entities: [] } as unknown as SceneDescription, 'scene.camera');
  });
});
