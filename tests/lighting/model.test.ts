// Holds src/lighting/model.ts (the float64 reference of the seed's lighting formula) to hand-derived values and its documented guards.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  attFactor,
  lambert,
  phong,
  specularTerm,
  safeLength,
  safeNormalize,
  shade,
  specularPower,
  toDisplayByte,
  type ReferenceLight,
  type ReferenceMaterial,
  type ShadingInput,
  type Vec3,
} from '../../src/lighting/model';
import { FLOAT32_MIN_NORMAL, MAX_LIGHT_COUNT, SPECULAR_FADE_SLOPE } from '../../src/lighting/limits';

// ---------------------------------------------------------------------------------------------
// Helpers (none of them calls the code under test).

const ORIGIN: Vec3 = [0, 0, 0];
const UP: Vec3 = [0, 0, 1];
const BLACK: Vec3 = [0, 0, 0];
const WHITE: Vec3 = [1, 1, 1];

/** The seed's three example curves. */
const RED_INFINITE: Vec3 = [0, 0, 1];
const GREEN: Vec3 = [1, 0, 1];
const BLUE: Vec3 = [3, 5, 1];

function material(overrides: Partial<ReferenceMaterial> = {}): ReferenceMaterial {
  return { diffuse: BLACK, specular: BLACK, ambient: BLACK, shininess: 1, ...overrides };
}

function light(position: Vec3, color: Vec3 = WHITE, attenuation: Vec3 = RED_INFINITE): ReferenceLight {
  return { position, color, attenuation };
}

function input(overrides: Partial<ShadingInput>): ShadingInput {
  return {
    point: ORIGIN,
    normal: UP,
    camera: [0, 0, 10],
    material: material(),
    lights: [],
    globalAmbient: BLACK,
    ...overrides,
  };
}

/** |actual - expected| <= rel·|expected| (plus a floor for expected = 0). */
function expectRelClose(actual: number, expected: number, rel = 1e-12): void {
  expect(Number.isFinite(actual)).toBe(true);
  const tolerance = rel * Math.abs(expected) + (expected === 0 ? rel : 0);
  if (!(Math.abs(actual - expected) <= tolerance)) {
    throw new Error(`expected ${actual} to be within ${rel} (relative) of ${expected}`);
  }
}

function expectVecRelClose(actual: readonly number[], expected: readonly number[], rel = 1e-12): void {
  expect(actual).toHaveLength(expected.length);
  expected.forEach((e, i) => expectRelClose(actual[i]!, e, rel));
}

function expectAllFinite(values: readonly number[]): void {
  for (const v of values) expect(Number.isFinite(v), `${v} is not finite`).toBe(true);
}

// ---------------------------------------------------------------------------------------------

describe('attFactor: the seed\'s three example curves', () => {
  const distances = [0, 0.5, 1, 2, 10] as const;

  it('red (0, 0, 1) is an infinite light: attFactor = 1 at every d', () => {
    for (const d of distances) expect(attFactor(RED_INFINITE, d)).toBe(1);
    // Even where d² would overflow: 0·d² + 0·d + 1 is still 1.
    expect(attFactor(RED_INFINITE, 1e200)).toBe(1);
    expect(attFactor(RED_INFINITE, Number.MAX_VALUE)).toBe(1);
  });

  it('green (1, 0, 1) is d² + 1', () => {
    // 0²+1, 0.5²+1, 1²+1, 2²+1, 10²+1
    const expected = [1, 1.25, 2, 5, 101];
    distances.forEach((d, i) => expect(attFactor(GREEN, d)).toBe(expected[i]));
  });

  it('blue (3, 5, 1) is 3d² + 5d + 1', () => {
    // 3·0+0+1, 3·0.25+2.5+1, 3+5+1, 12+10+1, 300+50+1
    const expected = [1, 4.25, 9, 23, 351];
    distances.forEach((d, i) => expect(attFactor(BLUE, d)).toBe(expected[i]));
  });

  it('a lit point\'s diffuse term falls as 1/attFactor (one light along the normal, lambert = 1)', () => {
    const curves: Array<[Vec3, (d: number) => number]> = [
      [RED_INFINITE, () => 1],
      [GREEN, (d) => d * d + 1],
      [BLUE, (d) => 3 * d * d + 5 * d + 1],
    ];
    const diffuse: Vec3 = [0.8, 0.4, 0.2];
    const color: Vec3 = [1, 0.5, 2];
    for (const [attenuation, hand] of curves) {
      for (const d of [0.5, 1, 2, 10]) {
        const result = shade(
          input({
            material: material({ diffuse, specular: BLACK, shininess: 8 }),
            lights: [light([0, 0, d], color, attenuation)],
          }),
        );
        // I = I_d · material_d · 1 / attFactor(d)
        const att = hand(d);
        expectVecRelClose(result, [(1 * 0.8) / att, (0.5 * 0.4) / att, (2 * 0.2) / att]);
      }
    }
  });
});

