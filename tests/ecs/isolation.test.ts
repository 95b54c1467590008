// Non-finite values that arise while a world runs are isolated, not fatal: a NaN or Infinity
// written into a component in the middle of a run of the room and of a maze level (or produced by a
// step of the frame) takes that one entity out of what is drawn, lit and simulated, reports it
// exactly once, and the frames go on with everything else moving and lighting. No non-finite number
// is left in the LightSetup, the view or the matrices of what is drawn. Node, no renderer.

import { readFileSync } from 'node:fs';
import { quat, vec3 } from 'gl-matrix';
import { afterEach, describe, expect, it, vi } from 'vitest';
import type { IsolationReport } from '../../src/ecs/isolationReport';
import { redraw, runFrame, type PipelineStep } from '../../src/ecs/pipeline';
import { MAZE_PIPELINE, MAZE_SIMULATION } from '../../src/maze/pipeline';
import type { GhostlightWorld } from '../../src/ecs/world';
import { roomScene } from '../../src/scene/room';
import { mazeWorld } from '../maze/mazeWorld';
import { DT, spawn, type Spawned } from './helpers';

function room(): Spawned & { reports: IsolationReport[] } {
  const spawned = spawn(roomScene().entities, { camera: roomScene().camera, ghostFlicker: roomScene().ghostFlicker, seed: 7 });
  const reports: IsolationReport[] = [];
  spawned.world.onIsolated = (report) => reports.push(report);
  return { ...spawned, reports };
}

const allFinite = (values: ArrayLike<number>): boolean => Array.from(values).every(Number.isFinite);

/**
 * What goes up to the GPU is finite: the LightSetup's lights, the view, every drawn entity's
 * matrices and colours. Collected, then asserted once: a maze has hundreds of drawables a frame.
 */
function expectUploadsFinite(world: GhostlightWorld): void {
  const bad: string[] = [];
  const setup = world.lightSetup;
  for (const [name, array] of [['position', setup.position], ['color', setup.color], ['attenuation', setup.attenuation]] as const) {
    if (!allFinite(array.subarray(0, setup.count * 3))) bad.push(`LightSetup.${name}`);
  }
  const { view } = world;
  for (const [name, matrix] of Object.entries({ view: view.view, projection: view.projection, viewProjection: view.viewProjection, cameraPosition: view.cameraPosition })) {
    if (!allFinite(matrix)) bad.push(`view.${name}`);
  }
  const { TransformationMatrix, ObjectMaterial, Emissive } = world.components;
  for (const eid of world.queries.litDrawables()) {
    const arrays = [TransformationMatrix.model[eid]!, TransformationMatrix.normal[eid]!, ObjectMaterial.diffuse[eid]!, ObjectMaterial.specular[eid]!, ObjectMaterial.ambient[eid]!];
    if (!arrays.every(allFinite)) bad.push(`lit entity ${eid}`);
  }
  for (const eid of world.queries.emissiveDrawables()) {
    if (!allFinite(TransformationMatrix.model[eid]!) || !allFinite(Emissive.color[eid]!)) bad.push(`emitter ${eid}`);
  }
  expect(bad, `frame ${world.time.frame}: non-finite numbers in what goes to the GPU`).toEqual([]);
}

function positionOf(world: GhostlightWorld, eid: number): number[] {
  return Array.from(world.components.Transformation.position[eid]!);
}

/** Whether the entity is in any of the frame's queries: what is drawn, lit, moved or checked. */
function inFrame(world: GhostlightWorld, eid: number): boolean {
  const q = world.queries;
  return [q.placed, q.lights, q.moving, q.colliders, q.staticColliders, q.transformed, q.litDrawables, q.emissiveDrawables, q.ghosts]
    .some((reader) => reader().includes(eid));
}

interface Corruption {
  what: string;
  /** The room entity written to. */
  entity: string;
  write(world: GhostlightWorld, eid: number): void;
  component: string;
  field: string;
}

