// Checks game control and the cameras: movement actions steer the player relative to the follow camera, toggleCamera swaps follow and free cameras, and the View follows the active camera.

import { vec3, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { pressAction, releaseAction, type Action } from '../../src/ecs/input';
import { runFrame } from '../../src/ecs/pipeline';
import type { CameraDescription } from '../../src/scene/description';
import { DT, GREY, runFrames, spawn, toArray, type Spawned } from './helpers';

const SPEED = 2;
const START: [number, number, number] = [0, 0.5, 0];

function scene(yawDegrees = 0, camera: Partial<CameraDescription> = {}): Spawned {
  return spawn(
    [
      { name: 'player', mesh: 'sphere', scale: 0.2, position: START, material: GREY, collider: { radius: 0.2 }, player: { speed: SPEED } },
      { name: 'marker', mesh: 'box', position: [5, 0, -5], material: GREY },
    ],
    {
      camera: {
        position: [1, 4, 6],
        lookAt: [0, 0.5, 0],
        follow: { target: 'player', distance: 4, height: 3, yaw: yawDegrees, stiffness: 4 },
        ...camera,
      },
    },
  );
}

function hold(s: Spawned, ...actions: Action[]): void {
  for (const action of actions) pressAction(s.world.input, action);
}

function release(s: Spawned, ...actions: Action[]): void {
  for (const action of actions) releaseAction(s.world.input, action);
}

function playerPosition(s: Spawned): number[] {
  return toArray(s.world.components.Transformation.position[s.id('player')]!);
}

function desired(s: Spawned): number[] {
  return toArray(s.world.components.Steering.desired[s.id('player')]!);
}

/** Clip-space x, y, z after the perspective divide, and w before it (the view-projection takes the offset from the camera). */
function project(s: Spawned, point: ArrayLike<number>): { x: number; y: number; z: number; w: number } {
  const camera = s.world.view.cameraPosition;
  const relative = [point[0]! - camera[0]!, point[1]! - camera[1]!, point[2]! - camera[2]!, 1];
  const clip = vec4.transformMat4(vec4.create(), relative, s.world.view.viewProjection);
  return { x: clip[0]! / clip[3]!, y: clip[1]! / clip[3]!, z: clip[2]! / clip[3]!, w: clip[3]! };
}

describe('GameControl: steering the player', () => {
  it.each<[Action, [number, number, number]]>([
    ['forward', [0, 0, -1]],
    ['back', [0, 0, 1]],
    ['left', [-1, 0, 0]],
    ['right', [1, 0, 0]],
  ])('%s with follow yaw 0 asks for speed toward %j and the player goes there', (action, direction) => {
    const s = scene();
    hold(s, action);
    runFrame(s.world, DT);
    const want = desired(s);
    for (let k = 0; k < 3; k++) expect(want[k]!).toBeCloseTo(direction[k]! * SPEED, 6);
    runFrames(s.world, 59);
    const moved = playerPosition(s).map((p, k) => p - START[k]!);
    const distance = Math.hypot(...moved);
    expect(distance).toBeGreaterThan(0.5);
    for (let k = 0; k < 3; k++) expect(moved[k]! / distance).toBeCloseTo(direction[k]!, 5);
  });

  it('normalises diagonal input to the player’s speed', () => {
    const s = scene();
    hold(s, 'forward', 'right');
    runFrame(s.world, DT);
    const want = desired(s);
    expect(Math.hypot(...want)).toBeCloseTo(SPEED, 5);
    expect(want[0]!).toBeCloseTo(SPEED / Math.SQRT2, 5);
    expect(want[2]!).toBeCloseTo(-SPEED / Math.SQRT2, 5);
    // Opposite keys cancel.
    hold(s, 'back');
    runFrame(s.world, DT);
    expect(desired(s)[2]).toBeCloseTo(0, 6);
    expect(desired(s)[0]).toBeCloseTo(SPEED, 5);
  });

  it('asks for nothing without input, and the player comes to a stop', () => {
    const s = scene();
    hold(s, 'forward');
    runFrames(s.world, 30);
    release(s, 'forward');
    runFrame(s.world, DT);
    expect(Math.hypot(...desired(s))).toBe(0);
    runFrames(s.world, 240);
    const stopped = playerPosition(s);
    runFrames(s.world, 30);
    const later = playerPosition(s);
    for (let k = 0; k < 3; k++) expect(later[k]!).toBeCloseTo(stopped[k]!, 4);
  });

  it.each([90, -135, 30])('moves relative to a follow camera at yaw %s°: forward is away from the camera, right is to its right', (yaw) => {
    const s = scene(yaw);
    runFrame(s.world, DT);
    const camera = s.world.view.cameraPosition;
    const player = playerPosition(s);
    const away = vec3.normalize(vec3.create(), [player[0]! - camera[0]!, 0, player[2]! - camera[2]!]);
    const rightward = vec3.cross(vec3.create(), away, [0, 1, 0]);

    hold(s, 'forward');
    runFrame(s.world, DT);
    const forward = desired(s);
    for (let k = 0; k < 3; k++) expect(forward[k]!).toBeCloseTo(away[k]! * SPEED, 5);

    release(s, 'forward');
    hold(s, 'right');
    runFrame(s.world, DT);
    const right = desired(s);
    for (let k = 0; k < 3; k++) expect(right[k]!).toBeCloseTo(rightward[k]! * SPEED, 5);
  });
});

describe('GameControl: toggleCamera', () => {
  it('switches the active camera between follow and free on each press, not while held', () => {
    const s = scene();
    const { cameras } = s.world;
    expect(cameras.follow).toBeGreaterThanOrEqual(0);
    expect(cameras.free).toBeGreaterThanOrEqual(0);
    expect(cameras.follow).not.toBe(cameras.free);
    expect(cameras.active).toBe(cameras.follow);

    hold(s, 'toggleCamera');
    runFrame(s.world, DT);
    expect(cameras.active).toBe(cameras.free);
    runFrames(s.world, 10);
    expect(cameras.active).toBe(cameras.free);

    release(s, 'toggleCamera');
    runFrame(s.world, DT);
    hold(s, 'toggleCamera');
    runFrame(s.world, DT);
    expect(cameras.active).toBe(cameras.follow);
  });

  it('while free, the player stands still and the free camera flies along its view direction', () => {
    const s = scene(0, { position: [0, 4, 6], lookAt: [0, 1, 0] });
    const { cameras, components: c } = s.world;
    hold(s, 'toggleCamera');
    runFrame(s.world, DT);
    release(s, 'toggleCamera');
    expect(cameras.active).toBe(cameras.free);
    const freeStart = toArray(c.Transformation.position[cameras.free]!);
    const playerStart = playerPosition(s);

    hold(s, 'forward');
    runFrames(s.world, 60, () => expect(Math.hypot(...desired(s))).toBe(0));
    expect(playerPosition(s)).toEqual(playerStart);
    const freeEnd = toArray(c.Transformation.position[cameras.free]!);
    const moved = freeEnd.map((p, k) => p - freeStart[k]!);
    const length = Math.hypot(...moved);
    expect(length).toBeGreaterThan(0.5);
    const look = vec3.normalize(vec3.create(), [0 - 0, 1 - 4, 0 - 6]);
    for (let k = 0; k < 3; k++) expect(moved[k]! / length).toBeCloseTo(look[k]!, 4);
    // The view moves with it.
    expect(toArray(s.world.view.cameraPosition)).toEqual(freeEnd);
  });

  it('while free, up raises the camera and turning keeps its position', () => {
    const s = scene();
    const { cameras, components: c } = s.world;
    hold(s, 'toggleCamera');
    runFrame(s.world, DT);
    const start = toArray(c.Transformation.position[cameras.free]!);
    hold(s, 'up');
    runFrames(s.world, 30);
    release(s, 'up');
    const raised = toArray(c.Transformation.position[cameras.free]!);
    expect(raised[1]!).toBeGreaterThan(start[1]! + 0.5);
    expect(raised[0]).toBeCloseTo(start[0]!, 5);
    expect(raised[2]).toBeCloseTo(start[2]!, 5);

    const yaw = c.FreeCamera.yaw[cameras.free]!;
    hold(s, 'left');
    runFrames(s.world, 30);
    expect(c.FreeCamera.yaw[cameras.free]!).toBeGreaterThan(yaw);
    expect(toArray(c.Transformation.position[cameras.free]!)).toEqual(raised);
  });

  it('leaves the follow camera in charge again after toggling back, and the player moves again', () => {
    const s = scene();
    hold(s, 'toggleCamera');
    runFrame(s.world, DT);
    release(s, 'toggleCamera');
    hold(s, 'toggleCamera');
    runFrame(s.world, DT);
    release(s, 'toggleCamera');
    expect(s.world.cameras.active).toBe(s.world.cameras.follow);
    hold(s, 'forward');
    runFrames(s.world, 30);
    expect(playerPosition(s)[2]!).toBeLessThan(START[2] - 0.2);
  });
});

describe('Cameras and the View', () => {
  it('places the follow camera behind and above its target on the first frame', () => {
    const s = scene(0);
    runFrame(s.world, DT);
    const camera = toArray(s.world.components.Transformation.position[s.world.cameras.follow]!);
    expect(camera[0]).toBeCloseTo(START[0], 5);
    expect(camera[1]).toBeCloseTo(START[1] + 3, 5);
    expect(camera[2]).toBeCloseTo(START[2] + 4, 5);
  });

  it('lets the follow camera lag behind a moving target and catch up once it stops', () => {
    const s = scene(0);
    runFrame(s.world, DT);
    hold(s, 'forward');
    runFrames(s.world, 60);
    const follow = s.world.cameras.follow;
    const lagging = toArray(s.world.components.Transformation.position[follow]!);
    const player = playerPosition(s);
    // Moving toward -z, the camera trails further than its distance of 4.
    expect(lagging[2]! - player[2]!).toBeGreaterThan(4 + 0.05);
    release(s, 'forward');
    runFrames(s.world, 600);
    const settled = toArray(s.world.components.Transformation.position[follow]!);
    const stopped = playerPosition(s);
    expect(settled[0]).toBeCloseTo(stopped[0]!, 3);
    expect(settled[1]).toBeCloseTo(stopped[1]! + 3, 3);
    expect(settled[2]).toBeCloseTo(stopped[2]! + 4, 3);
  });

  it('View.cameraPosition is the active camera’s position, follow or free', () => {
    const s = scene(45);
    const { cameras, components: c } = s.world;
    hold(s, 'forward');
    runFrames(s.world, 20, () => expect(toArray(s.world.view.cameraPosition)).toEqual(toArray(c.Transformation.position[cameras.active]!)));
    expect(cameras.active).toBe(cameras.follow);
    pressAction(s.world.input, 'toggleCamera');
    runFrames(s.world, 20, () => expect(toArray(s.world.view.cameraPosition)).toEqual(toArray(c.Transformation.position[cameras.active]!)));
    expect(cameras.active).toBe(cameras.free);
    expect(toArray(s.world.view.cameraPosition)).not.toEqual(toArray(c.Transformation.position[cameras.follow]!));
  });

  it('viewProjection maps the follow target to the centre of clip space, frame after frame', () => {
    const s = scene(30);
    hold(s, 'forward', 'left');
    runFrames(s.world, 90, () => {
      const target = project(s, s.world.components.Transformation.position[s.id('player')]!);
      expect(target.w).toBeGreaterThan(0);
      expect(Math.abs(target.x)).toBeLessThan(1e-5);
      expect(Math.abs(target.y)).toBeLessThan(1e-5);
      expect(target.z).toBeGreaterThan(-1);
      expect(target.z).toBeLessThan(1);
    });
    // A point off to the side does not land in the centre: the test can tell.
    const marker = project(s, s.world.components.Transformation.position[s.id('marker')]!);
    expect(Math.hypot(marker.x, marker.y)).toBeGreaterThan(0.05);
  });

  it('the free camera’s viewProjection centres the point straight ahead of it', () => {
    const s = scene(0, { position: [2, 3, 5], lookAt: [-1, 0.5, -2] });
    pressAction(s.world.input, 'toggleCamera');
    runFrame(s.world, DT);
    const eye: [number, number, number] = [2, 3, 5];
    const ahead = vec3.scaleAndAdd(vec3.create(), eye, vec3.normalize(vec3.create(), [-3, -2.5, -7]), 3);
    const centre = project(s, ahead);
    expect(Math.abs(centre.x)).toBeLessThan(1e-4);
    expect(Math.abs(centre.y)).toBeLessThan(1e-4);
    expect(centre.w).toBeGreaterThan(0);
  });

  it('uses the view’s aspect for the projection', () => {
    const s = scene(0);
    s.world.view.aspect = 2;
    runFrame(s.world, DT);
    const p = s.world.view.projection;
    // For a perspective matrix, m[0] = m[5] / aspect.
    expect(p[0]!).toBeCloseTo(p[5]! / 2, 6);
  });
});
