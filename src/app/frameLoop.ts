// The play-mode clock: one frame per animation frame, with the real time step capped so a tab
// coming back from the background does not fling everything through the walls.

/** The longest time step one frame may simulate, in seconds. */
export const MAX_FRAME_STEP = 0.1;

/** Runs `frame` every animation frame until stopped or until it throws (then `onError`). */
export function startFrameLoop(frame: (delta: number) => void, onError: (error: unknown) => void): () => void {
  let last: number | null = null;
  let handle = 0;
  let running = true;
  const tick = (now: number): void => {
    if (!running) return;
    const delta = last === null ? 0 : Math.min((now - last) / 1000, MAX_FRAME_STEP);
    last = now;
    try {
      frame(delta);
    } catch (error) {
      running = false;
      onError(error);
      return;
    }
    handle = requestAnimationFrame(tick);
  };
  handle = requestAnimationFrame(tick);
  return () => {
    running = false;
    cancelAnimationFrame(handle);
  };
}
