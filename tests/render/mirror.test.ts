// Planar reflections' geometry (render/mirror.ts, geometry.ts planeOf): which meshes are flat, the
// plane an object lies in, and the view mirrored in it, checked against mirroring the points
// themselves in float64.

import { mat4, quat } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { boxGeometry, planeGeometry, planeOf, sphereGeometry, type Geometry } from '../../src/render/geometry';
import { mirrorView, planeDistance, samePlane, worldPlaneOf, type MirrorPass } from '../../src/render/mirror';
import type { FrameInputs, FrameView } from '../../src/render/frameInputs';

const geometry = (positions: number[], normals: number[], indices = [0, 1, 2, 0, 2, 3]): Geometry => ({
  name: 'test', positions: new Float32Array(positions), normals: new Float32Array(normals), indices: new Uint16Array(indices),
});

describe('planeOf: which meshes can mirror', () => {
  it('finds the plane of the built-in plane and of a flat custom mesh, tilted and off its origin', () => {
    expect(planeOf(planeGeometry())).toEqual({ normal: [0, 1, 0], offset: 0 });
    // A square in the plane x + y = 2 (normal (1, 1, 0)/√2), its normals given unit length.
    const s = Math.SQRT1_2;
    const tilted = planeOf(geometry([2, 0, 0, 0, 2, 0, 0, 2, 1, 2, 0, 1], [s, s, 0, s, s, 0, s, s, 0, s, s, 0]));
    expect(tilted!.normal.map((v) => Number(v.toFixed(6)))).toEqual([0.707107, 0.707107, 0]);
    expect(tilted!.offset).toBeCloseTo(Math.SQRT2, 5);
  });

  it('refuses what is not one flat surface: boxes, spheres, a bent quad, mixed normals, no triangles', () => {
    expect(planeOf(boxGeometry())).toBeNull();
    expect(planeOf(sphereGeometry(8, 12))).toBeNull();
    const up = [0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0];
    expect(planeOf(geometry([0, 0, 0, 1, 0, 0, 1, 0.01, 1, 0, 0, 1], up))).toBeNull();
    expect(planeOf(geometry([0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1], [0, 1, 0, 0, 1, 0, 0, 1, 0, 0, -1, 0]))).toBeNull();
    expect(planeOf(geometry([0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1], [0, 2, 0, 0, 2, 0, 0, 2, 0, 0, 2, 0]))).toBeNull();
    expect(planeOf(geometry([0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1], up, []))).toBeNull();
  });
});

/** A frame with one object: a unit plane mesh moved by `model` (float64), its normal matrix `normal`. */
function frameWith(model: Float64Array, normal: Float32Array): FrameInputs {
  return {
    meshes: { planes: [planeOf(planeGeometry())] },
    components: { MeshRef: { mesh: [0] }, TransformationMatrix: { model: [model], normal: [normal] } },
  } as unknown as FrameInputs;
}

describe('worldPlaneOf: the plane an object lies in', () => {
  it('moves, turns and scales the mesh plane with the object, in float64 at 1e7 from the origin', () => {
    const rotation = quat.fromEuler(quat.create(), 30, 0, 20);
    const model = new Float64Array(16);
    mat4.fromRotationTranslationScale(model as unknown as mat4, rotation, [1e7, 1e7 + 0.25, -1e7], [3, 1, 5]);
    const normal = new Float32Array(9);
    // The inverse transpose of rotation · scale: rotation · scale⁻¹.
    const r = mat4.fromQuat(mat4.create(), rotation);
    for (let column = 0; column < 3; column++) for (let row = 0; row < 3; row++) normal[column * 3 + row] = r[column * 4 + row]! / [3, 1, 5][column]!;
    const plane = new Float64Array(4);
    expect(worldPlaneOf(frameWith(model, normal), 0, plane)).toBe(true);
    const expectedNormal = [r[4]!, r[5]!, r[6]!];
    for (let k = 0; k < 3; k++) expect(plane[k]).toBeCloseTo(expectedNormal[k]!, 6);
    // Every corner of the scaled, turned square lies in the plane.
    for (const [x, z] of [[-0.5, -0.5], [0.5, 0.5], [0.5, -0.5]] as const) {
      const p = [0, 1, 2].map((k) => model[k]! * x + model[8 + k]! * z + model[12 + k]!);
      expect(Math.abs(planeDistance(plane, p[0]!, p[1]!, p[2]!))).toBeLessThan(1e-6);
    }
  });

  it('tells the same plane within a millionth, and a plane a thousandth off from it', () => {
    const a = new Float64Array([0, 1, 0, 2]);
    expect(samePlane(a, new Float64Array([0, 1, 0, 2 + 1e-7]))).toBe(true);
    expect(samePlane(a, new Float64Array([0, 1, 0, 2.001]))).toBe(false);
    expect(samePlane(a, new Float64Array([0.001, Math.sqrt(1 - 1e-6), 0, 2]))).toBe(false);
  });
});

