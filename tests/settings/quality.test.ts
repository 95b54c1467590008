// The quality check's new field, maxTrianglePixels: its limits accepted, and past them a clear error
// that names the field, the value and what is expected.

import { describe, expect, it } from 'vitest';
import { checkRenderQuality, QUALITY_PRESETS } from '../../src/settings/quality';
import { MAX_TRIANGLE_PIXELS, MIN_TRIANGLE_PIXELS } from '../../src/render/options';
import { GhostlightInputError } from '../../src/core/errors';

describe('quality.maxTrianglePixels', () => {
  it('accepts 0 (faces as they are) and every value from MIN_TRIANGLE_PIXELS to MAX_TRIANGLE_PIXELS, defaulting to 256', () => {
    for (const value of [0, MIN_TRIANGLE_PIXELS, 100.5, MAX_TRIANGLE_PIXELS]) {
      expect(checkRenderQuality('test', { ...QUALITY_PRESETS.high, maxTrianglePixels: value }).maxTrianglePixels).toBe(value);
    }
    const { maxTrianglePixels: _, ...withoutIt } = QUALITY_PRESETS.high;
    expect(checkRenderQuality('test', withoutIt).maxTrianglePixels).toBe(256);
    expect(QUALITY_PRESETS.medium.maxTrianglePixels).toBe(128);
  });

  it('refuses values between 0 and the minimum, past the maximum, and non-numbers, saying what would be right', () => {
    for (const value of [-1, 4, MIN_TRIANGLE_PIXELS - 0.5, MAX_TRIANGLE_PIXELS + 1, Number.NaN, Infinity, '64']) {
      const check = (): unknown => checkRenderQuality('setQuality', { ...QUALITY_PRESETS.high, maxTrianglePixels: value });
      expect(check).toThrow(GhostlightInputError);
      expect(check).toThrow(`setQuality: quality.maxTrianglePixels is`);
      expect(check).toThrow(`expected 0 (faces as they are) or a number of pixels from ${MIN_TRIANGLE_PIXELS} to ${MAX_TRIANGLE_PIXELS}`);
    }
  });
});