describe('the seed\'s over-saturation example', () => {
  it('diffuse (0.9, 0.1, 0.1) under ten perfectly placed infinite white lights gives (9, 1, 1), shown as snow white', () => {
    const lights = Array.from({ length: 10 }, () => light([0, 0, 3], WHITE, RED_INFINITE));
    const result = shade(
      input({ material: material({ diffuse: [0.9, 0.1, 0.1], specular: BLACK, shininess: 4 }), lights }),
    );
    // 10 · 0.9 · 1 · 1 / 1 = 9 and 10 · 0.1 = 1, not clamped by the model.
    expectVecRelClose(result, [9, 1, 1], 1e-14);
    expect(result.map(toDisplayByte)).toEqual([255, 255, 255]);
  });

  it('toDisplayByte clamps to [0, 1] and rounds to 1/255', () => {
    expect(toDisplayByte(9)).toBe(255);
    expect(toDisplayByte(1)).toBe(255);
    expect(toDisplayByte(0)).toBe(0);
    expect(toDisplayByte(-3)).toBe(0);
    // 0.5 · 255 = 127.5 rounds half up to 128; (100/255) · 255 = 100.
    expect(toDisplayByte(0.5)).toBe(128);
    expect(toDisplayByte(100 / 255)).toBe(100);
  });
});

describe('lambert', () => {
  it('is 1 for a light along the normal', () => {
    expect(lambert(UP, UP)).toBe(1);
  });

  it('is 0.5 at 60° from the normal (cos 60° = 1/2)', () => {
    expect(lambert(UP, [Math.sqrt(3) / 2, 0, 0.5])).toBeCloseTo(0.5, 15);
    // Through shade: light at (√3, 0, 1) is 60° off the normal, at d = 2; infinite light.
    const result = shade(
      input({ material: material({ diffuse: WHITE }), lights: [light([Math.sqrt(3), 0, 1])] }),
    );
    expectVecRelClose(result, [0.5, 0.5, 0.5], 1e-14);
  });

  it('is 0 at 90° and behind the surface', () => {
    expect(lambert(UP, [1, 0, 0])).toBe(0);
    expect(lambert(UP, [0, 0, -1])).toBe(0);
    expect(lambert(UP, [Math.SQRT1_2, 0, -Math.SQRT1_2])).toBe(0);
    for (const position of [[5, 0, 0], [0, 0, -5], [3, 4, -1]] as Vec3[]) {
      const result = shade(input({ material: material({ diffuse: WHITE }), lights: [light(position)] }));
      expect(result).toEqual([0, 0, 0]);
    }
  });
});

