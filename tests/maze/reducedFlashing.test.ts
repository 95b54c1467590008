// Reduced flashing, measured on level 1 as the game plays it: the largest number of light changes
// in any one second. A change is a frame in which the scene's lighting flips: some ghost light's
// brightness (its level times whether it shines) crosses one half, or the frightened ghosts' body
// crosses halfway between blue and white. WCAG 2.3.1's bound is three a second; the seed's
// switching is measured beside it, so the measure is seen to catch what it is there to catch.

import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { runFrame } from '../../src/ecs/pipeline';
import { FADE_SECONDS, REDUCED_MIN_INTERVAL } from '../../src/ecs/systems/ghostSystem';
import { GhostMode } from '../../src/maze/ghostPolicy';
import { MAZE_PIPELINE } from '../../src/maze/pipeline';
import { FRIGHTENED_WARNING_SECONDS } from '../../src/maze/state';
import { keepHome, mazeWorld, type MazeWorld } from './mazeWorld';

const STEP = 1 / 60;
const LEVEL_1 = readFileSync(new URL('../../public/levels/level1.txt', import.meta.url), 'utf8');

/** Frames (of STEP) in which the lighting flipped, over `seconds` of play. */
function changeFrames(w: MazeWorld, seconds: number, brightness: (w: MazeWorld) => number[]): number[] {
  const frames: number[] = [];
  let before = brightness(w);
  for (let frame = 0; frame < seconds / STEP; frame++) {
    runFrame(w.world, STEP, MAZE_PIPELINE);
    const now = brightness(w);
    if (now.some((value, i) => (value > 0.5) !== (before[i]! > 0.5))) frames.push(frame);
    before = now;
  }
  return frames;
}

/** The most change frames in any window of one second. */
function mostInASecond(frames: readonly number[]): number {
  const perSecond = Math.round(1 / STEP);
  let most = 0;
  for (let start = 0, end = 0; end < frames.length; end++) {
    while (frames[end]! - frames[start]! >= perSecond) start++;
    most = Math.max(most, end - start + 1);
  }
  return most;
}

/** Each ghost light's brightness as the LightSetup takes it: its fading level, or 1, while it shines. */
const ghostLights = (w: MazeWorld): number[] =>
  w.ghosts.map((eid) => (w.world.components.Light.enabled[eid] ? (w.world.ghostFlicker.reduced ? w.world.ghostFlicker.level[eid]! : 1) : 0));

/** How white the frightened ghosts' bodies are: 0 deep blue, 1 white (by the red channel, 0.12 to 0.95). */
const bodyWhiteness = (w: MazeWorld): number[] => w.ghosts.map((eid) => (w.world.components.ObjectMaterial.diffuse[eid]![0]! - 0.12) / (0.95 - 0.12));

function level1(reduced: boolean): MazeWorld {
  const w = mazeWorld(LEVEL_1, { seed: 7 });
  w.world.ghostFlicker.reduced = reduced;
  keepHome(w);
  return w;
}

/** The last seconds of a fright: every ghost frightened, the warning about to begin. */
function frightened(reduced: boolean): MazeWorld {
  const w = level1(reduced);
  for (const eid of w.ghosts) w.maze.components.GhostBrain.mode[eid] = GhostMode.Frightened;
  w.maze.frightenedLeft = FRIGHTENED_WARNING_SECONDS + 0.05;
  return w;
}

describe('reduced flashing on level 1', () => {
  it('keeps the ghost lights under three changes in any second of a minute of play; the seed\'s switching does not', () => {
    const reduced = mostInASecond(changeFrames(level1(true), 60, ghostLights));
    const seeds = mostInASecond(changeFrames(level1(false), 60, ghostLights));
    console.log(`ghost lights, most changes in one second over 60 s: reduced ${reduced}, the seed's switching ${seeds}`);
    expect(reduced).toBeLessThan(3);
    expect(seeds).toBeGreaterThanOrEqual(3);
  });

  it('still distributes the light: under reduction every ghost shines at some time, at most `budget` fully at once', () => {
    const w = level1(true);
    const shone = new Set<number>();
    for (let frame = 0; frame < 30 / STEP; frame++) {
      runFrame(w.world, STEP, MAZE_PIPELINE);
      const levels = ghostLights(w);
      levels.forEach((value, i) => value > 0.99 && shone.add(i));
      expect(levels.filter((value) => value >= 1).length).toBeLessThanOrEqual(w.world.ghostFlicker.budget);
      // A fade moves no faster than FADE_SECONDS from dark to full.
    }
    expect(shone.size).toBe(w.ghosts.length);
    expect(FADE_SECONDS).toBeLessThan(REDUCED_MIN_INTERVAL);
  });

  it('turns the end-of-fright warning from a 4 Hz flash into a slow pulse', () => {
    const reduced = mostInASecond(changeFrames(frightened(true), FRIGHTENED_WARNING_SECONDS, bodyWhiteness));
    const seeds = mostInASecond(changeFrames(frightened(false), FRIGHTENED_WARNING_SECONDS, bodyWhiteness));
    console.log(`frightened warning, most changes in one second: reduced ${reduced}, flashing ${seeds}`);
    expect(reduced).toBeLessThan(3);
    expect(seeds).toBeGreaterThanOrEqual(3);
  });
});
