// Holds the float16 rounding to known binary16 values, the emulated shader to the float64 formula,
// and then runs the precision study: the seed's formula with float32 and float16 arithmetic, in the
// shaders' safe form and the seed's naive form, over light distances 1 to 1e6 and normal lengths
// 1e-8 to 1e6. The study prints its table (run `npx vitest run tests/lighting/emulatedPrecision.test.ts`)
// and asserts what it shows: where mediump on a 16-bit GPU would break.

import { describe, expect, it } from 'vitest';
import { displayError, shadeEmulated, toFloat16, toFloat32, type EmulatedForm, type Round } from '../../src/lighting/emulatedPrecision';
import { shade, type ShadingInput, type Vec3 } from '../../src/lighting/model';

describe('toFloat16', () => {
  // Expected values from the binary16 layout (1 sign, 5 exponent, 10 fraction bits), worked by hand.
  const cases: Array<[number, number, string]> = [
    [1, 1, 'one'],
    [65504, 65504, 'the largest finite value, (2 − 2^-10)·2^15'],
    [65519, 65504, 'just below the midpoint to 2^16 rounds down'],
    [65520, Infinity, 'the midpoint to 2^16: ties to even (65504 is odd) goes up, which overflows'],
    [-65520, -Infinity, 'negative overflow'],
    [1e6, Infinity, 'far beyond'],
    [1 + 2 ** -11, 1, 'half a step above 1: tie, 1 is even'],
    [1 + 3 * 2 ** -11, 1 + 2 ** -9, 'one and a half steps above 1: tie, rounds to the even 1 + 2·2^-10'],
    [1 + 2 ** -11 + 2 ** -20, 1 + 2 ** -10, 'just above the tie rounds up'],
    [0.1, 0.0999755859375, '0.1 = 1638.4 steps of 2^-14: 1638 · 2^-14'],
    [1 / 3, 0.333251953125, '1/3 = 1365.33 steps of 2^-12'],
    [2 ** -14, 2 ** -14, 'the smallest normal value'],
    [2 ** -24, 2 ** -24, 'the smallest subnormal'],
    [3 * 2 ** -25, 2 ** -23, '1.5 subnormal steps: tie, rounds to the even 2 steps'],
    [2 ** -25, 0, 'half the smallest subnormal: tie, rounds to the even 0'],
    [2 ** -25 + 2 ** -40, 2 ** -24, 'just above half the smallest subnormal'],
    [1e-6, 17 * 2 ** -24, '1e-6 = 16.78 subnormal steps'],
    [2048 + 1, 2048, 'above 2048 the step is 2: 2049 is a tie, 2048 even'],
    [2048 + 3, 2052, '2051 is a tie between 2050 (odd) and 2052'],
    [-0.1, -0.0999755859375, 'sign kept'],
  ];
  for (const [input, expected, why] of cases) {
    it(`${input} → ${expected} (${why})`, () => {
      expect(toFloat16(input)).toBe(expected);
    });
  }

  it('keeps NaN, ±0 and ±Infinity, and is idempotent on what it returns', () => {
    expect(toFloat16(Number.NaN)).toBeNaN();
    expect(Object.is(toFloat16(-0), -0)).toBe(true);
    expect(toFloat16(Infinity)).toBe(Infinity);
    for (let x = 1e-7; x < 7e4; x *= 1.37) expect(toFloat16(toFloat16(x))).toBe(toFloat16(x));
  });

  it('rounds every value to one of its two binary16 neighbours, the nearer one', () => {
    // Neighbours from the layout: a normal value in [2^e, 2^(e+1)) sits on a grid of 2^(e−10).
    for (let x = 2 ** -13; x < 60000; x *= 1.0123) {
      const step = 2 ** (Math.floor(Math.log2(x)) - 10);
      const below = Math.floor(x / step) * step;
      const rounded = toFloat16(x);
      expect([below, below + step]).toContain(rounded);
      expect(Math.abs(rounded - x)).toBeLessThanOrEqual(step / 2);
    }
  });
});

describe('toFloat32', () => {
  it('is Math.fround', () => {
    expect(toFloat32(0.1)).toBe(0.10000000149011612);
    expect(toFloat32(3.5e38)).toBe(Infinity);
  });
});

