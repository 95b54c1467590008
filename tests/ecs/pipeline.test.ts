// Checks the frame pipeline: the seed's system order, runFrame's bookkeeping (time, input), that a bad time step is refused before anything runs, and that a step that throws stops the world.

import { describe, expect, it } from 'vitest';
import { pressAction } from '../../src/ecs/input';
import { DRAW, PIPELINE, SIMULATION, redraw, runFrame, type PipelineStep } from '../../src/ecs/pipeline';
import { MAZE_PIPELINE, MAZE_SIMULATION } from '../../src/maze/pipeline';
import { createGhostlightWorld, type GhostlightWorld } from '../../src/ecs/world';
import { roomScene } from '../../src/scene/room';
import { spawnScene } from '../../src/scene/spawn';
import { DT, toArray } from './helpers';

const SEED_ORDER = [
  'GameControl',
  'GhostSystem',
  'Velocity',
  'Collision',
  'Movement',
  'Cameras',
  'UpdateLightSetup',
  'BuildTransformationMatrix',
  'Start3DDraw',
  'Render',
  'Stop3DDraw',
];

/**
 * The maze game's frame: its steps in their places among the seed's (input first, rules after
 * movement), and the check of every value after the last step that writes one, before the first
 * that builds an upload from them (the camera's view).
 */
const FULL_ORDER = [
  'GameControl', 'MazeControl', 'GhostBrain', 'GhostSystem', 'GridMovement', 'Velocity', 'Collision', 'Movement',
  'MazeRules', 'MazeLook', 'IsolateBadValues', 'Cameras', 'UpdateLightSetup', 'BuildTransformationMatrix', 'Start3DDraw', 'Render', 'Stop3DDraw',
];
/** The maze game's own steps (maze/pipeline.ts). */
const MAZE_STEPS = ['MazeControl', 'GhostBrain', 'GridMovement', 'MazeRules', 'MazeLook'];

function roomWorld(seed = 7): { world: GhostlightWorld; ids: Map<string, number> } {
  const world = createGhostlightWorld({ seed });
  const ids = spawnScene(world, roomScene());
  return { world, ids };
}

interface Call {
  name: string;
  delta: number;
  elapsed: number;
  frame: number;
  pressed: string[];
}

/** Wraps each real step so that its calls are recorded, then runs it. */
function recording(steps: readonly PipelineStep[], calls: Call[]): PipelineStep[] {
  return steps.map((step) => ({
    name: step.name,
    run: (world: GhostlightWorld) => {
      calls.push({
        name: step.name,
        delta: world.time.delta,
        elapsed: world.time.elapsed,
        frame: world.time.frame,
        pressed: [...world.input.pressed],
      });
      step.run(world);
    },
  }));
}

describe('PIPELINE', () => {
  it('keeps the seed order of systems, with IsolateBadValues before the first that builds an upload', () => {
    expect(PIPELINE.map((step) => step.name)).toEqual(FULL_ORDER.filter((name) => !MAZE_STEPS.includes(name)));
    expect(PIPELINE.map((step) => step.name).filter((name) => name !== 'IsolateBadValues')).toEqual(SEED_ORDER);
  });

  it('is the simulation followed by the draw', () => {
    expect(SIMULATION.map((s) => s.name)).toEqual(FULL_ORDER.slice(0, 14).filter((name) => !MAZE_STEPS.includes(name)));
    expect(DRAW.map((s) => s.name)).toEqual(['Start3DDraw', 'Render', 'Stop3DDraw']);
    expect(PIPELINE.map((s) => s.run)).toEqual([...SIMULATION, ...DRAW].map((s) => s.run));
  });

  it('has a distinct system function for every step', () => {
    expect(new Set(PIPELINE.map((step) => step.run)).size).toBe(PIPELINE.length);
  });
});

describe('MAZE_PIPELINE', () => {
  it('is the engine\'s steps, the same functions in the same order, with the maze steps in their places', () => {
    expect(MAZE_PIPELINE.map((step) => step.name)).toEqual(FULL_ORDER);
    expect(MAZE_PIPELINE.filter((step) => !MAZE_STEPS.includes(step.name)).map((step) => step.run)).toEqual(PIPELINE.map((step) => step.run));
    expect(MAZE_PIPELINE.map((s) => s.run)).toEqual([...MAZE_SIMULATION, ...DRAW].map((s) => s.run));
    expect(new Set(MAZE_PIPELINE.map((step) => step.run)).size).toBe(MAZE_PIPELINE.length);
  });
});

