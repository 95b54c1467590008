// The timed frames of every bench page (three.ts, peerPage.ts): the flicker as the GhostSystem's
// mirror or as independent periods, each frame's time, which ghost lights shone, and the programs
// linked while running, so that every renderer's run is measured step for step alike.

import { FIXED_STEP, ghostMask, type GhostFlickerMirror } from '../scenes/benchScene';
import { programLinks } from './linkCounter';
import type { BenchRunOptions, BenchRunResult } from './three';

/** What a page's run needs of its loaded scene. */
export interface TimedScene {
  readonly ghostCount: number;
  readonly mirror: GhostFlickerMirror | null;
  readonly linksAtLoad: number;
  /** One frame: the flicker advanced (or the given lights shining), drawn, and synced. */
  frame(shiningNow?: readonly boolean[]): void;
}

export function timeFrames(who: string, scene: TimedScene, frames: number, options: BenchRunOptions = {}): BenchRunResult {
  if (!Number.isInteger(frames) || frames < 0) throw new RangeError(`${who}.run: frames is ${frames}; expected a whole number >= 0`);
  if (options.flickerEvery !== undefined && scene.mirror) {
    const interval = options.flickerEvery * FIXED_STEP;
    scene.mirror.setIntervals(interval, interval);
  }
  const periods = options.independentFlicker;
  if (periods && periods.length !== scene.ghostCount) {
    throw new RangeError(`${who}.run: ${periods.length} flicker periods for ${scene.ghostCount} ghost lights`);
  }
  const shining = Array.from({ length: scene.ghostCount }, () => true);
  const linksBefore = programLinks();
  const times: number[] = [];
  const ghostMasks: number[] = [];
  for (let i = 0; i < frames; i++) {
    const start = performance.now();
    if (periods) {
      for (let k = 0; k < periods.length; k++) shining[k] = Math.floor(i / periods[k]!) % 2 === 0;
      scene.frame(shining);
    } else {
      scene.frame();
    }
    times.push(performance.now() - start);
    if (periods) ghostMasks.push(ghostMask(shining));
    else if (scene.mirror) ghostMasks.push(ghostMask(scene.mirror.shining));
  }
  return { times, programLinks: programLinks() - linksBefore, programLinksAtLoad: scene.linksAtLoad, ghostMasks };
}
