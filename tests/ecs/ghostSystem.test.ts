// Checks the seed's GhostSystem: flicker reproducible per seed and time step, at most `budget` ghost lights at once, every ghost lit in time, and no light but the ghosts' ever switched.

import { describe, expect, it } from 'vitest';
import type { EntityDescription, SceneDescription } from '../../src/scene/description';
import { DT, GREY, runFrames, spawn, type Spawned } from './helpers';

const GHOSTS = ['ghost-a', 'ghost-b', 'ghost-c', 'ghost-d', 'ghost-e'];

function ghost(name: string, index: number, enabled = false): EntityDescription {
  return {
    name,
    mesh: 'sphere',
    scale: 0.3,
    material: GREY,
    position: [index * 2 - 4, 1, -3],
    light: { color: [1, 0.3 + index * 0.1, 0.2], attenuation: [0.25, 0.3, 1], enabled },
    ghost: true,
  };
}

function ghostScene(seed: number, flicker: SceneDescription['ghostFlicker'] = { budget: 2 }, ghostsEnabled = false): Spawned {
  return spawn(
    [
      { name: 'player', position: [0, 0.5, 0], light: { color: [0.6, 0.3, 1.2], attenuation: [0.1, 0, 1] } },
      { name: 'lamp', position: [3, 2, 3], light: { color: [0.6, 0.45, 0.3], attenuation: [0.05, 0.15, 1] } },
      ...GHOSTS.map((name, i) => ghost(name, i, ghostsEnabled)),
    ],
    { seed, ghostFlicker: flicker },
  );
}

function litGhosts(scene: Spawned): string[] {
  return GHOSTS.filter((name) => scene.world.components.Light.enabled[scene.id(name)]);
}

/** The set of lit ghosts after each of `frames` frames, as strings like "ghost-a,ghost-d". */
function flickerSequence(scene: Spawned, frames: number, delta = DT): string[] {
  const sequence: string[] = [];
  runFrames(scene.world, frames, () => sequence.push(litGhosts(scene).join(',')), delta);
  return sequence;
}

describe('GhostSystem', () => {
  it('flickers the same way for the same seed and time step', () => {
    const first = flickerSequence(ghostScene(1234), 300);
    const second = flickerSequence(ghostScene(1234), 300);
    expect(second).toEqual(first);
    // Not trivially equal: the set of lit ghosts really changes over the run.
    expect(new Set(first).size).toBeGreaterThanOrEqual(3);
  });

  it('flickers differently for different seeds', () => {
    const sequences = [1, 2, 3, 0xdeadbeef].map((seed) => flickerSequence(ghostScene(seed), 300).join('|'));
    expect(new Set(sequences).size).toBe(sequences.length);
  });

  it('never has more than budget ghost lights on at once', () => {
    for (const budget of [1, 2, 3]) {
      const scene = ghostScene(99, { budget });
      let most = 0;
      runFrames(scene.world, 1200, () => {
        const lit = litGhosts(scene).length;
        expect(lit).toBeLessThanOrEqual(budget);
        most = Math.max(most, lit);
      });
      expect(most).toBe(budget);
    }
  });

  it('holds to the budget even when the scene starts with every ghost light on', () => {
    const scene = ghostScene(5, { budget: 2 }, true);
    expect(litGhosts(scene)).toEqual(GHOSTS);
    runFrames(scene.world, 300, () => expect(litGhosts(scene).length).toBeLessThanOrEqual(2));
  });

  it('lights every ghost at some point over a long run', () => {
    const scene = ghostScene(77, { budget: 1 });
    const everLit = new Set<string>();
    runFrames(scene.world, 60 * 60, () => litGhosts(scene).forEach((name) => everLit.add(name)));
    expect([...everLit].sort()).toEqual([...GHOSTS].sort());
  });

  it('keeps every ghost dark with budget 0, even ghosts that start lit', () => {
    const scene = ghostScene(3, { budget: 0 }, true);
    runFrames(scene.world, 600, () => expect(litGhosts(scene)).toEqual([]));
  });

  it('lights every ghost when the budget covers them all', () => {
    const scene = ghostScene(3, { budget: GHOSTS.length + 3 });
    runFrames(scene.world, 120, () => expect(litGhosts(scene)).toEqual(GHOSTS));
  });

  it('never touches the player’s light or any other non-ghost light', () => {
    const scene = ghostScene(8, { budget: 2 });
    const { Light } = scene.world.components;
    const player = scene.id('player');
    const lamp = scene.id('lamp');
    const playerColor = Array.from(Light.color[player]!);
    runFrames(scene.world, 600, () => {
      expect(Light.enabled[player]).toBe(true);
      expect(Light.enabled[lamp]).toBe(true);
    });
    // Switched off by game code, they stay off: the GhostSystem does not pick them either.
    Light.enabled[player] = false;
    Light.enabled[lamp] = false;
    runFrames(scene.world, 600, () => {
      expect(Light.enabled[player]).toBe(false);
      expect(Light.enabled[lamp]).toBe(false);
    });
    expect(Array.from(Light.color[player]!)).toEqual(playerColor);
  });

  it('changes the lit set no faster than minInterval allows', () => {
    const minInterval = 0.2;
    const scene = ghostScene(21, { budget: 2, minInterval, maxInterval: 0.3 });
    const sequence = flickerSequence(scene, 1800);
    let last = -Infinity;
    let changes = 0;
    for (let frame = 1; frame < sequence.length; frame++) {
      if (sequence[frame] === sequence[frame - 1]) continue;
      const time = frame * DT;
      expect(time - last).toBeGreaterThanOrEqual(minInterval - DT - 1e-9);
      last = time;
      changes++;
    }
    // 30 s at one redistribution per 0.2–0.3 s: a hundred or so, most of them a change.
    expect(changes).toBeGreaterThan(50);
    expect(changes).toBeLessThanOrEqual(30 / minInterval + 1);
  });
});