const ROOM_CORRUPTIONS: Corruption[] = [
  { what: 'a NaN position of a roaming ghost', entity: 'ghost-rose', write: (w, e) => (w.components.Transformation.position[e]![0] = NaN), component: 'Transformation', field: 'position[0]' },
  { what: 'an infinite velocity of a ghost', entity: 'ghost-frost', write: (w, e) => (w.components.Velocity.linear[e]![2] = -Infinity), component: 'Velocity', field: 'linear[2]' },
  { what: 'a NaN colour of the lamp', entity: 'lamp', write: (w, e) => (w.components.Light.color[e]![1] = NaN), component: 'Light', field: 'color[1]' },
  { what: 'an attenuation that reaches 0, on the lamp', entity: 'lamp', write: (w, e) => vec3.set(w.components.Light.attenuation[e]!, 0, -1, 1), component: 'Light', field: 'attenuation' },
  { what: 'a NaN diffuse colour of a crate', entity: 'crate-wood', write: (w, e) => (w.components.ObjectMaterial.diffuse[e]![0] = NaN), component: 'ObjectMaterial', field: 'diffuse[0]' },
  { what: 'a shininess of 0.5 on a sphere', entity: 'sphere-metal', write: (w, e) => (w.components.ObjectMaterial.shininess[e] = 0.5), component: 'ObjectMaterial', field: 'shininess' },
  { what: 'a reflectance of 2', entity: 'sphere-metal', write: (w, e) => (w.components.ObjectMaterial.reflectance[e] = 2), component: 'ObjectMaterial', field: 'reflectance' },
  { what: 'a NaN reflectance', entity: 'sphere-metal', write: (w, e) => (w.components.ObjectMaterial.reflectance[e] = Number.NaN), component: 'ObjectMaterial', field: 'reflectance' },
  { what: 'a scale of 0 on the pillar', entity: 'pillar', write: (w, e) => (w.components.Transformation.scale[e]![1] = 0), component: 'Transformation', field: 'scale[1]' },
  { what: 'a zero rotation quaternion on a crate', entity: 'crate-lacquer', write: (w, e) => quat.set(w.components.Transformation.rotation[e]!, 0, 0, 0, 0), component: 'Transformation', field: 'rotation' },
  { what: 'a position beyond MAX_COORDINATE on a sphere', entity: 'sphere-gold', write: (w, e) => (w.components.Transformation.position[e]![1] = 2e12), component: 'Transformation', field: 'position[1]' },
  { what: 'a NaN emission of the player orb', entity: 'player', write: (w, e) => (w.components.Emissive.color[e]![2] = NaN), component: 'Emissive', field: 'color[2]' },
];

