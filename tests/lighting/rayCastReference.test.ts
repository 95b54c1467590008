// Holds the ray-cast reference (e2e/support/rayCastReference.ts) to analytic geometry: hit depths,
// projected areas, shade() at hand-computed points, culling, clipping, invariance under large
// translations, the silhouette mask and the frame comparison, and the room scene's description;
// and its mirrors: the one bounce, solved here apart from the cast, and where a reflection lands.

import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  cameraBasis, compareToRayCast, describeRayCastComparison, mirrorPoint, pixelRay, projectPoint, quatFromEulerDegrees, rayCast,
  rayCastSceneFromDescription, rayCastSceneFromInputs, reflectedCentroid, silhouetteMask, RAY_CAST_FACE, type RayCastImage,
  type RayCastScene, type RayCastShape,
} from '../../e2e/support/rayCastReference';
import { shade, toDisplayByte, type ReferenceMaterial, type Vec3 } from '../../src/lighting/model';
import { PROBE_BACKGROUND, PROBE_KIND } from '../../src/testing/probeLabels';
import { roomScene } from '../../src/scene/room';
import type { PixelReadback, ShadingInputsReadback } from '../../src/testing/instruments';
import type { EntityDescription, SceneDescription } from '../../src/scene/description';
import { createGhostlightWorld } from '../../src/ecs/world';
import { createNamedEntity, setTransformation } from '../../src/ecs/entities';
import { mazeRayCastScene } from '../../e2e/support/mazeRayCast';
import { parseLevel } from '../../src/maze/level';
import { mazeScene, WALL_MATERIAL } from '../../src/maze/scene';
import { createMazeGrid, isOpen, tileCentreX, tileCentreZ } from '../../src/maze/grid';
import { CHUNK_TILES, WALL_HEIGHT } from '../../src/maze/geometry';

const MATTE: ReferenceMaterial = { diffuse: [0.6, 0.5, 0.4], specular: [0.3, 0.3, 0.3], ambient: [0.6, 0.5, 0.4], shininess: 8 };
const IDENTITY = [0, 0, 0, 1] as const;

function sceneOf(shapes: RayCastShape[], overrides: Partial<RayCastScene> = {}): RayCastScene {
  return {
    camera: { position: [0, 0, 0], lookAt: [0, 0, -1], fovYDegrees: 60, near: 0.05, far: 200 },
    width: 41,
    height: 31,
    globalAmbient: [0.05, 0.05, 0.06],
    clearColor: [0.01, 0.02, 0.03],
    lights: [{ position: [2, 3, 1], color: [1, 0.9, 0.8], attenuation: [0, 0, 1] }],
    shapes,
    ...overrides,
  };
}

function sphere(entity: number, position: Vec3, radius: number, extra: Partial<RayCastShape> = {}): RayCastShape {
  return { entity, kind: 'sphere', position, rotation: IDENTITY, scale: [radius, radius, radius], material: MATTE, ...extra };
}

const count = (values: ArrayLike<number>, wanted: number): number => Array.prototype.filter.call(values, (v: number) => v === wanted).length;

const IMAGE_ARRAYS = ['rgb', 'entity', 'kind', 'face', 'depth', 'mirror', 'reflectedEntity', 'reflectedFace'] as const;

/**
 * Where two images differ (NaN equal to NaN), the first few as "field[index]: a vs b": a plain loop
 * where toEqual on a dozen typed arrays of 20 000 values would take seconds.
 */
function imageDifferences(a: RayCastImage, b: RayCastImage, fields: readonly (typeof IMAGE_ARRAYS)[number][] = IMAGE_ARRAYS): string[] {
  const found: string[] = [];
  if (a.width !== b.width || a.height !== b.height) return [`size ${a.width}×${a.height} vs ${b.width}×${b.height}`];
  for (const field of fields) {
    const x = a[field];
    const y = b[field];
    for (let k = 0; k < x.length && found.length < 5; k++) if (!Object.is(x[k], y[k])) found.push(`${field}[${k}]: ${x[k]} vs ${y[k]}`);
  }
  return found;
}

/** The RGBA8 frame a perfect renderer would show for the image. */
function frameOf(image: RayCastImage): PixelReadback {
  const rgba: number[] = [];
  for (let pixel = 0; pixel < image.width * image.height; pixel++) {
    for (let channel = 0; channel < 3; channel++) rgba.push(toDisplayByte(image.rgb[pixel * 3 + channel]!));
    rgba.push(255);
  }
  return { width: image.width, height: image.height, rgba };
}

