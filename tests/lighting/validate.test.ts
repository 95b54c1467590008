// Holds src/lighting/validate.ts (API-boundary checks of lighting values) to what it refuses, what it accepts, and what its errors say; and its numbers-only twins, which the frame runs, to the same rules.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ATT_FACTOR_RELATIVE_MARGIN, attFactorMinimum, checkAttenuation, checkColor, checkGpuNumber, checkPosition, checkPositive, checkPositiveVec3, checkRotationQuaternion, checkScale, checkShininess, checkVec3, isAttenuationSafe, isColorSafe, isPositionSafe, isPositiveVec3Safe, isRotationSafe, isScaleSafe, ROTATION_NORM_TOLERANCE } from '../../src/lighting/validate';
import { GhostlightInputError } from '../../src/core/errors';
import { describeEntity } from '../../src/core/describe';
import { FLOAT32_MAX, MAX_COORDINATE, MIN_SCALE, UINT32_MAX } from '../../src/lighting/limits';

const WHERE = 'entity 7 ("ghost-2")';

/** Runs fn, expects a GhostlightInputError, returns its message. */
function errorOf(fn: () => unknown): string {
  try {
    fn();
  } catch (error) {
    expect(error).toBeInstanceOf(GhostlightInputError);
    expect((error as Error).name).toBe('GhostlightInputError');
    return (error as Error).message;
  }
  throw new Error('expected a GhostlightInputError, but nothing was thrown');
}

describe('describeEntity', () => {
  it('names the entity, with its name when it has one', () => {
    expect(describeEntity(7, 'ghost-2')).toBe('entity 7 ("ghost-2")');
    expect(describeEntity(12)).toBe('entity 12');
    expect(describeEntity(3, '')).toBe('entity 3');
  });
});

describe('checkGpuNumber', () => {
  it('accepts finite numbers up to ±FLOAT32_MAX and returns them unchanged', () => {
    for (const v of [0, -0, 1, -2.5, 1e-45, 1e38, -1e38, 3.4028234663852886e38, -3.4028234663852886e38]) {
      expect(checkGpuNumber(WHERE, 'x', v)).toBe(v);
    }
  });

  it('refuses NaN, ±Infinity and non-numbers, naming where and the field', () => {
    for (const bad of [NaN, Infinity, -Infinity, '1', null, undefined, [1], {}]) {
      const message = errorOf(() => checkGpuNumber(WHERE, 'color[1]', bad));
      expect(message.startsWith(`${WHERE}: color[1] is `)).toBe(true);
      expect(message).toContain('expected a finite number');
    }
  });

  it('exact messages', () => {
    expect(errorOf(() => checkGpuNumber(WHERE, 'color[1]', NaN))).toBe(
      'entity 7 ("ghost-2"): color[1] is NaN; expected a finite number',
    );
    expect(errorOf(() => checkGpuNumber('entity 3', 'shininess', -Infinity))).toBe(
      'entity 3: shininess is -Infinity; expected a finite number',
    );
    expect(errorOf(() => checkGpuNumber('entity 3', 'position[2]', 1e39))).toBe(
      'entity 3: position[2] is 1e+39, beyond float32 (±3.4028e+38); the GPU would see Infinity',
    );
  });

  it('refuses values finite in float64 but Infinity in float32 (1e39, -1e39, 1e300)', () => {
    for (const v of [1e39, -1e39, 1e300, Number.MAX_VALUE]) {
      expect(Number.isFinite(v)).toBe(true);
      expect(Number.isFinite(Math.fround(v))).toBe(false);
      const message = errorOf(() => checkGpuNumber(WHERE, 'attenuation[0]', v));
      expect(message).toContain(`${WHERE}: attenuation[0] is ${v}, beyond float32`);
      expect(message).toContain('the GPU would see Infinity');
    }
  });

  it('accepts exactly what float32 keeps finite (its doc: "still finite once rounded to float32")', () => {
    // Round-to-nearest sends everything below FLOAT32_MAX + 2^103 (half an ulp at 2^127) to
    // FLOAT32_MAX, not to Infinity: 3.4028235e38 reaches the GPU as 3.4028234663852886e38.
    const justAbove = 3.4028235e38;
    expect(justAbove).toBeGreaterThan(FLOAT32_MAX);
    expect(new Float32Array([justAbove])[0]).toBe(FLOAT32_MAX);
    expect(checkGpuNumber(WHERE, 'x', justAbove)).toBe(justAbove);
  });
});

