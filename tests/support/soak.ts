// The soak run: the game world played for a long time in Node, without a page or a renderer, by a
// driver that steers the player with the same input calls the keyboard makes. Pellets are eaten
// (their entities removed), lives are lost, levels are cleared and the next one built, and after a
// game over or a win the game starts again from the first level, each level a new world built the
// way the page builds it. What it measures: the live entity count at every level start (the same
// level must always start with the same count) and during play (the start count less what was
// eaten), and the heap after full garbage collections, which must come back to where it started.
// `npm run soak` (scripts/soak.mjs) runs it long; tests/ecs/soak.test.ts runs a short version.

import { Session } from 'node:inspector/promises';
import v8 from 'node:v8';
import { getAllEntities } from 'bitecs';
import { LEVEL_BANNER_SECONDS } from '../../src/app/game';
import { QUALITY_PRESETS, TESSELLATIONS } from '../../src/settings/quality';
import { pressAction, releaseAction, type Action } from '../../src/ecs/input';
import { runFrame } from '../../src/ecs/pipeline';
import { MAZE_PIPELINE } from '../../src/maze/pipeline';
import { createGhostlightWorld, type GhostlightWorld } from '../../src/ecs/world';
import { attachMaze } from '../../src/maze/attach';
import { cellIndex, columnAt, Direction, DIRECTIONS, isOpenToward, rowAt, STEP_COLUMN, STEP_ROW } from '../../src/maze/grid';
import { GhostMode } from '../../src/maze/ghostPolicy';
import type { Level } from '../../src/maze/level';
import { STARTING_LIVES, type GameProgress, type Maze } from '../../src/maze/state';
import { mazeScene } from '../../src/maze/scene';
import { GhostlightInputError } from '../../src/core/errors';
import { createRandom, type RandomGenerator } from '../../src/core/random';
import { spawnScene } from '../../src/scene/spawn';
import { bundledLevels } from '../maze/mazeWorld';

/** The real-time game's step, and the deterministic mode's default (mount's fixedStep). */
export const SOAK_STEP = 1 / 60;

/**
 * How much the heap after full collections may grow between the start and the end of a soak run,
 * in bytes. Without a leak it still moves: V8 goes on compiling, optimising and flushing code, and
 * keeps caches of its own, so that runs measured from 130 to 330 KB of growth over 20,000 steps
 * after the warm-up and -280 to -230 KB over 200,000. What the bound is there to catch is a level's
 * world kept alive after the next one replaced it: a level-1 world holds about 0.5 MB of heap, a
 * level-3 world about 0.95 MB (measured by holding twenty of each), and the short run starts about
 * seven levels, the long one over fifty. In the long run it also catches the smallest steady leak,
 * one number a step (8 bytes × 200,000 steps is 1.6 MB); a leak per frame in the short run is
 * tests/ecs/frameAllocation.test.ts's to catch.
 */
export const SOAK_HEAP_GROWTH_LIMIT = 1024 * 1024;

/**
 * The same for the memory of ArrayBuffers, outside the heap: a world's meshes and scratch arrays
 * are typed arrays, 120 KB of them for level 1 and 175 KB for level 3 (measured as above). Without
 * a leak it moves by a few kilobytes at most, the driver's scratch arrays sized for another maze.
 */
export const SOAK_BUFFER_GROWTH_LIMIT = 256 * 1024;

export interface SoakOptions {
  /** Fixed steps of the game world to run and measure (after the warm-up). */
  steps: number;
  /** Steps played first, unmeasured, so that V8 has compiled and optimised the systems. */
  warmUpSteps: number;
  /** Seed of the worlds (as mount's seed) and, mixed, of the driver's random turns. */
  seed: number;
  /** Steps between the progress samples (entity count and heap after GC). */
  sampleEvery: number;
  /** The levels in play order, parsed; default the bundled ones, read from public/. */
  levels?: readonly Level[];
  /** Told each sample as it is taken (the runner prints them). */
  onSample?: (sample: SoakSample) => void;
  /**
   * Called with each level's world as it is built, before its entities are counted: the soak's
   * own tests plant a leak here to see that the soak notices it.
   */
  onLevelStart?: (world: GhostlightWorld, levelIndex: number) => void;
}

