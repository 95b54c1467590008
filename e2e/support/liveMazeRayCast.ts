// The ray cast of a maze as a frame shows it mid-game: the level's walls and floor as exact shapes
// (mazeRayCast.ts), and everything that moves or goes (ghosts, the player, eaten pellets) where the
// world has it now, lit as the renderer lit it: the lights in upload order, each object by the
// lights selected for it (the instruments' shading inputs). Pure functions, like mazeRayCast.ts.

import type { Level } from '../../src/maze/level';
import { createMazeGrid } from '../../src/maze/grid';
import { mazeScene } from '../../src/maze/scene';
import type { ShadingInputsReadback } from '../../src/testing/instruments';
import { mazeRayCastScene, type MazeRayCastScene } from './mazeRayCast';

const CHUNK = /^maze-(walls|floor)-/;

export function liveMazeRayCast(level: Level, inputs: ShadingInputsReadback, width: number, height: number): MazeRayCastScene {
  const grid = createMazeGrid(level);
  const entityIds = new Map(Object.entries(inputs.names).map(([eid, name]) => [name, Number(eid)]));
  const base = mazeRayCastScene(mazeScene(level, grid), grid, width, height, { entityIds });
  const now = (eid: number) => inputs.transformations[eid] ?? inputs.emitterTransformations[eid];
  const shapes = base.shapes.flatMap((shape) => {
    const lights = shape.material ? { lights: inputs.selections[shape.entity] ?? [] } : {};
    if (CHUNK.test(shape.name ?? '')) return [{ ...shape, ...lights }];
    const transformation = now(shape.entity);
    // Not drawn now (a pellet eaten): not in the picture.
    return transformation ? [{ ...shape, ...transformation, ...lights }] : [];
  });
  const player = Object.entries(inputs.names).find(([, name]) => name === 'player');
  const target = player ? now(Number(player[0])) : undefined;
  if (!target) throw new Error('liveMazeRayCast: no player in the shading inputs; the follow camera looks at it');
  return {
    ...base,
    camera: { ...base.camera, position: inputs.camera, lookAt: target.position },
    lights: inputs.lights,
    globalAmbient: inputs.globalAmbient,
    clearColor: inputs.clearColor,
    shapes,
  };
}