describe('checkVec3', () => {
  it('accepts three finite numbers as an array or a typed array', () => {
    expect(checkVec3(WHERE, 'position', [1, -2, 3.5])).toEqual([1, -2, 3.5]);
    expect(checkVec3(WHERE, 'position', new Float32Array([0.5, 0.25, 2]))).toEqual([0.5, 0.25, 2]);
    expect(checkVec3(WHERE, 'position', new Float64Array([1e19, -1e19, 0]))).toEqual([1e19, -1e19, 0]);
  });

  it('names the bad component with its index', () => {
    const bad: Array<[unknown[], number, string]> = [
      [[NaN, 0, 0], 0, 'NaN'],
      [[0, Infinity, 0], 1, 'Infinity'],
      [[0, 0, -Infinity], 2, '-Infinity'],
      [[0, '1', 0], 1, '1'],
      [[0, 0, 1e39], 2, '1e+39'],
    ];
    for (const [value, index, shown] of bad) {
      const message = errorOf(() => checkVec3(WHERE, 'color', value));
      expect(message.startsWith(`${WHERE}: color[${index}] is ${shown}`)).toBe(true);
    }
    expect(errorOf(() => checkVec3(WHERE, 'color', [0.5, NaN, 0.5]))).toBe(
      'entity 7 ("ghost-2"): color[1] is NaN; expected a finite number',
    );
  });

  it('refuses the wrong shape, showing the value and what was expected', () => {
    expect(errorOf(() => checkVec3('entity 3', 'position', [1, 2]))).toBe(
      'entity 3: position is [1,2]; expected three numbers [x, y, z]',
    );
    for (const bad of ['1,2,3', [1, 2, 3, 4], [], 5, null, undefined, { 0: 1, 1: 2, 2: 3, length: 3 }]) {
      const message = errorOf(() => checkVec3(WHERE, 'position', bad));
      expect(message.startsWith(`${WHERE}: position is `)).toBe(true);
      expect(message).toContain('expected three numbers [x, y, z]');
    }
  });
});

describe('checkColor', () => {
  it('refuses a negative channel, naming its index', () => {
    expect(errorOf(() => checkColor(WHERE, 'color', [0.5, 0.5, -0.5]))).toBe(
      'entity 7 ("ghost-2"): color[2] is -0.5; a colour must be >= 0',
    );
    const message = errorOf(() => checkColor(WHERE, 'diffuse', [-1e-30, 0, 0]));
    expect(message).toContain('diffuse[0] is -1e-30');
  });

  it('accepts 0 and channels above 1 (over-saturation is allowed)', () => {
    expect(checkColor(WHERE, 'color', [0, 0, 0])).toEqual([0, 0, 0]);
    expect(checkColor(WHERE, 'color', [0.6, 0.3, 1.2])).toEqual([0.6, 0.3, 1.2]); // the player's light
    expect(checkColor(WHERE, 'color', [9, 1, 1])).toEqual([9, 1, 1]);
    expect(checkColor(WHERE, 'color', [1e6, 2, 3])).toEqual([1e6, 2, 3]);
  });

  it('refuses channels above MAX_COLOR (1e6), where products in the shader could overflow', () => {
    expect(errorOf(() => checkColor(WHERE, 'color', [1e38, 2, 3]))).toContain('color[0] is 1e+38; a colour channel must be <= 1000000');
  });

  it('still refuses non-finite channels', () => {
    expect(errorOf(() => checkColor(WHERE, 'color', [0, NaN, 0]))).toContain('color[1] is NaN');
  });
});

