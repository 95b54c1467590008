// Checks the physics systems: Velocity eases toward Steering.desired, Movement integrates positions, and Collision keeps moving spheres out of solid boxes (sliding along them, or bouncing).

import { vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { createNamedEntity, setSteering, setTransformation, setVelocity } from '../../src/ecs/entities';
import { pressAction } from '../../src/ecs/input';
import { runFrame } from '../../src/ecs/pipeline';
import { movementSystem } from '../../src/ecs/systems/movement';
import { velocitySystem } from '../../src/ecs/systems/velocity';
import { createGhostlightWorld, type GhostlightWorld } from '../../src/ecs/world';
import { createRandom } from '../../src/core/random';
import { roomScene } from '../../src/scene/room';
import { spawnScene } from '../../src/scene/spawn';
import type { CameraDescription, EntityDescription } from '../../src/scene/description';
import { DT, GREY, distanceToBox, runFrames, spawn, toArray, type Spawned } from './helpers';

type V3 = [number, number, number];

function steered(world: GhostlightWorld, velocity: V3, desired: V3, responsiveness: number): number {
  const eid = createNamedEntity(world, 'mover');
  setTransformation(world, eid, { position: [0, 0, 0] });
  setVelocity(world, eid, velocity);
  setSteering(world, eid, responsiveness);
  vec3.set(world.components.Steering.desired[eid]!, ...desired);
  return eid;
}

function stepVelocity(world: GhostlightWorld, delta: number, times: number): void {
  world.time.delta = delta;
  for (let i = 0; i < times; i++) velocitySystem(world);
}

describe('Velocity', () => {
  it('eases exponentially toward Steering.desired: v(t) = desired + (v0 − desired)·e^(−k·t)', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const v0: V3 = [-2, 0.5, 1];
    const desired: V3 = [3, 0, -1];
    const k = 6;
    const eid = steered(world, v0, desired, k);
    for (let frame = 1; frame <= 90; frame++) {
      stepVelocity(world, DT, 1);
      const decay = Math.exp(-k * frame * DT);
      const v = world.components.Velocity.linear[eid]!;
      for (let axis = 0; axis < 3; axis++) {
        expect(v[axis]!).toBeCloseTo(desired[axis]! + (v0[axis]! - desired[axis]!) * decay, 5);
      }
    }
  });

  it('never overshoots: each component stays on its starting side of desired, even for huge steps', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const v0: V3 = [-2, 4, 0];
    const desired: V3 = [3, -1, 0];
    const eid = steered(world, v0, desired, 10);
    for (const delta of [DT, 0.1, 0.5, 5, 1000]) {
      stepVelocity(world, delta, 3);
      const v = world.components.Velocity.linear[eid]!;
      expect(v[0]!).toBeLessThanOrEqual(desired[0] + 1e-6);
      expect(v[1]!).toBeGreaterThanOrEqual(desired[1] - 1e-6);
    }
    // After a thousand-second step it has arrived, and is exactly there rather than beyond.
    expect(toArray(world.components.Velocity.linear[eid]!)).toEqual([3, -1, 0]);
  });

  it('is frame-rate independent: 60 steps of 1/60 s equal 6 steps of 1/6 s', () => {
    const fine = createGhostlightWorld({ seed: 1 });
    const coarse = createGhostlightWorld({ seed: 1 });
    const a = steered(fine, [0, 0, 0], [2, 0, -2], 4);
    const b = steered(coarse, [0, 0, 0], [2, 0, -2], 4);
    stepVelocity(fine, 1 / 60, 60);
    stepVelocity(coarse, 1 / 6, 6);
    const va = fine.components.Velocity.linear[a]!;
    const vb = coarse.components.Velocity.linear[b]!;
    for (let axis = 0; axis < 3; axis++) expect(va[axis]!).toBeCloseTo(vb[axis]!, 5);
    expect(va[0]!).toBeCloseTo(2 * (1 - Math.exp(-4)), 5);
  });

  it('changes nothing over a zero step, and leaves entities without Steering alone', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = steered(world, [1, 2, 3], [0, 0, 0], 10);
    const drifting = createNamedEntity(world, 'drifting');
    setTransformation(world, drifting, { position: [0, 0, 0] });
    setVelocity(world, drifting, [4, 5, 6]);
    stepVelocity(world, 0, 1);
    expect(toArray(world.components.Velocity.linear[eid]!)).toEqual([1, 2, 3]);
    stepVelocity(world, 0.5, 4);
    expect(toArray(world.components.Velocity.linear[drifting]!)).toEqual([4, 5, 6]);
  });
});

describe('Movement', () => {
  it('integrates position by velocity × delta, and moves nothing without a Velocity', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const mover = createNamedEntity(world, 'mover');
    setTransformation(world, mover, { position: [1, 2, 3] });
    setVelocity(world, mover, [0.5, -1, 2]);
    const still = createNamedEntity(world, 'still');
    setTransformation(world, still, { position: [7, 7, 7] });
    world.time.delta = 0.1;
    for (let i = 0; i < 20; i++) movementSystem(world);
    const p = world.components.Transformation.position[mover]!;
    expect(p[0]!).toBeCloseTo(1 + 0.5 * 2, 5);
    expect(p[1]!).toBeCloseTo(2 - 1 * 2, 5);
    expect(p[2]!).toBeCloseTo(3 + 2 * 2, 5);
    expect(toArray(world.components.Transformation.position[still]!)).toEqual([7, 7, 7]);
  });
});

