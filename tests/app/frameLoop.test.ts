// The play-mode clock (src/app/frameLoop.ts) under a fake animation-frame scheduler: fixed steps
// for the real time that passed, at most MAX_CATCH_UP_SECONDS of them per animation frame with the
// rest dropped, one draw after them; hours in a hidden tab, a clock that jumps either way, a frame
// that takes a second and timestamps that are no number all cost a bounded frame. And, with the
// maze world stepped by the loop at its largest catch-up, the player stops at walls and meets a
// ghost head-on instead of passing through either.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { advanceClock, createFixedStepClock, drawSteppedWorld, MAX_CATCH_UP_SECONDS, startFrameLoop, type FixedStepClock, type FrameLoopCallbacks } from '../../src/app/frameLoop';
import { DEFAULT_FIXED_STEP } from '../../src/app/optionLimits';
import { runFrame } from '../../src/ecs/pipeline';
import { MAZE_SIMULATION } from '../../src/maze/pipeline';
import { columnAt, Direction, isOpen, rowAt, tileCentreX, tileCentreZ } from '../../src/maze/grid';
import { CONTACT_DISTANCE } from '../../src/maze/state';
import { GhostlightInputError } from '../../src/core/errors';
import type { Renderer } from '../../src/render/renderer';
import { lines, mazeWorld, positionOf, type MazeWorld } from '../maze/mazeWorld';

const STEP = DEFAULT_FIXED_STEP;
/** 1/60 s in milliseconds, as a 60 Hz display's timestamps advance. */
const FRAME_MS = 1000 / 60;

/** Feeds the clock these timestamps after a first one at 0 (which only starts it); the steps each ran. */
function stepsFor(clock: FixedStepClock, timestamps: readonly number[]): number[] {
  advanceClock(clock, 0);
  return timestamps.map((now) => advanceClock(clock, now));
}