describe('checkShininess', () => {
  it('accepts whole numbers 0, 1, 10000 and 2^32 - 1', () => {
    for (const f of [0, 1, 10000, 4294967295]) expect(checkShininess(WHERE, f)).toBe(f);
    expect(UINT32_MAX).toBe(2 ** 32 - 1);
  });

  it('refuses -1, 0.5, NaN and 2^32', () => {
    expect(errorOf(() => checkShininess(WHERE, -1))).toBe(
      'entity 7 ("ghost-2"): shininess is -1; expected a whole number from 0 to 4294967295 (a GLSL uint)',
    );
    expect(errorOf(() => checkShininess(WHERE, 0.5))).toContain('shininess is 0.5; expected a whole number');
    expect(errorOf(() => checkShininess(WHERE, NaN))).toBe(
      'entity 7 ("ghost-2"): shininess is NaN; expected a finite number',
    );
    expect(errorOf(() => checkShininess(WHERE, 2 ** 32))).toContain(
      'shininess is 4294967296; expected a whole number from 0 to 4294967295',
    );
    expect(errorOf(() => checkShininess(WHERE, '8'))).toContain('shininess is 8; expected a finite number');
  });
});

describe('checkAttenuation', () => {
  it('accepts the seed\'s curves, the player\'s light and (1, -1, 1)', () => {
    for (const a of [
      [0, 0, 1],
      [1, 0, 1],
      [3, 5, 1],
      [0.1, 0, 1],
      // y < 0 but y² = 1 < 4xz = 4: minimum 1 - 1/4 = 0.75 at d = 0.5
      [1, -1, 1],
    ]) {
      expect(checkAttenuation(WHERE, a)).toEqual(a);
    }
  });

  it('refuses z = 0 and z < 0 (attFactor ≤ 0 at d = 0)', () => {
    expect(errorOf(() => checkAttenuation(WHERE, [0, 0, 0]))).toContain('reaches 0 at d = 0');
    expect(errorOf(() => checkAttenuation(WHERE, [1, 0, 0]))).toContain('reaches 0 at d = 0');
    expect(errorOf(() => checkAttenuation(WHERE, [1, 1, -1]))).toContain('reaches -1 at d = 0');
  });

  it('refuses x < 0 and x = 0 with y < 0 (attFactor falls without bound)', () => {
    for (const a of [[-1, 0, 1], [-1e-9, 5, 1], [0, -1, 1], [0, -1e-9, 100]]) {
      const message = errorOf(() => checkAttenuation(WHERE, a));
      expect(message).toContain(`${WHERE}: attenuation is (${a.join(', ')})`);
      expect(message).toContain('falls below 0 for large d');
    }
  });

  it('refuses (1, -2, 1), which touches 0 at d = 1, and (1, -3, 1), which goes negative', () => {
    // 1 - 4/4 = 0 at d = 2/2 = 1
    expect(errorOf(() => checkAttenuation(WHERE, [1, -2, 1]))).toBe(
      'entity 7 ("ghost-2"): attenuation is (1, -2, 1): attFactor = 1·d² + -2·d + 1 reaches 0 at d = 1; ' +
        'expected attFactor = x·d² + y·d + z > 0 for every d >= 0: z > 0, x >= 0, and y >= 0 or y² < 4·x·z ' +
        '(the seed uses (0, 0, 1), (1, 0, 1), (3, 5, 1))',
    );
    // 1 - 9/4 = -1.25 at d = 3/2 = 1.5
    expect(errorOf(() => checkAttenuation(WHERE, [1, -3, 1]))).toContain('reaches -1.25 at d = 1.5');
  });

  it('refuses a near miss whose minimum is positive but too small for float32', () => {
    const y = -1.99999999;
    // minimum = 1 - y²/4 ≈ 1e-8 > 0 at d = -y/2 = 0.999999995; the terms there are ~4,
    // and 1e-8 < ATT_FACTOR_RELATIVE_MARGIN · 4 = 4e-5.
    const handMinimum = 1 - (y * y) / 4;
    expect(handMinimum).toBeGreaterThan(0);
    expect(handMinimum).toBeLessThan(ATT_FACTOR_RELATIVE_MARGIN * 4);
    const message = errorOf(() => checkAttenuation(WHERE, [1, y, 1]));
    expect(message).toContain(`${WHERE}: attenuation is (1, ${y}, 1)`);
    // Math.fround(-1.99999999) is -2: on the GPU the curve touches 0 at d = 1.
    expect(Math.fround(y)).toBe(-2);
    expect(message).toContain('becomes (1, -2, 1) in float32 on the GPU, which reaches 0 or below');
  });

  it('refuses a minimum that float32 keeps but whose margin is too thin', () => {
    // y = -1.999: exact minimum 1 - 1.999²/4 = 0.00099975, terms ~3·1.999²/4 + 1 = 3.997; the
    // margin 1e-5 · 3.997 = 4e-5 is met. y = -1.99999: minimum 1e-5, below 4e-5.
    expect(() => checkAttenuation(WHERE, [1, -1.999, 1])).not.toThrow();
    expect(errorOf(() => checkAttenuation(WHERE, [1, -1.99999, 1]))).toContain('comes within');
  });

  it('refuses an attFactor below MIN_ATT_FACTOR (1e-6) at its minimum', () => {
    expect(() => checkAttenuation(WHERE, [0, 0, 1e-6])).not.toThrow();
    expect(errorOf(() => checkAttenuation(WHERE, [0, 0, 1e-7]))).toContain('keep its minimum at least 0.000001');
  });

  it('judges attenuation as float32 holds it: a subnormal x is 0 on the GPU', () => {
    // (1e-46, -1e-24, 1): in float64 the minimum is hugely positive, but x rounds to 0 in float32
    // and attFactor = 1 - 1e-24·d then falls below 0 past d = 1e24.
    expect(errorOf(() => checkAttenuation(WHERE, [1e-46, -1e-24, 1]))).toMatch(/becomes \(0, -1\.0+\d*e-24, 1\) in float32 on the GPU/);
  });

  it('judges attenuation as written too: flushing to float32 must not make an unsafe one pass', () => {
    // (5e-324, -4.445517498970155e-162, 1), found by the property below: on the GPU both x and y
    // flush to 0, giving the safe (0, 0, 1), but in float64 (the CPU reference) y²/(4x) is 1 to
    // within rounding, so attFactor reaches 0 at d = -y/(2x) = 4.5e161.
    const written: [number, number, number] = [5e-324, -4.445517498970155e-162, 1];
    const y = written[1];
    expect(Math.fround(written[0])).toBe(0);
    expect(1 - (y * y) / (4 * written[0])).toBeLessThanOrEqual(0);
    expect(isAttenuationSafe(written)).toBe(false);
    expect(errorOf(() => checkAttenuation(WHERE, written))).toMatch(/reaches -?\d.* at d = 4\.49\d+e\+161/);
  });

  it('refuses a tiny positive minimum below the smallest normal float32', () => {
    expect(errorOf(() => checkAttenuation(WHERE, [0, 0, 1e-39]))).toContain('becomes (0, 0, 0) in float32 on the GPU');
  });

  it('refuses non-vectors and non-finite components through checkVec3', () => {
    expect(errorOf(() => checkAttenuation(WHERE, [1, NaN, 1]))).toContain('attenuation[1] is NaN');
    expect(errorOf(() => checkAttenuation(WHERE, [1, 0]))).toContain('attenuation is [1,0]');
  });

  // Independent of attFactorMinimum: sample attFactor = x·d² + y·d + z directly.
  const step = 0.01;
  function sampledMinimum(x: number, y: number, z: number): number {
    let minimum = Infinity;
    for (let i = 0; i <= 100 / step; i++) {
      const d = i * step;
      minimum = Math.min(minimum, x * d * d + y * d + z);
    }
    if (x > 0) {
      const vertex = -y / (2 * x); // analytic extremum of the parabola
      if (vertex >= 0 && Number.isFinite(vertex)) minimum = Math.min(minimum, x * vertex * vertex + y * vertex + z);
    }
    return minimum;
  }

  function accepts(a: [number, number, number]): boolean {
    try {
      checkAttenuation(WHERE, a);
      return true;
    } catch (error) {
      expect(error).toBeInstanceOf(GhostlightInputError);
      return false;
    }
  }

  const component = fc.oneof(
    fc.double({ min: -5, max: 5, noNaN: true }),
    fc.integer({ min: -5, max: 5 }),
    fc.constantFrom(0, -0, 1e-9, -1e-9),
  );
  // Near the boundary y² = 4xz, where rounding and the float32 margin matter.
  const nearBoundary = fc
    .tuple(fc.double({ min: 1e-3, max: 5, noNaN: true }), fc.double({ min: 1e-3, max: 5, noNaN: true }), fc.double({ min: 0.9, max: 1.1, noNaN: true }))
    .map(([x, z, t]): [number, number, number] => [x, -2 * Math.sqrt(x * z) * t, z]);
  const attenuation = fc.oneof(fc.tuple(component, component, component), nearBoundary);

  it('property: accepted attenuations stay > 0 on a dense grid of d in [0, 100] and at the vertex; a sampled minimum ≤ 0 is always refused', () => {
    let accepted = 0;
    let sampledNonPositive = 0;
    fc.assert(
      fc.property(attenuation, ([x, y, z]) => {
        const minimum = sampledMinimum(x, y, z);
        const ok = accepts([x, y, z]);
        if (ok) {
          accepted++;
          expect(minimum).toBeGreaterThan(0);
        }
        if (minimum <= 0) {
          sampledNonPositive++;
          expect(ok).toBe(false);
        }
      }),
      { numRuns: 400 },
    );
    // Both directions were exercised, not vacuously true.
    expect(accepted).toBeGreaterThan(20);
    expect(sampledNonPositive).toBeGreaterThan(20);
  });
});