describe('phong: Blinn\'s half vector', () => {
  it('is 1 when camera and light are mirrored about the normal', () => {
    const s: Vec3 = [Math.SQRT1_2, 0, Math.SQRT1_2];
    const v: Vec3 = [-Math.SQRT1_2, 0, Math.SQRT1_2];
    expect(phong(UP, s, v)).toBeCloseTo(1, 15);

    // Through shade: light at (1, 0, 1), camera at (-1, 0, 1): the specular term is phong^7 = 1.
    const result = shade(
      input({
        camera: [-1, 0, 1],
        material: material({ specular: [1, 0.5, 0.25], shininess: 7 }),
        lights: [light([1, 0, 1], WHITE, RED_INFINITE)],
      }),
    );
    expectVecRelClose(result, [1, 0.5, 0.25], 1e-14);
  });

  it('the specular term is phong^f: light along the normal, camera in the surface plane → phong = cos 45°', () => {
    // s = (0,0,1), v = (1,0,0), h = (1,0,1)/√2, so phong = n·h = 1/√2.
    expect(phong(UP, UP, [1, 0, 0])).toBeCloseTo(Math.SQRT1_2, 15);
    // (1/√2)^4 = 1/4, (1/√2)^3 = 1/(2√2), (1/√2)^1 = 1/√2
    const cases: Array<[number, number]> = [
      [4, 0.25],
      [3, 1 / (2 * Math.SQRT2)],
      [1, Math.SQRT1_2],
      [10, 1 / 32],
    ];
    for (const [f, hand] of cases) {
      const result = shade(
        input({
          camera: [7, 0, 0],
          material: material({ specular: WHITE, shininess: f }),
          lights: [light([0, 0, 2], WHITE, RED_INFINITE)],
        }),
      );
      expectVecRelClose(result, [hand, hand, hand], 1e-13);
    }
    expect(specularPower(Math.SQRT1_2, 4)).toBeCloseTo(0.25, 15);
  });
});