describe('the fixed-step clock', () => {
  it('allows 6 steps of 1/60 s a frame: the 0.1 s of catch-up', () => {
    expect(MAX_CATCH_UP_SECONDS).toBe(0.1);
    expect(createFixedStepClock().maxSteps).toBe(6);
    expect(createFixedStepClock(1 / 120).maxSteps).toBe(12);
    // A step longer than the catch-up still runs: one a frame.
    expect(createFixedStepClock(0.5).maxSteps).toBe(1);
  });

  it('runs one step per frame at 60 Hz, every other frame at 120 Hz, two at 30 Hz', () => {
    const at60 = createFixedStepClock();
    expect(stepsFor(at60, Array.from({ length: 600 }, (_, i) => (i + 1) * FRAME_MS))).toEqual(Array(600).fill(1));
    expect(at60.simulated).toBeCloseTo(10, 9);
    expect(at60.dropped).toBe(0);

    const at120 = createFixedStepClock();
    const steps120 = stepsFor(at120, Array.from({ length: 120 }, (_, i) => (i + 1) * FRAME_MS / 2));
    expect(steps120.filter((s) => s === 1)).toHaveLength(60);
    expect(steps120.filter((s) => s === 0)).toHaveLength(60);

    const at30 = createFixedStepClock();
    expect(stepsFor(at30, Array.from({ length: 30 }, (_, i) => (i + 1) * 2 * FRAME_MS))).toEqual(Array(30).fill(2));
  });

  it('carries what is short of a step to the next frame', () => {
    const clock = createFixedStepClock();
    expect(stepsFor(clock, [10, 20, 30, 40])).toEqual([0, 1, 0, 1]);
    expect(clock.carried).toBeCloseTo(0.04 - 2 * STEP, 12);
  });

  it('a frame that took one second runs 6 steps, drops the other 0.9 s, and owes nothing after', () => {
    const clock = createFixedStepClock();
    expect(stepsFor(clock, [1000, 1000 + FRAME_MS])).toEqual([6, 1]);
    expect(clock.simulated).toBeCloseTo(7 * STEP, 12);
    expect(clock.dropped).toBeCloseTo(0.9, 12);
    expect(clock.clampedFrames).toBe(1);
    expect(clock.carried).toBeLessThan(STEP);
  });

  it('a tab hidden for three hours costs one frame of 6 steps; every second of the rest is dropped', () => {
    const clock = createFixedStepClock();
    const hours = 3 * 3600 * 1000;
    expect(stepsFor(clock, [FRAME_MS, hours, hours + FRAME_MS])).toEqual([1, 6, 1]);
    expect(clock.dropped).toBeCloseTo(hours / 1000 - FRAME_MS / 1000 - 0.1, 6);
  });

  it('a clock that jumps backward runs nothing, and goes on from the time it jumped to', () => {
    const clock = createFixedStepClock();
    expect(stepsFor(clock, [FRAME_MS, 2 * FRAME_MS, -5000, -5000 + FRAME_MS, -5000 + 2 * FRAME_MS])).toEqual([1, 1, 0, 1, 1]);
    expect(clock.backwardJumps).toBe(1);
    expect(clock.dropped).toBe(0);
  });

  it('a clock that jumps forward a minute is clamped like a slow frame', () => {
    const clock = createFixedStepClock();
    expect(stepsFor(clock, [FRAME_MS, 60_000 + FRAME_MS, 60_000 + 2 * FRAME_MS])).toEqual([1, 6, 1]);
    expect(clock.dropped).toBeCloseTo(59.9, 9);
  });

  it('ignores a timestamp that is NaN, undefined or infinite, and measures the next from the last good one', () => {
    const clock = createFixedStepClock();
    const bad = [Number.NaN, undefined as unknown as number, Infinity, -Infinity];
    expect(stepsFor(clock, [FRAME_MS, ...bad, 2 * FRAME_MS])).toEqual([1, 0, 0, 0, 0, 1]);
    expect(clock.unusableTimestamps).toBe(4);
    // Bad from the very first frame: the clock starts at the first good one.
    const fresh = createFixedStepClock();
    expect([Number.NaN, 5000, 5000 + FRAME_MS].map((now) => advanceClock(fresh, now))).toEqual([0, 0, 1]);
  });

  it('over any timestamps, a frame runs 0 to 6 steps, less than a step is carried, and simulated + dropped + carried is the time that passed', () => {
    const timestamp = fc.oneof(
      { weight: 6, arbitrary: fc.double({ min: 0, max: 50, noNaN: true }).map((gap) => ({ gap })) }, // ordinary frames
      { weight: 1, arbitrary: fc.double({ min: 50, max: 1e8, noNaN: true }).map((gap) => ({ gap })) }, // stalls, hidden tabs
      { weight: 1, arbitrary: fc.double({ min: -1e7, max: -1e-3, noNaN: true }).map((gap) => ({ gap })) }, // jumps back
      { weight: 1, arbitrary: fc.constantFrom(Number.NaN, Infinity, -Infinity).map((bad) => ({ bad })) },
    );
    fc.assert(fc.property(fc.array(timestamp, { maxLength: 200 }), fc.constantFrom(1 / 60, 1 / 30, 1 / 144, 0.02), (frames, step) => {
      const clock = createFixedStepClock(step);
      let now = 1000;
      let passed = 0;
      let steps = 0;
      advanceClock(clock, now);
      for (const frame of frames) {
        let ran: number;
        if ('bad' in frame) ran = advanceClock(clock, frame.bad);
        else {
          now += frame.gap;
          if (frame.gap > 0) passed += frame.gap / 1000;
          ran = advanceClock(clock, now);
        }
        expect(Number.isInteger(ran) && ran >= 0 && ran <= clock.maxSteps).toBe(true);
        expect(clock.carried).toBeGreaterThanOrEqual(0);
        expect(clock.carried).toBeLessThan(step);
        steps += ran;
      }
      expect(clock.simulated).toBeCloseTo(steps * step, 6);
      // Within the tolerance a step may be taken early by (a millionth of a step each).
      expect(Math.abs(clock.simulated + clock.dropped + clock.carried - passed)).toBeLessThan(1e-6 * (1 + passed) + steps * step * 1e-6);
    }));
  });

  it('refuses a step or a catch-up that is not a positive number of seconds, naming it', () => {
    expect(() => createFixedStepClock(0)).toThrow(GhostlightInputError);
    expect(() => createFixedStepClock(0)).toThrow('createFixedStepClock: step is 0; expected seconds in (0, 1]');
    expect(() => createFixedStepClock(2)).toThrow('step is 2');
    expect(() => createFixedStepClock(Number.NaN)).toThrow('step is NaN');
    expect(() => createFixedStepClock(STEP, -1)).toThrow('createFixedStepClock: maxCatchUpSeconds is -1; expected seconds in (0, 10]');
  });
});

