// No allocation in the frame loop: the game world of level 1, built as the page builds it, plays
// 10,000 frames after a warm-up, and (1) the sampling heap profiler finds next to no bytes
// allocated by those frames, (2) the heap after a full garbage collection has not grown. The
// ghosts roam and catch the player, and the player runs laps, so the frames do what a frame of
// play does (the draw aside: this world has no renderer).

import { readFileSync } from 'node:fs';
import { Session } from 'node:inspector/promises';
import v8 from 'node:v8';
import { describe, expect, it } from 'vitest';
import { pressAction, releaseAction, type Action } from '../../src/ecs/input';
import { runFrame } from '../../src/ecs/pipeline';
import { MAZE_PIPELINE } from '../../src/maze/pipeline';
import { GhostMode } from '../../src/maze/ghostPolicy';
import { mazeWorld } from '../maze/mazeWorld';

/**
 * V8 optimises a system only once it has run enough bytecode, and the cheap ones (collision,
 * velocity and movement find nothing to do in the maze) take over 10,000 frames to get there;
 * until then they run in the interpreter, which boxes every fractional number it computes. So the
 * warm-up is long; it takes about a second.
 */
const WARM_UP_FRAMES = 20_000;
const MEASURED_FRAMES = 10_000;
const DT = 1 / 60;

/**
 * Bytes the measured frames may allocate in all, 8 a frame on average. What is left now (about 5 a
 * frame, measured) comes from things that happen, not from frames: V8's Sets reallocate their table
 * on a key press and release, a death adds an event, the GhostSystem's rarely-run redistribution
 * boxes the random number it draws. One small object allocated per frame breaks the bound: a boxed
 * number (16 bytes) adds 160,000 bytes over the run; an object of two fields made by one system
 * each frame, and dropped, measured 61 bytes a frame.
 */
const ALLOCATED_LIMIT = 8 * MEASURED_FRAMES;

/**
 * Growth of the heap after a full collection, measured at a few kilobytes either way. The smallest
 * leak, one number a frame pushed onto an array (8 bytes unboxed in a double array), retains
 * 80,000 bytes over the run (measured: +88,640 bytes, and 32 bytes a frame allocated); a leak of
 * one object a frame, 16 bytes or more, twice that and more.
 */
const HEAP_GROWTH_LIMIT = 16_384;

/** The inspector protocol's sampling heap profile (the parts read here). */
interface ProfileNode {
  callFrame: { functionName: string; url: string; lineNumber: number };
  selfSize: number;
  children: ProfileNode[];
}

