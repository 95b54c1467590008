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

describe('the reflection options', () => {
  it('accept every resolution, both object choices and any distance > 0 (Infinity too), defaulting to full, all, Infinity', () => {
    for (const reflection of ['off', 'full', 'half', 'quarter'] as const) {
      expect(checkRenderQuality('test', { ...QUALITY_PRESETS.high, reflection }).reflection).toBe(reflection);
    }
    for (const reflectedObjects of ['all', 'light-sources'] as const) {
      expect(checkRenderQuality('test', { ...QUALITY_PRESETS.high, reflectedObjects }).reflectedObjects).toBe(reflectedObjects);
    }
    for (const reflectionDistance of [Number.MIN_VALUE, 0.5, 1e30, Infinity]) {
      expect(checkRenderQuality('test', { ...QUALITY_PRESETS.high, reflectionDistance }).reflectionDistance).toBe(reflectionDistance);
    }
    const { reflection: _r, reflectedObjects: _o, reflectionDistance: _d, ...withoutThem } = QUALITY_PRESETS.high;
    expect(checkRenderQuality('test', withoutThem)).toMatchObject({ reflection: 'full', reflectedObjects: 'all', reflectionDistance: Infinity });
  });

  it('refuse anything else, saying what would be right', () => {
    const refusals: Array<[Record<string, unknown>, string]> = [
      [{ reflection: 'double' }, 'setQuality: quality.reflection is "double"; expected one of "off", "full", "half", "quarter"'],
      [{ reflection: 0.5 }, 'setQuality: quality.reflection is 0.5; expected one of'],
      [{ reflectedObjects: 'ghosts' }, 'setQuality: quality.reflectedObjects is "ghosts"; expected one of "all", "light-sources"'],
      [{ reflectionDistance: 0 }, 'setQuality: quality.reflectionDistance is 0; expected a distance > 0, or Infinity to mirror everything'],
      [{ reflectionDistance: -3 }, 'setQuality: quality.reflectionDistance is -3; expected a distance > 0'],
      [{ reflectionDistance: Number.NaN }, 'setQuality: quality.reflectionDistance is NaN; expected a distance > 0'],
      [{ reflectionDistance: '10' }, 'setQuality: quality.reflectionDistance is "10"; expected a distance > 0'],
    ];
    for (const [fields, message] of refusals) {
      const check = (): unknown => checkRenderQuality('setQuality', { ...QUALITY_PRESETS.high, ...fields });
      expect(check).toThrow(GhostlightInputError);
      expect(check).toThrow(message);
    }
  });
});