/** A fake requestAnimationFrame: frames run only when the test says, with the timestamp it gives. */
function fakeFrames() {
  let pending: ((now: number) => void) | null = null;
  let handles = 0;
  const cancelled: number[] = [];
  return {
    requestFrame: (callback: (now: number) => void): number => {
      pending = callback;
      return ++handles;
    },
    cancelFrame: (handle: number): void => {
      cancelled.push(handle);
      pending = null;
    },
    /** Runs the frame requested last, at `now`; false if none was requested. */
    frame(now: number): boolean {
      const callback = pending;
      pending = null;
      if (!callback) return false;
      callback(now);
      return true;
    },
    get waiting(): boolean {
      return pending !== null;
    },
    cancelled,
  };
}

describe('the frame loop', () => {
  it('runs the steps each frame owes, each of one fixed step, and then draws once', () => {
    const frames = fakeFrames();
    const calls: string[] = [];
    const clock = createFixedStepClock();
    const stop = startFrameLoop({ step: (seconds) => calls.push(`step ${seconds}`), draw: () => calls.push('draw') }, (error) => { throw error; }, { ...frames, clock });
    const perFrame: string[][] = [];
    for (const now of [0, FRAME_MS, 3 * FRAME_MS, 3 * FRAME_MS, 1000, 1000 + FRAME_MS / 2]) {
      calls.length = 0;
      expect(frames.frame(now)).toBe(true);
      perFrame.push([...calls]);
    }
    const step = `step ${STEP}`;
    expect(perFrame).toEqual([
      ['draw'], // the first frame only starts the clock
      [step, 'draw'],
      [step, step, 'draw'],
      ['draw'], // nothing elapsed: nothing simulated, the same picture
      [step, step, step, step, step, step, 'draw'], // 0.95 s owed, 0.1 s simulated
      ['draw'],
    ]);
    expect(clock.dropped).toBeCloseTo(1 - 3 * STEP - 0.1, 9);
    stop();
    expect(frames.waiting).toBe(false);
    expect(frames.cancelled).toHaveLength(1);
  });

  it('a step that throws stops the loop: the error is reported once, nothing is drawn, no frame is asked for again', () => {
    const frames = fakeFrames();
    const errors: unknown[] = [];
    const calls: string[] = [];
    let steps = 0;
    const callbacks: FrameLoopCallbacks = {
      step: () => {
        if (++steps === 2) throw new Error('bad step');
        calls.push('step');
      },
      draw: () => calls.push('draw'),
    };
    startFrameLoop(callbacks, (error) => errors.push(error), frames);
    frames.frame(0);
    frames.frame(5 * FRAME_MS);
    expect(calls).toEqual(['draw', 'step']);
    expect(errors).toEqual([new Error('bad step')]);
    expect(frames.waiting).toBe(false);
  });

  it('a draw that throws stops it the same way', () => {
    const frames = fakeFrames();
    const errors: unknown[] = [];
    startFrameLoop({ step: () => {}, draw: () => { throw new Error('lost context'); } }, (error) => errors.push(error), frames);
    frames.frame(0);
    expect(errors).toEqual([new Error('lost context')]);
    expect(frames.waiting).toBe(false);
  });

  it('stopped from inside a step, it runs no more steps, draws nothing and asks for no frame', () => {
    const frames = fakeFrames();
    const calls: string[] = [];
    let stop = (): void => {};
    stop = startFrameLoop({ step: () => { calls.push('step'); stop(); }, draw: () => calls.push('draw') }, (error) => { throw error; }, frames);
    frames.frame(0);
    frames.frame(1000);
    expect(calls).toEqual(['draw', 'step']);
    expect(frames.waiting).toBe(false);
  });

  it('refuses a bad step before it starts', () => {
    const frames = fakeFrames();
    expect(() => startFrameLoop({ step: () => {}, draw: () => {} }, () => {}, { ...frames, step: -1 / 60 })).toThrow('step is -0.016666666666666666');
    expect(frames.waiting).toBe(false);
  });
});

describe('drawing the latest step', () => {
  const LEVEL = lines('---', '#####', '#P.G#', '#####');
  /** A renderer that breaks the first draw that touches it. */
  const brokenRenderer = {} as unknown as Renderer;

  it('draws nothing for a world that has not stepped yet (no camera yet), and the world is not stopped', () => {
    const w = mazeWorld(LEVEL);
    w.world.renderer = brokenRenderer;
    expect(() => drawSteppedWorld(w.world)).not.toThrow();
    expect(w.world.failure).toBeNull();
  });

  it('a draw that throws stops the world, as a frame that throws does', () => {
    const w = mazeWorld(LEVEL);
    runFrame(w.world, STEP, MAZE_SIMULATION);
    w.world.renderer = brokenRenderer;
    expect(() => drawSteppedWorld(w.world)).toThrow(TypeError);
    expect(w.world.failure).toBeInstanceOf(TypeError);
    w.world.renderer = null;
    expect(() => runFrame(w.world, STEP, MAZE_SIMULATION)).toThrow(/^this world stopped at frame 1/);
  });
});