/** A view as the camera system makes it: rotation alone, a perspective, their product, the camera. */
function viewFrom(camera: [number, number, number], target: [number, number, number]): FrameView {
  const view = mat4.lookAt(new Float64Array(16) as unknown as mat4, [0, 0, 0], [target[0] - camera[0], target[1] - camera[1], target[2] - camera[2]], [0, 1, 0]);
  const projection = mat4.perspective(new Float64Array(16) as unknown as mat4, 1, 4 / 3, 0.05, 100);
  const viewProjection = mat4.multiply(new Float64Array(16) as unknown as mat4, projection, view);
  return { view, projection, viewProjection, cameraPosition: new Float64Array(camera) as unknown as FrameView['cameraPosition'], near: 0.05, far: 100 };
}

function passFor(plane: number[]): MirrorPass {
  const m = () => new Float64Array(16) as unknown as mat4;
  return { plane: new Float64Array(plane), view: { view: m(), projection: m(), viewProjection: m(), cameraPosition: new Float64Array(3), near: 0, far: 0 }, clipPlane: new Float32Array(4) } as unknown as MirrorPass;
}

const transform = (matrix: ArrayLike<number>, p: number[]): number[] =>
  [0, 1, 2, 3].map((row) => matrix[row]! * p[0]! + matrix[4 + row]! * p[1]! + matrix[8 + row]! * p[2]! + matrix[12 + row]!);

describe('mirrorView: the scene seen in the mirror', () => {
  for (const [label, plane] of [['the floor y = 0.5', [0, 1, 0, 0.5]], ['a tilted plane', [0.6, 0.8, 0, -0.3]]] as const) {
    it(`${label}: a point drawn relative to the mirrored camera lands where its mirror image does in the real view`, () => {
      const camera: [number, number, number] = [1, 3, 2];
      const from = viewFrom(camera, [0, 0.4, -1]);
      const pass = passFor([...plane]);
      expect(mirrorView(from, pass)).toBe(true);
      const [nx, ny, nz, h] = plane;
      const mirror = (p: number[]): number[] => {
        const d = nx * p[0]! + ny * p[1]! + nz * p[2]! - h;
        return [p[0]! - 2 * d * nx, p[1]! - 2 * d * ny, p[2]! - 2 * d * nz];
      };
      const c2 = Array.from(pass.view.cameraPosition);
      mirror(camera).forEach((value, k) => expect(c2[k]).toBeCloseTo(value, 12));
      for (const p of [[0.3, 1.2, -0.5], [-2, 0.6, -3], [1.5, 4, 0.2]]) {
        const drawn = transform(pass.view.viewProjection, [p[0]! - c2[0]!, p[1]! - c2[1]!, p[2]! - c2[2]!]);
        const m = mirror(p);
        const real = transform(from.viewProjection, [m[0]! - camera[0], m[1]! - camera[1], m[2]! - camera[2]]);
        drawn.forEach((value, k) => expect(value).toBeCloseTo(real[k]!, 10));
        // The cut: the clip plane's distance in the mirrored camera's frame is the point's from the plane.
        const side = pass.clipPlane[0]! * (p[0]! - c2[0]!) + pass.clipPlane[1]! * (p[1]! - c2[1]!) + pass.clipPlane[2]! * (p[2]! - c2[2]!) + pass.clipPlane[3]!;
        expect(side).toBeCloseTo(nx * p[0]! + ny * p[1]! + nz * p[2]! - h, 5);
      }
      // The mirror turns the view over: its determinant changes sign.
      expect(Math.sign(mat4.determinant(pass.view.viewProjection))).toBe(-Math.sign(mat4.determinant(from.viewProjection)));
    });
  }

  it('draws no mirror for a camera in the plane or behind it, and nothing non-finite', () => {
    for (const y of [0.5, 0.5 - 1e-12, -4]) {
      const pass = passFor([0, 1, 0, 0.5]);
      expect(mirrorView(viewFrom([1, y, 2], [0, 0.4, -1]), pass), `camera at y = ${y}`).toBe(false);
    }
    // Just above it (grazing): a mirror, and every number finite.
    const pass = passFor([0, 1, 0, 0.5]);
    expect(mirrorView(viewFrom([1, 0.5 + 1e-9, 2], [0, 0.5, -1]), pass)).toBe(true);
    expect(Array.from(pass.view.viewProjection).every(Number.isFinite)).toBe(true);
    expect(Array.from(pass.clipPlane).every(Number.isFinite)).toBe(true);
  });
});
