// capture(): the current frame as PNG bytes. The frame is drawn again and read back from the shared
// context's drawing buffer before it is shown (drawAndRead), then encoded by the browser's own PNG
// encoder.

import { redraw } from '../ecs/pipeline.js';
import type { GhostlightWorld } from '../ecs/world.js';
import { drawAndRead, targetHeight, targetWidth } from '../render/renderer.js';

export async function captureFrame(world: GhostlightWorld): Promise<Uint8Array> {
  const renderer = world.renderer;
  if (!renderer) throw new Error('capture: this world draws nothing (it has no renderer)');
  const { gl } = renderer;
  const { width, height, pixels } = drawAndRead(renderer, () => redraw(world), () => {
    const size = { width: targetWidth(renderer), height: targetHeight(renderer) };
    const read = new Uint8ClampedArray(size.width * size.height * 4);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.readPixels(0, 0, size.width, size.height, gl.RGBA, gl.UNSIGNED_BYTE, read);
    return { ...size, pixels: read };
  });
  // GL rows run bottom-up; an image's run top-down.
  const flipped = new Uint8ClampedArray(pixels.length);
  const row = width * 4;
  for (let y = 0; y < height; y++) flipped.set(pixels.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  const canvas = new OffscreenCanvas(width, height);
  canvas.getContext('2d')!.putImageData(new ImageData(flipped, width, height), 0, 0);
  const blob = await canvas.convertToBlob({ type: 'image/png' });
  return new Uint8Array(await blob.arrayBuffer());
}
