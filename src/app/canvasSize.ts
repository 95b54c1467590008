// Keeps the canvas's drawing buffer matched to its container's size and the device pixel ratio
// (capped, since a 3× phone screen would cost nine times the fragments for little gain).

export interface CanvasSizing {
  /** Fixed drawing-buffer size in pixels (tests); otherwise the container's size decides. */
  fixed?: { width: number; height: number };
  maxPixelRatio: number;
}

export function applyCanvasSize(canvas: HTMLCanvasElement, container: HTMLElement, sizing: CanvasSizing): void {
  if (sizing.fixed) {
    canvas.width = sizing.fixed.width;
    canvas.height = sizing.fixed.height;
    canvas.style.width = `${sizing.fixed.width}px`;
    canvas.style.height = `${sizing.fixed.height}px`;
    return;
  }
  const ratio = Math.min(window.devicePixelRatio || 1, sizing.maxPixelRatio);
  const width = Math.max(1, Math.round(container.clientWidth * ratio));
  const height = Math.max(1, Math.round(container.clientHeight * ratio));
  if (canvas.width !== width) canvas.width = width;
  if (canvas.height !== height) canvas.height = height;
}

/** Calls `onResize` whenever the container changes size or the page moves to another screen. */
export function watchContainerSize(container: HTMLElement, onResize: () => void): () => void {
  const observer = new ResizeObserver(onResize);
  observer.observe(container);
  let ratioQuery = matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`);
  const onRatioChange = (): void => {
    ratioQuery.removeEventListener('change', onRatioChange);
    ratioQuery = matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`);
    ratioQuery.addEventListener('change', onRatioChange);
    onResize();
  };
  ratioQuery.addEventListener('change', onRatioChange);
  return () => {
    observer.disconnect();
    ratioQuery.removeEventListener('change', onRatioChange);
  };
}