describe('attFactorMinimum', () => {
  it('y >= 0: the minimum is z at d = 0', () => {
    expect(attFactorMinimum([0, 0, 1])).toEqual({ minimum: 1, at: 0, termSize: 1 });
    expect(attFactorMinimum([3, 5, 1])).toEqual({ minimum: 1, at: 0, termSize: 1 });
    expect(attFactorMinimum([1, 0, -2])).toEqual({ minimum: -2, at: 0, termSize: 2 });
  });

  it('x > 0, y < 0: the vertex d = -y/(2x), minimum z - y²/(4x)', () => {
    // (1, -1, 1): d = 1/2, 1/4 - 1/2 + 1 = 0.75; terms there: 1/4 + 1/2 + 1 = 1.75
    expect(attFactorMinimum([1, -1, 1])).toEqual({ minimum: 0.75, at: 0.5, termSize: 1.75 });
    // (2, -4, 3): d = 1, 2 - 4 + 3 = 1; terms there: 2 + 4 + 3 = 9
    expect(attFactorMinimum([2, -4, 3])).toEqual({ minimum: 1, at: 1, termSize: 9 });
    // (1, -3, 1): d = 1.5, 2.25 - 4.5 + 1 = -1.25
    const r = attFactorMinimum([1, -3, 1]);
    expect(r.minimum).toBe(-1.25);
    expect(r.at).toBe(1.5);
    // (1, -2, 1) = (d - 1)²: 0 at d = 1
    expect(attFactorMinimum([1, -2, 1])).toMatchObject({ minimum: 0, at: 1 });
  });

  it('x < 0, or x = 0 with y < 0: no minimum (falls without bound)', () => {
    expect(attFactorMinimum([-1, 0, 1]).minimum).toBe(-Infinity);
    expect(attFactorMinimum([-1, 5, 1]).minimum).toBe(-Infinity);
    expect(attFactorMinimum([0, -1, 1]).minimum).toBe(-Infinity);
  });
});

