// The play-mode clock: a fixed-step loop. The real time between animation frames is added up and
// simulated in steps of one fixed length (the deterministic mode's, 1/60 s unless fixedStep says
// otherwise), then the frame is drawn once. One animation frame simulates at most
// MAX_CATCH_UP_SECONDS of game time; whatever is owed beyond that is dropped rather than caught up
// later. So a tab back from hours in the background, a clock that jumps, or a frame that took a
// second costs at most a few steps and one draw: there is no spiral of ever longer frames, and
// since a step is always the same short length, nothing moves further in one step than it does at
// 60 frames a second (the grid movement and the ghost contact never see a long step to tunnel by).

import { redraw, SIMULATION, runFrame } from '../ecs/pipeline.js';
import type { GhostlightWorld } from '../ecs/world.js';
import { GhostlightInputError } from '../core/errors.js';
import { DEFAULT_FIXED_STEP } from './optionLimits.js';


/**
 * The most game time one animation frame catches up, in seconds: 6 steps of 1/60 s. A device
 * drawing at 10 frames a second or more still plays in real time; a slower one plays slower,
 * rather than taking ever longer over frames that each owe more.
 */
export const MAX_CATCH_UP_SECONDS = 0.1;

/**
 * A step is taken when the time carried reaches this much less than a whole step: rAF's
 * timestamps at 60 Hz are 16.666... ms give or take rounding, and one a hair short of the step must
 * not leave a frame without one.
 */
const STEP_TOLERANCE = 1e-6;

/** The clock's state, in plain number fields that a frame overwrites in place. */
export interface FixedStepClock {
  /** Seconds per step. */
  readonly step: number;
  /** Steps one animation frame may run at most (MAX_CATCH_UP_SECONDS' worth, at least one). */
  readonly maxSteps: number;
  /** The last timestamp used, in milliseconds; NaN before the first. */
  last: number;
  /** Real seconds not yet simulated: less than one step after every frame. */
  carried: number;
  /** Seconds simulated in all, and real seconds thrown away because a frame owed more than maxSteps. */
  simulated: number;
  dropped: number;
  /** Frames that ran maxSteps and dropped the rest. */
  clampedFrames: number;
  /** Timestamps that were no finite number (ignored), and ones earlier than the last (the clock starts again from them). */
  unusableTimestamps: number;
  backwardJumps: number;
}

function checkSeconds(where: string, field: string, value: unknown, min: number, max: number): number {
  if (!(typeof value === 'number' && value > min && value <= max)) {
    throw new GhostlightInputError(`${where}: ${field} is ${String(value)}; expected seconds in (${min}, ${max}]`);
  }
  return value;
}

export function createFixedStepClock(step = DEFAULT_FIXED_STEP, maxCatchUpSeconds = MAX_CATCH_UP_SECONDS): FixedStepClock {
  checkSeconds('createFixedStepClock', 'step', step, 0, 1);
  checkSeconds('createFixedStepClock', 'maxCatchUpSeconds', maxCatchUpSeconds, 0, 10);
  return {
    step,
    maxSteps: Math.max(1, Math.floor(maxCatchUpSeconds / step + STEP_TOLERANCE)),
    last: Number.NaN,
    carried: 0,
    simulated: 0,
    dropped: 0,
    clampedFrames: 0,
    unusableTimestamps: 0,
    backwardJumps: 0,
  };
}

/**
 * Moves the clock to `now` (an animation frame's timestamp, milliseconds) and says how many steps
 * to run for it: 0 to maxSteps. The first timestamp only starts the clock. One that is no finite
 * number is ignored; one earlier than the last starts the clock again from there (nothing
 * elapsed); a gap worth more than maxSteps runs maxSteps and drops the rest, carried time included.
 */