export interface SoakSample {
  /** Measured steps run so far. */
  step: number;
  /** 1-based. */
  level: number;
  entities: number;
  /** The count the level started with, less the pickups eaten since. */
  expectedEntities: number;
  /** Bytes used after two full garbage collections, on the heap and by ArrayBuffers. */
  heapUsed: number;
  buffersUsed: number;
}

export interface SoakReport {
  steps: number;
  warmUpSteps: number;
  seed: number;
  /** Seconds of game time the measured steps simulated. */
  simulatedSeconds: number;
  wallSeconds: number;
  /** Live entities and heap after GC at the start (after the warm-up) and at the end, each just after a game restart. */
  entitiesStart: number;
  entitiesEnd: number;
  heapStart: number;
  heapEnd: number;
  heapGrowthLimit: number;
  buffersStart: number;
  buffersEnd: number;
  bufferGrowthLimit: number;
  /** Counted over the measured steps. */
  levelStarts: number;
  levelsCompleted: number;
  gamesOver: number;
  gamesWon: number;
  /** New games begun after a game over or a win. */
  restarts: number;
  livesLost: number;
  pelletsEaten: number;
  ghostsEaten: number;
  /** Per level (index 0 is level 1): the entity count its first start had, and how many times it started (warm-up included). */
  levelStartEntities: (number | null)[];
  levelStartCounts: number[];
  samples: SoakSample[];
  /** Every entity count that was not what it should have been (the first few). */
  entityMismatches: string[];
}

function checkWholeNumber(field: string, value: unknown, min: number): number {
  if (!(typeof value === 'number' && Number.isInteger(value) && value >= min)) {
    throw new GhostlightInputError(`runSoak: ${field} is ${String(value)}; expected a whole number >= ${min}`);
  }
  return value;
}

/** A level's world as mount's buildWorld makes it (the default quality's tessellation), without a renderer. */
function buildLevelWorld(level: Level, progress: GameProgress, seed: number): { world: GhostlightWorld; maze: Maze } {
  const world = createGhostlightWorld({ seed });
  world.sphereDetail = TESSELLATIONS[QUALITY_PRESETS.high.tessellation];
  const names = spawnScene(world, mazeScene(level));
  const maze = attachMaze(world, names, level, progress);
  return { world, maze };
}

const DIRECTION_ACTIONS: readonly Action[] = ['forward', 'forward', 'right', 'back', 'left']; // indexed by Direction

/**
 * The driver: a player that goes for the nearest thing to eat (a pellet, an orb, a blue ghost) by
 * breadth-first search, keeping clear of the cells near dangerous ghosts, running from them when
 * nothing is safely in reach, and now and then taking a random turn, so that it clears levels but
 * also gets caught. It steers as the keyboard does: a press and release of the direction key when
 * the way it wants changes.
 */
interface Driver {
  /** Scratch sized for this maze; called when a new level's world is built. */
  useMaze(maze: Maze): void;
  steer(world: GhostlightWorld, maze: Maze): void;
}

/** Out of a hundred decisions, how many are a random turn instead of the planned one. */
const RANDOM_TURN_PERCENT = 1;
/** Cells this close to a dangerous ghost (along the corridors) are not walked into. */
const KEEP_AWAY_CELLS = 1;
/** How often the driver looks again, in steps. */
const DECIDE_EVERY_STEPS = 2;
/** A blue ghost with less than this many seconds of fright left counts as dangerous. */
const FRIGHT_MARGIN_SECONDS = 1;