describe('rayCast geometry', () => {
  it('hits a sphere straight ahead at distance − radius, covering its analytic projected disc', () => {
    // 101 × 101 pixels: the centre pixel (50, 50) has its centre exactly at NDC (0, 0).
    const distance = 10;
    const radius = 2;
    const scene = sceneOf([sphere(7, [0, 0, -distance], radius)], { width: 101, height: 101, camera: { position: [0, 0, 0], lookAt: [0, 0, -1], fovYDegrees: 40, near: 0.05, far: 200 } });
    const image = rayCast(scene);
    const centre = 50 * 101 + 50;
    expect(image.entity[centre]).toBe(7);
    expect(image.kind[centre]).toBe(PROBE_KIND.lit);
    expect(Math.abs(image.depth[centre]! - (distance - radius))).toBeLessThan(1e-9);
    // The silhouette is a cone of half-angle asin(r/D); on the image plane z = −1 it is a circle of
    // radius tan(asin(r/D)), and a pixel is 2·tan(fovY/2)/H wide.
    const pixelSize = (2 * Math.tan((40 * Math.PI) / 360)) / 101;
    const discRadius = Math.tan(Math.asin(radius / distance)) / pixelSize;
    const area = Math.PI * discRadius * discRadius;
    const covered = count(image.entity, 7);
    // Pixel centres sample the disc: the count is off by a fraction of the perimeter at most (here
    // about 2π·24 ≈ 150 px); a 1 % error would mean a wrong projection or aspect.
    expect(Math.abs(covered - area)).toBeLessThan(0.1 * 2 * Math.PI * discRadius);
    expect(Math.abs(covered - area) / area).toBeLessThan(0.01);
  });

  it('keeps the aspect: a sphere on a wide image covers the same disc as on a square one', () => {
    const lens = { position: [0, 0, 0] as Vec3, lookAt: [0, 0, -1] as Vec3, fovYDegrees: 40, near: 0.05, far: 200 };
    const square = rayCast(sceneOf([sphere(1, [0, 0, -10], 2)], { width: 101, height: 101, camera: lens }));
    const wide = rayCast(sceneOf([sphere(1, [0, 0, -10], 2)], { width: 201, height: 101, camera: lens }));
    expect(count(wide.entity, 1)).toBe(count(square.entity, 1));
  });

  it('shades a box face facing the camera with shade() at the analytically known hit point', () => {
    // The camera at (1, 2, 3) looks down −z: right = +x, up = +y, forward = −z. The box 6 × 6 × 4
    // at (1.5, 2.25, −5) shows its +z face at z = −3, depth 6 from the camera, over x from −1.5 to
    // 4.5 and y from −0.75 to 5.25 (the pixels below fall inside it).
    const camera = { position: [1, 2, 3] as Vec3, lookAt: [1, 2, -10] as Vec3, fovYDegrees: 50, near: 0.1, far: 100 };
    const light = { position: [0.5, 4, 0] as Vec3, color: [0.9, 0.8, 1] as Vec3, attenuation: [0.02, 0.1, 1] as Vec3 };
    const box: RayCastShape = { entity: 3, kind: 'box', position: [1.5, 2.25, -5], rotation: IDENTITY, scale: [6, 6, 4], material: MATTE };
    const width = 40;
    const height = 30;
    const image = rayCast(sceneOf([box], { camera, width, height, lights: [light] }));
    const tanHalf = Math.tan((50 * Math.PI) / 360);
    for (const [x, y] of [[20, 15], [12, 9], [27, 22], [8, 5]] as const) {
      const pixel = y * width + x;
      const ndcX = (2 * (x + 0.5)) / width - 1;
      const ndcY = (2 * (y + 0.5)) / height - 1;
      const point: Vec3 = [1 + 6 * ndcX * tanHalf * (width / height), 2 + 6 * ndcY * tanHalf, -3];
      const expected = shade({ point, normal: [0, 0, 1], camera: camera.position, material: MATTE, lights: [light], globalAmbient: [0.05, 0.05, 0.06] });
      expect(image.entity[pixel]).toBe(3);
      expect(image.face[pixel]).toBe(RAY_CAST_FACE.posZ);
      expect(Math.abs(image.depth[pixel]! - 6)).toBeLessThan(1e-12);
      for (let channel = 0; channel < 3; channel++) expect(Math.abs(image.rgb[pixel * 3 + channel]! - expected[channel]!)).toBeLessThan(1e-12);
    }
  });

  it('rotates by the quaternion and scales per axis: a box turned 90° about y shows its −x face, 3 wide', () => {
    // fromEuler(0, 90, 0) takes local +x to world −z, so local −x faces the camera at +z. Scale
    // (0.5, 1, 3): along world x the box spans its local z, 3 wide: 3/(2·5·tan 30°) of the width.
    const box: RayCastShape = { entity: 4, kind: 'box', position: [0, 0, -5.25], rotation: quatFromEulerDegrees([0, 90, 0]), scale: [0.5, 1, 3], material: MATTE };
    const image = rayCast(sceneOf([box], { width: 301, height: 301 }));
    const middle = 150 * 301 + 150;
    expect(image.face[middle]).toBe(RAY_CAST_FACE.negX);
    expect(Math.abs(image.depth[middle]! - 5)).toBeLessThan(1e-12);
    const row = Array.from(image.entity.subarray(150 * 301, 151 * 301));
    const expectedWidth = (3 / (2 * 5 * Math.tan(Math.PI / 6))) * 301;
    expect(Math.abs(count(row, 4) - expectedWidth)).toBeLessThanOrEqual(1);
  });

  it('normalises the quaternion: a float32 rotation slightly off unit length turns, never scales', () => {
    const turned = quatFromEulerDegrees([20, 30, 40]);
    const box = (rotation: readonly [number, number, number, number]): RayCastShape => ({ entity: 1, kind: 'box', position: [0, 0, -4], rotation, scale: [1, 2, 1], material: MATTE });
    const unit = rayCast(sceneOf([box(turned)]));
    const long = rayCast(sceneOf([box([turned[0] * 1.5, turned[1] * 1.5, turned[2] * 1.5, turned[3] * 1.5])]));
    expect(long.entity).toEqual(unit.entity);
    for (let k = 0; k < unit.rgb.length; k++) expect(Math.abs(long.rgb[k]! - unit.rgb[k]!)).toBeLessThan(1e-12);
  });

  it('shades a rotated, stretched sphere with the ellipsoid’s own normal (the inverse transpose)', () => {
    // Scale (3, 1.5, 1), turned 90° about z: local x → world y, local y → world −x, so in world
    // axes the ellipsoid x²/1.5² + y²/3² + z²/1² = 1 around its centre, whose normal is the gradient
    // (x/1.5², y/3², z). The hit is solved here in world axes, apart from the cast's local frame.
    const shape: RayCastShape = { entity: 1, kind: 'sphere', position: [0, 0, -6], rotation: quatFromEulerDegrees([0, 0, 90]), scale: [3, 1.5, 1], material: MATTE };
    const scene = sceneOf([shape]);
    const image = rayCast(scene);
    const semi: Vec3 = [1.5, 3, 1];
    const centre: Vec3 = [0, 0, -6];
    const tanHalf = Math.tan(Math.PI / 6);
    for (const [x, y] of [[23, 20], [18, 8], [20, 15]] as const) {
      const d: Vec3 = [((2 * (x + 0.5)) / 41 - 1) * tanHalf * (41 / 31), ((2 * (y + 0.5)) / 31 - 1) * tanHalf, -1];
      let a = 0;
      let b = 0;
      let c = -1;
      for (let k = 0; k < 3; k++) {
        a += (d[k]! * d[k]!) / semi[k]! ** 2;
        b += (-2 * d[k]! * centre[k]!) / semi[k]! ** 2;
        c += centre[k]! ** 2 / semi[k]! ** 2;
      }
      const t = (-b - Math.sqrt(b * b - 4 * a * c)) / (2 * a);
      const point: Vec3 = [t * d[0], t * d[1], t * d[2]];
      const normal: Vec3 = [point[0] / 1.5 ** 2, point[1] / 3 ** 2, (point[2] + 6) / 1];
      const expected = shade({ point, normal, camera: [0, 0, 0], material: MATTE, lights: scene.lights, globalAmbient: scene.globalAmbient });
      const pixel = y * 41 + x;
      expect(image.entity[pixel]).toBe(1);
      expect(Math.abs(image.depth[pixel]! - t)).toBeLessThan(1e-9);
      for (let channel = 0; channel < 3; channel++) expect(Math.abs(image.rgb[pixel * 3 + channel]! - expected[channel]!)).toBeLessThan(1e-9);
    }
  });

  it('culls back faces: the plane from below and a sphere around the camera show nothing', () => {
    const plane: RayCastShape = { entity: 2, kind: 'plane', position: [0, 0, -3], rotation: IDENTITY, scale: [20, 1, 20], material: MATTE };
    const lookDown = { position: [0, 4, -3] as Vec3, lookAt: [0, 0, -3.001] as Vec3, fovYDegrees: 60, near: 0.05, far: 200 };
    const lookUp = { position: [0, -4, -3] as Vec3, lookAt: [0, 0, -3.001] as Vec3, fovYDegrees: 60, near: 0.05, far: 200 };
    expect(count(rayCast(sceneOf([plane], { camera: lookDown })).entity, 2)).toBe(41 * 31);
    const below = rayCast(sceneOf([plane], { camera: lookUp }));
    expect(count(below.entity, PROBE_BACKGROUND)).toBe(41 * 31);
    expect(count(below.kind, PROBE_KIND.background)).toBe(41 * 31);
    expect(Array.from(below.rgb.subarray(0, 3))).toEqual([0.01, 0.02, 0.03]);
    // The plane's extent is |x|, |z| <= 0.5 locally: from above, a 1 × 1 plane covers only part.
    const small = rayCast(sceneOf([{ ...plane, scale: [1, 1, 1] }], { camera: lookDown }));
    expect(count(small.entity, 2)).toBeGreaterThan(0);
    expect(count(small.entity, 2)).toBeLessThan(41 * 31 / 4);
    // Inside a sphere every face is a back face; a box around the camera likewise.
    expect(count(rayCast(sceneOf([sphere(5, [0.3, -0.2, 0.1], 3)])).entity, PROBE_BACKGROUND)).toBe(41 * 31);
    const room: RayCastShape = { entity: 6, kind: 'box', position: [0, 0, 0], rotation: IDENTITY, scale: [4, 4, 4], material: MATTE };
    expect(count(rayCast(sceneOf([room])).entity, PROBE_BACKGROUND)).toBe(41 * 31);
    // ... and from outside, the sphere shows.
    expect(count(rayCast(sceneOf([sphere(5, [0, 0, -10], 3)])).entity, 5)).toBeGreaterThan(100);
  });

  it('clips at near and far: a clipped front hit shows what lies behind, not its own back face', () => {
    const front = sphere(1, [0, 0, -3], 1); // front at depth 2
    const back = sphere(2, [0, 0, -8], 1); // front at depth 7
    const centre = 15 * 41 + 20;
    const at = (near: number, far: number): RayCastImage =>
      rayCast(sceneOf([front, back], { camera: { position: [0, 0, 0], lookAt: [0, 0, -1], fovYDegrees: 60, near, far } }));
    expect(at(0.05, 200).entity[centre]).toBe(1);
    expect(at(2.5, 200).entity[centre]).toBe(2);
    expect(at(2.5, 6.5).entity[centre]).toBe(PROBE_BACKGROUND);
    // Straddling the near plane, the sphere keeps only its rim: every hit it still shows is >= near.
    const straddling = at(2.1, 200);
    let shown = 0;
    for (let pixel = 0; pixel < 41 * 31; pixel++) {
      if (straddling.entity[pixel] !== 1) continue;
      shown++;
      expect(straddling.depth[pixel]!).toBeGreaterThanOrEqual(2.1);
    }
    expect(shown).toBeGreaterThan(0);
    expect(shown).toBeLessThan(count(at(0.05, 200).entity, 1));
  });

  it('draws emitters unlit in their colour and hides what lies behind them', () => {
    const lamp: RayCastShape = { entity: 9, kind: 'sphere', position: [0, 0, -4], rotation: IDENTITY, scale: [1, 1, 1], emissive: [1, 0.75, 0.45] };
    const image = rayCast(sceneOf([sphere(1, [0, 0, -10], 3), lamp]));
    const centre = 15 * 41 + 20;
    expect(image.entity[centre]).toBe(9);
    expect(image.kind[centre]).toBe(PROBE_KIND.emitter);
    expect(Array.from(image.rgb.subarray(centre * 3, centre * 3 + 3))).toEqual([1, 0.75, 0.45]);
  });

  it('shades each shape with its own lights only, when given', () => {
    const lights = [
      { position: [0, 0, 5] as Vec3, color: [1, 0, 0] as Vec3, attenuation: [0, 0, 1] as Vec3 },
      { position: [0, 0, 5] as Vec3, color: [0, 0, 1] as Vec3, attenuation: [0, 0, 1] as Vec3 },
    ];
    const centre = 15 * 41 + 20;
    const all = rayCast(sceneOf([sphere(1, [0, 0, -5], 1)], { lights, globalAmbient: [0, 0, 0] }));
    const onlyRed = rayCast(sceneOf([sphere(1, [0, 0, -5], 1, { lights: [0] })], { lights, globalAmbient: [0, 0, 0] }));
    expect(all.rgb[centre * 3 + 2]).toBeGreaterThan(0.1);
    expect(onlyRed.rgb[centre * 3 + 2]).toBe(0);
    expect(onlyRed.rgb[centre * 3]).toBe(all.rgb[centre * 3]);
    expect(() => rayCast(sceneOf([sphere(1, [0, 0, -5], 1, { lights: [2] })], { lights }))).toThrow('light index 2');
  });

  it('tries each shape only on the pixels its bounds reach, with the image of trying every shape everywhere', () => {
    // A field of boxes, spheres and planes in front, beside, around and behind the camera, some
    // overlapping, some reaching through the camera plane, some off screen; a wide, uneven image.
    const shapes: RayCastShape[] = [];
    const kinds = ['box', 'sphere', 'plane'] as const;
    let state = 12345;
    const random = (): number => ((state = (Math.imul(state, 1103515245) + 12345) >>> 0) / 2 ** 32);
    for (let entity = 1; entity <= 60; entity++) {
      const kind = kinds[entity % 3]!;
      const position: Vec3 = [(random() - 0.5) * 12, (random() - 0.5) * 8, 2 - random() * 16];
      const scale: Vec3 = [0.1 + random() * 1.5, 0.1 + random() * 1.5, 0.1 + random() * 1.5];
      const rotation = quatFromEulerDegrees([random() * 360, random() * 360, random() * 360]);
      shapes.push({ entity, kind, position, rotation, scale: kind === 'sphere' ? [scale[0], scale[0], scale[0]] : scale, material: MATTE });
    }
    const scene = sceneOf(shapes, { width: 97, height: 41, camera: { position: [0.3, 0.2, 0], lookAt: [1, -0.5, -6], fovYDegrees: 75, near: 0.05, far: 200 } });
    const culled = rayCast(scene);
    const everywhere = rayCast(scene, { cull: false });
    expect(Array.from(culled.entity)).toEqual(Array.from(everywhere.entity));
    expect(Array.from(culled.rgb)).toEqual(Array.from(everywhere.rgb));
    expect(new Set(culled.entity).size).toBeGreaterThan(10);
  });
});