describe('the room, with a bad value written directly in the middle of a run', () => {
  it.each(ROOM_CORRUPTIONS)('$what: isolated and reported once, the rest goes on moving and lighting', ({ entity, write, component, field }) => {
    const { world, id, reports } = room();
    const bad = id(entity);
    const ghosts = ['ghost-ember', 'ghost-rose', 'ghost-frost', 'ghost-amber'].map(id).filter((eid) => eid !== bad);
    for (let i = 0; i < 30; i++) runFrame(world, DT, MAZE_PIPELINE);
    const drawnBefore = world.queries.litDrawables().length + world.queries.emissiveDrawables().length;
    expect(world.isolated).toEqual([]);

    write(world, bad);
    const badFrame = world.time.frame;
    const before = ghosts.map((eid) => positionOf(world, eid));
    for (let i = 0; i < 60; i++) {
      runFrame(world, DT, MAZE_PIPELINE);
      expectUploadsFinite(world);
      // Written again and again: still one report.
      if (i % 10 === 0) write(world, bad);
    }

    expect(world.failure).toBeNull();
    expect(world.time.frame).toBe(90);
    expect(reports).toHaveLength(1);
    expect(reports[0]).toMatchObject({ entity: bad, name: entity, component, field, frame: badFrame });
    expect(reports[0]!.message).toContain(`${component} of entity ${bad} ("${entity}"): ${field} `);
    expect(reports[0]!.message).toContain('is isolated: no longer drawn, lit or simulated');
    expect(world.isolated).toEqual(reports);
    expect(inFrame(world, bad)).toBe(false);
    // One fewer thing drawn: each of these is drawn (the lamp as its emitting bulb).
    const drawnAfter = world.queries.litDrawables().length + world.queries.emissiveDrawables().length;
    expect(drawnAfter).toBe(drawnBefore - 1);
    // The other ghosts went on moving, and stayed finite.
    ghosts.forEach((eid, k) => {
      expect(positionOf(world, eid)).not.toEqual(before[k]);
      expect(allFinite(positionOf(world, eid))).toBe(true);
    });
    // The lights other than an isolated one still shine: the player's light at least.
    expect(Array.from(world.lightSetup.source.subarray(0, world.lightSetup.count))).toContain(id('player') === bad ? id('lamp') : id('player'));
    if (component === 'Light') expect(Array.from(world.lightSetup.source.subarray(0, world.lightSetup.count))).not.toContain(bad);
  });

  it('a NaN position of the player, which the camera follows: the view holds still and stays finite', () => {
    const { world, id, reports } = room();
    const player = id('player');
    for (let i = 0; i < 20; i++) runFrame(world, DT, MAZE_PIPELINE);
    world.components.Transformation.position[player]![1] = NaN;
    for (let i = 0; i < 30; i++) {
      runFrame(world, DT, MAZE_PIPELINE);
      expectUploadsFinite(world);
    }
    expect(reports.map((r) => [r.entity, r.field])).toEqual([[player, 'position[1]']]);
    // The frame the NaN was found in had already eased the camera toward the player's last good
    // spot; from then on it holds.
    const held = Array.from(world.view.viewProjection);
    runFrame(world, DT, MAZE_PIPELINE);
    expect(Array.from(world.view.viewProjection)).toEqual(held);
    // The free camera still flies.
    world.input.pressed.add('toggleCamera');
    runFrame(world, DT, MAZE_PIPELINE);
    world.input.held.add('forward');
    for (let i = 0; i < 10; i++) runFrame(world, DT, MAZE_PIPELINE);
    expect(Array.from(world.view.viewProjection)).not.toEqual(held);
    expectUploadsFinite(world);
  });

  it('a camera set out of its limits is isolated and the view stays as the last good frame left it', () => {
    const { world, reports } = room();
    for (let i = 0; i < 10; i++) runFrame(world, DT, MAZE_PIPELINE);
    const active = world.cameras.active;
    const view = Array.from(world.view.viewProjection);
    world.components.Camera.near[active] = 0;
    for (let i = 0; i < 5; i++) runFrame(world, DT, MAZE_PIPELINE);
    expect(reports.map((r) => [r.entity, r.component, r.field, r.value])).toEqual([[active, 'Camera', 'near', 0]]);
    expect(Array.from(world.view.viewProjection)).toEqual(view);
    expectUploadsFinite(world);
  });
});