function describeFrame(node: ProfileNode): string {
  const { functionName, url, lineNumber } = node.callFrame;
  const file = url.replace(/^.*\/(src|tests|node_modules)\//, '$1/');
  return `${functionName || '(anonymous)'} (${file || 'native'}:${lineNumber + 1})`;
}

/** The profile's node of the function named `name`, searched depth first. */
function findNode(node: ProfileNode, name: string): ProfileNode | null {
  if (node.callFrame.functionName === name) return node;
  for (const child of node.children) {
    const found = findNode(child, name);
    if (found) return found;
  }
  return null;
}

/**
 * Bytes allocated under `root`, by site: the allocating function and its callers up to `root`
 * (V8 names the outermost function of optimised code, so a function inlined into its caller counts
 * as its caller). The line numbers are of the code as vitest transformed it.
 */
function allocationSites(root: ProfileNode): [string, number][] {
  const sites = new Map<string, number>();
  const visit = (node: ProfileNode, callers: string[]): void => {
    const path = [describeFrame(node), ...callers];
    if (node.selfSize > 0) sites.set(path.slice(0, 4).join(' < '), (sites.get(path.slice(0, 4).join(' < ')) ?? 0) + node.selfSize);
    for (const child of node.children) visit(child, path);
  };
  visit(root, []);
  return [...sites].sort((a, b) => b[1] - a[1]);
}

describe('the frame loop', () => {
  it('allocates next to nothing over 10,000 frames of play, and the heap does not grow', async () => {
    const text = readFileSync(new URL('../../public/levels/level1.txt', import.meta.url), 'utf8');
    // As the page builds it (parse, scene, spawn, attach), with lives enough that the game never
    // ends: deaths and respawns stay in the frames measured, a game over would make them trivial.
    const w = mazeWorld(text, { progress: { score: 0, lives: 1_000_000 } });
    const { world, maze, player } = w;
    const m = maze.components.GridMover;
    const position = world.components.Transformation.position;
    expect(maze.level.tiles[12 * maze.level.width + 9]).toBe('player');

    // Laps of the empty corridor round the ghost house (columns 6-12, rows 7-12 of level 1),
    // anticlockwise from the player's start (9, 12): no pellet lies on it, so the level is never
    // cleared, and the ghosts leaving the house come out onto it and hunt the player down.
    const lap = (column: number, row: number): Action => {
      if (row === 12 && column < 12) return 'right';
      if (column === 12 && row > 7) return 'forward';
      if (row === 7 && column > 6) return 'left';
      return 'back';
    };
    let asked: Action | null = null;
    const movers = [player, ...maze.ghosts];
    const travelled = new Float64Array(movers.length);
    const last = new Float64Array(movers.length * 2);
    let playingFrames = 0;
    let roamingGhostFrames = 0;

    // One frame of play, as its own function so that V8 optimises it like any other hot function
    // (a long loop in one call runs unoptimised until on-stack replacement). Written to allocate
    // nothing itself: no closures made, no arrays grown, indexed loops. Input goes in as the keyboard
    // puts it: a press and release of the direction key, once each time the way changes.
    const playFrame = (): void => {
      const action = lap(m.column[player]!, m.row[player]!);
      if (action !== asked) {
        pressAction(world.input, action);
        releaseAction(world.input, action);
        asked = action;
      }
      for (let i = 0; i < movers.length; i++) {
        last[2 * i] = position[movers[i]!]![0]!;
        last[2 * i + 1] = position[movers[i]!]![2]!;
      }
      runFrame(world, DT, MAZE_PIPELINE);
      for (let i = 0; i < movers.length; i++) {
        travelled[i]! += Math.abs(position[movers[i]!]![0]! - last[2 * i]!) + Math.abs(position[movers[i]!]![2]! - last[2 * i + 1]!);
      }
      if (maze.phase === 'playing') playingFrames++;
      for (let i = 0; i < maze.ghosts.length; i++) {
        if (maze.components.GhostBrain.mode[maze.ghosts[i]!] === GhostMode.Roaming) roamingGhostFrames++;
      }
    };
    const play = (frames: number): void => {
      for (let frame = 0; frame < frames; frame++) playFrame();
    };

    play(WARM_UP_FRAMES);
    const livesBefore = maze.progress.lives;
    travelled.fill(0);
    playingFrames = 0;
    roamingGhostFrames = 0;

    const session = new Session();
    session.connect();
    const heapAfterGc = async (): Promise<number> => {
      // Twice: what a first full collection finalises can be released only by the next.
      await session.post('HeapProfiler.collectGarbage');
      await session.post('HeapProfiler.collectGarbage');
      return v8.getHeapStatistics().used_heap_size;
    };
    let heapBefore: number;
    let heapAfter: number;
    let head: ProfileNode;
    try {
      await session.post('HeapProfiler.enable');
      heapBefore = await heapAfterGc();
      // Every 16 bytes on average, so nearly every object is sampled, counting those collected
      // again (most of a frame's garbage would be, by the next minor collection).
      await session.post('HeapProfiler.startSampling', {
        samplingInterval: 16,
        includeObjectsCollectedByMajorGC: true,
        includeObjectsCollectedByMinorGC: true,
      });
      play(MEASURED_FRAMES);
      heapAfter = await heapAfterGc();
      head = (await session.post('HeapProfiler.stopSampling')).profile.head as ProfileNode;
    } finally {
      session.disconnect();
    }

    // Only what the frames allocated: not the inspector's own messages about it.
    const frames = findNode(head, 'play');
    expect(frames, 'the profile has the frame loop (play) in it').not.toBeNull();
    const sites = allocationSites(frames!);
    const allocated = sites.reduce((sum, [, bytes]) => sum + bytes, 0);
    const report =
      `${MEASURED_FRAMES} frames after ${WARM_UP_FRAMES} of warm-up: ${allocated} bytes allocated, `
      + `${(allocated / MEASURED_FRAMES).toFixed(2)} a frame; heap after GC ${heapBefore} -> ${heapAfter} bytes `
      + `(${heapAfter - heapBefore >= 0 ? '+' : ''}${heapAfter - heapBefore})\n`
      + sites.slice(0, 12).map(([site, bytes]) => `  ${String(bytes).padStart(8)} B  ${site}`).join('\n');
    console.log(report);

    // The game went on all along: still in play, the ghosts out hunting (they caught the player
    // now and then, and it came back), and everyone moving.
    expect(maze.phase === 'playing' || maze.phase === 'dying').toBe(true);
    expect(playingFrames).toBeGreaterThan(0.8 * MEASURED_FRAMES);
    expect(roamingGhostFrames).toBeGreaterThan(0.5 * maze.ghosts.length * MEASURED_FRAMES);
    const deaths = livesBefore - maze.progress.lives;
    expect(deaths).toBeGreaterThan(0);
    // The player runs at 4 tiles a second and a ghost at 3, over 167 seconds.
    expect(travelled[0]).toBeGreaterThan(300);
    for (let i = 1; i < movers.length; i++) expect(travelled[i]).toBeGreaterThan(100);

    expect(allocated, report).toBeLessThan(ALLOCATED_LIMIT);
    expect(heapAfter - heapBefore, report).toBeLessThan(HEAP_GROWTH_LIMIT);
  }, 120_000);
});