describe('extremes', () => {
  const ambientOnly = { globalAmbient: [0.2, 0.4, 0.6] as Vec3 };
  const materialAmbient: Vec3 = [0.5, 0.5, 0.5];
  // global_ambient · material_a = (0.2·0.5, 0.4·0.5, 0.6·0.5)
  const ambientResult = [0.2 * 0.5, 0.4 * 0.5, 0.6 * 0.5];

  it('a light exactly at the shaded point (d = 0) is finite and adds nothing: only ambient remains', () => {
    for (const attenuation of [RED_INFINITE, GREEN, BLUE, [0.1, 0, 1] as Vec3]) {
      const result = shade(
        input({
          ...ambientOnly,
          point: [1, 2, 3],
          camera: [1, 2, 10],
          material: material({ diffuse: WHITE, specular: WHITE, ambient: materialAmbient, shininess: 16 }),
          lights: [light([1, 2, 3], [5, 5, 5], attenuation)],
        }),
      );
      expectAllFinite(result);
      expectVecRelClose(result, ambientResult, 1e-15);
    }
  });

  it('a zero-length normal is finite and reflects nothing (only ambient)', () => {
    const result = shade(
      input({
        ...ambientOnly,
        normal: [0, 0, 0],
        material: material({ diffuse: WHITE, specular: WHITE, ambient: materialAmbient, shininess: 16 }),
        lights: [light([0, 0, 2]), light([1, 1, 1], [2, 2, 2], GREEN)],
      }),
    );
    expectAllFinite(result);
    expectVecRelClose(result, ambientResult, 1e-15);
  });

  it('normals of length 1e-30 and 1e30 are finite and give the same answer as the unit normal', () => {
    // Naive float32 would fail here: (1e-30)² underflows to 0 and (1e30)² overflows to Infinity.
    expect(Math.fround(Math.fround(1e-30) * Math.fround(1e-30))).toBe(0);
    expect(Math.fround(Math.fround(1e30) * Math.fround(1e30))).toBe(Infinity);

    // Normal along (1, 2, 2)/3, light at (1, 2, 2) (d = 3, lambert = 1), camera at (2, 4, 4)
    // (v along the normal, so h = n and phong = 1). Attenuation (1, 0, 1): attFactor = 9 + 1 = 10.
    // I = color · (material_d + material_s · 1^8) / 10 with color = 1.
    const hand = [(0.5 + 0.25) / 10, (0.25 + 0.25) / 10, (0.125 + 0.25) / 10];
    const normals: Vec3[] = [
      [1 / 3, 2 / 3, 2 / 3],
      [1e-30, 2e-30, 2e-30],
      [1e30, 2e30, 2e30],
      [1, 2, 2],
    ];
    for (const normal of normals) {
      const result = shade(
        input({
          normal,
          camera: [2, 4, 4],
          material: material({ diffuse: [0.5, 0.25, 0.125], specular: [0.25, 0.25, 0.25], shininess: 8 }),
          lights: [light([1, 2, 2], WHITE, GREEN)],
        }),
      );
      expectVecRelClose(result, hand, 1e-13);
    }
    // Axis-aligned tiny/huge normals: light straight above at d = 2, attenuation (1,0,1) → 1/5.
    for (const normal of [[0, 0, 1e-30], [0, 0, 1e30], [0, 0, Number.MIN_VALUE], [0, 0, 1e308]] as Vec3[]) {
      const result = shade(
        input({ normal, material: material({ diffuse: WHITE }), lights: [light([0, 0, 2], WHITE, GREEN)] }),
      );
      expectVecRelClose(result, [1 / 5, 1 / 5, 1 / 5], 1e-15);
    }
  });

  it('shininess 0: the specular term is material_s · I_s / attFactor wherever lambert > 0 (phong^0 = 1, never pow(0, 0))', () => {
    // Light at (1, 0, 1): lambert = cos 45° > 0, d = √2, attenuation (1, 0, 1): attFactor = 2 + 1 = 3.
    // Diffuse is 0, so I = color · material_s / 3 for every camera, including the camera exactly
    // opposite the light (v = -s, h = 0, phong = 0: the pow(0, 0) case).
    const color: Vec3 = [0.6, 0.3, 1.2];
    const specular: Vec3 = [0.5, 1, 0.25];
    const hand = [(0.6 * 0.5) / 3, (0.3 * 1) / 3, (1.2 * 0.25) / 3];
    const cameras: Vec3[] = [[0, 0, 5], [-1, 0, 1], [10, -3, 0.5], [-1, 0, -1], [0, 0, -4], [0, 0, 0]];
    expect(specularPower(0, 0)).toBe(1);
    for (const camera of cameras) {
      const result = shade(
        input({ camera, material: material({ specular, shininess: 0 }), lights: [light([1, 0, 1], color, GREEN)] }),
      );
      expectVecRelClose(result, hand, 1e-14);
    }
  });

  it('shininess 10000 is finite: phong^10000 by hand near the highlight, ~0 away from it', () => {
    // Light along the normal (s = n), camera at angle φ from it: h bisects them, phong = cos(φ/2).
    for (const phi of [0, 0.002, 0.01, 0.02]) {
      const camera: Vec3 = [Math.sin(phi) * 4, 0, Math.cos(phi) * 4];
      const result = shade(
        input({
          camera,
          material: material({ specular: WHITE, shininess: 10000 }),
          lights: [light([0, 0, 3], WHITE, RED_INFINITE)],
        }),
      );
      const hand = Math.cos(phi / 2) ** 10000; // φ = 0.02: cos(0.01)^10000 ≈ e^-0.5 ≈ 0.6065
      expectVecRelClose(result, [hand, hand, hand], 1e-9);
    }
    // Far from the highlight: φ = 1 rad, cos(0.5)^10000 ≈ 10^-568, i.e. 0 in float64.
    for (const camera of [[Math.sin(1) * 4, 0, Math.cos(1) * 4], [5, 0, 0.1], [0, 3, 3]] as Vec3[]) {
      const result = shade(
        input({
          camera,
          material: material({ specular: WHITE, shininess: 10000 }),
          lights: [light([0, 0, 3], WHITE, RED_INFINITE)],
        }),
      );
      expectAllFinite(result);
      for (const c of result) {
        expect(c).toBeGreaterThanOrEqual(0);
        expect(c).toBeLessThan(1e-300);
      }
    }
  });

  it('a light behind the surface gives no specular, even where the seed\'s raw phong is > 0 (documented correction)', () => {
    // Light just below the surface plane at (1, 0, -0.1), camera straight above at (0, 0, 1).
    // Seed's raw phong, by hand: s = (1, 0, -0.1)/√1.01, v = (0, 0, 1), h = s + v.
    const sLength = Math.sqrt(1 + 0.01);
    const h = [1 / sLength, 0, -0.1 / sLength + 1];
    const rawPhong = Math.max(h[2]! / Math.sqrt(h[0]! ** 2 + h[1]! ** 2 + h[2]! ** 2), 0);
    expect(rawPhong).toBeGreaterThan(0.6); // ≈ 0.671: the seed would leak a highlight
    // ... and the seed's lambert there is max(-0.1/√1.01, 0) = 0.

    for (const shininess of [1, 2, 16, 10000]) {
      const result = shade(
        input({
          camera: [0, 0, 1],
          material: material({ diffuse: WHITE, specular: WHITE, shininess }),
          lights: [light([1, 0, -0.1], WHITE, RED_INFINITE)],
        }),
      );
      expect(result).toEqual([0, 0, 0]);
    }
    expect(specularTerm(UP, [1 / sLength, 0, -0.1 / sLength], UP, 0, 16)).toBe(0);
    expect(specularTerm(UP, [1 / sLength, 0, -0.1 / sLength], UP, 0, 0)).toBe(0);
  });

  // The three tests below apply the header's two rules ("a light exactly at the shaded point adds
  // nothing", "the specular term counts only where lambert > 0") to shininess 0.
  it('shininess 0: a light behind the surface still gives no specular', () => {
    const result = shade(
      input({
        camera: [0, 0, 1],
        material: material({ diffuse: WHITE, specular: WHITE, shininess: 0 }),
        lights: [light([1, 0, -0.1], WHITE, RED_INFINITE)],
      }),
    );
    // lambert = 0, so neither term counts: I = 0.
    expect(result).toEqual([0, 0, 0]);
  });

  it('shininess 0: a light exactly at the shaded point still adds nothing (only ambient)', () => {
    const result = shade(
      input({
        ...ambientOnly,
        point: [1, 2, 3],
        material: material({ diffuse: WHITE, specular: WHITE, ambient: materialAmbient, shininess: 0 }),
        lights: [light([1, 2, 3], WHITE, GREEN)],
      }),
    );
    expectVecRelClose(result, ambientResult, 1e-15);
  });

  it('shininess 0: a zero-length normal still reflects nothing (only ambient)', () => {
    const result = shade(
      input({
        ...ambientOnly,
        normal: [0, 0, 0],
        material: material({ diffuse: WHITE, specular: WHITE, ambient: materialAmbient, shininess: 0 }),
        lights: [light([0, 0, 2], WHITE, GREEN)],
      }),
    );
    expectVecRelClose(result, ambientResult, 1e-15);
  });

  it('distances from 1e-6 to 1e19: an infinite light gives exactly material_d · color at every height', () => {
    const diffuse: Vec3 = [0.9, 0.1, 0.1];
    const color: Vec3 = [0.6, 0.3, 1.2];
    for (const h of [1e-6, 1e-3, 1, 1e3, 1e10, 1e15, 1e19]) {
      const result = shade(
        input({
          camera: [0, 5, 5],
          material: material({ diffuse, shininess: 32 }),
          lights: [light([0, 0, h], color, RED_INFINITE)],
        }),
      );
      expect(result).toEqual([0.6 * 0.9, 0.3 * 0.1, 1.2 * 0.1]);
    }
  });

  it('distances from 1e-6 to 1e19: attenuation (1, 0, 1) gives color / (h² + 1), never NaN or Infinity', () => {
    const color: Vec3 = [0.6, 0.3, 1.2];
    for (const h of [1e-6, 1e-3, 1, 1e3, 1e10, 1e15, 1e19]) {
      const result = shade(
        input({
          camera: [0, 5, 5],
          material: material({ diffuse: WHITE, shininess: 32 }),
          lights: [light([0, 0, h], color, GREEN)],
        }),
      );
      const att = h * h + 1; // at 1e19: 1e38 (≈ 1e-38 per unit of colour)
      expectVecRelClose(result, [0.6 / att, 0.3 / att, 1.2 / att], 1e-14);
      for (const c of result) expect(c).toBeGreaterThan(0);
    }
    // The 1e19 case by hand: 1 / (1e38 + 1) ≈ 1e-38, well above zero in float64.
    const far = shade(input({ material: material({ diffuse: WHITE }), lights: [light([0, 0, 1e19], WHITE, GREEN)] }));
    expectVecRelClose(far, [1e-38, 1e-38, 1e-38], 1e-14);
  });

  describe('many lights at one spot', () => {
    // Light at (0, 0, 2) along the normal (lambert 1), camera at (0, 0, 5) (v = s, h = n, phong 1),
    // attenuation (1, 0, 1): attFactor = 5. One light: color · (material_d + material_s) / 5
    //   r = 1 · (0.5 + 0.2) / 5 = 0.14, g = 0.5 · (0.25 + 0.2) / 5 = 0.045, b = 2 · (1 + 0.2) / 5 = 0.48
    const one = [0.14, 0.045, 0.48];
    for (const n of [1, 8, 100]) {
      it(`${n} identical lights give ${n} times one light`, () => {
        const lights = Array.from({ length: n }, () => light([0, 0, 2], [1, 0.5, 2], GREEN));
        const result = shade(
          input({
            camera: [0, 0, 5],
            material: material({ diffuse: [0.5, 0.25, 1], specular: [0.2, 0.2, 0.2], shininess: 12 }),
            lights,
          }),
        );
        expectAllFinite(result);
        expectVecRelClose(result, one.map((c) => n * c), 1e-13);
      });
    }
  });

  it('zero lights (light_count 0) give exactly global_ambient · material_a', () => {
    const result = shade(
      input({
        globalAmbient: [0.1, 0.2, 0.3],
        material: material({ diffuse: WHITE, specular: WHITE, ambient: [0.5, 0.5, 2], shininess: 3 }),
        lights: [],
      }),
    );
    expect(result).toEqual([0.1 * 0.5, 0.2 * 0.5, 0.3 * 2]);
  });

  it('MAX_LIGHT_COUNT (8) lights sum all eight, plus ambient once', () => {
    expect(MAX_LIGHT_COUNT).toBe(8);
    // Light i (i = 1..8) straight above at height i, attenuation (1, 0, 1): attFactor = i² + 1,
    // colour (i, 1, 0). Diffuse (1, 0.5, 1), no specular, ambient 0.1 · 1.
    const lights = Array.from({ length: 8 }, (_, k) => light([0, 0, k + 1], [k + 1, 1, 0], GREEN));
    const result = shade(
      input({
        globalAmbient: [0.1, 0.1, 0.1],
        material: material({ diffuse: [1, 0.5, 1], ambient: WHITE, shininess: 5 }),
        lights,
      }),
    );
    // r = 1/2 + 2/5 + 3/10 + 4/17 + 5/26 + 6/37 + 7/50 + 8/65 + 0.1
    const r = 1 / 2 + 2 / 5 + 3 / 10 + 4 / 17 + 5 / 26 + 6 / 37 + 7 / 50 + 8 / 65 + 0.1;
    // g = 0.5 · (1/2 + 1/5 + 1/10 + 1/17 + 1/26 + 1/37 + 1/50 + 1/65) + 0.1
    const g = 0.5 * (1 / 2 + 1 / 5 + 1 / 10 + 1 / 17 + 1 / 26 + 1 / 37 + 1 / 50 + 1 / 65) + 0.1;
    expectVecRelClose(result, [r, g, 0.1], 1e-14);
  });
});