const FOLLOW: CameraDescription = {
  position: [0, 3, 4],
  lookAt: [0, 0.5, 0],
  follow: { target: 'player', distance: 4, height: 3, yaw: 0 },
};

/** A long wall across -z: its near face is at z = -2.5, spanning x from -10 to 10, y from 0 to 1. */
const WALL: EntityDescription = { name: 'wall', mesh: 'box', position: [0, 0.5, -3], scale: [20, 1, 1], solid: true, material: GREY };
const WALL_FACE_Z = -2.5;
const RADIUS = 0.3;

function wallScene(): Spawned {
  return spawn(
    [WALL, { name: 'player', mesh: 'sphere', scale: RADIUS, position: [0, 0.5, 0], material: GREY, collider: { radius: RADIUS }, player: { speed: 3 } }],
    { camera: FOLLOW },
  );
}

function distanceTo(scene: Spawned, mover: number, box: number): number {
  const { Transformation, StaticCollider } = scene.world.components;
  return distanceToBox(Transformation.position[mover]!, Transformation.position[box]!, StaticCollider.halfExtents[box]!);
}

describe('Collision: sliding', () => {
  it('a player driven into a solid box never ends up overlapping it, and comes to rest against it', () => {
    const scene = wallScene();
    const player = scene.id('player');
    const wall = scene.id('wall');
    pressAction(scene.world.input, 'forward');
    runFrames(scene.world, 300, () => expect(distanceTo(scene, player, wall)).toBeGreaterThanOrEqual(RADIUS - 1e-6));
    // It got there: touching the face, not stopped short of it.
    expect(distanceTo(scene, player, wall)).toBeLessThan(RADIUS + 0.01);
    expect(scene.world.components.Transformation.position[player]![2]!).toBeCloseTo(WALL_FACE_Z + RADIUS, 2);
  });

  it('never overlaps at larger time steps either', () => {
    const scene = wallScene();
    const player = scene.id('player');
    const wall = scene.id('wall');
    pressAction(scene.world.input, 'forward');
    runFrames(scene.world, 100, () => expect(distanceTo(scene, player, wall)).toBeGreaterThanOrEqual(RADIUS - 1e-6), 0.1);
  });

  it('slides along the box: the tangential part of the motion is kept', () => {
    const scene = wallScene();
    const player = scene.id('player');
    const wall = scene.id('wall');
    const position = scene.world.components.Transformation.position[player]!;
    pressAction(scene.world.input, 'forward');
    pressAction(scene.world.input, 'right');
    // Long enough to reach the wall and get up to speed along it.
    runFrames(scene.world, 150, () => expect(distanceTo(scene, player, wall)).toBeGreaterThanOrEqual(RADIUS - 1e-6));
    expect(distanceTo(scene, player, wall)).toBeLessThan(RADIUS + 0.01);
    const before = toArray(position);
    const frames = 60;
    runFrames(scene.world, frames, () => expect(distanceTo(scene, player, wall)).toBeGreaterThanOrEqual(RADIUS - 1e-6));
    const after = toArray(position);
    const alongX = (after[0]! - before[0]!) / (frames * DT);
    // Full tangential speed of a diagonal at speed 3: 3/√2 along x, none lost to the wall.
    expect(alongX).toBeCloseTo(3 / Math.SQRT2, 1);
    expect(Math.abs(after[2]! - before[2]!)).toBeLessThan(1e-4);
  });

  it('pushes a sphere that starts inside a box out through the nearest face', () => {
    const scene = spawn([
      { name: 'block', mesh: 'box', position: [0, 0, 0], scale: 2, solid: true, material: GREY },
      { name: 'stuck', position: [0.8, 0.1, -0.2], collider: { radius: 0.25 } },
    ]);
    runFrame(scene.world, DT);
    const p = toArray(scene.world.components.Transformation.position[scene.id('stuck')]!);
    expect(p[0]!).toBeCloseTo(1.25, 5);
    expect(p[1]!).toBeCloseTo(0.1, 5);
    expect(p[2]!).toBeCloseTo(-0.2, 5);
    expect(distanceTo(scene, scene.id('stuck'), scene.id('block'))).toBeGreaterThanOrEqual(0.25 - 1e-6);
  });

  it('pushes a sphere that starts partly overlapping a box out to touching distance', () => {
    const scene = spawn([
      { name: 'block', mesh: 'box', position: [0, 0, 0], scale: 2, solid: true, material: GREY },
      { name: 'grazing', position: [0, 0, 1.1], collider: { radius: 0.25 } },
    ]);
    runFrame(scene.world, DT);
    expect(distanceTo(scene, scene.id('grazing'), scene.id('block'))).toBeCloseTo(0.25, 5);
  });

  it('never overlaps either of two boxes it is pressed between', () => {
    // A sphere of radius r in the notch between box A's vertical edge and box B's face, driven
    // diagonally into it: sliding off B must not push it into A.
    const r = 0.5;
    const a = r / Math.SQRT2;
    const scene = spawn(
      [
        { name: 'A', mesh: 'box', position: [0, 0, 0], scale: 2, solid: true, material: GREY },
        // B's face is 2e-3 beyond touching distance, so the sphere starts clear of both boxes.
        { name: 'B', mesh: 'box', position: [1 + a + r + 2e-3 + 1, 0, 0], scale: 2, solid: true, material: GREY },
        { name: 'player', position: [1 + a + 1e-3, 0, 1 + a + 1e-3], collider: { radius: r }, player: { speed: 3 } },
      ],
      { camera: { ...FOLLOW, position: [3, 3, 6] } },
    );
    const player = scene.id('player');
    pressAction(scene.world.input, 'forward');
    pressAction(scene.world.input, 'right');
    expect(distanceTo(scene, player, scene.id('A'))).toBeGreaterThan(r);
    expect(distanceTo(scene, player, scene.id('B'))).toBeGreaterThan(r);
    let closestA = Infinity;
    let closestB = Infinity;
    runFrames(scene.world, 120, () => {
      closestA = Math.min(closestA, distanceTo(scene, player, scene.id('A')));
      closestB = Math.min(closestB, distanceTo(scene, player, scene.id('B')));
    });
    expect(closestB).toBeGreaterThanOrEqual(r - 1e-6);
    expect(closestA).toBeGreaterThanOrEqual(r - 1e-6);
  });
});

