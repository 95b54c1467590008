// Checks the touch adapter's pure parts: which way a swipe goes and when it is too short, and when
// the on-screen d-pad shows. The DOM wiring is tested in the browser.

import { describe, expect, it } from 'vitest';
import { attachTouchControls, classifySwipe, shouldShowTouchpad, SWIPE_MIN_DISTANCE, TOUCHPAD_MAX_AUTO_WIDTH } from '../../src/app/touch';
import { createInput } from '../../src/ecs/input';
import { GhostlightInputError } from '../../src/core/errors';

describe('classifySwipe', () => {
  it('uses 24 CSS px as the game minimum', () => {
    expect(SWIPE_MIN_DISTANCE).toBe(24);
  });

  it.each([
    [30, 0, 'right'],
    [-30, 0, 'left'],
    [0, 30, 'back'],
    [0, -30, 'forward'],
  ] as const)('reads (%i, %i) as %s: screen y grows downward, so up the screen is forward', (dx, dy, direction) => {
    expect(classifySwipe(dx, dy, 24)).toBe(direction);
  });

  it('gives the dominant axis of a slanted swipe', () => {
    expect(classifySwipe(40, 39, 24)).toBe('right');
    expect(classifySwipe(-40, 39, 24)).toBe('left');
    expect(classifySwipe(39, 40, 24)).toBe('back');
    expect(classifySwipe(39, -40, 24)).toBe('forward');
    expect(classifySwipe(-5, -100, 24)).toBe('forward');
    expect(classifySwipe(100, -5, 24)).toBe('right');
  });

  it('sends an exact diagonal to the horizontal axis', () => {
    expect(classifySwipe(30, 30, 24)).toBe('right');
    expect(classifySwipe(-30, -30, 24)).toBe('left');
    expect(classifySwipe(-30, 30, 24)).toBe('left');
  });

  it('is null under the minimum distance and fires exactly at it', () => {
    expect(classifySwipe(23.99, 0, 24)).toBeNull();
    expect(classifySwipe(24, 0, 24)).toBe('right');
    expect(classifySwipe(0, -23, 24)).toBeNull();
    expect(classifySwipe(0, -24, 24)).toBe('forward');
  });

  it('measures the straight-line distance, not the dominant axis alone', () => {
    // 18 px across and 17 down: about 24.8 px travelled, though neither axis reaches 24.
    expect(classifySwipe(18, 17, 24)).toBe('right');
    expect(classifySwipe(16, 16, 24)).toBeNull();
  });

  it('follows the minimum it is given', () => {
    expect(classifySwipe(50, 0, 60)).toBeNull();
    expect(classifySwipe(5, 0, 4)).toBe('right');
  });

  it('is null for no movement, even with a minimum of 0', () => {
    expect(classifySwipe(0, 0, 0)).toBeNull();
    expect(classifySwipe(0, 0, 24)).toBeNull();
    expect(classifySwipe(-0, 0, 0)).toBeNull();
  });

  it('agrees with the sign of the dominant axis for a sweep of angles', () => {
    for (let degrees = 0; degrees < 360; degrees += 7) {
      const radians = (degrees * Math.PI) / 180;
      const dx = 50 * Math.cos(radians);
      const dy = 50 * Math.sin(radians);
      const expected = Math.abs(dx) >= Math.abs(dy) ? (dx > 0 ? 'right' : 'left') : dy > 0 ? 'back' : 'forward';
      expect(classifySwipe(dx, dy, 24), `${degrees}°`).toBe(expected);
    }
  });

  it.each([
    [Number.NaN, 0, 24, /dx is NaN; expected a finite distance/],
    [0, Number.POSITIVE_INFINITY, 24, /dy is Infinity; expected a finite distance/],
    [30, 0, -1, /minDistance is -1; expected a finite number of CSS px >= 0/],
    [30, 0, Number.NaN, /minDistance is NaN/],
  ])('refuses classifySwipe(%s, %s, %s)', (dx, dy, minDistance, message) => {
    expect(() => classifySwipe(dx, dy, minDistance)).toThrow(GhostlightInputError);
    expect(() => classifySwipe(dx, dy, minDistance)).toThrow(message);
  });
});

describe('shouldShowTouchpad', () => {
  it('always shows under "always" and never under "never", whatever the device', () => {
    for (const coarse of [false, true]) {
      for (const width of [320, 1920]) {
        expect(shouldShowTouchpad('always', coarse, width)).toBe(true);
        expect(shouldShowTouchpad('never', coarse, width)).toBe(false);
      }
    }
  });

  it('shows under "auto" for a coarse pointer or a container narrower than 480 px', () => {
    expect(TOUCHPAD_MAX_AUTO_WIDTH).toBe(480);
    expect(shouldShowTouchpad('auto', true, 1920)).toBe(true);
    expect(shouldShowTouchpad('auto', false, 479)).toBe(true);
    expect(shouldShowTouchpad('auto', false, 480)).toBe(false);
    expect(shouldShowTouchpad('auto', false, 1280)).toBe(false);
  });
});

describe('attachTouchControls', () => {
  it('refuses an unknown pad mode before touching the container', () => {
    const container = {} as HTMLElement;
    const attach = () => attachTouchControls(container, createInput(), { pad: 'sometimes' as never });
    expect(attach).toThrow(GhostlightInputError);
    expect(attach).toThrow(/options\.pad is "sometimes"; expected one of "auto", "always", "never"/);
  });
});