describe('safeLength / safeNormalize', () => {
  const cases: Array<[Vec3, number, Vec3]> = [
    // vector, hand length, hand direction
    [[1e-30, 0, 0], 1e-30, [1, 0, 0]],
    [[3e-30, 4e-30, 0], 5e-30, [0.6, 0.8, 0]],
    [[1e-6, 2e-6, 2e-6], 3e-6, [1 / 3, 2 / 3, 2 / 3]],
    [[0, 0, -1e19], 1e19, [0, 0, -1]],
    [[1e19, 1e19, 1e19], Math.sqrt(3) * 1e19, [1 / Math.sqrt(3), 1 / Math.sqrt(3), 1 / Math.sqrt(3)]],
    [[3e30, -4e30, 12e30], 13e30, [3 / 13, -4 / 13, 12 / 13]],
    [[1e30, 2e30, 2e30], 3e30, [1 / 3, 2 / 3, 2 / 3]],
  ];

  for (const [v, length, direction] of cases) {
    it(`|(${v.join(', ')})| = ${length}`, () => {
      expectRelClose(safeLength(v), length, 1e-15);
      expectVecRelClose(safeNormalize(v), direction, 1e-15);
    });
  }

  it('the zero vector has length 0 and normalises to the zero vector', () => {
    expect(safeLength([0, 0, 0])).toBe(0);
    expect(safeLength([-0, 0, -0])).toBe(0);
    const n = safeNormalize([0, 0, 0]);
    expect(n.map(Math.abs)).toEqual([0, 0, 0]);
    expectAllFinite(n);
  });

  const finite = fc.double({ noNaN: true, noDefaultInfinity: true });
  const anyVec = fc.tuple(finite, finite, finite) as fc.Arbitrary<Vec3>;

  it('property: safeNormalize returns unit length, or zero only for the zero vector', () => {
    fc.assert(
      fc.property(anyVec, (v) => {
        const n = safeNormalize(v);
        expectAllFinite(n);
        const isZeroInput = v.every((c) => c === 0);
        const length = Math.hypot(n[0], n[1], n[2]);
        if (isZeroInput) {
          expect(length).toBe(0);
        } else {
          expect(Math.abs(length - 1)).toBeLessThan(1e-12);
          // same direction as v: each component has v's sign (or is 0)
          v.forEach((c, i) => expect(c * n[i]!).toBeGreaterThanOrEqual(0));
        }
      }),
      { numRuns: 2000 },
    );
  });

  it('property: safeLength matches Math.hypot to 1e-12 relative', () => {
    fc.assert(
      fc.property(anyVec, (v) => {
        const expected = Math.hypot(v[0], v[1], v[2]);
        const actual = safeLength(v);
        if (expected === Infinity) {
          // True length beyond Number.MAX_VALUE: no finite answer exists.
          expect(actual).toBe(Infinity);
          return;
        }
        // Subnormal results are quantised to multiples of Number.MIN_VALUE, hence the absolute floor.
        expect(Math.abs(actual - expected)).toBeLessThanOrEqual(1e-12 * expected + 2 * Number.MIN_VALUE);
      }),
      { numRuns: 2000 },
    );
  });
});