function createDriver(random: RandomGenerator): Driver {
  let ghostDistance = new Int32Array(0);
  let distance = new Int32Array(0);
  let firstStep = new Int8Array(0);
  let queue = new Int32Array(0);
  let sinceDecision = 0;

  /** Fills ghostDistance: steps from every cell to the nearest dangerous ghost (-1: none reaches it). */
  const measureGhosts = (world: GhostlightWorld, maze: Maze): void => {
    const grid = maze.grid;
    const { GridMover: m, GhostBrain: b, Transformation } = maze.components;
    ghostDistance.fill(-1);
    let tail = 0;
    const seed = (column: number, row: number): void => {
      if (column < 0 || row < 0 || column >= grid.width || row >= grid.height) return;
      const index = cellIndex(grid, column, row);
      if (ghostDistance[index] === 0) return;
      ghostDistance[index] = 0;
      queue[tail++] = index;
    };
    for (let i = 0; i < maze.ghosts.length; i++) {
      const eid = maze.ghosts[i]!;
      const mode = b.mode[eid]!;
      if (mode !== GhostMode.Roaming && !(mode === GhostMode.Frightened && maze.frightenedLeft < FRIGHT_MARGIN_SECONDS)) continue;
      // Both the cell it is in and the one it heads for.
      seed(m.column[eid]!, m.row[eid]!);
      const position = Transformation.position[eid]!;
      seed(columnAt(grid, position[0]!), rowAt(grid, position[2]!));
    }
    let head = 0;
    while (head < tail) {
      const index = queue[head++]!;
      const c = index % grid.width;
      const r = (index - c) / grid.width;
      for (let d = 0; d < DIRECTIONS.length; d++) {
        const direction = DIRECTIONS[d]!;
        if (!isOpenToward(grid, c, r, direction)) continue;
        const next = cellIndex(grid, c + STEP_COLUMN[direction]!, r + STEP_ROW[direction]!);
        if (ghostDistance[next] !== -1) continue;
        ghostDistance[next] = ghostDistance[index]! + 1;
        queue[tail++] = next;
      }
    }
  };

  const isSafe = (index: number): boolean => ghostDistance[index] === -1 || ghostDistance[index]! > KEEP_AWAY_CELLS;

  /** The direction of the first step toward the nearest food from (column, row) by safe cells, or None. */
  const toFood = (world: GhostlightWorld, maze: Maze, column: number, row: number): Direction => {
    const grid = maze.grid;
    const huntGhosts = maze.frightenedLeft >= FRIGHT_MARGIN_SECONDS;
    distance.fill(-1);
    const start = cellIndex(grid, column, row);
    distance[start] = 0;
    firstStep[start] = Direction.None;
    let head = 0;
    let tail = 0;
    queue[tail++] = start;
    while (head < tail) {
      const index = queue[head++]!;
      const c = index % grid.width;
      const r = (index - c) / grid.width;
      if (index !== start && isFood(world, maze, index, huntGhosts)) return firstStep[index]! as Direction;
      for (let d = 0; d < DIRECTIONS.length; d++) {
        const direction = DIRECTIONS[d]!;
        if (!isOpenToward(grid, c, r, direction)) continue;
        const next = cellIndex(grid, c + STEP_COLUMN[direction]!, r + STEP_ROW[direction]!);
        if (distance[next] !== -1 || !isSafe(next)) continue;
        distance[next] = distance[index]! + 1;
        firstStep[next] = index === start ? direction : firstStep[index]!;
        queue[tail++] = next;
      }
    }
    return Direction.None;
  };

  /** The open way whose next cell is farthest from the dangerous ghosts. */
  const awayFromGhosts = (maze: Maze, column: number, row: number): Direction => {
    let best: Direction = Direction.None;
    let bestDistance = -2;
    for (let d = 0; d < DIRECTIONS.length; d++) {
      const direction = DIRECTIONS[d]!;
      if (!isOpenToward(maze.grid, column, row, direction)) continue;
      const far = ghostDistance[cellIndex(maze.grid, column + STEP_COLUMN[direction]!, row + STEP_ROW[direction]!)]!;
      const score = far === -1 ? Number.MAX_SAFE_INTEGER : far;
      if (score > bestDistance) {
        best = direction;
        bestDistance = score;
      }
    }
    return best;
  };

  const randomOpenDirection = (maze: Maze, column: number, row: number): Direction => {
    const first = random.integer(4);
    for (let k = 0; k < 4; k++) {
      const direction = DIRECTIONS[(first + k) % 4]!;
      if (isOpenToward(maze.grid, column, row, direction)) return direction;
    }
    return Direction.None;
  };

  return {
    useMaze(maze) {
      const cells = maze.grid.width * maze.grid.height;
      ghostDistance = new Int32Array(cells);
      distance = new Int32Array(cells);
      firstStep = new Int8Array(cells);
      queue = new Int32Array(cells);
    },
    steer(world, maze) {
      if (maze.phase !== 'playing') return;
      // Every other step is quick enough: the player covers a fifteenth of a tile in between.
      if (++sinceDecision < DECIDE_EVERY_STEPS) return;
      sinceDecision = 0;
      const m = maze.components.GridMover;
      const player = maze.player;
      // The cell it heads for: a turn asked for now is taken there (or at once, if it is back).
      const column = m.column[player]!;
      const row = m.row[player]!;
      let way: Direction;
      if (random.integer(100) < RANDOM_TURN_PERCENT) way = randomOpenDirection(maze, column, row);
      else {
        measureGhosts(world, maze);
        way = toFood(world, maze, column, row);
        if (way === Direction.None) way = awayFromGhosts(maze, column, row);
      }
      if (way === Direction.None || way === m.wanted[player]) return;
      const action = DIRECTION_ACTIONS[way]!;
      pressAction(world.input, action);
      releaseAction(world.input, action);
    },
  };
}