/**
 * The maze world run by the loop as mount runs it (a step is MAZE_SIMULATION, a frame draws), every
 * animation frame a second after the last: each frame simulates the most the loop allows.
 * `afterStep` sees the world after every step.
 */
function playSlowFrames(w: MazeWorld, frameCount: number, afterStep: () => void): FixedStepClock {
  const frames = fakeFrames();
  const clock = createFixedStepClock();
  const stop = startFrameLoop({
    step: (seconds) => {
      runFrame(w.world, seconds, MAZE_SIMULATION);
      afterStep();
    },
    draw: () => drawSteppedWorld(w.world),
  }, (error) => { throw error; }, { ...frames, clock });
  for (let frame = 0; frame <= frameCount; frame++) frames.frame(frame * 1000);
  stop();
  return clock;
}

describe('no tunnelling at the largest catch-up', () => {
  it('the player at 12 tiles a second, a second a frame, stops at the wall and never stands in it', () => {
    const w = mazeWorld(lines('player-speed: 12', '---', '#########', '#P......#', '#.#######', '#G......#', '#########'));
    w.maze.components.GhostBrain.releaseAt[w.ghosts[0]!] = Infinity;
    w.maze.components.GridMover.wanted[w.player] = Direction.East;
    const grid = w.maze.grid;
    const rowZ = tileCentreZ(grid, 1);
    let steps = 0;
    let furthest = positionOf(w, w.player)[0];
    const clock = playSlowFrames(w, 10, () => {
      steps++;
      const [x, z] = positionOf(w, w.player);
      // On the corridor's centre line, in an open cell, never past the last one.
      expect(z).toBe(rowZ);
      expect(isOpen(grid, columnAt(grid, x), rowAt(grid, z))).toBe(true);
      expect(x).toBeLessThanOrEqual(tileCentreX(grid, 7));
      // At most 12 tiles/s × 1/60 s a step.
      expect(x - furthest).toBeLessThanOrEqual(12 * STEP + 1e-6); // float32 positions
      furthest = Math.max(furthest, x);
    });
    expect(steps).toBe(60); // 10 frames of 6 steps
    expect(clock.clampedFrames).toBe(10);
    expect(clock.dropped).toBeCloseTo(10 - 1, 9);
    // 60 steps of 0.2 tiles would be 12 tiles; the corridor has 6, and the player waits at its end.
    expect(positionOf(w, w.player)).toEqual([tileCentreX(grid, 7), rowZ]);
    expect(w.maze.components.GridMover.direction[w.player]).toBe(Direction.None);
  });

  it('a ghost met head-on, both at 12 tiles a second, a second a frame, is touched, not passed through', () => {
    // The chaser leaves (9,1) westward for its corner, (1,1), where the player starts.
    const w = mazeWorld(lines('player-speed: 12', 'ghost-speed: 12', '---', '###########', '#P.......G#', '#.#######.#', '#.........#', '###########'));
    const [ghost] = w.ghosts as [number];
    w.maze.components.GridMover.wanted[w.player] = Direction.East;
    let closest = Infinity;
    let diedAtStep = -1;
    let steps = 0;
    playSlowFrames(w, 5, () => {
      steps++;
      if (diedAtStep >= 0) return;
      const [px, pz] = positionOf(w, w.player);
      const [gx, gz] = positionOf(w, ghost);
      expect(pz).toBe(gz); // both on row 1
      closest = Math.min(closest, gx - px);
      if (w.maze.phase === 'dying') diedAtStep = steps;
      // Until they touch, the player is always west of the ghost: never through it.
      else expect(px).toBeLessThan(gx);
    });
    expect(diedAtStep).toBeGreaterThan(0);
    expect(w.maze.progress.lives).toBe(2);
    // 7.6 tiles apart, closing at 0.4 tiles a step: within reach (0.6) on step 18 or 19, and the
    // contact is found on the step they come within reach, never later.
    expect(closest).toBeLessThan(CONTACT_DISTANCE + 0.4);
    expect(diedAtStep).toBeGreaterThanOrEqual(18);
    expect(diedAtStep).toBeLessThanOrEqual(19);
  });
});