describe('property: shade over valid inputs', () => {
  const coordinate = fc.oneof(
    fc.double({ min: -1e19, max: 1e19, noNaN: true }),
    fc.constantFrom(0, 1, -1, 1e-6, -1e-6, 1e19, -1e19),
  );
  const position = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;
  const channel = fc.double({ min: 0, max: 10, noNaN: true });
  const color = fc.tuple(channel, channel, channel) as fc.Arbitrary<Vec3>;
  // Valid attenuation: z > 0 (at least the smallest normal float32, as checkAttenuation demands),
  // x, y >= 0, so attFactor >= z > 0 for every d >= 0.
  const attenuation = fc.tuple(
    fc.double({ min: 0, max: 10, noNaN: true }),
    fc.double({ min: 0, max: 10, noNaN: true }),
    fc.double({ min: FLOAT32_MIN_NORMAL, max: 10, noNaN: true }),
  ) as fc.Arbitrary<Vec3>;
  const referenceLight = fc.record({ position, color, attenuation });
  const referenceMaterial = fc.record({
    diffuse: color,
    specular: color,
    ambient: color,
    shininess: fc.oneof(fc.integer({ min: 0, max: 10000 }), fc.constantFrom(0, 1, 10000)),
  });

  it('returns finite, non-negative channels', () => {
    fc.assert(
      fc.property(
        position,
        position,
        position,
        referenceMaterial,
        fc.array(referenceLight, { maxLength: MAX_LIGHT_COUNT }),
        color,
        (point, normal, camera, mat, lights, globalAmbient) => {
          const result = shade({ point, normal, camera, material: mat, lights, globalAmbient });
          expect(result).toHaveLength(3);
          for (const c of result) {
            expect(Number.isFinite(c), `channel ${c}`).toBe(true);
            expect(c).toBeGreaterThanOrEqual(0);
          }
        },
      ),
      { numRuns: 1000 },
    );
  });
});

