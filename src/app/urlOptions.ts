// Reads the page's URL flags into mount options, for tests and for sharing a reproducible run:
//   ?deterministic        fixed time step, frames only on ghostlight.step(n), instruments on
//   &seed=42              the random seed (ghost flicker)
//   &step=0.016666        seconds per deterministic frame
//   &size=160x120         a fixed drawing-buffer size in pixels
//   &scene=room           the lit demo room instead of the maze game (the renderer's tests use it)
//   &level=level2         start the game at a bundled level (of all three), or &level=levels/a.txt,levels/b.txt to
//                         play those files in order
//   &play                 skip the title screen
//   &sound                sound on even in deterministic mode (which is muted otherwise)
//   &origin=1e7,-2e7      lay the maze with its centre at x = 1e7, z = -2e7 (docs/precision.md)
// A flag that does not parse is an error naming the flag and the expected form.

import { GhostlightInputError } from '../core/errors.js';
import { EXPECTED, isCanvasSide, isFixedStep, isSeed, MAX_FIXED_STEP } from './optionLimits.js';
import { MAX_COORDINATE } from '../lighting/limits.js';
import type { MazeOrigin } from '../maze/grid.js';
import { isLevelPath } from './levelLoader.js';
import type { GhostlightOptions } from './mount.js';

const KNOWN_FLAGS = ['deterministic', 'seed', 'step', 'size', 'scene', 'level', 'play', 'sound', 'origin'];

export interface PageFlags {
  scene: 'maze' | 'room';
  /** Level files to play, in order. */
  levels: readonly string[];
  /** Index into `levels` of the one to start at. */
  startLevel: number;
  skipTitle: boolean;
  /** Sound on in deterministic mode too. */
  sound: boolean;
  /** Where the maze's centre lies; the origin unless the flag says. */
  mazeOrigin: MazeOrigin;
}

function flagError(flag: string, value: string, expected: string): GhostlightInputError {
  return new GhostlightInputError(`URL flag "${flag}" is "${value}"; expected ${expected}`);
}

export function optionsFromUrl(search: string): GhostlightOptions {
  const params = new URLSearchParams(search);
  const options: GhostlightOptions = {};
  for (const flag of params.keys()) {
    if (!KNOWN_FLAGS.includes(flag)) throw flagError(flag, params.get(flag) ?? '', `one of the flags ${KNOWN_FLAGS.join(', ')}`);
  }
  const deterministic = params.get('deterministic');
  if (deterministic !== null) {
    if (!['', '1', 'true'].includes(deterministic)) throw flagError('deterministic', deterministic, 'no value, 1 or true');
    options.deterministic = true;
  }
  const seed = params.get('seed');
  if (seed !== null) {
    if (!/^\d+$/.test(seed) || !isSeed(Number(seed))) throw flagError('seed', seed, EXPECTED.seed);
    options.seed = Number(seed);
  }
  const step = params.get('step');
  if (step !== null) {
    const value = Number(step);
    if (step.trim() === '' || !isFixedStep(value)) throw flagError('step', step, `seconds per frame in (0, ${MAX_FIXED_STEP}], like 0.016666`);
    options.fixedStep = value;
  }
  const size = params.get('size');
  if (size !== null) {
    const match = /^(\d{1,4})x(\d{1,4})$/.exec(size);
    if (!match || !isCanvasSide(Number(match[1])) || !isCanvasSide(Number(match[2]))) throw flagError('size', size, `${EXPECTED.canvasSize}, like 160x120`);
    options.size = { width: Number(match[1]), height: Number(match[2]) };
  }
  return options;
}

/** The page's own flags (which scene, which levels); optionsFromUrl reads the mount options. */
export function pageFlagsFromUrl(search: string, bundled: readonly string[]): PageFlags {
  const params = new URLSearchParams(search);
  const scene = params.get('scene') ?? 'maze';
  if (scene !== 'maze' && scene !== 'room') throw flagError('scene', scene, '"maze" (the game, the default) or "room" (the lit demo room)');
  let levels = bundled;
  let startLevel = 0;
  const level = params.get('level');
  if (level !== null) {
    const bundledIndex = bundled.findIndex((file) => file === `levels/${level}.txt` || file === level);
    const files = level.split(',');
    if (bundledIndex >= 0) startLevel = bundledIndex;
    else if (files.every(isLevelPath)) levels = files;
    else {
      const names = bundled.map((file) => file.replace(/^levels\/|\.txt$/g, '')).join(', ');
      throw flagError('level', level, `a bundled level (${names}), or paths to .txt files separated by commas, like levels/a.txt,levels/b.txt`);
    }
  }
  const isSet = (flag: string): boolean => {
    const value = params.get(flag);
    if (value !== null && !['', '1', 'true'].includes(value)) throw flagError(flag, value, 'no value, 1 or true');
    return value !== null;
  };
  return { scene, levels, startLevel, skipTitle: isSet('play'), sound: isSet('sound'), mazeOrigin: mazeOriginFlag(params.get('origin')) };
}

function mazeOriginFlag(value: string | null): MazeOrigin {
  if (value === null) return { x: 0, z: 0 };
  const parts = value.split(',');
  const numbers = parts.map((part) => (part.trim() === '' ? Number.NaN : Number(part)));
  if (numbers.length !== 2 || !numbers.every((number) => Math.abs(number) <= MAX_COORDINATE)) {
    throw flagError('origin', value, `x,z of the maze's centre, each from -${MAX_COORDINATE} to ${MAX_COORDINATE}, like 1e7,-2e7`);
  }
  return { x: numbers[0]!, z: numbers[1]! };
}
