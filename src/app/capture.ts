// capture(): the current frame as PNG bytes. The frame is drawn again into the canvas and read
// back in the same task, before the browser composites it (after which WebGL may clear the
// drawing buffer), then encoded by the browser's own PNG encoder.

import { redraw } from '../ecs/pipeline.js';
import type { GhostlightWorld } from '../ecs/world.js';

export async function captureFrame(world: GhostlightWorld): Promise<Uint8Array> {
  const renderer = world.renderer;
  if (!renderer) throw new Error('capture: this world draws nothing (it has no renderer)');
  const { gl } = renderer;
  const target = renderer.target;
  renderer.target = null; // the canvas, whatever an instrument had bound
  try {
    redraw(world);
    const width = gl.drawingBufferWidth;
    const height = gl.drawingBufferHeight;
    const pixels = new Uint8ClampedArray(width * height * 4);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    // GL rows run bottom-up; an image's run top-down.
    const flipped = new Uint8ClampedArray(pixels.length);
    const row = width * 4;
    for (let y = 0; y < height; y++) flipped.set(pixels.subarray((height - 1 - y) * row, (height - y) * row), y * row);
    const canvas = new OffscreenCanvas(width, height);
    canvas.getContext('2d')!.putImageData(new ImageData(flipped, width, height), 0, 0);
    const blob = await canvas.convertToBlob({ type: 'image/png' });
    return new Uint8Array(await blob.arrayBuffer());
  } finally {
    renderer.target = target;
  }
}
