// How the maze's state shows: vulnerable ghosts turn deep blue (light and body), flashing white
// in their last seconds; eaten ghosts shrink to a pair of eyes; the player's orb fades out while
// it dies. Only components are written; the draw shows them like any other scene.

import { vec3 } from 'gl-matrix';
import { GhostMode } from '../ghostPolicy.js';
import { DEATH_SECONDS, FRIGHTENED_WARNING_SECONDS, mazeOf } from '../state.js';
import { GHOST_MATERIAL, GHOST_RADIUS, PLAYER_RADIUS } from '../scene.js';
import type { GhostlightWorld } from '../../ecs/world.js';

const FRIGHTENED_BODY = vec3.fromValues(0.12, 0.16, 0.75);
const FRIGHTENED_LIGHT = vec3.fromValues(0.15, 0.25, 1);
const WARNING_BODY = vec3.fromValues(0.95, 0.95, 1);
const GHOST_BODY = vec3.fromValues(...GHOST_MATERIAL.diffuse);
const EYES_RADIUS = 0.12;
/** Flashes per second in the warning time. */
const WARNING_FLASH_RATE = 4;
/** Reduced flashing: the warning is one slow pulse from blue to white and back over its two seconds, instead. */
export const REDUCED_WARNING_PULSE_RATE = 0.5;
const warningBody = vec3.create();

export function mazeLookSystem(world: GhostlightWorld): void {
  const maze = mazeOf(world);
  if (!maze) return;
  const { GhostBrain: b, ObjectMaterial, Light, Transformation } = maze.components;
  const inWarning = maze.frightenedLeft > 0 && maze.frightenedLeft < FRIGHTENED_WARNING_SECONDS;
  const reduced = world.ghostFlicker.reduced;
  const warning = inWarning && (reduced || Math.floor(maze.frightenedLeft * WARNING_FLASH_RATE * 2) % 2 === 0);
  if (warning && reduced) {
    // 0 (blue) to 1 (white) and back over the warning: a slow change, never a flash.
    const toWhite = 0.5 - 0.5 * Math.cos(2 * Math.PI * REDUCED_WARNING_PULSE_RATE * (FRIGHTENED_WARNING_SECONDS - maze.frightenedLeft));
    vec3.lerp(warningBody, FRIGHTENED_BODY, WARNING_BODY, toWhite);
  }
  const warningColor = reduced ? warningBody : WARNING_BODY;
  for (let i = 0; i < maze.ghosts.length; i++) {
    const eid = maze.ghosts[i]!;
    const mode = b.mode[eid]!;
    const diffuse = ObjectMaterial.diffuse[eid]!;
    if (mode === GhostMode.Frightened) {
      vec3.copy(diffuse, warning ? warningColor : FRIGHTENED_BODY);
      vec3.copy(Light.color[eid]!, FRIGHTENED_LIGHT);
    } else {
      vec3.copy(diffuse, GHOST_BODY);
      vec3.copy(Light.color[eid]!, b.color[eid]!);
    }
    const radius = mode === GhostMode.Eaten ? EYES_RADIUS : GHOST_RADIUS;
    vec3.set(Transformation.scale[eid]!, radius, radius, radius);
  }
  const dying = maze.phase === 'dying' || maze.phase === 'over' ? Math.min(1, maze.phaseTime / DEATH_SECONDS) : 0;
  const playerScale = PLAYER_RADIUS * (1 - 0.85 * (maze.phase === 'over' ? 1 : dying));
  vec3.set(Transformation.scale[maze.player]!, playerScale, playerScale, playerScale);
}