describe('runFrame', () => {
  it('runs every step exactly once, in order, each frame', () => {
    const { world } = roomWorld();
    const calls: Call[] = [];
    const steps = recording(MAZE_PIPELINE, calls);
    runFrame(world, DT, steps);
    expect(calls.map((c) => c.name)).toEqual(FULL_ORDER);
    runFrame(world, DT, steps);
    runFrame(world, DT, steps);
    expect(calls.map((c) => c.name)).toEqual([...FULL_ORDER, ...FULL_ORDER, ...FULL_ORDER]);
  });

  it('gives every step this frame’s delta, and advances elapsed and frame only after the steps', () => {
    const { world } = roomWorld();
    const calls: Call[] = [];
    const steps = recording(MAZE_PIPELINE, calls);
    runFrame(world, 0.25, steps);
    runFrame(world, 0.125, steps);
    const first = calls.slice(0, FULL_ORDER.length);
    const second = calls.slice(FULL_ORDER.length);
    for (const call of first) expect(call).toMatchObject({ delta: 0.25, elapsed: 0, frame: 0 });
    for (const call of second) expect(call).toMatchObject({ delta: 0.125, elapsed: 0.25, frame: 1 });
    expect(world.time.elapsed).toBeCloseTo(0.375, 12);
    expect(world.time.frame).toBe(2);
  });

  it('accumulates elapsed time and counts frames over many frames, a zero step included', () => {
    const { world } = roomWorld();
    const deltas = [0.01, 0.02, 0, 0.1, 1 / 60, 0.05];
    for (const delta of deltas) runFrame(world, delta);
    expect(world.time.frame).toBe(deltas.length);
    expect(world.time.elapsed).toBeCloseTo(deltas.reduce((a, b) => a + b, 0), 12);
    expect(world.time.delta).toBe(0.05);
  });

  it('uses PIPELINE when no step list is given (same state as passing it explicitly)', () => {
    const a = roomWorld(11);
    const b = roomWorld(11);
    pressAction(a.world.input, 'forward');
    pressAction(b.world.input, 'forward');
    for (let i = 0; i < 30; i++) {
      runFrame(a.world, DT);
      runFrame(b.world, DT, PIPELINE);
    }
    const player = a.ids.get('player')!;
    const start = roomScene().entities.find((e) => e.name === 'player')!.position;
    const moved = toArray(a.world.components.Transformation.position[player]!);
    // The default list really simulated: the player walked toward -z.
    expect(moved[2]!).toBeLessThan(start[2] - 0.1);
    expect(moved).toEqual(toArray(b.world.components.Transformation.position[player]!));
    expect(toArray(a.world.lightSetup.source)).toEqual(toArray(b.world.lightSetup.source));
  });

  it('clears input.pressed at the end of the frame, after the steps saw it, and keeps input.held', () => {
    const { world } = roomWorld();
    const calls: Call[] = [];
    pressAction(world.input, 'forward');
    pressAction(world.input, 'toggleCamera');
    runFrame(world, DT, recording(PIPELINE, calls));
    for (const call of calls) expect(call.pressed.sort()).toEqual(['forward', 'toggleCamera']);
    expect(world.input.pressed.size).toBe(0);
    expect([...world.input.held].sort()).toEqual(['forward', 'toggleCamera']);
  });

  it.each([-1, -1e-12, Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY])(
    'refuses a time step of %s with a RangeError, running no step and leaving time untouched',
    (delta) => {
      const { world } = roomWorld();
      runFrame(world, 0.02);
      const before = { ...world.time };
      const calls: Call[] = [];
      expect(() => runFrame(world, delta, recording(PIPELINE, calls))).toThrow(RangeError);
      expect(() => runFrame(world, delta)).toThrow(/frame time step/);
      expect(calls).toEqual([]);
      expect(world.time).toEqual(before);
    },
  );

  it('runs a custom step list instead of the pipeline', () => {
    const { world, ids } = roomWorld();
    const player = ids.get('player')!;
    const before = toArray(world.components.Transformation.position[player]!);
    const calls: Call[] = [];
    pressAction(world.input, 'forward');
    runFrame(world, 0.5, recording([], calls));
    expect(calls).toEqual([]);
    expect(toArray(world.components.Transformation.position[player]!)).toEqual(before);
    expect(world.time.frame).toBe(1);
  });
});

describe('a step that throws', () => {
  it('stops the world: no later step of that frame runs, and no further frame, even once the cause is gone', () => {
    const { world } = roomWorld();
    runFrame(world, DT);
    let broken = true;
    const calls: Call[] = [];
    const failing: PipelineStep = {
      name: 'Failing',
      run: () => {
        if (broken) throw new Error('a bug in a step');
      },
    };
    const steps = recording([...SIMULATION.slice(0, 3), failing, ...SIMULATION.slice(3)], calls);
    world.input.pressed.add('toggleCamera');
    expect(() => runFrame(world, DT, steps)).toThrow('a bug in a step');
    expect(calls.map((c) => c.name)).toEqual([...SIMULATION.slice(0, 3).map((s) => s.name), 'Failing']);
    expect(world.time.frame, 'the frame did not count').toBe(1);
    expect(world.input.pressed.size, 'a press is not seen again by the next frame').toBe(0);
    expect(world.failure?.message).toBe('a bug in a step');

    // Repairing the cause does not revive a world that stopped part-way through a frame.
    broken = false;
    expect(() => runFrame(world, DT, steps)).toThrow('this world stopped at frame 1 (a bug in a step); load a new scene to go on');
    expect(() => redraw(world)).toThrow('this world stopped at frame 1');
  });
});

describe('draw steps without a renderer', () => {
  it('are no-ops: redraw and the DRAW steps change neither time nor state', () => {
    const { world, ids } = roomWorld();
    runFrame(world, DT);
    expect(world.renderer).toBeNull();
    const player = ids.get('player')!;
    const time = { ...world.time };
    const position = toArray(world.components.Transformation.position[player]!);
    const setup = toArray(world.lightSetup.color);
    redraw(world);
    for (const step of DRAW) step.run(world);
    expect(world.time).toEqual(time);
    expect(toArray(world.components.Transformation.position[player]!)).toEqual(position);
    expect(toArray(world.lightSetup.color)).toEqual(setup);
  });
});
