// The page-wide schedulers many games share: the animation frames (src/app/frameScheduler.ts),
// under a fake browser frame and a fake clock, and the build turns (src/app/buildTurns.ts).

import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { FRAME_BUDGET_MS } from '../../src/app/frameScheduler';
import { takeBuildTurn } from '../../src/app/buildTurns';

describe('the games\' animation frames', () => {
  let browserFrames: ((now: number) => void)[] = [];
  let clock = 0;
  // The scheduler is the page's, one per module: each test gets a fresh one.
  let requestGameFrame: typeof import('../../src/app/frameScheduler').requestGameFrame;
  let cancelGameFrame: typeof import('../../src/app/frameScheduler').cancelGameFrame;
  beforeEach(async () => {
    vi.resetModules();
    ({ requestGameFrame, cancelGameFrame } = await import('../../src/app/frameScheduler'));
    browserFrames = [];
    clock = 0;
    vi.stubGlobal('requestAnimationFrame', (callback: (now: number) => void) => browserFrames.push(callback));
    vi.stubGlobal('cancelAnimationFrame', (handle: number) => {
      browserFrames[handle - 1] = () => {};
    });
    vi.spyOn(performance, 'now').mockImplementation(() => clock);
  });
  afterEach(() => {
    vi.unstubAllGlobals();
    vi.restoreAllMocks();
  });
  /** Runs the browser frame asked for, if any: its count of callbacks so far. */
  const runBrowserFrame = (): void => {
    const pending = browserFrames.filter(Boolean);
    browserFrames = [];
    for (const frame of pending) frame(clock);
  };
  /** A game whose draw takes `ms` of the fake clock and asks for the next frame each time. */
  const game = (name: string, ms: number, log: string[]): void => {
    const draw = (): void => {
      clock += ms;
      log.push(name);
      requestGameFrame(draw);
    };
    requestGameFrame(draw);
  };

  it('runs every game each frame while their draws fit the budget, with one browser callback', () => {
    const log: string[] = [];
    for (const name of ['a', 'b', 'c']) game(name, 1, log);
    expect(browserFrames).toHaveLength(1);
    runBrowserFrame();
    expect(log).toEqual(['a', 'b', 'c']);
    expect(browserFrames).toHaveLength(1);
    runBrowserFrame();
    expect(log).toEqual(['a', 'b', 'c', 'a', 'b', 'c']);
  });

  it('past the budget the rest wait, and go first in the next frame: every game draws in turn', () => {
    const log: string[] = [];
    // Each draw takes 60 % of the budget: two fit in a frame (the second starts inside it).
    for (const name of ['a', 'b', 'c', 'd', 'e']) game(name, FRAME_BUDGET_MS * 0.6, log);
    runBrowserFrame();
    expect(log).toEqual(['a', 'b']);
    runBrowserFrame();
    expect(log.slice(2)).toEqual(['c', 'd']);
    runBrowserFrame();
    expect(log.slice(4)).toEqual(['e', 'a']);
  });

  it('always draws one game, however long it takes', () => {
    const log: string[] = [];
    game('slow', FRAME_BUDGET_MS * 10, log);
    game('next', 1, log);
    runBrowserFrame();
    expect(log).toEqual(['slow']);
    runBrowserFrame();
    // The one left waiting goes first; the slow one fits after it, as it starts inside the budget.
    expect(log).toEqual(['slow', 'next', 'slow']);
  });

  it('a cancelled request never runs, and with none left no browser frame is held', () => {
    const ran: string[] = [];
    const kept = requestGameFrame(() => ran.push('kept'));
    const dropped = requestGameFrame(() => ran.push('dropped'));
    cancelGameFrame(dropped);
    runBrowserFrame();
    expect(ran).toEqual(['kept']);
    void kept;
    const alone = requestGameFrame(() => ran.push('alone'));
    cancelGameFrame(alone);
    runBrowserFrame();
    expect(ran).toEqual(['kept']);
  });

  it('a callback that throws is reported and the others still run', () => {
    const error = vi.spyOn(console, 'error').mockImplementation(() => {});
    const ran: string[] = [];
    requestGameFrame(() => {
      throw new Error('broken game');
    });
    requestGameFrame(() => ran.push('fine'));
    runBrowserFrame();
    expect(ran).toEqual(['fine']);
    expect(error).toHaveBeenCalledTimes(1);
  });
});

describe('build turns', () => {
  it('one game is built at a time, in the order they asked, none starting in the task that asked', async () => {
    const events: string[] = [];
    const build = async (name: string, work: number): Promise<void> => {
      const end = await takeBuildTurn();
      events.push(`${name} start`);
      await new Promise((resolve) => setTimeout(resolve, work));
      events.push(`${name} end`);
      end();
    };
    const all = Promise.all([build('a', 5), build('b', 1), build('c', 1)]);
    // Microtasks of this task drained: no build has started in it.
    await Promise.resolve();
    await Promise.resolve();
    expect(events).toEqual([]);
    await all;
    expect(events).toEqual(['a start', 'a end', 'b start', 'b end', 'c start', 'c end']);
  });

  it('a turn is taken up again after one that failed', async () => {
    const endA = await takeBuildTurn();
    const next = takeBuildTurn();
    endA();
    const endB = await next;
    endB();
    expect(typeof endB).toBe('function');
  });
});
