// Turns a spawned level scene into a game: the maze state (mazeOf), the grid movers of the player and the
// ghosts, the ghosts' brains and the pickups' kinds. Run on a fresh world (mount's setupWorld),
// so a refusal leaves the running game untouched.

import { addComponent, Not } from 'bitecs';
import { vec3 } from 'gl-matrix';
import { createPosition } from '../ecs/components.js';
import { cachedQuery } from '../ecs/queries.js';
import type { GhostlightWorld } from '../ecs/world.js';
import { createMazeComponents, type MazeComponents } from './components.js';
import { PickupKind, ghostSpeed } from './systems/mazeRules.js';
import { cellIndex, createMazeGrid, tileCentreX, tileCentreZ, type MazeGrid } from './grid.js';
import { GhostMode, PERSONALITY_COUNT, scatterCorners } from './ghostPolicy.js';
import type { Level } from './level.js';
import { GHOST_RELEASE_INTERVAL, setMaze, type GameProgress, type Maze } from './state.js';
import { ghostName, pickupName } from './scene.js';

function entityNamed(names: ReadonlyMap<string, number>, name: string, level: Level): number {
  const eid = names.get(name);
  if (eid === undefined) throw new Error(`${level.file}: the level's scene has no entity "${name}"; build it with mazeScene()`);
  return eid;
}

function addGridMover(world: GhostlightWorld, maze: Maze, eid: number, column: number, row: number, speed: number): void {
  const { grid } = maze;
  const m = maze.components.GridMover;
  addComponent(world, eid, m);
  m.column[eid] = column;
  m.row[eid] = row;
  m.direction[eid] = 0;
  m.wanted[eid] = 0;
  m.speed[eid] = speed;
  // On its cell's centre, at the height mazeScene spawned it at.
  m.local[eid] = createPosition([tileCentreX(grid, column), world.components.Transformation.position[eid]![1]!, tileCentreZ(grid, row)]);
  m.previous[eid] = createPosition(m.local[eid]!);
}

export function attachMaze(world: GhostlightWorld, names: ReadonlyMap<string, number>, level: Level, progress: GameProgress, grid: MazeGrid = createMazeGrid(level)): Maze {
  const c: MazeComponents = { ...world.components, ...createMazeComponents() };
  const cells = level.width * level.height;
  const player = entityNamed(names, 'player', level);
  const ghosts = level.ghostStarts.map((_, index) => entityNamed(names, ghostName(index), level));
  const maze: Maze = {
    components: c,
    gridMovers: cachedQuery(world, [c.GridMover, c.Transformation, Not(c.Isolated)]),
    level,
    grid,
    pickupAt: new Int32Array(cells).fill(-1),
    pelletsLeft: 0,
    progress,
    phase: 'playing',
    phaseTime: 0,
    playTime: 0,
    frightenedLeft: 0,
    combo: 0,
    scheduleTime: 0,
    player,
    ghosts,
    corners: scatterCorners(grid),
    events: [],
    playerDistances: new Int32Array(cells),
    playerFieldCell: -1,
    targetDistances: new Int32Array(cells),
    // A frame crosses at most a few cells; the grid's size is a bound that never overflows.
    visited: new Int32Array(cells),
    visitedCount: 0,
  };
  setMaze(world, maze);

  addGridMover(world, maze, player, level.playerStart.column, level.playerStart.row, level.settings.playerSpeed);
  ghosts.forEach((eid, index) => {
    const home = level.ghostStarts[index]!;
    addGridMover(world, maze, eid, home.column, home.row, ghostSpeed(maze, GhostMode.Roaming));
    addComponent(world, eid, c.GhostBrain);
    c.GhostBrain.personality[eid] = index % PERSONALITY_COUNT;
    c.GhostBrain.mode[eid] = GhostMode.House;
    c.GhostBrain.releaseAt[eid] = index * GHOST_RELEASE_INTERVAL;
    c.GhostBrain.homeColumn[eid] = home.column;
    c.GhostBrain.homeRow[eid] = home.row;
    c.GhostBrain.decidedCell[eid] = -1;
    c.GhostBrain.color[eid] = vec3.clone(c.Light.color[eid]!);
  });
  level.tiles.forEach((tile, index) => {
    if (tile !== 'pellet' && tile !== 'power') return;
    const column = index % level.width;
    const row = (index - column) / level.width;
    const eid = entityNamed(names, pickupName(column, row), level);
    addComponent(world, eid, c.Pickup);
    c.Pickup.kind[eid] = tile === 'power' ? PickupKind.Power : PickupKind.Pellet;
    maze.pickupAt[cellIndex(grid, column, row)] = eid;
    maze.pelletsLeft++;
  });
  return maze;
}