describe('rayCast under translation', () => {
  // A small room: floor, a rotated crate, a stretched sphere, an emitter and two lights. With
  // `dyadic`, every coordinate is rounded to 1/64, so x + t is exact in float64 for the t below.
  function translatedScene(t: number, dyadic = false): RayCastScene {
    const at = (p: Vec3): Vec3 => {
      const q = dyadic ? p.map((v) => Math.round(v * 64) / 64) : p;
      return [q[0]! + t, q[1]!, q[2]! + t];
    };
    return sceneOf(
      [
        { entity: 1, kind: 'plane', position: at([0, 0, 0]), rotation: IDENTITY, scale: [8, 1, 8], material: MATTE },
        { entity: 2, kind: 'box', position: at([-1.2, 0.5, -0.7]), rotation: quatFromEulerDegrees([10, 35, -5]), scale: [1, 1, 1.4], material: { ...MATTE, shininess: 16 } },
        { entity: 3, kind: 'sphere', position: at([1.1, 0.6, 0.3]), rotation: quatFromEulerDegrees([0, 0, 30]), scale: [0.6, 0.4, 0.5], material: MATTE },
        { entity: 4, kind: 'sphere', position: at([0.2, 1.6, -1.5]), rotation: IDENTITY, scale: [0.3, 0.3, 0.3], emissive: [1, 0.8, 0.5] },
      ],
      {
        width: 128,
        height: 96,
        camera: { position: at([0.3, 2.6, 4.1]), lookAt: at([0, 0.4, -0.2]), fovYDegrees: 55, near: 0.05, far: 200 },
        lights: [
          { position: at([0.2, 1.6, -1.5]), color: [1, 0.8, 0.5], attenuation: [0.05, 0.15, 1] },
          { position: at([-2, 3, 2]), color: [0.4, 0.4, 0.6], attenuation: [0, 0.1, 1] },
        ],
      },
    );
  }

  const base = rayCast(translatedScene(0));

  it('has something of every kind to compare', () => {
    for (const entity of [1, 2, 3, 4]) expect(count(base.entity, entity)).toBeGreaterThan(20);
    expect(count(base.kind, PROBE_KIND.background)).toBeGreaterThan(20);
  });

  for (const t of [1e5, 1e7, 1e9]) {
    it(`gives the same image translated by (${t}, 0, ${t})`, () => {
      const moved = rayCast(translatedScene(t));
      let labelChanges = 0;
      let worstRgb = 0;
      for (let pixel = 0; pixel < base.width * base.height; pixel++) {
        if (moved.entity[pixel] !== base.entity[pixel] || moved.face[pixel] !== base.face[pixel]) {
          labelChanges++;
          continue;
        }
        for (let channel = 0; channel < 3; channel++) {
          worstRgb = Math.max(worstRgb, Math.abs(moved.rgb[pixel * 3 + channel]! - base.rgb[pixel * 3 + channel]!));
        }
      }
      // At 1e9 float64 keeps positions to 1.2e-7 (its ulp there): the shapes move by that much
      // against the camera, which flips only a pixel whose centre lies within ~1e-7 of an edge.
      // Measured: no label changes at any t; rgb within 1.3e-11 (1e5), 1.3e-9 (1e7), 8.0e-8 (1e9).
      expect(worstRgb).toBeLessThan(1e-6);
      expect(labelChanges).toBeLessThanOrEqual(2);
    });
  }

  it('gives a bit-identical image when the translated coordinates are exact (up to 1e12)', () => {
    // Coordinates on a 1/64 grid stay exact when 1e5 … 1e12 is added (ulp(1e12) = 2^-13), and
    // their differences from the camera are exact too: computed relative to the camera, the cast
    // sees the same numbers. Any step on absolute coordinates (camera + ray, an inverse model
    // matrix applied to the camera) rounds at 1e-7 and shows here.
    const exact = rayCast(translatedScene(0, true));
    for (const t of [1e5, 1e7, 1e9, 1e12]) {
      const moved = rayCast(translatedScene(t, true));
      expect(moved.entity).toEqual(exact.entity);
      expect(moved.face).toEqual(exact.face);
      expect(moved.rgb).toEqual(exact.rgb);
      expect(moved.depth).toEqual(exact.depth);
    }
  });
});

describe('silhouetteMask', () => {
  const image = rayCast(sceneOf([sphere(1, [0, 0, -10], 3)], { width: 61, height: 61 }));
  const mask = silhouetteMask(image);

  it('marks a ring around the sphere and nothing inside or far outside it', () => {
    // Disc radius in pixels: tan(asin(0.3)) / (2·tan 30° / 61).
    const radius = Math.tan(Math.asin(0.3)) / ((2 * Math.tan(Math.PI / 6)) / 61);
    let marked = 0;
    for (let y = 0; y < 61; y++) {
      for (let x = 0; x < 61; x++) {
        const r = Math.hypot(x - 30, y - 30);
        if (mask[y * 61 + x]) {
          marked++;
          expect(Math.abs(r - radius)).toBeLessThan(2);
        }
        if (Math.abs(r - radius) > 2) expect(mask[y * 61 + x]).toBe(0);
      }
    }
    // A ring about two pixels wide: 2 · 2π r pixels, within a generous factor.
    expect(marked).toBeGreaterThan(2 * Math.PI * radius);
    expect(marked).toBeLessThan(3 * 2 * Math.PI * radius);
    expect(mask[30 * 61 + 30]).toBe(0);
  });

  it('marks the crease between two box faces and nothing in the middle of a face', () => {
    // A box seen from a corner: three faces meet, each told apart by its face label.
    const box: RayCastShape = { entity: 1, kind: 'box', position: [0, 0, 0], rotation: IDENTITY, scale: [2, 2, 2], material: MATTE };
    const corner = rayCast(sceneOf([box], { width: 61, height: 61, camera: { position: [3, 2.5, 3.5], lookAt: [0, 0, 0], fovYDegrees: 50, near: 0.05, far: 200 } }));
    const creases = silhouetteMask(corner);
    const faces = new Set<number>();
    for (let pixel = 0; pixel < 61 * 61; pixel++) if (corner.entity[pixel] === 1) faces.add(corner.face[pixel]!);
    expect([...faces].sort()).toEqual([RAY_CAST_FACE.posX, RAY_CAST_FACE.posY, RAY_CAST_FACE.posZ]);
    let creasePixels = 0;
    let interiorPixels = 0;
    for (let pixel = 0; pixel < 61 * 61; pixel++) {
      if (corner.entity[pixel] !== 1) continue;
      const x = pixel % 61;
      const y = Math.floor(pixel / 61);
      // A pixel whose 8 neighbours all show its face is interior; one next to another face is a crease.
      let alone = true;
      for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) if (corner.face[(y + dy) * 61 + x + dx] !== corner.face[pixel]) alone = false;
      if (alone) {
        interiorPixels++;
        expect(creases[pixel]).toBe(0);
      } else {
        creasePixels++;
        expect(creases[pixel]).toBe(1);
      }
    }
    expect(interiorPixels).toBeGreaterThan(100);
    expect(creasePixels).toBeGreaterThan(20);
  });

  it('adds the edges of a second label image', () => {
    // The GPU's labels with the sphere one pixel to the right: the ring widens there.
    const shifted = Int32Array.from(image.entity, (_, pixel) => (pixel % 61 === 0 ? PROBE_BACKGROUND : image.entity[pixel - 1]!));
    const both = silhouetteMask(image, shifted);
    let added = 0;
    for (let pixel = 0; pixel < mask.length; pixel++) {
      expect(both[pixel]!).toBeGreaterThanOrEqual(mask[pixel]!);
      if (both[pixel] && !mask[pixel]) added++;
    }
    expect(added).toBeGreaterThan(0);
    expect(both[30 * 61 + 30]).toBe(0);
  });
});

