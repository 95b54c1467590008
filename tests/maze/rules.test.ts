// Checks the maze rules through the ECS frame (runFrame): eating, power orbs and frightened time, eating ghosts, deaths, game over, clearing a level, ghost releases, the scatter/chase schedule and fast frames.

import { vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { runFrame } from '../../src/ecs/pipeline';
import { MAZE_PIPELINE } from '../../src/maze/pipeline';
import { Direction, tileCentreX, tileCentreZ } from '../../src/maze/grid';
import { GhostMode } from '../../src/maze/ghostPolicy';
import {
  DEATH_SECONDS, FIRST_GHOST_POINTS, GHOST_RELEASE_INTERVAL, isChasing, MODE_SCHEDULE, PELLET_POINTS, POWER_POINTS,
} from '../../src/maze/state';
import { cellOf, keepHome, lines, modeOf, mazeWorld, positionOf, runFrames, type MazeWorld } from './mazeWorld';

/** A quarter second: at 4 tiles a second the player goes exactly one tile a frame, and timers add up exactly. */
const QUARTER = 0.25;

function steer(w: MazeWorld, direction: Direction): void {
  w.maze.components.GridMover.wanted[w.player] = direction;
}

function kinds(events: readonly { kind: string }[]): string[] {
  return events.map((e) => e.kind);
}

/** Puts a ghost standing on a cell's centre, to decide afresh (test set-up, not a rule). */
function placeGhost(w: MazeWorld, eid: number, column: number, row: number): void {
  const { GridMover: m, GhostBrain: b } = w.maze.components;
  // In the maze's frame, where the movement and the rules work (GridMovement places it in the world).
  const local = m.local[eid]!;
  local[0] = tileCentreX(w.maze.grid, column);
  local[2] = tileCentreZ(w.maze.grid, row);
  vec3.copy(m.previous[eid]!, local);
  m.column[eid] = column;
  m.row[eid] = row;
  m.direction[eid] = Direction.None;
  m.wanted[eid] = Direction.None;
  b.decidedCell[eid] = -1;
}

describe('eating', () => {
  // Player (8,5) between a power orb (7,5) and a pellet (9,5); one ghost far off at (1,1), in the
  // chaser's own scatter corner, a second kept in the house.
  const ORB = lines(
    'player-speed: 4',
    'ghost-speed: 1',
    'frightened-seconds: 2',
    '---',
    '###########',
    '#GG.......#',
    '#.#######.#',
    '#.#######.#',
    '#.#######.#',
    '#......oP.#',
    '###########',
  );

  it('a pellet scores PELLET_POINTS, is gone from the count, and raises one pellet event', () => {
    const w = mazeWorld(ORB);
    keepHome(w);
    const before = w.maze.pelletsLeft;
    expect(before).toBe(7 + 3 + 8 + 3); // row 1, column 9, row 5 (the orb included), column 1
    steer(w, Direction.East);
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(w.maze.events).toEqual([{ kind: 'pellet', points: PELLET_POINTS }]);
    expect(w.maze.progress.score).toBe(PELLET_POINTS);
    expect(w.maze.pelletsLeft).toBe(before - 1);
    expect(w.names.has('pickup-9-5')).toBe(true);
    expect(w.maze.pickupAt[5 * 11 + 9]).toBe(-1);
    // Standing at the wall: nothing more to eat, nothing more happens.
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(w.maze.events).toEqual([]);
    expect(w.maze.progress.score).toBe(PELLET_POINTS);
  });

  it('a power orb scores POWER_POINTS and frightens every roaming ghost for exactly the level\'s time', () => {
    const w = mazeWorld(ORB);
    const [roamer, waiting] = w.ghosts as [number, number];
    keepHome(w, [waiting]);
    steer(w, Direction.West);
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(w.maze.events).toEqual([{ kind: 'power', points: POWER_POINTS }]);
    expect(w.maze.progress.score).toBe(POWER_POINTS);
    expect(modeOf(w, roamer)).toBe(GhostMode.Frightened);
    expect(modeOf(w, waiting)).toBe(GhostMode.House);
    const schedule = w.maze.scheduleTime;
    // Back east, away from the ghost: it stops at the wall after eating (9,5).
    steer(w, Direction.East);
    // 2 s after the orb's frame: frightened through 7 more quarter frames, roaming on the 8th.
    runFrames(w, 7, QUARTER);
    expect(modeOf(w, roamer)).toBe(GhostMode.Frightened);
    expect(w.maze.frightenedLeft).toBe(QUARTER);
    expect(w.maze.scheduleTime).toBe(schedule); // frightened time is not scatter/chase time
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(modeOf(w, roamer)).toBe(GhostMode.Roaming);
    expect(w.maze.frightenedLeft).toBe(0);
    expect(w.maze.components.GridMover.speed[roamer]).toBe(1);
    expect(w.maze.phase).toBe('playing');
  });

  it('frightened ghosts eaten on one orb score 200, then 400', () => {
    // Player (1,1) runs east over a pellet and the orb (3,1); the ghosts wait at (4,4), (4,5).
    const w = mazeWorld(lines(
      'ghost-speed: 1',
      '---',
      '#########',
      '#P.o....#',
      '#.#####.#',
      '#.......#',
      '####G####',
      '####G####',
      '#########',
    ));
    const [a, b] = w.ghosts as [number, number];
    w.maze.components.GhostBrain.releaseAt[b] = 0;
    steer(w, Direction.East);
    runFrames(w, 2, QUARTER); // (2,1), then the orb
    expect(modeOf(w, a)).toBe(GhostMode.Frightened);
    expect(modeOf(w, b)).toBe(GhostMode.Frightened);
    // Both ahead of the player; fleeing east at 0.6 tiles a second they are caught one by one.
    placeGhost(w, a, 5, 1);
    placeGhost(w, b, 6, 1);
    const score = w.maze.progress.score;
    const events = runFrames(w, 3, QUARTER);
    const eaten = events.filter((e) => e.kind === 'ghostEaten');
    expect(eaten).toEqual([{ kind: 'ghostEaten', points: FIRST_GHOST_POINTS }, { kind: 'ghostEaten', points: 2 * FIRST_GHOST_POINTS }]);
    expect(modeOf(w, a)).toBe(GhostMode.Eaten);
    expect(modeOf(w, b)).toBe(GhostMode.Eaten);
    expect(w.maze.progress.score).toBe(score + 3 * PELLET_POINTS + 600); // (4,1), (5,1), (6,1)
    expect(w.maze.phase).toBe('playing');
    expect(w.maze.progress.lives).toBe(3);
  });
});

describe('dying', () => {
  // The chaser leaves (9,1) westward for its corner, (1,1), where the player starts.
  const HEAD_ON = lines(
    '---',
    '###########',
    '#P.......G#',
    '#.#######.#',
    '#.........#',
    '###########',
  );

  /** Runs until the player touches a ghost; returns the frames it took. */
  function runIntoGhost(w: MazeWorld): number {
    steer(w, Direction.East);
    for (let frame = 1; frame <= 40; frame++) {
      runFrame(w.world, QUARTER, MAZE_PIPELINE);
      if (kinds(w.maze.events).includes('death')) return frame;
    }
    throw new Error('the player never met the ghost');
  }

  it('touching a roaming ghost costs a life; after DEATH_SECONDS all start again from home', () => {
    const w = mazeWorld(HEAD_ON);
    const [ghost] = w.ghosts as [number];
    runIntoGhost(w);
    expect(w.maze.progress.lives).toBe(2);
    expect(w.maze.phase).toBe('dying');
    const player = positionOf(w, w.player);
    const frames = DEATH_SECONDS / QUARTER;
    expect(frames).toBe(6);
    const during = runFrames(w, frames - 1, QUARTER);
    expect(during).toEqual([]);
    expect(w.maze.phase).toBe('dying');
    expect(positionOf(w, w.player)).toEqual(player); // nothing moves while the player dies
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(w.maze.phase).toBe('playing');
    expect(cellOf(w, w.player)).toEqual({ column: 1, row: 1 });
    expect(positionOf(w, w.player)).toEqual([tileCentreX(w.maze.grid, 1), tileCentreZ(w.maze.grid, 1)]);
    expect(positionOf(w, ghost)).toEqual([tileCentreX(w.maze.grid, 9), tileCentreZ(w.maze.grid, 1)]);
    expect(modeOf(w, ghost)).toBe(GhostMode.House);
    expect(w.maze.components.GridMover.direction[w.player]).toBe(Direction.None);
    expect(w.maze.playTime).toBe(0);
  });

  it('the third death ends the game with one gameOver event', () => {
    const w = mazeWorld(HEAD_ON);
    for (const lives of [2, 1]) {
      runIntoGhost(w);
      expect(w.maze.progress.lives).toBe(lives);
      runFrames(w, DEATH_SECONDS / QUARTER, QUARTER);
      expect(w.maze.phase).toBe('playing');
    }
    runIntoGhost(w);
    expect(w.maze.progress.lives).toBe(0);
    expect(w.maze.phase).toBe('dying');
    const events = runFrames(w, DEATH_SECONDS / QUARTER, QUARTER);
    expect(events).toEqual([{ kind: 'gameOver', points: 0 }]);
    expect(w.maze.phase).toBe('over');
    expect(runFrames(w, 20, QUARTER)).toEqual([]);
    expect(w.maze.phase).toBe('over');
    expect(w.maze.progress.lives).toBe(0);
  });

  it('a ghost in the house or eaten is harmless', () => {
    const w = mazeWorld(lines('---', '#####', '#P.G#', '#.#.#', '#...#', '#####'));
    const [ghost] = w.ghosts as [number];
    keepHome(w);
    steer(w, Direction.East);
    runFrames(w, 4, QUARTER); // the player stands on the ghost's house cell
    expect(cellOf(w, w.player)).toEqual({ column: 3, row: 1 });
    expect(w.maze.phase).toBe('playing');
    expect(modeOf(w, ghost)).toBe(GhostMode.House);
  });
});

describe('clearing the level', () => {
  it('eating the last pellet gives phase cleared and one levelComplete event; then nothing moves', () => {
    const w = mazeWorld(lines('---', '#######', '#P..o.#', '#.###G#', '#.....#', '#######'));
    keepHome(w);
    expect(w.maze.pelletsLeft).toBe(4 + 1 + 5);
    // One tile a frame: east to (5,1), down through the house (5,2) to (5,3), west to (1,3), up to (1,2).
    // Each turn is asked for early and kept until it is open.
    const turns: Record<number, Direction> = { 1: Direction.East, 2: Direction.South, 6: Direction.West, 8: Direction.North };
    const left: number[] = [];
    const events: string[] = [];
    for (let frame = 1; frame <= 11; frame++) {
      if (turns[frame] !== undefined) steer(w, turns[frame]!);
      runFrame(w.world, QUARTER, MAZE_PIPELINE);
      left.push(w.maze.pelletsLeft);
      events.push(...kinds(w.maze.events));
    }
    expect(left).toEqual([9, 8, 7, 6, 6, 5, 4, 3, 2, 1, 0]);
    expect(events.filter((k) => k === 'levelComplete')).toHaveLength(1);
    expect(events.slice(-2)).toEqual(['pellet', 'levelComplete']);
    expect(w.maze.phase).toBe('cleared');
    expect(w.maze.progress.score).toBe(9 * PELLET_POINTS + POWER_POINTS);
    const at = positionOf(w, w.player);
    expect(runFrames(w, 5, QUARTER)).toEqual([]);
    expect(positionOf(w, w.player)).toEqual(at);
  });
});

describe('ghost releases', () => {
  it('ghosts leave the house one every GHOST_RELEASE_INTERVAL seconds', () => {
    const w = mazeWorld(lines('ghost-speed: 1', '---', '###########', '#GGG......#', '#.#######.#', '#........P#', '###########'));
    expect(GHOST_RELEASE_INTERVAL / QUARTER).toBe(10);
    const modes = (): number[] => w.ghosts.map((eid) => modeOf(w, eid));
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(modes()).toEqual([GhostMode.Roaming, GhostMode.House, GhostMode.House]);
    // The brain reads the play time before this frame adds to it: 2.5 s is seen in frame 11.
    runFrames(w, 9, QUARTER);
    expect(modes()).toEqual([GhostMode.Roaming, GhostMode.House, GhostMode.House]);
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(modes()).toEqual([GhostMode.Roaming, GhostMode.Roaming, GhostMode.House]);
    runFrames(w, 9, QUARTER);
    expect(modes()).toEqual([GhostMode.Roaming, GhostMode.Roaming, GhostMode.House]);
    runFrame(w.world, QUARTER, MAZE_PIPELINE);
    expect(modes()).toEqual([GhostMode.Roaming, GhostMode.Roaming, GhostMode.Roaming]);
    expect(w.maze.phase).toBe('playing');
  });
});

describe('the scatter/chase schedule', () => {
  it('is the documented 7, 20, 7, 20, 5 seconds, then chase for good', () => {
    expect(MODE_SCHEDULE).toEqual([7, 20, 7, 20, 5]);
    const at = (times: number[]): boolean[] => times.map(isChasing);
    expect(at([0, 6.999])).toEqual([false, false]);
    expect(at([7, 26.999])).toEqual([true, true]);
    expect(at([27, 33.999])).toEqual([false, false]);
    expect(at([34, 53.999])).toEqual([true, true]);
    expect(at([54, 58.999])).toEqual([false, false]);
    expect(at([59, 100, 1e6])).toEqual([true, true, true]);
  });

  it('a chaser circles its corner while scattering, and comes for the player when the chase starts', () => {
    // The chaser's corner is (1,1), on the small loop of columns 1 to 3; the player stands at (5,5).
    const w = mazeWorld(lines(
      'ghost-speed: 2',
      '---',
      '#########',
      '#G..#...#',
      '#.#.#.#.#',
      '#.......#',
      '#####.###',
      '#####P###',
      '#########',
    ));
    const [ghost] = w.ghosts as [number];
    let death = -1;
    for (let frame = 1; frame <= 14 * 4 && death < 0; frame++) {
      runFrame(w.world, QUARTER, MAZE_PIPELINE);
      if (w.maze.scheduleTime <= 7) expect(cellOf(w, ghost).column).toBeLessThanOrEqual(3);
      if (kinds(w.maze.events).includes('death')) death = frame;
    }
    // Chase from 7 s. A ghost does not turn back when the mode changes, so it may first go once
    // round the loop (8 tiles) before the 4 to the player: 12 tiles at 2 a second.
    expect(death * QUARTER).toBeGreaterThan(7);
    expect(death * QUARTER).toBeLessThanOrEqual(7 + 12 / 2);
  });
});

describe('fast frames', () => {
  it('a fast frame still eats every pellet on the way', () => {
    const w = mazeWorld(lines('player-speed: 12', '---', '##############', '#P...........#', '#.##########.#', '#......G.....#', '##############'));
    keepHome(w);
    const before = w.maze.pelletsLeft;
    steer(w, Direction.East);
    const events = runFrames(w, 10, 0.1); // 1.2 tiles a frame, to (12,1) and the wall
    expect(cellOf(w, w.player)).toEqual({ column: 12, row: 1 });
    expect(events).toEqual(new Array(11).fill({ kind: 'pellet', points: PELLET_POINTS }));
    expect(w.maze.pelletsLeft).toBe(before - 11);
    // Three tiles in one frame: down to the wall at (12,3), then (11,3), (10,3), (9,3) in the next.
    steer(w, Direction.South);
    expect(runFrames(w, 1, 0.25)).toHaveLength(2);
    expect(cellOf(w, w.player)).toEqual({ column: 12, row: 3 });
    steer(w, Direction.West);
    expect(runFrames(w, 1, 0.25)).toEqual(new Array(3).fill({ kind: 'pellet', points: PELLET_POINTS }));
    expect(cellOf(w, w.player)).toEqual({ column: 9, row: 3 });
    expect(w.maze.pelletsLeft).toBe(before - 16);
    expect(w.maze.pickupAt.filter((eid) => eid >= 0).length).toBe(w.maze.pelletsLeft);
  });

  it('a ghost crossing the player within one frame still touches it', () => {
    // Player (1,1) east, the chaser (5,1) west toward its corner (1,1): 12 tiles a second each.
    const w = mazeWorld(lines('player-speed: 12', 'ghost-speed: 12', '---', '#########', '#P   G..#', '#########'));
    const [ghost] = w.ghosts as [number];
    steer(w, Direction.East);
    runFrame(w.world, 0.1, MAZE_PIPELINE); // 2.2 and 3.8: 1.6 apart
    expect(w.maze.events).toEqual([]);
    expect(positionOf(w, ghost)[0] - positionOf(w, w.player)[0]).toBeCloseTo(1.6, 5); // positions are float32
    runFrame(w.world, 0.1, MAZE_PIPELINE); // 3.4 and 2.6: passed each other, 0.8 apart at the end
    expect(positionOf(w, w.player)[0] - positionOf(w, ghost)[0]).toBeCloseTo(0.8, 5);
    expect(w.maze.events).toEqual([{ kind: 'death', points: 0 }]);
    expect(w.maze.phase).toBe('dying');
  });
});
