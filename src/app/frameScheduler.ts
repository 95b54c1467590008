// The page's animation frames, for every game on it: one browser callback a frame, in which the
// games that asked draw in turn until FRAME_BUDGET_MS is spent. Those not reached draw first in the
// next frame. So twenty games on a slow machine cost each of them frames, not the host page its
// responsiveness; one game, or many on a fast GPU, draws every frame as before.

/** Time the games' draws may take in one animation frame before the rest wait for the next; one always draws. */
export const FRAME_BUDGET_MS = 10;

interface Waiting {
  readonly id: number;
  readonly callback: (now: number) => void;
}

let waiting: Waiting[] = [];
let browserFrame = 0;
let lastId = 0;

function runFrame(now: number): void {
  browserFrame = 0;
  const batch = waiting;
  waiting = [];
  const start = performance.now();
  let served = 0;
  for (; served < batch.length; served++) {
    if (served > 0 && performance.now() - start >= FRAME_BUDGET_MS) break;
    try {
      batch[served]!.callback(now);
    } catch (error) {
      // A game's own callback reports its failures; one that escapes must not starve the others.
      console.error(error);
    }
  }
  // Those not reached go first next time, before the ones that asked again in this frame (no new
  // array in the usual frame, where every game was reached).
  if (served < batch.length) waiting = batch.slice(served).concat(waiting);
  if (waiting.length > 0 && browserFrame === 0) browserFrame = requestAnimationFrame(runFrame);
}

/** Like requestAnimationFrame, for a game: `callback` runs in a coming animation frame, in its turn. */
export function requestGameFrame(callback: (now: number) => void): number {
  const id = ++lastId;
  waiting.push({ id, callback });
  if (browserFrame === 0) browserFrame = requestAnimationFrame(runFrame);
  return id;
}

export function cancelGameFrame(id: number): void {
  waiting = waiting.filter((entry) => entry.id !== id);
  if (waiting.length === 0 && browserFrame !== 0) {
    cancelAnimationFrame(browserFrame);
    browserFrame = 0;
  }
}