describe('the specular fade at the horizon (continuity of the back-leak correction)', () => {
  // Camera straight above, surface normal UP (z). A light at elevation θ above the surface plane,
  // far along +x: lambert = sin θ.
  const specularOnly = (elevationSine: number, shininess = 4): number => {
    const cosine = Math.sqrt(1 - elevationSine * elevationSine);
    const result = shade(
      input({
        camera: [0, 0, 10],
        material: material({ diffuse: BLACK, specular: WHITE, shininess }),
        lights: [light([100 * cosine, 0, 100 * elevationSine])],
      }),
    );
    return result[0];
  };

  it('is the seed\'s full specular once the light is above asin(1/8) ≈ 7.2°', () => {
    // sin θ = 0.5 (30°): s = (cos 30°, 0, 1/2), v = (0, 0, 1); h ∝ s + v, phong = n·h/|h|.
    const s = [Math.sqrt(3) / 2, 0, 0.5];
    const h = [s[0]!, 0, s[2]! + 1];
    const phongByHand = h[2]! / Math.hypot(h[0]!, h[2]!);
    expectRelClose(specularOnly(0.5), phongByHand ** 4, 1e-9);
    expect(SPECULAR_FADE_SLOPE).toBe(8);
  });

  it('fades linearly below it: at sin θ = 1/16 the specular is half of the unfaded value', () => {
    const sine = 1 / 16;
    const s = [Math.sqrt(1 - sine * sine), 0, sine];
    const phongByHand = (s[2]! + 1) / Math.hypot(s[0]!, s[2]! + 1);
    expectRelClose(specularOnly(sine), 0.5 * phongByHand ** 4, 1e-6);
  });

  it('property: a light nudged across the surface plane changes the colour by no more than the nudge', () => {
    // Without the fade the colour would jump by the whole highlight (about 0.2 here) when
    // rounding moves a grazing light from just above the plane to just below it.
    fc.assert(
      fc.property(fc.double({ min: 1e-12, max: 1e-4, noNaN: true }), fc.integer({ min: 1, max: 64 }), (nudge, shininess) => {
        const above = specularOnly(nudge, shininess);
        const below = specularOnly(-nudge, shininess);
        expect(below).toBe(0);
        expect(Math.abs(above - below)).toBeLessThanOrEqual(SPECULAR_FADE_SLOPE * nudge * 1.0001);
      }),
    );
  });
});