export function advanceClock(clock: FixedStepClock, now: number): number {
  if (typeof now !== 'number' || !Number.isFinite(now)) {
    clock.unusableTimestamps++;
    return 0;
  }
  if (Number.isNaN(clock.last)) {
    clock.last = now;
    return 0;
  }
  if (now < clock.last) {
    clock.backwardJumps++;
    clock.last = now;
    return 0;
  }
  clock.carried += (now - clock.last) / 1000;
  clock.last = now;
  const owed = Math.floor(clock.carried / clock.step + STEP_TOLERANCE);
  if (owed > clock.maxSteps) {
    clock.dropped += clock.carried - clock.maxSteps * clock.step;
    clock.carried = 0;
    clock.simulated += clock.maxSteps * clock.step;
    clock.clampedFrames++;
    return clock.maxSteps;
  }
  // Never below zero: the tolerance may take a step a hair before it is fully owed.
  clock.carried = Math.max(0, clock.carried - owed * clock.step);
  clock.simulated += owed * clock.step;
  return owed;
}

export interface FrameLoopCallbacks {
  /** Advances the game by one step of `seconds` (always the clock's step). */
  step(seconds: number): void;
  /** Draws what the steps left, once each animation frame, after them. */
  draw(): void;
}

export interface FrameLoopOptions {
  /** Seconds per step; default DEFAULT_FIXED_STEP. */
  step?: number;
  /** Default MAX_CATCH_UP_SECONDS. */
  maxCatchUpSeconds?: number;
  /** The clock to keep, for a caller that reads what was simulated and dropped; made from the two above otherwise. */
  clock?: FixedStepClock;
  /** The animation-frame scheduler; default the browser's (tests pass a fake one). */
  requestFrame?: (callback: (now: number) => void) => number;
  cancelFrame?: (handle: number) => void;
}

/**
 * Runs the game every animation frame, in fixed steps, until stopped (the function it returns) or
 * until a step or a draw throws (then `onError`, and nothing more runs).
 */
export function startFrameLoop(callbacks: FrameLoopCallbacks, onError: (error: unknown) => void, options: FrameLoopOptions = {}): () => void {
  const clock = options.clock ?? createFixedStepClock(options.step, options.maxCatchUpSeconds);
  const request = options.requestFrame ?? ((callback: (now: number) => void) => requestAnimationFrame(callback));
  const cancel = options.cancelFrame ?? ((handle: number) => cancelAnimationFrame(handle));
  // A constant for the frame's calls: passing it on boxes nothing.
  const seconds = clock.step;
  let handle = 0;
  let running = true;
  const tick = (now: number): void => {
    if (!running) return;
    try {
      const steps = advanceClock(clock, now);
      // `running` again: a step may stop the loop (a game that ends itself, or an embedder's destroy).
      for (let i = 0; i < steps && running; i++) callbacks.step(seconds);
      if (running) callbacks.draw();
    } catch (error) {
      running = false;
      onError(error);
      return;
    }
    if (running) handle = request(tick);
  };
  handle = request(tick);
  return () => {
    running = false;
    cancel(handle);
  };
}

/**
 * Draws a world as its last step left it. A world that has not run a step yet (just built by a
 * level change, or by a start, with no step in this animation frame) has no camera or matrices
 * to draw with, so nothing is drawn and the canvas keeps the last picture. A draw that throws
 * stops the world, as a frame that throws does (runFrame).
 */
export function drawSteppedWorld(world: GhostlightWorld): void {
  if (world.time.frame === 0) return;
  try {
    redraw(world);
  } catch (error) {
    world.failure ??= error instanceof Error ? error : new Error(String(error));
    throw error;
  }
}

/** The loop's callbacks for a bare world (mount's start): each step simulates, each frame draws. */
export function worldLoopCallbacks(currentWorld: () => GhostlightWorld): FrameLoopCallbacks {
  return {
    step: (seconds) => runFrame(currentWorld(), seconds, SIMULATION),
    draw: () => drawSteppedWorld(currentWorld()),
  };
}
