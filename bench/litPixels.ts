// The check that a renderer drew the scene: the share of pixels brighter than the clear colour by
// more than LIT_STEP in some channel. A peer that draws nothing (a program that did not link, a
// frame read from the wrong buffer) would otherwise look fast; every benchmark that times a peer
// holds its frame to this first.

import type { PixelFrame } from './pages/threeDriver';
import type { Vec3 } from './scenes/benchScene';

/** In 1/255 steps: more than this above the clear colour in some channel is lit. */
export const LIT_STEP = 8;

/**
 * The least share of lit pixels a frame of the bench scenes may have. Ghostlight's frames of the
 * field have 20 to 60 % (its objects cover most of the view; the ambient alone is under 8/255).
 */
export const MIN_LIT_SHARE = 0.05;

/** A peer may light from half to twice Ghostlight's share of the same scene: lights or objects missing, or extra, show. */
export const LIT_SHARE_RATIO_RANGE: readonly [number, number] = [0.5, 2];

export function litShare(frame: PixelFrame, clearColor: Vec3): number {
  const clear = clearColor.map((value) => Math.round(value * 255));
  let lit = 0;
  const pixels = frame.width * frame.height;
  for (let i = 0; i < pixels; i++) {
    for (let c = 0; c < 3; c++) {
      if (frame.rgba[i * 4 + c]! - clear[c]! > LIT_STEP) {
        lit++;
        break;
      }
    }
  }
  return lit / pixels;
}

/**
 * Throws, naming the renderer and the figures, unless the frame's lit share is at least
 * MIN_LIT_SHARE and (given Ghostlight's share of the same scene) within LIT_SHARE_RATIO_RANGE of it.
 * Returns the share.
 */
export function requireLit(renderer: string, frame: PixelFrame, clearColor: Vec3, ghostlightShare?: number): number {
  const share = litShare(frame, clearColor);
  const percent = (value: number): string => `${(value * 100).toFixed(1)} %`;
  if (!(share >= MIN_LIT_SHARE)) {
    throw new Error(`${renderer} drew ${percent(share)} lit pixels (${frame.width}×${frame.height}); at least ${percent(MIN_LIT_SHARE)} expected: it is not drawing the scene`);
  }
  if (ghostlightShare !== undefined && ghostlightShare > 0) {
    const ratio = share / ghostlightShare;
    if (ratio < LIT_SHARE_RATIO_RANGE[0] || ratio > LIT_SHARE_RATIO_RANGE[1]) {
      throw new Error(`${renderer} drew ${percent(share)} lit pixels where Ghostlight drew ${percent(ghostlightShare)} of the same scene (ratio ${ratio.toFixed(2)}, outside ${LIT_SHARE_RATIO_RANGE.join(' to ')})`);
    }
  }
  return share;
}