describe('compareToRayCast', () => {
  const image = rayCast(sceneOf([sphere(1, [0, 0, -10], 3)], { width: 61, height: 61 }));
  const mask = silhouetteMask(image);
  const perfect = frameOf(image);
  const centre = 30 * 61 + 30;
  const ringPixel = mask.indexOf(1);

  it('measures a frame of the reference bytes as exact, inside and on the silhouette', () => {
    const result = compareToRayCast(perfect, image);
    expect(result.interior.worst).toBe(0);
    expect(result.silhouette.worst).toBe(0);
    expect(result.interior.pixels + result.silhouette.pixels).toBe(61 * 61);
    expect(result.mirror.pixels).toBe(0);
    expect(result.silhouette.pixels).toBe(count(mask, 1));
    expect(result.interior.worstAt).toBeUndefined();
    expect(result.mismatches).toEqual({ backgroundForSurface: 0, surfaceForBackground: 0, otherEntity: null, first: [] });
    expect(describeRayCastComparison('perfect', result)).toContain('interior');
  });

  it('reports one interior pixel off by 5 at that pixel, in the interior', () => {
    const frame = { ...perfect, rgba: [...perfect.rgba] };
    frame.rgba[centre * 4 + 1]! += frame.rgba[centre * 4 + 1]! > 200 ? -5 : 5;
    const result = compareToRayCast(frame, image);
    expect(result.interior.worst).toBe(5);
    expect(result.interior.worstAt).toEqual({ x: 30, y: 30, channel: 1 });
    expect(result.interior.over2Count).toBe(1);
    expect(result.silhouette.worst).toBe(0);
  });

  it('reports one silhouette pixel off by 5 on the silhouette, not the interior', () => {
    const frame = { ...perfect, rgba: [...perfect.rgba] };
    frame.rgba[ringPixel * 4 + 2]! += frame.rgba[ringPixel * 4 + 2]! > 200 ? -5 : 5;
    const result = compareToRayCast(frame, image);
    expect(result.silhouette.worst).toBe(5);
    expect(result.silhouette.worstAt).toEqual({ x: ringPixel % 61, y: Math.floor(ringPixel / 61), channel: 2 });
    expect(result.interior.worst).toBe(0);
  });

  it('counts the background shown where a surface should be, and another entity by its labels', () => {
    const frame = { ...perfect, rgba: [...perfect.rgba] };
    const clear = image.clearColor.map(toDisplayByte);
    for (let channel = 0; channel < 3; channel++) frame.rgba[centre * 4 + channel] = clear[channel]!;
    const result = compareToRayCast(frame, image);
    expect(result.mismatches.backgroundForSurface).toBe(1);
    expect(result.mismatches.first[0]).toContain('(30, 30)');
    // A surface where the background should be: a corner pixel painted grey.
    const painted = { ...perfect, rgba: [...perfect.rgba] };
    painted.rgba.splice(0, 3, 128, 128, 128);
    expect(compareToRayCast(painted, image).mismatches.surfaceForBackground).toBe(1);
    // The GPU's labels say entity 8 drew the centre; interior elsewhere agrees.
    const labels = Int32Array.from(image.entity);
    labels[centre] = 8;
    const labelled = compareToRayCast(perfect, image, { otherLabels: labels });
    // The label change makes its 3×3 neighbourhood silhouette, which takes the centre out of the interior.
    expect(labelled.mask[centre]).toBe(1);
    expect(labelled.mismatches.otherEntity).toBe(0);
    // A whole interior block drawn by another entity: its inner pixels are interior mismatches.
    for (let y = 27; y <= 33; y++) for (let x = 27; x <= 33; x++) labels[y * 61 + x] = 8;
    expect(compareToRayCast(perfect, image, { otherLabels: labels }).mismatches.otherEntity).toBe(25);
  });

  it('refuses a frame of another size', () => {
    expect(() => compareToRayCast({ width: 2, height: 2, rgba: new Array<number>(16).fill(0) }, image)).toThrow('differ in size');
  });
});

describe('silhouetteMask and compareToRayCast with a mirror', () => {
  // The floor mirror under a lamp, as in 'rayCast with a mirror', smaller.
  const camera = { position: [0, 1.5, 2] as Vec3, lookAt: [0, 0.3, -6] as Vec3, fovYDegrees: 60, near: 0.05, far: 200 };
  const mirror: RayCastShape = { entity: 1, kind: 'plane', position: [0, 0, -5], rotation: IDENTITY, scale: [20, 1, 20], material: { ...MATTE, reflectance: 0.4 } };
  const lamp: RayCastShape = { entity: 2, kind: 'sphere', position: [0, 1.2, -6], rotation: IDENTITY, scale: [0.5, 0.5, 0.5], emissive: [1, 0.75, 0.45] };
  const image = rayCast(sceneOf([mirror, lamp], { width: 80, height: 60, camera }));
  const mask = silhouetteMask(image);
  const reflectionCentre = (() => {
    const { x, y } = projectPoint(camera, 80, 60, mirrorPoint(lamp.position, [0, 0, 0], [0, 1, 0]));
    return Math.floor(y) * 80 + Math.floor(x);
  })();

  it('marks the edge of the reflected image, which the mirror’s own labels do not show', () => {
    const withoutReflection = silhouetteMask({ width: 80, height: 60, entity: image.entity, face: image.face });
    let reflectedEdge = 0;
    for (let y = 1; y < 59; y++) {
      for (let x = 1; x < 79; x++) {
        const p = y * 80 + x;
        let changes = false;
        for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) if (image.reflectedEntity[p + dy * 80 + dx] !== image.reflectedEntity[p]) changes = true;
        if (changes) expect(mask[p]).toBe(1);
        if (changes && image.entity[p] === 1 && !withoutReflection[p]) reflectedEdge++;
      }
    }
    expect(reflectedEdge).toBeGreaterThan(20);
    expect(image.reflectedEntity[reflectionCentre]).toBe(2);
    expect(mask[reflectionCentre]).toBe(0);
  });

  it('measures the mirror’s interior apart from the rest, and a non-reflective scene has none', () => {
    const perfect = compareToRayCast(frameOf(image), image);
    let mirrorInterior = 0;
    for (let pixel = 0; pixel < 80 * 60; pixel++) if (!mask[pixel] && image.mirror[pixel]) mirrorInterior++;
    expect(perfect.mirror.pixels).toBe(mirrorInterior);
    expect(mirrorInterior).toBeGreaterThan(1000);
    expect(perfect.interior.pixels + perfect.mirror.pixels + perfect.silhouette.pixels).toBe(80 * 60);
    expect([perfect.interior.worst, perfect.mirror.worst, perfect.silhouette.worst]).toEqual([0, 0, 0]);
    expect(describeRayCastComparison('mirror', perfect)).toContain(`mirror ${mirrorInterior} pixels`);
    // One byte off in the reflection: the mirror's worst, not the interior's.
    const frame = frameOf(image);
    frame.rgba[reflectionCentre * 4]! += frame.rgba[reflectionCentre * 4]! > 200 ? -5 : 5;
    const off = compareToRayCast(frame, image);
    expect(off.mirror.worst).toBe(5);
    expect(off.mirror.worstAt).toEqual({ x: reflectionCentre % 80, y: Math.floor(reflectionCentre / 80), channel: 0 });
    expect(off.interior.worst).toBe(0);
    // Without reflectance the same scene's mirror region is empty and its interior takes those pixels.
    const matte = rayCast(sceneOf([{ ...mirror, material: MATTE }, lamp], { width: 80, height: 60, camera }));
    const plain = compareToRayCast(frameOf(matte), matte);
    expect(plain.mirror.pixels).toBe(0);
    expect(plain.interior.pixels + plain.silhouette.pixels).toBe(80 * 60);
  });
});