describe('Collision: bouncing', () => {
  it('a bouncing ghost reverses the normal component of its velocity and keeps the rest', () => {
    const scene = spawn([
      WALL,
      { name: 'ghost', position: [0, 0.5, 0], velocity: [0.5, 0, -2], collider: { radius: RADIUS, bounce: true } },
    ]);
    const ghost = scene.id('ghost');
    const wall = scene.id('wall');
    const velocity = scene.world.components.Velocity.linear[ghost]!;
    const seen: number[][] = [];
    runFrames(scene.world, 180, () => {
      expect(distanceTo(scene, ghost, wall)).toBeGreaterThanOrEqual(RADIUS - 1e-6);
      seen.push(toArray(velocity));
    });
    expect(seen[0]).toEqual([0.5, 0, -2]);
    const last = seen[seen.length - 1]!;
    expect(last[0]!).toBeCloseTo(0.5, 6);
    expect(last[1]!).toBeCloseTo(0, 6);
    expect(last[2]!).toBeCloseTo(2, 6);
    // It flew off the wall again.
    expect(scene.world.components.Transformation.position[ghost]![2]!).toBeGreaterThan(WALL_FACE_Z + RADIUS + 1);
    // One bounce, and nothing in between: every recorded velocity is one of the two.
    for (const v of seen) expect(Math.abs(v[2]!)).toBeCloseTo(2, 6);
  });

  it('keeps its speed when it bounces off a box’s corner edge', () => {
    const scene = spawn([
      { name: 'block', mesh: 'box', position: [0, 0, 0], scale: 2, solid: true, material: GREY },
      { name: 'ghost', position: [3, 0, 2.2], velocity: [-1.5, 0, -1], collider: { radius: 0.4, bounce: true } },
    ]);
    const ghost = scene.id('ghost');
    const velocity = scene.world.components.Velocity.linear[ghost]!;
    const speed = vec3.length(velocity);
    const start = toArray(velocity);
    runFrames(scene.world, 240, () => {
      expect(distanceTo(scene, ghost, scene.id('block'))).toBeGreaterThanOrEqual(0.4 - 1e-6);
      expect(vec3.length(velocity)).toBeCloseTo(speed, 5);
    });
    // It did hit: the velocity was turned.
    expect(toArray(velocity)).not.toEqual(start);
  });
});

describe('Collision in the room', () => {
  it('keeps the player and the ghosts out of every solid over a long random walk', () => {
    const world = createGhostlightWorld({ seed: 2024 });
    const ids = spawnScene(world, roomScene());
    const { Transformation, StaticCollider, Collider } = world.components;
    const solids = world.queries.staticColliders().slice();
    const movers = world.queries.colliders().slice();
    expect(solids.length).toBeGreaterThanOrEqual(8);
    expect(movers).toContain(ids.get('player'));
    const choices = createRandom(555);
    const moves = ['forward', 'back', 'left', 'right'] as const;
    let worst = Infinity;
    for (let frame = 0; frame < 3000; frame++) {
      if (frame % 30 === 0) {
        world.input.held.clear();
        for (const move of moves) if (choices.next() < 0.4) pressAction(world.input, move);
      }
      runFrame(world, DT);
      for (const mover of movers) {
        for (const solid of solids) {
          const gap = distanceToBox(Transformation.position[mover]!, Transformation.position[solid]!, StaticCollider.halfExtents[solid]!) - Collider.radius[mover]!;
          worst = Math.min(worst, gap);
        }
      }
    }
    expect(worst).toBeGreaterThanOrEqual(-1e-6);
  });
});