function isFood(world: GhostlightWorld, maze: Maze, index: number, huntGhosts: boolean): boolean {
  if (maze.pickupAt[index]! >= 0) return true;
  if (!huntGhosts) return false;
  const { GridMover: m, GhostBrain: b } = maze.components;
  for (let i = 0; i < maze.ghosts.length; i++) {
    const eid = maze.ghosts[i]!;
    if (b.mode[eid] === GhostMode.Frightened && cellIndex(maze.grid, m.column[eid]!, m.row[eid]!) === index) return true;
  }
  return false;
}

/** Bytes in use after full garbage collections, through the inspector (no --expose-gc needed). */
async function memoryAfterGc(session: Session): Promise<{ heap: number; buffers: number }> {
  // Twice: what a first full collection finalises can be released only by the next.
  await session.post('HeapProfiler.collectGarbage');
  await session.post('HeapProfiler.collectGarbage');
  return { heap: v8.getHeapStatistics().used_heap_size, buffers: process.memoryUsage().arrayBuffers };
}

const MISMATCHES_KEPT = 10;

/**
 * Plays the game for `warmUpSteps`, restarts it and measures, plays `steps` more (sampling every
 * `sampleEvery`), restarts it and measures again. The game's screens are src/app/game.ts's without
 * the page: a cleared level stays up, its world still running, for LEVEL_BANNER_SECONDS before the
 * next level is built with the score and lives carried over; a game over, or a win after the last
 * level, is confirmed at once and the first level is built again with fresh lives.
 */