describe('the physics, with a bad body among good ones', () => {
  it('a NaN body, a body with NaN velocity and a box of infinite size carry nothing into the spheres around them', () => {
    const { world, id, reports } = room();
    const c = world.components;
    const crate = id('crate-wood');
    const pillar = id('pillar');
    const ghost = id('ghost-ember');
    const others = ['ghost-rose', 'ghost-frost', 'ghost-amber', 'player'].map(id);
    for (let i = 0; i < 10; i++) runFrame(world, DT, MAZE_PIPELINE);
    // Bodies sitting inside the boxes, so that collision meets the bad values this very frame.
    vec3.copy(c.Transformation.position[others[0]!]!, c.Transformation.position[crate]!);
    vec3.copy(c.Transformation.position[others[1]!]!, c.Transformation.position[pillar]!);
    vec3.set(c.StaticCollider.halfExtents[crate]!, Infinity, Infinity, Infinity);
    c.Transformation.position[pillar]![0] = NaN;
    vec3.set(c.Velocity.linear[ghost]!, NaN, 0, NaN);
    for (let i = 0; i < 120; i++) {
      runFrame(world, DT, MAZE_PIPELINE);
      for (const eid of others) {
        expect(allFinite(positionOf(world, eid)), `position of ${c.Name[eid]} at frame ${i}`).toBe(true);
        expect(allFinite(c.Velocity.linear[eid]!), `velocity of ${c.Name[eid]} at frame ${i}`).toBe(true);
      }
    }
    expect(reports.map((r) => [c.Name[r.entity], r.component, r.field]).sort()).toEqual([
      ['crate-wood', 'StaticCollider', 'halfExtents[0]'],
      ['ghost-ember', 'Velocity', 'linear[0]'],
      ['pillar', 'Transformation', 'position[0]'],
    ]);
    // The three were found in the frame they went bad, before any of it reached an upload.
    expect(new Set(reports.map((r) => r.frame))).toEqual(new Set([10]));
    expectUploadsFinite(world);
  });

  it('a step of the frame that produces NaN (here after Movement) isolates that entity before the draw', () => {
    const { world, id, reports } = room();
    const ghost = id('ghost-amber');
    let poisonAt = 15;
    const poison: PipelineStep = {
      name: 'Poison',
      run: (w) => {
        if (w.time.frame === poisonAt) w.components.Transformation.position[ghost]![2] = Infinity;
      },
    };
    const movement = MAZE_SIMULATION.findIndex((step) => step.name === 'Movement');
    const steps = [...MAZE_PIPELINE.slice(0, movement + 1), poison, ...MAZE_PIPELINE.slice(movement + 1)];
    for (let i = 0; i < 40; i++) {
      runFrame(world, DT, steps);
      expectUploadsFinite(world);
    }
    expect(reports.map((r) => [r.entity, r.field, r.frame])).toEqual([[ghost, 'position[2]', 15]]);
    poisonAt = -1;
  });
});