// ---------------------------------------------------------------------------------------------
// The study's surface: the shaded point at the origin, a tilted normal, the camera nearby, one
// light along a fixed direction at distance d.

const LIGHT_DIRECTION: Vec3 = [0.36, 0.48, 0.8];
const NORMAL: Vec3 = [0, 0.6, 0.8];
const INFINITE: Vec3 = [0, 0, 1];
const INVERSE_SQUARE: Vec3 = [1, 0, 1];

function surface(d: number, attenuation: Vec3, color: Vec3, normalLength = 1): ShadingInput {
  return {
    point: [0, 0, 0],
    normal: [NORMAL[0] * normalLength, NORMAL[1] * normalLength, NORMAL[2] * normalLength],
    camera: [1, -0.5, 2],
    material: { diffuse: [0.6, 0.5, 0.4], specular: [0.4, 0.4, 0.4], ambient: [1, 1, 1], shininess: 16 },
    lights: [{ position: [LIGHT_DIRECTION[0] * d, LIGHT_DIRECTION[1] * d, LIGHT_DIRECTION[2] * d], color, attenuation }],
    globalAmbient: [0.02, 0.02, 0.02],
  };
}

const identity: Round = (x) => x;

describe('shadeEmulated', () => {
  it('with no rounding, the safe form is shade of model.ts to within float64 rounding (a few ulps)', () => {
    // Not to the last bit: the shaders multiply by reciprocals and sum before applying the
    // material, where model.ts divides and applies it per light; the same formula, rounded apart.
    for (const d of [0, 1e-6, 0.5, 3, 1e4, 1e19]) {
      for (const normalLength of [0, 1e-30, 1, 1e30]) {
        const input = surface(d, INVERSE_SQUARE, [0.8, 0.7, 0.6], normalLength);
        const exact = shade(input);
        shadeEmulated(input, identity, 'safe').forEach((value, c) =>
          expect(Math.abs(value - exact[c]!), `d ${d}, |n| ${normalLength}, channel ${c}`).toBeLessThanOrEqual(8 * Number.EPSILON * Math.abs(exact[c]!)),
        );
      }
    }
  });

  it('with no rounding, the naive form agrees with shade where nothing overflows', () => {
    for (const d of [0.5, 3, 1e4]) {
      const input = surface(d, [0.3, 0.2, 1], [0.8, 0.7, 0.6]);
      const exact = shade(input);
      shadeEmulated(input, identity, 'naive').forEach((value, c) => expect(value).toBeCloseTo(exact[c]!, 13));
    }
  });

  it('with float32 rounding stays within float32 noise of shade', () => {
    const input = surface(3, INVERSE_SQUARE, [0.8, 0.7, 0.6]);
    const exact = shade(input);
    for (const form of ['safe', 'naive'] as const) {
      shadeEmulated(input, toFloat32, form).forEach((value, c) => expect(Math.abs(value - exact[c]!)).toBeLessThan(1e-6));
    }
  });

  it('rounds at each operation: float16 moves the result by about 2^-11 of it, float32 by far less', () => {
    const input = surface(3, INVERSE_SQUARE, [0.8, 0.7, 0.6]);
    const exact = shade(input);
    const half = shadeEmulated(input, toFloat16, 'safe');
    const single = shadeEmulated(input, toFloat32, 'safe');
    const relative = (a: Vec3): number => Math.max(...a.map((value, c) => Math.abs(value - exact[c]!) / exact[c]!));
    // A few dozen roundings of 2^-11 (4.9e-4) at most, and more than none.
    expect(relative(half)).toBeGreaterThan(1e-5);
    expect(relative(half)).toBeLessThan(1e-2);
    expect(relative(single)).toBeLessThan(1e-5);
  });
});

// ---------------------------------------------------------------------------------------------
// The study.

const DISTANCES = [1, 10, 100, 200, 255, 256, 300, 1000, 1e4, 6e4, 65504, 7e4, 1e5, 1e6];
const NORMAL_LENGTHS = [1e-8, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1, 100, 255, 256, 1e3, 1e4, 6e4, 1e5, 1e6];

const VARIANTS: Array<{ name: string; round: Round; form: EmulatedForm }> = [
  { name: 'f32 safe', round: toFloat32, form: 'safe' },
  { name: 'f32 naive', round: toFloat32, form: 'naive' },
  { name: 'f16 safe', round: toFloat16, form: 'safe' },
  { name: 'f16 naive', round: toFloat16, form: 'naive' },
];