export async function runSoak(options: SoakOptions): Promise<SoakReport> {
  const steps = checkWholeNumber('steps', options.steps, 1);
  const warmUpSteps = checkWholeNumber('warmUpSteps', options.warmUpSteps, 0);
  const seed = checkWholeNumber('seed', options.seed, 0);
  const sampleEvery = checkWholeNumber('sampleEvery', options.sampleEvery, 1);
  const levels = options.levels ?? bundledLevels();
  if (levels.length === 0) throw new GhostlightInputError('runSoak: levels is empty; expected at least one parsed level');

  const driver = createDriver(createRandom((seed ^ 0x9e3779b9) >>> 0));
  const levelStartEntities: (number | null)[] = levels.map(() => null);
  const levelStartCounts = levels.map(() => 0);
  const entityMismatches: string[] = [];
  const mismatch = (message: string): void => {
    if (entityMismatches.length < MISMATCHES_KEPT) entityMismatches.push(message);
  };
  const counts = { levelStarts: 0, levelsCompleted: 0, gamesOver: 0, gamesWon: 0, restarts: 0, livesLost: 0, pelletsEaten: 0, ghostsEaten: 0 };

  let world!: GhostlightWorld;
  let maze!: Maze;
  let levelIndex = 0;
  let banner = false;
  let bannerTime = 0;
  /** Live entities when this level's world was built, and pickups eaten in it since. */
  let worldStartEntities = 0;
  let eatenInWorld = 0;
  let measuredSteps = 0;

  const loadLevel = (index: number, progress: GameProgress): void => {
    ({ world, maze } = buildLevelWorld(levels[index]!, progress, seed));
    levelIndex = index;
    banner = false;
    driver.useMaze(maze);
    options.onLevelStart?.(world, index);
    worldStartEntities = getAllEntities(world).length;
    eatenInWorld = 0;
    const first = levelStartEntities[index];
    if (first === null || first === undefined) levelStartEntities[index] = worldStartEntities;
    else if (first !== worldStartEntities) {
      mismatch(`level ${index + 1} started with ${worldStartEntities} entities at step ${measuredSteps}; its first start had ${first}`);
    }
    levelStartCounts[index]!++;
    counts.levelStarts++;
  };
  const restart = (): void => {
    loadLevel(0, { score: 0, lives: STARTING_LIVES });
  };

  const step = (): void => {
    driver.steer(world, maze);
    runFrame(world, SOAK_STEP, MAZE_PIPELINE);
    const events = maze.events;
    for (let i = 0; i < events.length; i++) {
      const kind = events[i]!.kind;
      if (kind === 'pellet' || kind === 'power') {
        counts.pelletsEaten++;
        eatenInWorld++;
      } else if (kind === 'ghostEaten') counts.ghostsEaten++;
      else if (kind === 'death') counts.livesLost++;
    }
    // As game.ts's afterFrame: which screen comes up, and what is built when it goes.
    if (maze.phase === 'over') {
      counts.gamesOver++;
      counts.restarts++;
      restart();
    } else if (maze.phase === 'cleared') {
      if (!banner) {
        banner = true;
        bannerTime = 0;
        counts.levelsCompleted++;
      } else {
        bannerTime += SOAK_STEP;
        if (bannerTime >= LEVEL_BANNER_SECONDS) {
          if (levelIndex + 1 < levels.length) loadLevel(levelIndex + 1, maze.progress);
          else {
            counts.gamesWon++;
            counts.restarts++;
            restart();
          }
        }
      }
    }
  };
  const liveEntities = (): number => {
    const live = getAllEntities(world).length;
    if (live !== worldStartEntities - eatenInWorld) {
      mismatch(`level ${levelIndex + 1} has ${live} entities at step ${measuredSteps}; expected ${worldStartEntities} less the ${eatenInWorld} pickups eaten`);
    }
    return live;
  };

  const session = new Session();
  session.connect();
  try {
    restart();
    for (let i = 0; i < warmUpSteps; i++) step();
    // What counts starts here, from a fresh game: the start and the end are measured in the same
    // state (the first level just built), so that the figures compare like with like.
    for (const key of Object.keys(counts) as (keyof typeof counts)[]) counts[key] = 0;
    restart();
    const entitiesStart = liveEntities();
    const start = await memoryAfterGc(session);
    const samples: SoakSample[] = [];
    const started = performance.now();
    while (measuredSteps < steps) {
      const until = Math.min(steps, measuredSteps + sampleEvery);
      for (; measuredSteps < until; measuredSteps++) step();
      const entities = liveEntities();
      const memory = await memoryAfterGc(session);
      const sample: SoakSample = {
        step: measuredSteps, level: levelIndex + 1, entities, expectedEntities: worldStartEntities - eatenInWorld, heapUsed: memory.heap, buffersUsed: memory.buffers,
      };
      samples.push(sample);
      options.onSample?.(sample);
    }
    const wallSeconds = (performance.now() - started) / 1000;
    restart();
    const entitiesEnd = liveEntities();
    const end = await memoryAfterGc(session);
    return {
      steps, warmUpSteps, seed, simulatedSeconds: steps * SOAK_STEP, wallSeconds,
      entitiesStart, entitiesEnd, heapStart: start.heap, heapEnd: end.heap, heapGrowthLimit: SOAK_HEAP_GROWTH_LIMIT,
      buffersStart: start.buffers, buffersEnd: end.buffers, bufferGrowthLimit: SOAK_BUFFER_GROWTH_LIMIT,
      ...counts, levelStartEntities, levelStartCounts, samples, entityMismatches,
    };
  } finally {
    session.disconnect();
  }
}