describe('GhostlightInputError from a check', () => {
  it('carries the field to blame and the value it held', () => {
    const cases: Array<[() => unknown, string, unknown]> = [
      [() => checkVec3(WHERE, 'color', [0, NaN, 0]), 'color[1]', NaN],
      [() => checkColor(WHERE, 'color', [0, 0, -2]), 'color[2]', -2],
      [() => checkPosition(WHERE, 'position', [2e20, 0, 0]), 'position[0]', 2e20],
      [() => checkShininess(WHERE, 0.5), 'shininess', 0.5],
      [() => checkAttenuation(WHERE, [0, -1, 1]), 'attenuation', [0, -1, 1]],
      [() => checkVec3(WHERE, 'scale', 'big'), 'scale', 'big'],
    ];
    for (const [check, field, value] of cases) {
      let caught: unknown;
      try {
        check();
      } catch (error) {
        caught = error;
      }
      expect(caught).toBeInstanceOf(GhostlightInputError);
      expect((caught as GhostlightInputError).field).toBe(field);
      expect((caught as GhostlightInputError).value).toEqual(value);
    }
  });
});

describe('checkPositive, checkScale, checkRotationQuaternion', () => {
  it('checkPositive refuses 0, negatives and what float32 rounds to 0', () => {
    expect(checkPositive(WHERE, 'radius', 1e-45)).toBe(1e-45);
    expect(errorOf(() => checkPositive(WHERE, 'radius', 0))).toBe('entity 7 ("ghost-2"): radius is 0; expected a number > 0');
    expect(errorOf(() => checkPositive(WHERE, 'radius', -1))).toContain('radius is -1; expected a number > 0');
    expect(errorOf(() => checkPositive(WHERE, 'halfExtents[1]', 5e-324))).toBe(
      'entity 7 ("ghost-2"): halfExtents[1] is 5e-324, which float32 rounds to 0; expected a number > 0 of at least 1.4e-45',
    );
  });

  it('checkScale takes factors from MIN_SCALE to MAX_SCALE, naming the axis out of range', () => {
    expect(checkScale(WHERE, 'scale', [1e-6, 1, 1e6])).toEqual([1e-6, 1, 1e6]);
    expect(errorOf(() => checkScale(WHERE, 'scale', [1, 0, 1]))).toBe('entity 7 ("ghost-2"): scale[1] is 0; expected a number from 0.000001 to 1000000');
    expect(errorOf(() => checkScale(WHERE, 'scale', [1, 1, 1.000001e6]))).toContain('scale[2] is 1000001');
  });

  it('checkRotationQuaternion takes four numbers of squared length within the tolerance of 1', () => {
    expect(checkRotationQuaternion(WHERE, 'rotation', new Float32Array([0, 0, 0, 1]))).toEqual([0, 0, 0, 1]);
    expect(checkRotationQuaternion(WHERE, 'rotation', [0, Math.sqrt(1 + ROTATION_NORM_TOLERANCE), 0, 0])).toHaveLength(4);
    expect(errorOf(() => checkRotationQuaternion(WHERE, 'rotation', [0, 0, 0, 0]))).toBe(
      'entity 7 ("ghost-2"): rotation is [0,0,0,0], of squared length 0; expected a unit quaternion (squared length within 0.01 of 1): ' +
        'normalise it (quat.normalize) after composing rotations',
    );
    expect(errorOf(() => checkRotationQuaternion(WHERE, 'rotation', [0, 0, 1]))).toContain('expected a quaternion of four numbers');
    expect(errorOf(() => checkRotationQuaternion(WHERE, 'rotation', [0, 0, NaN, 1]))).toContain('rotation[2] is NaN');
  });
});