type Row = { x: number; exact: Vec3; errors: Record<string, number> };

function sweep(values: number[], inputAt: (x: number) => ShadingInput): Row[] {
  return values.map((x) => {
    const input = inputAt(x);
    const exact = shade(input);
    const errors: Record<string, number> = {};
    for (const variant of VARIANTS) errors[variant.name] = displayError(shadeEmulated(input, variant.round, variant.form), exact);
    return { x, exact, errors };
  });
}

function printTable(title: string, column: string, rows: Row[]): void {
  const cell = (value: number): string => (Number.isNaN(value) ? 'NaN' : value.toFixed(3)).padStart(10);
  const lines = [
    title,
    `${column.padStart(10)} ${'float64 R'.padStart(10)} ${VARIANTS.map((v) => v.name.padStart(10)).join(' ')}   (error in 1/255 steps)`,
    ...rows.map((row) => `${String(row.x).padStart(10)} ${row.exact[0].toPrecision(3).padStart(10)} ${VARIANTS.map((v) => cell(row.errors[v.name]!)).join(' ')}`),
  ];
  console.log(lines.join('\n'));
}

/** Broken on screen: NaN, or more than 2/255 off. */
const broken = (error: number): boolean => Number.isNaN(error) || error > 2;
const errorsAt = (rows: Row[], variant: string, where: (x: number) => boolean): number[] => rows.filter((row) => where(row.x)).map((row) => row.errors[variant]!);