describe('a maze level, with bad values in the middle of play', () => {
  const level1 = readFileSync(new URL('../../public/levels/level1.txt', import.meta.url), 'utf8');

  it('a lamp’s NaN light, a pellet’s NaN position and a ghost made NaN by a step: each isolated once, the game plays on', () => {
    const w = mazeWorld(level1, { seed: 3 });
    const { world, maze } = w;
    const reports: IsolationReport[] = [];
    world.onIsolated = (report) => reports.push(report);
    const c = world.components;
    const lamp = world.queries.lights().find((eid) => c.Name[eid]?.startsWith('lamp'));
    expect(lamp, 'level 1 has a lamp').toBeDefined();
    const released = maze.ghosts[0]!;
    let poison = false;
    const gridMovement = MAZE_PIPELINE.findIndex((step) => step.name === 'GridMovement');
    const steps: PipelineStep[] = [
      ...MAZE_PIPELINE.slice(0, gridMovement + 1),
      { name: 'Poison', run: (wd) => { if (poison) wd.components.Transformation.position[released]![0] = NaN; } },
      ...MAZE_PIPELINE.slice(gridMovement + 1),
    ];
    world.input.pressed.add('left');
    for (let i = 0; i < 120; i++) runFrame(world, DT, steps);

    // The pellet farthest from the player, so that it is not eaten (and removed) meanwhile.
    const player = positionOf(world, w.player);
    const distance = (eid: number): number => Math.hypot(positionOf(world, eid)[0]! - player[0]!, positionOf(world, eid)[2]! - player[2]!);
    const pellet = Array.from(maze.pickupAt).filter((eid) => eid >= 0).sort((a, b) => distance(b) - distance(a))[0]!;
    c.Light.color[lamp!]![0] = NaN;
    c.Transformation.position[pellet]![1] = NaN;
    poison = true;
    // Back the way it came (open, as it came from there), so that it is moving while this runs.
    world.input.pressed.add('right');
    const playerBefore = positionOf(world, w.player);
    const others = maze.ghosts.filter((eid) => eid !== released);
    const othersBefore = others.map((eid) => positionOf(world, eid));
    for (let i = 0; i < 240; i++) {
      runFrame(world, DT, steps);
      expectUploadsFinite(world);
    }
    expect(world.failure).toBeNull();
    expect(reports.map((r) => [r.entity, r.component, r.field]).sort()).toEqual(
      [[lamp, 'Light', 'color[0]'], [pellet, 'Transformation', 'position[1]'], [released, 'Transformation', 'position[0]']].sort(),
    );
    for (const eid of [lamp!, pellet, released]) expect(inFrame(world, eid)).toBe(false);
    // The game went on: the player moved, the ghosts let out of the house meanwhile moved, all finite.
    expect(['playing', 'dying']).toContain(maze.phase);
    expect(positionOf(world, w.player)).not.toEqual(playerBefore);
    for (const eid of others) expect(allFinite(positionOf(world, eid))).toBe(true);
    expect(others.filter((eid, k) => positionOf(world, eid).join() !== othersBefore[k]!.join()).length).toBeGreaterThan(0);
  });

  it('even the player made NaN: isolated once, and the ghosts play on without a throw or a NaN', () => {
    const w = mazeWorld(level1, { seed: 5 });
    const { world, maze } = w;
    const reports: IsolationReport[] = [];
    world.onIsolated = (report) => reports.push(report);
    for (let i = 0; i < 60; i++) runFrame(world, DT, MAZE_PIPELINE);
    // After GridMovement, which would put a NaN position back on its cell centre.
    const gridMovement = MAZE_PIPELINE.findIndex((step) => step.name === 'GridMovement');
    const steps: PipelineStep[] = [
      ...MAZE_PIPELINE.slice(0, gridMovement + 1),
      { name: 'Poison', run: (wd) => { wd.components.Transformation.position[w.player]![2] = NaN; } },
      ...MAZE_PIPELINE.slice(gridMovement + 1),
    ];
    runFrame(world, DT, steps);
    const before = maze.ghosts.map((eid) => positionOf(world, eid));
    for (let i = 0; i < 600; i++) {
      runFrame(world, DT, MAZE_PIPELINE);
      expectUploadsFinite(world);
    }
    expect(reports.map((r) => [r.entity, r.field])).toEqual([[w.player, 'position[2]']]);
    for (const eid of maze.ghosts) expect(allFinite(positionOf(world, eid))).toBe(true);
    expect(maze.ghosts.filter((eid, k) => positionOf(world, eid).join() !== before[k]!.join()).length).toBeGreaterThan(1);
  });
});

describe('reporting', () => {
  afterEach(() => vi.restoreAllMocks());

  it('by default, one console.warn per isolated entity, with the report’s message', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const { world, id } = spawn(roomScene().entities, { camera: roomScene().camera });
    runFrame(world, DT, MAZE_PIPELINE);
    world.components.Transformation.position[id('sphere-moss')]![0] = NaN;
    world.components.Light.color[id('lamp')]![0] = -1;
    for (let i = 0; i < 10; i++) runFrame(world, DT, MAZE_PIPELINE);
    expect(warn).toHaveBeenCalledTimes(2);
    expect(warn.mock.calls.map((call) => call[0])).toEqual(world.isolated.map((report) => report.message));
    expect(warn.mock.calls[0]![0]).toMatch(/^Transformation of entity \d+ \("sphere-moss"\): position\[0\] is NaN; expected a finite number\. Frame 1: /);
  });

  it('redraw checks what game code wrote since the last frame before drawing it', () => {
    const { world, id, reports } = room();
    runFrame(world, DT, MAZE_PIPELINE);
    const crate = id('crate-lacquer');
    world.components.ObjectMaterial.specular[crate]![2] = Infinity;
    redraw(world);
    expect(reports.map((r) => [r.entity, r.field])).toEqual([[crate, 'specular[2]']]);
    expect(world.queries.litDrawables()).not.toContain(crate);
  });
});
