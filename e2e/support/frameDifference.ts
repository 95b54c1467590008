// How two frames of the same size differ, byte for byte: the largest channel difference and how
// many pixels differ at all (a frame that must be the same bytes as another has 0 of them).

import type { PixelReadback } from '../../src/testing/instruments';

export function frameDifference(a: PixelReadback, b: PixelReadback): { worst: number; pixels: number } {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`frames ${a.width}×${a.height} and ${b.width}×${b.height} differ in size`);
  let worst = 0;
  let pixels = 0;
  for (let pixel = 0; pixel < a.width * a.height; pixel++) {
    let differs = false;
    for (let channel = 0; channel < 3; channel++) {
      const error = Math.abs(a.rgba[pixel * 4 + channel]! - b.rgba[pixel * 4 + channel]!);
      worst = Math.max(worst, error);
      if (error > 0) differs = true;
    }
    if (differs) pixels++;
  }
  return { worst, pixels };
}
