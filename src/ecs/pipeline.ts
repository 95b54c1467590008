// The frame, in one place: every system in the seed's order. Data flows one way, from input
// through the simulation to the LightSetup, the matrices and the draw. IsolateBadValues stands
// between the steps that write values and those that build GPU uploads from them: a step list that
// leaves it out uploads what it is given unchecked.

import { buildTransformationMatrixSystem } from './systems/buildTransformationMatrix.js';
import { cameraSystem } from './systems/cameras.js';
import { collisionSystem } from './systems/collision.js';
import { gameControlSystem } from './systems/gameControl.js';
import { ghostSystem } from './systems/ghostSystem.js';
import { isolateBadValuesSystem } from './systems/isolateBadValues.js';
import { movementSystem } from './systems/movement.js';
import { renderSystem } from './systems/render.js';
import { start3DDrawSystem } from './systems/start3DDraw.js';
import { stop3DDrawSystem } from './systems/stop3DDraw.js';
import { updateLightSetupSystem } from './systems/updateLightSetup.js';
import { velocitySystem } from './systems/velocity.js';
import type { GhostlightWorld } from './world.js';

export interface PipelineStep {
  readonly name: string;
  readonly run: (world: GhostlightWorld) => void;
}

/**
 * Everything up to the draw: what a frame computes. The physics steps move what has a Velocity; a
 * game adds its own steps among these (maze/pipeline.ts).
 */
export const SIMULATION: readonly PipelineStep[] = [
  { name: 'GameControl', run: gameControlSystem },
  { name: 'GhostSystem', run: ghostSystem },
  { name: 'Velocity', run: velocitySystem },
  { name: 'Collision', run: collisionSystem },
  { name: 'Movement', run: movementSystem },
  { name: 'IsolateBadValues', run: isolateBadValuesSystem },
  { name: 'Cameras', run: cameraSystem },
  { name: 'UpdateLightSetup', run: updateLightSetupSystem },
  { name: 'BuildTransformationMatrix', run: buildTransformationMatrixSystem },
];

/** The draw: a no-op for a world without a renderer. */
export const DRAW: readonly PipelineStep[] = [
  { name: 'Start3DDraw', run: start3DDrawSystem },
  { name: 'Render', run: renderSystem },
  { name: 'Stop3DDraw', run: stop3DDrawSystem },
];

export const PIPELINE: readonly PipelineStep[] = [...SIMULATION, ...DRAW];

/** The steps that build what a draw reads from the state (the view, the LightSetup, the matrices), and change nothing else. */
const VIEW: readonly PipelineStep[] = SIMULATION.slice(SIMULATION.findIndex((step) => step.name === 'Cameras'));

function refuseIfStopped(world: GhostlightWorld): void {
  if (world.failure) {
    throw new Error(`this world stopped at frame ${world.time.frame} (${world.failure.message}); load a new scene to go on`);
  }
}

/**
 * Runs one frame that advances time by `delta` seconds. A bad value in a component does not throw:
 * IsolateBadValues takes its entity out and the frame goes on (ecs/isolation.ts). A step that does
 * throw (a GL error in checked mode, a bug) leaves the frame half done, so the world is marked
 * stopped rather than run on from a state no frame ever finished.
 */
export function runFrame(world: GhostlightWorld, delta: number, steps: readonly PipelineStep[] = PIPELINE): void {
  if (!(delta >= 0) || !Number.isFinite(delta)) {
    throw new RangeError(`frame time step is ${delta}; expected a finite number of seconds >= 0`);
  }
  refuseIfStopped(world);
  world.time.delta = delta;
  try {
    // Indexed, not for…of: the frame loop allocates no iterator.
    for (let i = 0; i < steps.length; i++) steps[i]!.run(world);
  } catch (error) {
    world.failure = error instanceof Error ? error : new Error(String(error));
    throw error;
  } finally {
    // Only when something was pressed: V8's Set.prototype.clear allocates a new table every call,
    // empty or not, and most frames see no press.
    if (world.input.pressed.size > 0) world.input.pressed.clear();
  }
  world.time.elapsed += delta;
  world.time.frame++;
}

/**
 * Draws the current state again without advancing it (into whatever target the renderer has).
 * The values are checked first: game code may have written some since the last frame, and the draw
 * reads materials and emission straight from the components.
 */
export function redraw(world: GhostlightWorld): void {
  refuseIfStopped(world);
  isolateBadValuesSystem(world);
  // A world that has run no frame yet (a game behind its title screen) has no view, lights or
  // matrices: they are built from its state first, as its first frame would build them.
  if (world.time.frame === 0) for (const step of VIEW) step.run(world);
  for (const step of DRAW) step.run(world);
}
