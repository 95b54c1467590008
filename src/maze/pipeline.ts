// The maze game's frame: the engine's steps (ecs/pipeline.ts) with the maze's in their places among
// them. Input first; the ghosts decide before anything moves; the rules and the look after the
// movement and before IsolateBadValues, so what they write is checked before it is drawn.

import { DRAW, SIMULATION, type PipelineStep } from '../ecs/pipeline.js';
import { ghostBrainSystem } from './systems/ghostBrain.js';
import { gridMovementSystem } from './systems/gridMovement.js';
import { mazeControlSystem } from './systems/mazeControl.js';
import { mazeLookSystem } from './systems/mazeLook.js';
import { mazeRulesSystem } from './systems/mazeRules.js';

/** `steps` with `added` put in after the engine's step `after`. */
function insertAfter(steps: readonly PipelineStep[], after: string, added: readonly PipelineStep[]): PipelineStep[] {
  const at = steps.findIndex((step) => step.name === after);
  if (at < 0) throw new Error(`maze pipeline: the engine has no step "${after}" to follow`);
  return [...steps.slice(0, at + 1), ...added, ...steps.slice(at + 1)];
}

const withInput = insertAfter(SIMULATION, 'GameControl', [
  { name: 'MazeControl', run: mazeControlSystem },
  { name: 'GhostBrain', run: ghostBrainSystem },
]);
const withMoves = insertAfter(withInput, 'GhostSystem', [{ name: 'GridMovement', run: gridMovementSystem }]);
export const MAZE_SIMULATION: readonly PipelineStep[] = insertAfter(withMoves, 'Movement', [
  { name: 'MazeRules', run: mazeRulesSystem },
  { name: 'MazeLook', run: mazeLookSystem },
]);

export const MAZE_PIPELINE: readonly PipelineStep[] = [...MAZE_SIMULATION, ...DRAW];
