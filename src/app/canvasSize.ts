// Keeps the canvas's drawing buffer matched to its container's size and the device pixel ratio
// (capped, since a 3× phone screen would cost nine times the fragments for little gain), times the
// quality's resolution scale. The canvas's CSS size does not follow the scale: it keeps filling its
// box, so the browser upscales a smaller drawing buffer (fewer fragments, softer image).

export interface CanvasSizing {
  /**
   * Fixed size in pixels (tests): the drawing buffer at resolution scale 1, and the canvas's CSS
   * size at every scale. Otherwise the container's size decides.
   */
  fixed?: { width: number; height: number };
  maxPixelRatio: number;
  /**
   * Drawing-buffer pixels per CSS pixel before the device pixel ratio (0.25 to 1; default 1). It
   * multiplies the capped ratio, or a fixed size, each side rounded to whole pixels and at least 1.
   */
  resolutionScale?: number;
}

/** A side of the drawing buffer: `css` pixels times `ratio`, rounded, never below 1 pixel. */
export function scaledSide(css: number, ratio: number): number {
  return Math.max(1, Math.round(css * ratio));
}

export function applyCanvasSize(canvas: HTMLCanvasElement, container: HTMLElement, sizing: CanvasSizing): void {
  const scale = sizing.resolutionScale ?? 1;
  if (sizing.fixed) {
    canvas.width = scaledSide(sizing.fixed.width, scale);
    canvas.height = scaledSide(sizing.fixed.height, scale);
    canvas.style.width = `${sizing.fixed.width}px`;
    canvas.style.height = `${sizing.fixed.height}px`;
    return;
  }
  const ratio = Math.min(window.devicePixelRatio || 1, sizing.maxPixelRatio) * scale;
  const width = scaledSide(container.clientWidth, ratio);
  const height = scaledSide(container.clientHeight, ratio);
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