/** What is not flat, or shows the soak did not play: one line each; empty when all is well. */
export function soakProblems(report: SoakReport): string[] {
  const problems = [...report.entityMismatches];
  if (report.entitiesEnd !== report.entitiesStart) {
    problems.push(`entities: ${report.entitiesStart} at the start, ${report.entitiesEnd} at the end (both just after a restart); expected the same`);
  }
  const growth = report.heapEnd - report.heapStart;
  if (growth >= report.heapGrowthLimit) {
    problems.push(`heap after GC grew by ${growth} bytes (${report.heapStart} -> ${report.heapEnd}); expected under ${report.heapGrowthLimit}`);
  }
  const bufferGrowth = report.buffersEnd - report.buffersStart;
  if (bufferGrowth >= report.bufferGrowthLimit) {
    problems.push(`ArrayBuffers after GC grew by ${bufferGrowth} bytes (${report.buffersStart} -> ${report.buffersEnd}); expected under ${report.bufferGrowthLimit}`);
  }
  // A soak that never rebuilt a level, or never ate, proves nothing about either.
  if (report.pelletsEaten === 0) problems.push('no pellet was eaten: the driver did not play');
  if (report.levelStarts < 2) problems.push(`only ${report.levelStarts} level start(s) in the measured steps; expected levels cleared or games restarted`);
  return problems;
}

const kb = (bytes: number): string => `${(bytes / 1024).toFixed(1)} KB`;

const signed = (bytes: number): string => `${bytes >= 0 ? '+' : ''}${bytes}`;

export function formatSoakReport(report: SoakReport): string {
  const growth = report.heapEnd - report.heapStart;
  const bufferGrowth = report.buffersEnd - report.buffersStart;
  return [
    `soak: ${report.steps} steps of ${SOAK_STEP.toFixed(6)} s (${(report.simulatedSeconds / 60).toFixed(1)} min of play) after ${report.warmUpSteps} warm-up steps, seed ${report.seed}, ${report.wallSeconds.toFixed(1)} s wall`,
    `  entities: start ${report.entitiesStart}, end ${report.entitiesEnd} (both at a fresh level 1); at each level's start: ${report.levelStartEntities.map((count, index) => `level ${index + 1} ${count ?? '-'} (${report.levelStartCounts[index]} starts)`).join(', ')}`,
    `  heap after GC: start ${report.heapStart} B, end ${report.heapEnd} B, growth ${signed(growth)} B (${kb(growth)}; limit ${kb(report.heapGrowthLimit)})`,
    `  ArrayBuffers after GC: start ${report.buffersStart} B, end ${report.buffersEnd} B, growth ${signed(bufferGrowth)} B (limit ${kb(report.bufferGrowthLimit)})`,
    `  play: ${report.levelStarts} level starts, ${report.levelsCompleted} levels completed, ${report.gamesOver} games over, ${report.gamesWon} games won, ${report.restarts} restarts, ${report.livesLost} lives lost, ${report.pelletsEaten} pellets and orbs eaten, ${report.ghostsEaten} ghosts eaten`,
  ].join('\n');
}

export function formatSoakSample(sample: SoakSample): string {
  return `  step ${String(sample.step).padStart(7)}: level ${sample.level}, ${sample.entities} entities (expected ${sample.expectedEntities}), heap after GC ${sample.heapUsed} B, ArrayBuffers ${sample.buffersUsed} B`;
}