describe('the numbers-only twins the frame runs', () => {
  /** Whether a throwing check accepts the value. */
  function passes(check: () => unknown): boolean {
    try {
      check();
      return true;
    } catch (error) {
      expect(error).toBeInstanceOf(GhostlightInputError);
      return false;
    }
  }

  const hostile = fc.oneof(
    fc.constantFrom(NaN, Infinity, -Infinity, -0, 0, 1e-45, 5e-324, 1e-6, Math.fround(1e-6), 1e6, 1e20, Math.fround(1e20), 1e21, 1e39, FLOAT32_MAX),
    fc.double(),
    fc.double({ min: -2, max: 2, noNaN: true }),
    fc.double({ min: 1e-3, max: 10, noNaN: true }),
    fc.double({ min: 1e-3, max: 10, noNaN: true }),
  );
  const vec = fc.oneof(fc.tuple(hostile, hostile, hostile), fc.array(hostile, { maxLength: 4 }));
  const quaternion = fc.oneof(fc.tuple(hostile, hostile, hostile, hostile), fc.array(hostile, { minLength: 3, maxLength: 5 }),
    fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
      .map(([x, y, z]): number[] => {
        const w = Math.sqrt(Math.max(0, 1 - x * x - y * y - z * z));
        return [x, y, z, w];
      }));

  const pairs: Array<{ name: string; values: fc.Arbitrary<number[]>; twin: (v: number[]) => boolean; check: (v: number[]) => unknown }> = [
    { name: 'position', values: vec, twin: isPositionSafe, check: (v) => checkPosition(WHERE, 'position', v) },
    { name: 'colour', values: vec, twin: isColorSafe, check: (v) => checkColor(WHERE, 'color', v) },
    { name: 'scale', values: vec, twin: isScaleSafe, check: (v) => checkScale(WHERE, 'scale', v) },
    { name: 'half extents', values: vec, twin: isPositiveVec3Safe, check: (v) => checkPositiveVec3(WHERE, 'halfExtents', v) },
    { name: 'rotation', values: quaternion, twin: isRotationSafe, check: (v) => checkRotationQuaternion(WHERE, 'rotation', v) },
    { name: 'attenuation', values: vec, twin: isAttenuationSafe, check: (v) => checkAttenuation(WHERE, v) },
  ];

  it.each(pairs)('$name: what the twin refuses, the check refuses with its message; what the check accepts, stored as float32, the twin accepts', ({ values, twin, check }) => {
    let refused = 0;
    let accepted = 0;
    fc.assert(
      fc.property(values, (value) => {
        if (!twin(value)) {
          refused++;
          expect(passes(() => check(value))).toBe(false);
        }
        if (value.length >= 3 && passes(() => check(value))) {
          accepted++;
          // As a component holds it: a Float32Array of the same numbers.
          expect(twin(Array.from(new Float32Array(value)))).toBe(true);
        }
      }),
      { numRuns: 500 },
    );
    expect(refused).toBeGreaterThan(20);
    expect(accepted).toBeGreaterThan(5);
  });

  it('limits that float32 cannot hold exactly are rounded outward: the setter\'s own boundary values still pass once stored', () => {
    expect(Math.fround(MIN_SCALE)).toBeLessThan(MIN_SCALE);
    // Positions are float64: the limit itself passes, the next float64 outward does not; a velocity
    // (float32, the same rule) at the limit rounds inward.
    expect(isPositionSafe(new Float64Array([MAX_COORDINATE, -MAX_COORDINATE, 0]))).toBe(true);
    expect(isPositionSafe([MAX_COORDINATE * (1 + 2 ** -52), 0, 0])).toBe(false);
    expect(isPositionSafe(new Float32Array([MAX_COORDINATE, -MAX_COORDINATE, 0]))).toBe(true);
    expect(isScaleSafe(new Float32Array([MIN_SCALE, MIN_SCALE, 1]))).toBe(true);
    // And the next float32 outward is refused.
    expect(isScaleSafe([Math.fround(MIN_SCALE) * (1 - 2 ** -23), 1, 1])).toBe(false);
  });

  it('an attenuation safe as written and on the GPU, but not once stored as float32, is refused at the setter (found by fuzzing)', () => {
    // x rounds to 0 while y stays a subnormal below it: once stored, attFactor falls without bound.
    const attenuation: [number, number, number] = [3.606776754286773e-130, -7.006492321624087e-46, FLOAT32_MAX];
    expect(errorOf(() => checkAttenuation(WHERE, attenuation))).toContain(
      'becomes (0, -1.401298464324817e-45, 3.4028234663852886e+38) once stored as float32, which reaches 0 or below',
    );
    expect(isAttenuationSafe(new Float32Array(attenuation))).toBe(false);
  });

  it('refuse a missing vector and a missing element', () => {
    for (const twin of [isPositionSafe, isColorSafe, isScaleSafe, isPositiveVec3Safe, isRotationSafe]) {
      expect(twin(undefined)).toBe(false);
      expect(twin([1, 1])).toBe(false);
    }
  });
});