describe('rayCastSceneFromDescription', () => {
  it('builds the room scene: every entity a built-in mesh, the enabled lights, the follow camera', () => {
    const room = roomScene();
    const scene = rayCastSceneFromDescription(room, 64, 48);
    expect(scene.shapes.length).toBe(room.entities.filter((entity) => entity.mesh !== undefined).length);
    expect(scene.shapes.find((shape) => shape.name === 'floor')!.kind).toBe('plane');
    // The ghosts' lights start disabled; the player's and the lamp's are on.
    expect(scene.lights.length).toBe(2);
    // The follow camera at spawn: player (0, 0.6, 0.5) + (0, 4.5, 4.5), looking at the player.
    expect(scene.camera.position).toEqual([0, 5.1, 5]);
    expect(scene.camera.lookAt).toEqual([0, 0.6, 0.5]);
    expect([scene.camera.fovYDegrees, scene.camera.near, scene.camera.far]).toEqual([60, 0.05, 200]);
    // Defaults: ambient = diffuse, rotation (0, 20, 0) as fromEuler gives it.
    const crate = scene.shapes.find((shape) => shape.name === 'crate-lacquer')!;
    expect(crate.material!.ambient).toEqual([0.8, 0.15, 0.1]);
    expect(crate.rotation[1]).toBeCloseTo(Math.sin((10 * Math.PI) / 180), 15);
    const image = rayCast(scene);
    expect(count(image.kind, PROBE_KIND.lit)).toBeGreaterThan(64 * 48 * 0.5);
    expect(count(image.kind, PROBE_KIND.emitter)).toBeGreaterThan(0);
    expect(count(image.entity, room.entities.findIndex((entity) => entity.name === 'floor'))).toBeGreaterThan(100);
    for (const value of image.rgb) expect(Number.isFinite(value)).toBe(true);
  });

  it('places the follow camera at its target plus (sin yaw · distance, height, cos yaw · distance)', () => {
    const scene: SceneDescription = {
      camera: { position: [9, 9, 9], lookAt: [0, 0, 0], fovY: 45, near: 0.5, far: 50, follow: { target: 'ball', distance: 4, height: 1.5, yaw: 90 } },
      entities: [{ name: 'ball', mesh: 'sphere', position: [1, 2, 3], material: { diffuse: [0.5, 0.5, 0.5] } }],
    };
    const { camera } = rayCastSceneFromDescription(scene, 8, 8);
    expect(camera.position[0]).toBeCloseTo(5, 12);
    expect(camera.position[1]).toBeCloseTo(3.5, 12);
    expect(camera.position[2]).toBeCloseTo(3, 12);
    expect(camera.lookAt).toEqual([1, 2, 3]);
    expect([camera.fovYDegrees, camera.near, camera.far]).toEqual([45, 0.5, 50]);
  });

  it('turns Euler degrees into the quaternion setTransformation stores', () => {
    const world = createGhostlightWorld({ seed: 1 });
    const eid = createNamedEntity(world, 'turned');
    for (const rotation of [[30, 45, 60], [-120, 10, 75], [0, 20, 0]] as Vec3[]) {
      setTransformation(world, eid, { position: [0, 0, 0], rotation });
      const stored = world.components.Transformation.rotation[eid]!;
      const ours = quatFromEulerDegrees(rotation);
      // The world stores float32: equal to its precision.
      for (let k = 0; k < 4; k++) expect(Math.abs(ours[k]! - stored[k]!)).toBeLessThan(1e-7);
    }
  });

  it('takes defaults and the world ids, and refuses geometry of its own by name', () => {
    const scene: SceneDescription = {
      camera: { position: [0, 0, 5], lookAt: [0, 0, 0] },
      entities: [
        { name: 'lamp', position: [0, 2, 0], light: { color: [1, 1, 1] } },
        { name: 'ball', mesh: 'sphere', position: [0, 0, 0], material: { diffuse: [0.5, 0.5, 0.5] } },
      ],
    };
    const built = rayCastSceneFromDescription(scene, 8, 8, { entityIds: new Map([['ball', 42]]) });
    expect(built.globalAmbient).toEqual([0.05, 0.05, 0.06]);
    expect(built.clearColor).toEqual([0, 0, 0]);
    expect(built.lights).toEqual([{ position: [0, 2, 0], color: [1, 1, 1], attenuation: [0, 0, 1] }]);
    expect(built.shapes).toEqual([
      { entity: 42, name: 'ball', kind: 'sphere', position: [0, 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1], material: { diffuse: [0.5, 0.5, 0.5], specular: [0, 0, 0], ambient: [0.5, 0.5, 0.5], shininess: 1 } },
    ]);
    const custom: SceneDescription = {
      ...scene,
      entities: [...scene.entities, { name: 'tri', mesh: { name: 'triangle', positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], normals: [0, 0, 1, 0, 0, 1, 0, 0, 1], indices: [0, 1, 2] }, position: [0, 0, 0], material: { diffuse: [1, 1, 1] } }],
    };
    expect(() => rayCastSceneFromDescription(custom, 8, 8)).toThrow('"tri" (triangle)');
  });

  it('passes a material’s reflectance through, and leaves it out where the material has none', () => {
    // Cast to the wider material type: the description's material gains the field with issue 16.
    const mirrorMaterial = { diffuse: [0.2, 0.2, 0.25], reflectance: 0.35 } as { diffuse: Vec3 };
    const scene: SceneDescription = {
      camera: { position: [0, 2, 4], lookAt: [0, 0, 0] },
      entities: [
        { name: 'mirror', mesh: 'plane', position: [0, 0, 0], scale: [10, 1, 10], material: mirrorMaterial },
        { name: 'ball', mesh: 'sphere', position: [0, 1, 0], scale: 0.5, material: { diffuse: [0.5, 0.5, 0.5] } },
      ],
    };
    const built = rayCastSceneFromDescription(scene, 32, 24);
    expect(built.shapes[0]!.material!.reflectance).toBe(0.35);
    expect('reflectance' in built.shapes[1]!.material!).toBe(false);
    expect(count(rayCast(built).reflectedEntity, 1)).toBeGreaterThan(10);
  });
});