describe('the precision study', () => {
  it('light distance, an infinite light (attenuation 0, 0, 1): the vector maths alone', () => {
    const rows = sweep(DISTANCES, (d) => surface(d, INFINITE, [0.8, 0.7, 0.6]));
    printTable('distance sweep, infinite light, colour (0.8, 0.7, 0.6)', 'd', rows);
    // float32: both forms exact to the byte everywhere (d² stays far below 3.4e38).
    for (const variant of ['f32 safe', 'f32 naive']) for (const error of errorsAt(rows, variant, () => true)) expect(error).toBeLessThan(0.01);
    // Naive float16: dot(S, S) = d² passes 65504 just above d = 255.9; from there |S| is Infinity,
    // S/|S| is 0 and x·d² is 0·Infinity = NaN.
    for (const error of errorsAt(rows, 'f16 naive', (d) => d <= 255)) expect(error).toBeLessThan(0.5);
    for (const error of errorsAt(rows, 'f16 naive', (d) => d >= 300)) expect(broken(error)).toBe(true);
    // Safe float16: within rounding (0.05/255) up to d = 60000, far past the naive form; NaN from
    // d = 65504 on, where safe_length's m · sqrt(dot(s, s)) itself overflows to Infinity and the
    // Horner att_factor meets (0 · Infinity + 0) · Infinity: Horner protects against d² overflowing,
    // not against d overflowing, which float32 never reaches but float16 does.
    for (const error of errorsAt(rows, 'f16 safe', (d) => d <= 6e4)) expect(error).toBeLessThan(0.5);
    for (const error of errorsAt(rows, 'f16 safe', (d) => d >= 65504)) expect(error).toBeNaN();
  });

  it('light distance, the seed\'s inverse-square light (1, 0, 1): harmless loss of a dim light, visible loss of a bright one', () => {
    const dim = sweep(DISTANCES, (d) => surface(d, INVERSE_SQUARE, [1, 1, 1]));
    printTable('distance sweep, attenuation (1, 0, 1), colour 1', 'd', dim);
    // x·d² overflows for d > 256 and the light becomes 0 in both forms' float16; the true light is
    // then below 1/65504 of its colour, far under 1/255, so nothing shows, until d = 1e5, where
    // to_light's own components pass 65504 and the safe form is NaN (0/0 in the normalisation).
    for (const error of errorsAt(dim, 'f16 safe', (d) => d <= 7e4)) expect(error).toBeLessThan(0.5);
    for (const error of errorsAt(dim, 'f16 safe', (d) => d >= 1e5)) expect(error).toBeNaN();
    // The naive form is NaN past d²'s overflow: attenuation.y · d = 0 · Infinity.
    for (const error of errorsAt(dim, 'f16 naive', (d) => d >= 300)) expect(error).toBeNaN();

    const bright = sweep(DISTANCES, (d) => surface(d, INVERSE_SQUARE, [1e4, 1e4, 1e4]));
    printTable('distance sweep, attenuation (1, 0, 1), colour 1e4 (legal: MAX_COLOR is 1e6)', 'd', bright);
    for (const error of errorsAt(bright, 'f32 safe', () => true)) expect(error).toBeLessThan(0.01);
    // A bright light is still worth 0.107 (27/255) at d = 256 and 1.4/255 at d = 1000: losing it
    // to the overflow of x·d² shows, even in the safe form.
    for (const error of errorsAt(bright, 'f16 safe', (d) => d <= 255)) expect(error).toBeLessThan(0.5);
    for (const error of errorsAt(bright, 'f16 safe', (d) => d >= 256 && d <= 300)) expect(error).toBeGreaterThan(10);
    expect(errorsAt(bright, 'f16 safe', (d) => d === 1000)[0]).toBeGreaterThan(1);
  });

  it('normal length, at d = 5 with an infinite light', () => {
    const rows = sweep(NORMAL_LENGTHS, (length) => surface(5, INFINITE, [0.8, 0.7, 0.6], length));
    printTable('normal length sweep, d = 5, infinite light', '|n|', rows);
    for (const variant of ['f32 safe', 'f32 naive']) for (const error of errorsAt(rows, variant, () => true)) expect(error).toBeLessThan(0.01);
    // Naive float16: dot(n, n) underflows to 0 below |n| ≈ 2.4e-4 (0/0 = NaN) and loses bits in
    // the subnormals above it; it overflows from |n| = 256 (n/Infinity = 0: the light is lost).
    for (const error of errorsAt(rows, 'f16 naive', (length) => length >= 1e-8 && length <= 1e-4)) expect(error).toBeNaN();
    for (const error of errorsAt(rows, 'f16 naive', (length) => length >= 256 && length <= 6e4)) expect(error).toBeGreaterThan(100);
    // Safe float16: fine from 1e-6 (its components are subnormal: 17 steps of 2^-24, a few percent
    // off in direction, still under 1/255) to 6e4; at 1e-8 the components round to 0 (no
    // direction, the light is lost), from 1e5 the normal itself is Infinity (NaN).
    for (const error of errorsAt(rows, 'f16 safe', (length) => length >= 1e-6 && length <= 6e4)) expect(error).toBeLessThan(1);
    expect(errorsAt(rows, 'f16 safe', (length) => length === 1e-8)[0]).toBeGreaterThan(50);
    for (const error of errorsAt(rows, 'f16 safe', (length) => length >= 1e5)) expect(error).toBeNaN();
  });

  it('float32 has the same break, far out: the naive d² overflows past d ≈ 1.8e19, the safe form does not', () => {
    for (const d of [1e19, 2e19, 1e20]) {
      const input = surface(d, INFINITE, [0.8, 0.7, 0.6]);
      const exact = shade(input);
      const safe = displayError(shadeEmulated(input, toFloat32, 'safe'), exact);
      const naive = displayError(shadeEmulated(input, toFloat32, 'naive'), exact);
      console.log(`float32 at d = ${d}: safe ${safe.toFixed(3)}/255, naive ${Number.isNaN(naive) ? 'NaN' : naive.toFixed(3)}`);
      expect(safe).toBeLessThan(0.01);
      // sqrt(3.4e38) = 1.84e19.
      if (d > 1.85e19) expect(broken(naive)).toBe(true);
      else expect(naive).toBeLessThan(0.01);
    }
  });

  it('a light colour above 65504 is Infinity in a mediump uniform: Infinity · 0 = NaN where it does not reach', () => {
    // The light below the surface: lambert = 0, so the reflection is 0 and the colour times it is
    // 0 · Infinity in float16 (the true contribution is 0).
    const input: ShadingInput = { ...surface(3, INFINITE, [1e5, 1e5, 1e5]), lights: [{ position: [0, -3, -4], color: [1e5, 1e5, 1e5], attenuation: INFINITE }] };
    const exact = shade(input);
    expect(displayError(shadeEmulated(input, toFloat32, 'safe'), exact)).toBeLessThan(0.01);
    expect(displayError(shadeEmulated(input, toFloat16, 'safe'), exact)).toBeNaN();
  });
});