describe('rayCastSceneFromInputs', () => {
  const inputs: ShadingInputsReadback = {
    camera: [0, 0, 5],
    globalAmbient: [0.1, 0.1, 0.1],
    lights: [
      { position: [0, 3, 3], color: [1, 1, 1], attenuation: [0, 0, 1] },
      { position: [3, 0, 3], color: [1, 0, 0], attenuation: [0, 0, 1] },
    ],
    materials: { 5: MATTE },
    names: { 5: 'ball', 6: 'lamp' },
    emissive: { 6: [0.9, 0.8, 0.7] },
    clearColor: [0.01, 0.02, 0.03],
    emitterTransformations: {},
    transformations: { 5: { position: [0, 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
    droppedLights: 0,
    selections: { 5: [0] },
    drawnMeshes: { 5: 'sphere-4x6', 6: 'box-faces-010101' },
  };
  const lens = { lookAt: [0, 0, 0] as Vec3, fovYDegrees: 60, near: 0.05, far: 100 };

  it('places the lit entities, takes the camera position from the inputs, and lists emitters it cannot place', () => {
    const scene = rayCastSceneFromInputs(inputs, lens, 16, 16);
    expect(scene.camera.position).toEqual([0, 0, 5]);
    expect(scene.shapes.map((shape) => [shape.entity, shape.kind])).toEqual([[5, 'sphere']]);
    expect(scene.shapes[0]!.lights).toBeUndefined();
    expect(scene.omitted).toEqual([{ entity: 6, reason: expect.stringContaining('emitter') }]);
    const placed = rayCastSceneFromInputs(inputs, lens, 16, 16, { selected: true, emitters: { 6: { position: [0, 0, 2], rotation: [0, 0, 0, 1], scale: [0.5, 0.5, 0.5] } } });
    expect(placed.shapes.map((shape) => [shape.entity, shape.kind])).toEqual([[5, 'sphere'], [6, 'box']]);
    expect(placed.shapes[0]!.lights).toEqual([0]);
    expect(placed.omitted).toEqual([]);
    const image = rayCast(placed);
    expect(image.entity[8 * 16 + 8]).toBe(6);
  });

  it('refuses a custom mesh', () => {
    expect(() => rayCastSceneFromInputs({ ...inputs, drawnMeshes: { 5: 'custom:teapot' } }, lens, 4, 4)).toThrow('"custom:teapot"');
  });
});

describe('projectPoint and mirrorPoint', () => {
  it('projects points as pixelRay casts them, and mirrors them through any plane', () => {
    const camera = { position: [1, 2, 3] as Vec3, lookAt: [-2, 0.5, -4] as Vec3, fovYDegrees: 47, near: 0.05, far: 200 };
    const basis = cameraBasis(camera);
    for (const [x, y, t] of [[0, 0, 1], [13, 7, 4.5], [39, 29, 12]] as const) {
      const d = pixelRay(camera, basis, 40, 30, x, y);
      const projected = projectPoint(camera, 40, 30, [camera.position[0] + t * d[0], camera.position[1] + t * d[1], camera.position[2] + t * d[2]]);
      expect(projected.x).toBeCloseTo(x + 0.5, 10);
      expect(projected.y).toBeCloseTo(y + 0.5, 10);
    }
    expect(() => projectPoint(camera, 40, 30, [1, 2, 10])).toThrow('not in front of the camera');
    const mirrored = mirrorPoint([1, 5, 2], [0, 1, 0], [0, 2, 0]);
    expect(mirrored).toEqual([1, -3, 2]);
    const tilted = mirrorPoint([3, 0, 0], [0, 0, 0], [1, 1, 0]);
    expect(tilted[0]).toBeCloseTo(0, 12);
    expect(tilted[1]).toBeCloseTo(-3, 12);
  });
});

describe('rayCast with a mirror', () => {
  // A floor mirror 20 × 20 at y = 0 seen from above and in front; things stand on and above it.
  const WIDTH = 160;
  const HEIGHT = 120;
  const CAMERA = { position: [0, 1.5, 2] as Vec3, lookAt: [0, 0.3, -6] as Vec3, fovYDegrees: 60, near: 0.05, far: 200 };
  const LAMP_COLOUR: Vec3 = [1, 0.75, 0.45];
  const SHINY: ReferenceMaterial = { diffuse: [0.3, 0.5, 0.7], specular: [0.8, 0.8, 0.8], ambient: [0.3, 0.5, 0.7], shininess: 16 };

  function floor(reflectance: number | undefined, extra: Partial<RayCastShape> = {}): RayCastShape {
    const material: ReferenceMaterial = reflectance === undefined ? MATTE : { ...MATTE, reflectance };
    return { entity: 1, kind: 'plane', position: [0, 0, -5], rotation: IDENTITY, scale: [20, 1, 20], material, ...extra };
  }

  function mirrorScene(shapes: RayCastShape[], overrides: Partial<RayCastScene> = {}): RayCastScene {
    return sceneOf(shapes, { width: WIDTH, height: HEIGHT, camera: CAMERA, lights: [{ position: [1, 4, -2], color: [1, 0.9, 0.8], attenuation: [0, 0.05, 1] }], ...overrides });
  }

  /** The pixel a point projects into. */
  const pixelAt = (point: Vec3, camera = CAMERA): number => {
    const { x, y } = projectPoint(camera, WIDTH, HEIGHT, point);
    return Math.floor(y) * WIDTH + Math.floor(x);
  };

  /** Where the pixel's ray, from camera, meets the plane y = 0 (solved here, apart from the cast). */
  function floorPointOf(pixel: number, camera = CAMERA): { point: Vec3; direction: Vec3 } {
    const direction = pixelRay(camera, cameraBasis(camera), WIDTH, HEIGHT, pixel % WIDTH, Math.floor(pixel / WIDTH));
    const t = -camera.position[1] / direction[1];
    return { point: [camera.position[0] + t * direction[0], 0, camera.position[2] + t * direction[2]], direction };
  }

  const floorShade = (point: Vec3, scene: RayCastScene): Vec3 =>
    shade({ point, normal: [0, 1, 0], camera: scene.camera.position, material: MATTE, lights: scene.lights, globalAmbient: scene.globalAmbient });

  const expectRgb = (image: RayCastImage, pixel: number, expected: Vec3, tolerance = 1e-12): void => {
    for (let channel = 0; channel < 3; channel++) expect(Math.abs(image.rgb[pixel * 3 + channel]! - expected[channel]!)).toBeLessThan(tolerance);
  };

  const lamp: RayCastShape = { entity: 2, kind: 'sphere', position: [0, 1.2, -6], rotation: IDENTITY, scale: [0.5, 0.5, 0.5], emissive: LAMP_COLOUR };

  it('shows an emissive sphere above it at its mirror image, blended by r, and the clear colour where the reflection meets nothing', () => {
    const r = 0.3;
    const scene = mirrorScene([floor(r), lamp]);
    const image = rayCast(scene);
    const mirrored = pixelAt(mirrorPoint(lamp.position, [0, 0, 0], [0, 1, 0]));
    expect(image.entity[mirrored]).toBe(1);
    expect(image.mirror[mirrored]).toBe(1);
    expect(image.reflectedEntity[mirrored]).toBe(2);
    expect(image.reflectedFace[mirrored]).toBe(0);
    const lit = floorShade(floorPointOf(mirrored).point, scene);
    expectRgb(image, mirrored, [0, 1, 2].map((c) => (1 - r) * lit[c]! + r * LAMP_COLOUR[c]!) as unknown as Vec3);
    // The mirror's bottom-left corner reflects the sky behind the camera's view: the clear colour.
    const corner = 0;
    expect(image.mirror[corner]).toBe(1);
    expect(image.reflectedEntity[corner]).toBe(PROBE_BACKGROUND);
    expect(image.reflectedFace[corner]).toBe(RAY_CAST_FACE.none);
    const cornerLit = floorShade(floorPointOf(corner).point, scene);
    expectRgb(image, corner, [0, 1, 2].map((c) => (1 - r) * cornerLit[c]! + r * scene.clearColor[c]!) as unknown as Vec3);
    // The sphere itself is no mirror, and the mirror image lies below it, apart.
    const direct = pixelAt(lamp.position);
    expect([image.entity[direct], image.mirror[direct], image.reflectedEntity[direct]]).toEqual([2, 0, PROBE_BACKGROUND]);
    expect(Math.floor(direct / WIDTH) - Math.floor(mirrored / WIDTH)).toBeGreaterThan(20);
    // Every mirror pixel is the plane's; nothing else is.
    for (let pixel = 0; pixel < WIDTH * HEIGHT; pixel++) expect(image.mirror[pixel]).toBe(image.entity[pixel] === 1 ? 1 : 0);
  });

  it('with reflectance 0 is the image without reflectance, exactly', () => {
    const lit = sphere(3, [0.8, 0.6, -4], 0.6, { material: SHINY });
    const without = rayCast(mirrorScene([floor(undefined), lamp, lit]));
    const zero = rayCast(mirrorScene([floor(0), lamp, lit]));
    expect(imageDifferences(zero, without)).toEqual([]);
    expect(count(zero.mirror, 1)).toBe(0);
    expect(count(zero.reflectedEntity, PROBE_BACKGROUND)).toBe(WIDTH * HEIGHT);
    // ... which reflectance does change.
    expect(imageDifferences(rayCast(mirrorScene([floor(0.5), lamp, lit])), without, ['rgb']).length).toBeGreaterThan(0);
  });

  it('with reflectance 1 shows the reflection alone, a lit object shaded as seen from the mirror point', () => {
    const ball = sphere(3, [0.4, 0.7, -4], 0.6, { material: SHINY });
    const scene = mirrorScene([floor(1), ball]);
    const image = rayCast(scene);
    let checked = 0;
    let viewMatters = 0;
    for (let pixel = 0; pixel < WIDTH * HEIGHT; pixel += 7) {
      if (image.mirror[pixel] !== 1) continue;
      const { point: m, direction } = floorPointOf(pixel);
      const reflected: Vec3 = [direction[0], -direction[1], direction[2]];
      // |m + s·reflected − c|² = 0.36, the nearer root.
      const w = [m[0] - 0.4, m[1] - 0.7, m[2] + 4];
      const a = reflected[0] ** 2 + reflected[1] ** 2 + reflected[2] ** 2;
      const b = w[0]! * reflected[0] + w[1]! * reflected[1] + w[2]! * reflected[2];
      const c = w[0]! ** 2 + w[1]! ** 2 + w[2]! ** 2 - 0.36;
      const discriminant = b * b - a * c;
      if (!(discriminant >= 0 && b < 0)) {
        expect(image.reflectedEntity[pixel]).toBe(PROBE_BACKGROUND);
        expectRgb(image, pixel, scene.clearColor);
        continue;
      }
      const s = (-b - Math.sqrt(discriminant)) / a;
      const q: Vec3 = [m[0] + s * reflected[0], m[1] + s * reflected[1], m[2] + s * reflected[2]];
      const normal: Vec3 = [q[0] - 0.4, q[1] - 0.7, q[2] + 4];
      const input = { point: q, normal, material: SHINY, lights: scene.lights, globalAmbient: scene.globalAmbient };
      const fromMirror = shade({ ...input, camera: m }).map((v) => Math.min(Math.max(v, 0), 1)) as unknown as Vec3;
      const fromCamera = shade({ ...input, camera: CAMERA.position }).map((v) => Math.min(Math.max(v, 0), 1));
      if (Math.max(...fromCamera.map((v, k) => Math.abs(v - fromMirror[k]!))) > 1e-3) viewMatters++;
      expect(image.reflectedEntity[pixel]).toBe(3);
      expectRgb(image, pixel, fromMirror, 1e-9);
      checked++;
    }
    expect(checked).toBeGreaterThan(30);
    // The specular depends on where it is seen from: shading from the camera would be wrong here.
    expect(viewMatters).toBeGreaterThan(10);
  });

  it('seen from below or from within its plane, shows nothing of itself and changes nothing', () => {
    const ball = sphere(3, [0, 1.2, -6], 0.6, { material: SHINY });
    for (const position of [[0, -1, 2], [0, 0, 2]] as Vec3[]) {
      const camera = { ...CAMERA, position, lookAt: [0, 0.8, -6] as Vec3 };
      const withMirror = rayCast(mirrorScene([floor(0.7), ball], { camera }));
      const withoutMirror = rayCast(mirrorScene([ball], { camera }));
      expect(imageDifferences(withMirror, withoutMirror)).toEqual([]);
      expect(count(withMirror.entity, 1)).toBe(0);
      expect(count(withMirror.entity, 3)).toBeGreaterThan(100);
    }
  });

  it('bounces once: a mirror seen in a mirror shows its own lit colour, whichever way round', () => {
    // A wall mirror standing on the floor mirror, facing the camera: fromEuler(90, 0, 0) turns the
    // plane's +y to +z, its local z to −y, so it spans x from −3 to 3 and y from 0 to 2 at z = −7.
    const WALL: ReferenceMaterial = { ...SHINY, reflectance: 0.6 };
    const wall: RayCastShape = { entity: 8, kind: 'plane', position: [0, 1, -7], rotation: quatFromEulerDegrees([90, 0, 0]), scale: [6, 1, 2], material: WALL };
    const r = 0.5;
    const scene = mirrorScene([floor(r), wall]);
    const image = rayCast(scene);
    const clamp = (c: Vec3): Vec3 => c.map((v) => Math.min(Math.max(v, 0), 1)) as unknown as Vec3;
    const blend = (lit: Vec3, seen: Vec3, reflectance: number): Vec3 => [0, 1, 2].map((k) => (1 - reflectance) * lit[k]! + reflectance * seen[k]!) as unknown as Vec3;
    const basis = cameraBasis(CAMERA);
    let floorShowsWall = 0;
    let wallShowsFloor = 0;
    for (let pixel = 0; pixel < WIDTH * HEIGHT; pixel += 3) {
      const d = pixelRay(CAMERA, basis, WIDTH, HEIGHT, pixel % WIDTH, Math.floor(pixel / WIDTH));
      if (image.entity[pixel] === 1 && image.reflectedEntity[pixel] === 8) {
        const { point: m } = floorPointOf(pixel);
        const s = (-7 - m[2]) / d[2];
        const q: Vec3 = [m[0] + s * d[0], -s * d[1], -7];
        const seen = shade({ point: q, normal: [0, 0, 1], camera: m, material: WALL, lights: scene.lights, globalAmbient: scene.globalAmbient });
        expectRgb(image, pixel, blend(floorShade(m, scene), clamp(seen), r), 1e-9);
        floorShowsWall++;
      } else if (image.entity[pixel] === 8 && image.reflectedEntity[pixel] === 1) {
        const t = (-7 - CAMERA.position[2]) / d[2];
        const m: Vec3 = [t * d[0], CAMERA.position[1] + t * d[1], -7];
        const s = -m[1] / d[1];
        const q: Vec3 = [m[0] + s * d[0], 0, -7 - s * d[2]];
        const input = { normal: [0, 0, 1] as Vec3, camera: CAMERA.position, material: WALL, lights: scene.lights, globalAmbient: scene.globalAmbient };
        const seen = shade({ point: q, normal: [0, 1, 0], camera: m, material: MATTE, lights: scene.lights, globalAmbient: scene.globalAmbient });
        expectRgb(image, pixel, blend(shade({ ...input, point: m }), clamp(seen), 0.6), 1e-9);
        wallShowsFloor++;
      }
    }
    expect(floorShowsWall).toBeGreaterThan(100);
    expect(wallShowsFloor).toBeGreaterThan(100);
  });

  it('meets an object resting on it: the sphere and its reflection both reach the contact point', () => {
    // The sphere touches the mirror at P, which its own front just hides (P's tangent plane is the
    // mirror's); P lies inside both the sphere's image and its reflection's, so in P's column the
    // pixel below the sphere's lowest already shows the reflection, with no bare mirror between.
    const resting = sphere(3, [0, 1, -5], 1, { material: SHINY });
    const image = rayCast(mirrorScene([floor(0.5), resting]));
    const contact = projectPoint(CAMERA, WIDTH, HEIGHT, [0, 0, -5]);
    const x = Math.floor(contact.x);
    let lowest = 0;
    while (lowest < HEIGHT && image.entity[lowest * WIDTH + x] !== 3) lowest++;
    expect(Math.abs(lowest + 0.5 - contact.y)).toBeLessThan(1.5);
    const below = (lowest - 1) * WIDTH + x;
    expect(image.mirror[below]).toBe(1);
    expect(image.reflectedEntity[below]).toBe(3);
    // Away from P they part: a column 4 px aside has bare mirror between the two.
    let aside = 0;
    while (image.entity[aside * WIDTH + x + 4] !== 3) aside++;
    expect(image.reflectedEntity[(aside - 1) * WIDTH + x + 4]).toBe(PROBE_BACKGROUND);
  });

  it('ignores the part of an object below its plane: a box reaching far under it mirrors as its upper part alone', () => {
    // From −3 to 0.3 in y against from 0 to 0.3. Casting from the camera mirrored below the plane
    // without clipping there would find the lower part on the way up to the mirror point.
    const deep: RayCastShape = { entity: 4, kind: 'box', position: [0, -1.35, -1], rotation: quatFromEulerDegrees([0, 25, 0]), scale: [1, 3.3, 1], material: SHINY };
    const upper: RayCastShape = { ...deep, position: [0, 0.15, -1], scale: [1, 0.3, 1] };
    const withDeep = rayCast(mirrorScene([floor(0.6), deep, lamp]));
    const withUpper = rayCast(mirrorScene([floor(0.6), upper, lamp]));
    expect(count(withDeep.reflectedEntity, 4)).toBeGreaterThan(50);
    expect(imageDifferences(withDeep, withUpper, ['entity', 'face', 'mirror', 'reflectedEntity', 'reflectedFace'])).toEqual([]);
    let worst = 0;
    for (let k = 0; k < withDeep.rgb.length; k++) worst = Math.max(worst, Math.abs(withDeep.rgb[k]! - withUpper.rgb[k]!));
    expect(worst).toBeLessThan(1e-12);
  });

  it('casts reflected rays with or without bounds culling to the same image', () => {
    const shapes = [floor(0.5), lamp, sphere(3, [0.8, 0.6, -4], 0.6, { material: SHINY }), { ...floor(0.5), entity: 5, position: [0, 0.001, -30] as Vec3, scale: [0.5, 1, 0.5] as Vec3 }];
    const culled = rayCast(mirrorScene(shapes));
    const everywhere = rayCast(mirrorScene(shapes), { cull: false });
    expect(imageDifferences(culled, everywhere)).toEqual([]);
    expect(new Set(culled.reflectedEntity)).toEqual(new Set([PROBE_BACKGROUND, 2, 3]));
  });

  it('gives the same image translated by (1e7, 1e7, 1e7)', () => {
    const at = (p: Vec3, t: number): Vec3 => [p[0] + t, p[1] + t, p[2] + t];
    const sceneAt = (t: number): RayCastScene =>
      mirrorScene(
        [
          floor(0.4, { position: at([0, 0, -5], t) }),
          { ...lamp, position: at(lamp.position, t) },
          sphere(3, at([0.8, 0.6, -4], t), 0.6, { material: SHINY }),
          { entity: 4, kind: 'box', position: at([-1, 0.2, -3], t), rotation: quatFromEulerDegrees([0, 30, 0]), scale: [0.8, 1, 0.8], material: MATTE },
        ],
        {
          camera: { ...CAMERA, position: at(CAMERA.position, t), lookAt: at(CAMERA.lookAt, t) },
          lights: [{ position: at([1, 4, -2], t), color: [1, 0.9, 0.8], attenuation: [0, 0.05, 1] }],
        },
      );
    const base = rayCast(sceneAt(0));
    const moved = rayCast(sceneAt(1e7));
    expect(new Set(base.reflectedEntity)).toEqual(new Set([PROBE_BACKGROUND, 2, 3, 4]));
    let labelChanges = 0;
    let worst = 0;
    let worstInMirror = 0;
    for (let pixel = 0; pixel < WIDTH * HEIGHT; pixel++) {
      const labels = [base.entity, base.face, base.mirror, base.reflectedEntity, base.reflectedFace];
      const movedLabels = [moved.entity, moved.face, moved.mirror, moved.reflectedEntity, moved.reflectedFace];
      if (labels.some((values, k) => values[pixel] !== movedLabels[k]![pixel])) {
        labelChanges++;
        continue;
      }
      for (let channel = 0; channel < 3; channel++) {
        const error = Math.abs(moved.rgb[pixel * 3 + channel]! - base.rgb[pixel * 3 + channel]!);
        worst = Math.max(worst, error);
        if (base.mirror[pixel]) worstInMirror = Math.max(worstInMirror, error);
      }
    }
    // ulp(1e7) = 1.9e-9: each position is that far off against the camera, a few 1e-10 of the
    // distances here, which shininess 16 amplifies. Measured: no label changes; rgb within 5.8e-9
    // (the shiny sphere seen directly, a channel of 0.13), 1.0e-9 on the mirror.
    expect(worst).toBeLessThan(2e-8);
    expect(worstInMirror).toBeLessThan(5e-9);
    expect(labelChanges).toBeLessThanOrEqual(2);
  });

  it('clips the reflection by its unfolded depth, as the mirrored pass with the camera’s projection does', () => {
    // Unfolded, the pixel's ray goes straight on into the mirrored world: the reflection of the
    // lamp shows where that ray meets the mirrored lamp at a view depth within [near, far]. Far
    // 8 cuts the mirrored lamp's image in two (82 pixels kept, 44 clipped) and keeps all of the
    // lamp, which is nearer.
    const far = 8;
    const camera = { ...CAMERA, far };
    const image = rayCast(mirrorScene([floor(0.5), lamp], { camera }));
    const centre = mirrorPoint(lamp.position, [0, 0, 0], [0, 1, 0]);
    let shown = 0;
    let clipped = 0;
    for (let pixel = 0; pixel < WIDTH * HEIGHT; pixel++) {
      if (!image.mirror[pixel]) continue;
      const d = pixelRay(camera, cameraBasis(camera), WIDTH, HEIGHT, pixel % WIDTH, Math.floor(pixel / WIDTH));
      const w = [camera.position[0] - centre[0], camera.position[1] - centre[1], camera.position[2] - centre[2]];
      const a = d[0] ** 2 + d[1] ** 2 + d[2] ** 2;
      const b = w[0]! * d[0] + w[1]! * d[1] + w[2]! * d[2];
      const discriminant = b * b - a * (w[0]! ** 2 + w[1]! ** 2 + w[2]! ** 2 - 0.25);
      const depth = discriminant >= 0 ? (-b - Math.sqrt(discriminant)) / a : Infinity;
      // A pixel whose depth lies within rounding of far could go either way.
      if (Math.abs(depth - far) < 1e-9) continue;
      const expected = depth <= far ? 2 : PROBE_BACKGROUND;
      expect(image.reflectedEntity[pixel]).toBe(expected);
      if (expected === 2) shown++;
      else if (Number.isFinite(depth)) clipped++;
    }
    expect(shown).toBeGreaterThan(20);
    expect(clipped).toBeGreaterThan(20);
    // The lamp itself, nearer, is whole on screen.
    expect(count(image.entity, 2)).toBe(count(rayCast(mirrorScene([floor(0.5), lamp])).entity, 2));
  });

  it('puts the reflection of a small sphere where its mirrored centre projects, to a quarter pixel', () => {
    // A small sphere, 0.2 seen at about 6 (4 px across, 51 px): perspective moves a sphere's
    // image centroid off its projected centre by about (r/d)² times its distance from the image
    // centre, a few hundredths of a pixel here; at 0.6 it is 0.54 px off (measured), at 1, 0.88 px.
    const small: RayCastShape = { entity: 7, kind: 'sphere', position: [0.6, 0.6, -3], rotation: IDENTITY, scale: [0.2, 0.2, 0.2], emissive: LAMP_COLOUR };
    const image = rayCast(mirrorScene([floor(0.8), small]));
    const centroid = reflectedCentroid(image, 7);
    const expected = projectPoint(CAMERA, WIDTH, HEIGHT, mirrorPoint(small.position, [0, 0, 0], [0, 1, 0]));
    expect(centroid.count).toBeGreaterThan(40);
    expect(Math.hypot(centroid.x - expected.x, centroid.y - expected.y)).toBeLessThan(0.25);
    // Not where the sphere itself is, nor where nothing is reflected.
    const direct = projectPoint(CAMERA, WIDTH, HEIGHT, small.position);
    expect(Math.hypot(centroid.x - direct.x, centroid.y - direct.y)).toBeGreaterThan(10);
    expect(reflectedCentroid(image, 99)).toEqual({ x: Number.NaN, y: Number.NaN, count: 0 });
  });

  it('refuses a reflective shape that is not a plane, naming it, and a reflectance outside 0 to 1', () => {
    const box: RayCastShape = { entity: 5, name: 'crate', kind: 'box', position: [0, 0.5, -4], rotation: IDENTITY, scale: [1, 1, 1], material: { ...MATTE, reflectance: 0.5 } };
    expect(() => rayCast(mirrorScene([floor(0.5), box]))).toThrow('entity 5 ("crate"): reflectance 0.5 on a box; only planes mirror');
    expect(() => rayCast(mirrorScene([sphere(6, [0, 1, -4], 0.5, { material: { ...MATTE, reflectance: 1 } })]))).toThrow('entity 6: reflectance 1 on a sphere');
    expect(() => rayCast(mirrorScene([floor(1.5)]))).toThrow('reflectance 1.5; expected 0 to 1');
    expect(() => rayCast(mirrorScene([floor(Number.NaN)]))).toThrow('expected 0 to 1');
  });
});

describe('mazeRayCastScene', () => {
  // Three blocks across and two down (CHUNK_TILES = 4): walls, a lamp, pellets, power orbs, the
  // player and a ghost, every kind of tile mazeScene lays.
  const LEVEL_TEXT = ['#########', '#o.....o#', '#.##L##.#', '#...P...#', '#.##G##.#', '#########'].join('\n');
  const level = parseLevel(LEVEL_TEXT, 'levels/ray-cast.txt');
  const WIDTH = 160;
  const HEIGHT = 120;
  // Straight down but for a hair (a lookAt camera has no right axis exactly down): north up.
  const topDown = (origin: { x: number; z: number }) => ({ position: [origin.x, 14, origin.z + 1e-3] as Vec3, lookAt: [origin.x, 0, origin.z] as Vec3, fovYDegrees: 50, near: 0.05, far: 100 });
  const idsOf = (scene: SceneDescription): Map<string, number> => new Map(scene.entities.map((entity, index) => [entity.name, 1000 + 3 * index]));

  function castAt(origin: { x: number; z: number }) {
    const grid = createMazeGrid(level, origin);
    const description = mazeScene(level, grid);
    const ids = idsOf(description);
    const scene = mazeRayCastScene(description, grid, WIDTH, HEIGHT, { entityIds: ids });
    scene.camera = topDown(origin);
    return { grid, description, ids, scene, image: rayCast(scene) };
  }

  const origin = castAt({ x: 0, z: 0 });

  it('casts every wall tile as a box top at WALL_HEIGHT and every open tile as floor at 0, with its chunk’s id', () => {
    const { grid, ids, scene, image } = origin;
    const basis = cameraBasis(scene.camera);
    for (let row = 0; row < grid.height; row++) {
      for (let column = 0; column < grid.width; column++) {
        const open = isOpen(grid, column, row);
        // Off the centre toward a corner, clear of what stands on the tile (a ghost is 0.34 round).
        const point: Vec3 = [tileCentreX(grid, column) + 0.35, open ? 0 : WALL_HEIGHT, tileCentreZ(grid, row) + 0.35];
        const { x, y } = projectPoint(scene.camera, WIDTH, HEIGHT, point);
        const pixel = Math.floor(y) * WIDTH + Math.floor(x);
        const block = `${Math.floor(column / CHUNK_TILES)}-${Math.floor(row / CHUNK_TILES)}`;
        const where = `tile (${column}, ${row})`;
        expect(image.entity[pixel], where).toBe(ids.get(open ? `maze-floor-${block}` : `maze-walls-${block}`));
        expect(image.face[pixel], where).toBe(open ? 0 : RAY_CAST_FACE.posY);
        const d = pixelRay(scene.camera, basis, WIDTH, HEIGHT, Math.floor(x), Math.floor(y));
        const hitY = scene.camera.position[1] + image.depth[pixel]! * d[1];
        expect(Math.abs(hitY - (open ? 0 : WALL_HEIGHT)), where).toBeLessThan(1e-12);
      }
    }
    // North is up: the first grid row is at the top of the image.
    expect(projectPoint(scene.camera, WIDTH, HEIGHT, [0, 0, tileCentreZ(grid, 0)]).y).toBeGreaterThan(HEIGHT / 2);
  });

  it('keeps the chunks’ materials, lists the pellets apart, and casts the rest as the description says', () => {
    const { description, ids, scene, image } = origin;
    const wallShapes = scene.shapes.filter((shape) => shape.kind === 'box');
    expect(wallShapes.length).toBe(level.tiles.filter((tile) => tile === 'wall' || tile === 'lamp').length);
    expect(scene.shapes.filter((shape) => shape.name?.startsWith('maze-floor')).length).toBe(level.tiles.filter((tile) => tile !== 'wall' && tile !== 'lamp').length);
    expect(wallShapes[0]!.material).toEqual({ ...WALL_MATERIAL, ambient: WALL_MATERIAL.diffuse });
    const pellets = description.entities.filter((entity) => typeof entity.mesh === 'object' && entity.mesh.name === 'pellet');
    expect(pellets.length).toBe(level.pelletCount);
    expect([...scene.pelletEntities].sort()).toEqual(pellets.map((entity) => ids.get(entity.name)!).sort());
    const pellet = scene.shapes.find((shape) => shape.entity === ids.get(pellets[0]!.name))!;
    expect([pellet.kind, pellet.scale]).toEqual(['sphere', [0.09, 0.09, 0.09]]);
    // The power orbs are built-in spheres, the same on the GPU: not pellets.
    const power = description.entities.find((entity) => entity.emissive && entity.name.startsWith('pickup-'))!;
    expect(scene.pelletEntities.has(ids.get(power.name)!)).toBe(false);
    for (const id of [...scene.pelletEntities, ids.get(power.name)!, ids.get('player')!, ids.get('ghost-1')!]) expect(count(image.entity, id)).toBeGreaterThan(0);
    // The player's light and the lamp's; the ghost's starts disabled.
    expect(scene.lights.length).toBe(2);
  });

  it('passes a floor’s reflectance to its tiles, which then mirror the maze', () => {
    const grid = createMazeGrid(level);
    const description = mazeScene(level, grid);
    const shiny = { ...description, entities: description.entities.map((entity) => (entity.name.startsWith('maze-floor') ? { ...entity, material: { ...entity.material!, reflectance: 0.3 } as EntityDescription['material'] } : entity)) };
    const scene = mazeRayCastScene(shiny, grid, WIDTH, HEIGHT);
    expect(scene.shapes.filter((shape) => shape.material?.reflectance === 0.3).length).toBe(level.tiles.filter((tile) => tile !== 'wall' && tile !== 'lamp').length);
    // From the follow camera, low enough to see walls in the floor.
    const image = rayCast({ ...scene, camera: { ...scene.camera, position: [0, 2, 3.5], lookAt: [0, 0, -1] } });
    const wallIds = new Set(scene.shapes.filter((shape) => shape.kind === 'box').map((shape) => shape.entity));
    expect(Array.from(image.reflectedEntity).filter((id) => wallIds.has(id)).length).toBeGreaterThan(100);
  });

  it('gives the same image with the maze laid at (5e5, −2.5e5)', () => {
    const far = castAt({ x: 5e5, z: -2.5e5 });
    expect(imageDifferences(far.image, origin.image, ['entity', 'face', 'kind', 'mirror'])).toEqual([]);
    let worst = 0;
    for (let k = 0; k < origin.image.rgb.length; k++) worst = Math.max(worst, Math.abs(far.image.rgb[k]! - origin.image.rgb[k]!));
    // Only the lamp's position rounds there (wall + 0.58 · (open − wall), ulp 6e-11).
    expect(worst).toBeLessThan(1e-9);
  });

  it('builds a bundled level as the game shows it, from its follow camera', () => {
    const bundled = parseLevel(readFileSync(new URL('../../public/levels/level1.txt', import.meta.url), 'utf8'), 'levels/level1.txt');
    const grid = createMazeGrid(bundled);
    const description = mazeScene(bundled, grid);
    const scene = mazeRayCastScene(description, grid, 64, 48);
    expect(scene.shapes.length).toBe(bundled.width * bundled.height + description.entities.filter((entity) => !/^maze-/.test(entity.name) && entity.mesh !== undefined).length);
    const image = rayCast(scene);
    const chunkIds = new Set(description.entities.flatMap((entity, index) => (/^maze-/.test(entity.name) ? [index] : [])));
    expect(Array.from(image.entity).filter((id) => chunkIds.has(id)).length).toBeGreaterThan(64 * 48 * 0.5);
    expect(Array.from(image.entity).some((id) => scene.pelletEntities.has(id))).toBe(true);
    for (const value of image.rgb) expect(Number.isFinite(value)).toBe(true);
  });

  it('refuses a grid the description was not built from, and a description that is no maze', () => {
    const description = mazeScene(level);
    const shifted = createMazeGrid(level, { x: 2, z: 0 });
    expect(() => mazeRayCastScene(description, shifted, 8, 8)).toThrow('"maze-walls-0-0" is at (-2.5, 0, -1) where this grid puts its block at (-0.5, 0, -1)');
    const other = createMazeGrid(parseLevel(['#####', '#P.G#', '#####'].join('\n'), 'levels/other.txt'));
    expect(() => mazeRayCastScene(description, other, 8, 8)).toThrow('was the description built from it?');
    expect(() => mazeRayCastScene(roomScene(), createMazeGrid(level), 8, 8)).toThrow('no maze-walls');
  });
});
