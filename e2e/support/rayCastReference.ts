// A second float64 reference for a rendered frame that shares none of the GPU's path: a ray cast
// through every pixel centre against the exact shapes of the built-in meshes, with the camera's
// projection built from the camera's own description, shaded with shade() from lighting/model.ts.
//
// The other reference (errorMeasure.ts, referenceComparison.ts) shades the very point the GPU
// rasterised, so what rasterisation gets wrong (interpolation drift, tessellation facets, depth and
// clipping errors, a camera or transform off at a large translation) is invisible to it; here the
// pixel's surface, point and normal come from geometry alone. Pure functions with no Playwright or
// DOM import: the browser tests and the vitest tests both load this file.
//
// Conventions (those of render/geometry.ts and ecs/entities.ts):
// - 'box' (and every 'box-faces-…' subset: a camera sees no other face) is the unit cube, side 1,
//   centred; 'sphere-RxS' of any tessellation is the exact sphere of radius 1; 'plane' is the unit
//   square in the xz plane, facing +y, one-sided.
// - p_world = position + rotate(q, scale ⊙ p_local), q a gl-matrix quaternion [x, y, z, w];
//   n_world = rotate(q, n_local / scale), the inverse transpose (shade() normalises it).
// - Back faces are culled: only a front-facing hit counts, and it counts only if its view depth
//   (the distance along the camera's forward axis) lies in [near, far], as clipping decides.
// - Everything is computed relative to the camera, in float64: each shape's and light's position
//   has the camera subtracted once, so a scene translated by 1e9 casts and shades the same image.
// - Mirrors (material.reflectance r > 0, planes only): one bounce, as the GPU's mirrored pass draws
//   it. The view ray reflects about the plane's normal at its hit M and is cast on against every
//   other shape; the reflected hit Q counts if the unfolded path's depth t_M + s lies in [near,
//   far] (the mirrored pass keeps the camera's projection) and Q is on the plane's front side (the
//   pass clips what lies below). Q is shaded as seen from M; the pixel is blendReflection(I_M, I_Q, r).

import { quat } from 'gl-matrix';
import { blendReflection, safeNormalize, shade, toDisplayByte, type ReferenceLight, type ReferenceMaterial, type Vec3 } from '../../src/lighting/model';
import { SCENE_LIGHT_LIMIT } from '../../src/lighting/limits';
import { PROBE_BACKGROUND, PROBE_KIND } from '../../src/testing/probeLabels';
import type { PixelReadback, ShadingInputsReadback, SurfaceProbeReadback } from '../../src/testing/instruments';
import type { CameraDescription, EntityDescription, SceneDescription } from '../../src/scene/description';
import type { ErrorStats } from './errorMeasure';

/** A gl-matrix quaternion: x, y, z, w. */
export type Quat = readonly [number, number, number, number];

/** The camera as described, not as the renderer's matrices hold it. */
export interface RayCastCamera {
  position: Vec3;
  lookAt: Vec3;
  fovYDegrees: number;
  near: number;
  far: number;
}

export type RayCastShapeKind = 'box' | 'sphere' | 'plane';

export interface RayCastShape {
  /** The entity id written to the image where this shape is hit (the world's id, to compare with the GPU's). */
  entity: number;
  /** For messages only. */
  name?: string;
  kind: RayCastShapeKind;
  position: Vec3;
  /** Normalised here: a quaternion read back as float32 is a rotation only to about 1e-7. */
  rotation: Quat;
  /** Per axis, every one > 0. */
  scale: Vec3;
  /**
   * Drawn lit with this material; give exactly one of material and emissive. A reflectance > 0
   * makes the shape a mirror, which only a 'plane' may be.
   */
  material?: ReferenceMaterial;
  /** Drawn unlit in this colour (a light's body). */
  emissive?: Vec3;
  /** Indices into the scene's lights that shade this shape (the renderer's selection); default all. */
  lights?: readonly number[];
}

export interface RayCastScene {
  camera: RayCastCamera;
  width: number;
  height: number;
  globalAmbient: Vec3;
  clearColor: Vec3;
  lights: ReferenceLight[];
  shapes: RayCastShape[];
  /** Entities the world draws that the scene could not include, with why (see rayCastSceneFromInputs). */
  omitted?: { entity: number; reason: string }[];
}

/** Box faces in render/geometry.ts's BOX_FACES order; a sphere's or plane's one face is 0. */
export const RAY_CAST_FACE = { posX: 0, negX: 1, posY: 2, negY: 3, posZ: 4, negZ: 5, none: -1 } as const;

export interface RayCastImage {
  width: number;
  height: number;
  /** Unclamped float64 colour, three per pixel, bottom row first like the readbacks. */
  rgb: Float64Array;
  /** The entity hit per pixel, PROBE_BACKGROUND (−1) where nothing is. */
  entity: Int32Array;
  /** The PROBE_KIND per pixel. */
  kind: Uint8Array;
  /** The face hit (RAY_CAST_FACE), −1 where nothing is. */
  face: Int8Array;
  /** The hit's view depth (distance along the camera's forward axis), NaN where nothing is. */
  depth: Float64Array;
  /** 1 where the pixel shows a mirror (a plane of reflectance > 0), else 0. */
  mirror: Uint8Array;
  /** The entity the mirror shows at the pixel, PROBE_BACKGROUND where it shows none or the pixel is no mirror. */
  reflectedEntity: Int32Array;
  /** The face of that entity (RAY_CAST_FACE), −1 where there is none. */
  reflectedFace: Int8Array;
  /** The scene's clear colour, to tell a frame's background from a surface. */
  clearColor: Vec3;
}

// ——— Small float64 vector helpers (plain arrays, no gl-matrix: nothing here is float32). ———

function sub(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** v rotated by the unit quaternion q: v + 2w(u × v) + 2u × (u × v), u = (x, y, z). */
function rotate(q: Quat, v: Vec3): Vec3 {
  const u: Vec3 = [q[0], q[1], q[2]];
  const w = q[3];
  const uv = cross(u, v);
  const uuv = cross(u, uv);
  return [v[0] + 2 * (w * uv[0] + uuv[0]), v[1] + 2 * (w * uv[1] + uuv[1]), v[2] + 2 * (w * uv[2] + uuv[2])];
}

function normalizeQuat(q: Quat, where: string): Quat {
  const length = Math.hypot(q[0], q[1], q[2], q[3]);
  if (!(length > 0) || !Number.isFinite(length)) throw new Error(`${where}: rotation ${JSON.stringify(q)} is not a rotation`);
  return [q[0] / length, q[1] / length, q[2] / length, q[3] / length];
}

/** Euler degrees to the quaternion setTransformation stores: gl-matrix's fromEuler, here in float64. */
export function quatFromEulerDegrees(rotation: Vec3): Quat {
  const out: [number, number, number, number] = [0, 0, 0, 1];
  quat.fromEuler(out, rotation[0], rotation[1], rotation[2]);
  return out;
}

export interface CameraBasis {
  forward: Vec3;
  right: Vec3;
  up: Vec3;
}

/** A standard lookAt's basis with world up (0, 1, 0): forward, right = forward × up, up = right × forward. */
export function cameraBasis(camera: RayCastCamera): CameraBasis {
  const forward = safeNormalize(sub(camera.lookAt, camera.position));
  const right = safeNormalize(cross(forward, [0, 1, 0]));
  if (!(Math.abs(forward[0]) + Math.abs(forward[1]) + Math.abs(forward[2]) > 0)) throw new Error('ray cast: camera lookAt equals its position');
  if (!(Math.abs(right[0]) + Math.abs(right[1]) + Math.abs(right[2]) > 0)) {
    throw new Error('ray cast: camera looks straight up or down; a lookAt with world up (0, 1, 0) has no right axis there');
  }
  return { forward, right, up: cross(right, forward) };
}

/**
 * The view ray through pixel (x, y), y from the bottom, in world axes and scaled so its forward
 * component is 1: the ray's parameter t at a point is that point's view depth.
 */
export function pixelRay(camera: RayCastCamera, basis: CameraBasis, width: number, height: number, x: number, y: number): Vec3 {
  const tanHalf = Math.tan((camera.fovYDegrees * Math.PI) / 360);
  const cx = ((2 * (x + 0.5)) / width - 1) * tanHalf * (width / height);
  const cy = ((2 * (y + 0.5)) / height - 1) * tanHalf;
  const { forward, right, up } = basis;
  return [
    right[0] * cx + up[0] * cy + forward[0],
    right[1] * cx + up[1] * cy + forward[1],
    right[2] * cx + up[2] * cy + forward[2],
  ];
}

/**
 * Where `point` (world) lands in the image: pixelRay inverted, in pixels from the left and from the
 * bottom, pixel (x, y)'s centre at (x + 0.5, y + 0.5). A point at or behind the camera plane is refused.
 */
export function projectPoint(camera: RayCastCamera, width: number, height: number, point: Vec3): { x: number; y: number } {
  const { forward, right, up } = cameraBasis(camera);
  const offset = sub(point, camera.position);
  const along = (axis: Vec3): number => offset[0] * axis[0] + offset[1] * axis[1] + offset[2] * axis[2];
  const depth = along(forward);
  if (!(depth > 0)) throw new Error(`projectPoint: ${JSON.stringify(point)} lies at view depth ${depth}, not in front of the camera`);
  const tanHalf = Math.tan((camera.fovYDegrees * Math.PI) / 360);
  return {
    x: ((along(right) / depth / (tanHalf * (width / height)) + 1) * width) / 2,
    y: ((along(up) / depth / tanHalf + 1) * height) / 2,
  };
}

/** `point` mirrored through the plane through `planePoint` with normal `planeNormal` (any length > 0). */
export function mirrorPoint(point: Vec3, planePoint: Vec3, planeNormal: Vec3): Vec3 {
  const n = safeNormalize(planeNormal);
  if (!(Math.abs(n[0]) + Math.abs(n[1]) + Math.abs(n[2]) > 0)) throw new Error('mirrorPoint: the plane normal has no direction');
  const offset = sub(point, planePoint);
  const twice = 2 * (offset[0] * n[0] + offset[1] * n[1] + offset[2] * n[2]);
  return [point[0] - twice * n[0], point[1] - twice * n[1], point[2] - twice * n[2]];
}

/**
 * The mean position (pixel centres, x + 0.5 and y + 0.5, as projectPoint gives them) of the
 * pixels whose mirror shows `entity`, and how many there are; NaN for x and y when none does.
 */
export function reflectedCentroid(image: Pick<RayCastImage, 'width' | 'height' | 'reflectedEntity'>, entity: number): { x: number; y: number; count: number } {
  let sumX = 0;
  let sumY = 0;
  let count = 0;
  for (let y = 0; y < image.height; y++) {
    for (let x = 0; x < image.width; x++) {
      if (image.reflectedEntity[y * image.width + x] !== entity) continue;
      sumX += x + 0.5;
      sumY += y + 0.5;
      count++;
    }
  }
  return count === 0 ? { x: Number.NaN, y: Number.NaN, count } : { x: sumX / count, y: sumY / count, count };
}

/** A shape ready to intersect: the camera in its own unit frame, and the maps into and out of it. */
interface PreparedShape {
  shape: RayCastShape;
  rotation: Quat;
  inverseRotation: Quat;
  /** The camera's position in the shape's unit frame (local coordinates). */
  origin: Vec3;
  /** The shape's position relative to the camera, and its bounding sphere's radius (to skip reflected rays that miss it). */
  centre: Vec3;
  radius: number;
  lights: ReferenceLight[];
  /** The material's reflectance, 0 for none and for emitters. */
  reflectance: number;
  /** For a mirror: its unit world normal, about which view rays reflect. */
  mirrorNormal?: Vec3;
}

function prepare(scene: RayCastScene, shape: RayCastShape, cameraLights: ReferenceLight[]): PreparedShape {
  const where = `ray cast: entity ${shape.entity}${shape.name ? ` ("${shape.name}")` : ''}`;
  if ((shape.material === undefined) === (shape.emissive === undefined)) {
    throw new Error(`${where}: give exactly one of material and emissive`);
  }
  if (!shape.scale.every((s) => s > 0 && Number.isFinite(s))) throw new Error(`${where}: scale ${JSON.stringify(shape.scale)}; expected every axis > 0`);
  const rotation = normalizeQuat(shape.rotation, where);
  const inverseRotation: Quat = [-rotation[0], -rotation[1], -rotation[2], rotation[3]];
  // The camera minus the shape's position, once, in float64: the only subtraction of large numbers.
  const fromShape = rotate(inverseRotation, sub(scene.camera.position, shape.position));
  const origin: Vec3 = [fromShape[0] / shape.scale[0], fromShape[1] / shape.scale[1], fromShape[2] / shape.scale[2]];
  const lights = (shape.lights ?? cameraLights.map((_, index) => index)).map((index) => {
    const light = cameraLights[index];
    if (!light) throw new Error(`${where}: light index ${index}; the scene has ${cameraLights.length} lights`);
    return light;
  });
  const reflectance = shape.material?.reflectance ?? 0;
  if (!(reflectance >= 0 && reflectance <= 1)) throw new Error(`${where}: reflectance ${reflectance}; expected 0 to 1`);
  const prepared: PreparedShape = {
    shape, rotation, inverseRotation, origin, centre: sub(shape.position, scene.camera.position), radius: boundingRadius(shape), lights, reflectance,
  };
  if (reflectance > 0) {
    // Refused up front, seen or not: the GPU's mirrored pass reflects through a plane, nothing else.
    if (shape.kind !== 'plane') throw new Error(`${where}: reflectance ${reflectance} on a ${shape.kind}; only planes mirror`);
    prepared.mirrorNormal = safeNormalize(rotate(rotation, [0, 1, 0]));
  }
  return prepared;
}

/** A direction (or offset) from world axes into the shape's unit frame: the inverse rotation, then 1/scale. */
function toLocal(prepared: PreparedShape, v: Vec3): Vec3 {
  const r = rotate(prepared.inverseRotation, v);
  const s = prepared.shape.scale;
  return [r[0] / s[0], r[1] / s[1], r[2] / s[2]];
}

/** The world normal of a hit (the inverse transpose; shade() normalises it). */
function worldNormal(prepared: PreparedShape, hit: Hit): Vec3 {
  const s = prepared.shape.scale;
  return rotate(prepared.rotation, [hit.normal[0] / s[0], hit.normal[1] / s[1], hit.normal[2] / s[2]]);
}

interface Hit {
  t: number;
  face: number;
  /** The normal in the shape's unit frame. */
  normal: Vec3;
}

/** The front-facing hit of the ray origin + t·direction (local coordinates), or null. */
function intersect(kind: RayCastShapeKind, o: Vec3, d: Vec3): Hit | null {
  if (kind === 'sphere') {
    // |o + t d|² = 1. A camera inside (c ≤ 0) sees only back faces; c/q is the nearer root without
    // the cancellation of (−b − √D)/a when the camera is close to the surface.
    const a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
    const c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - 1;
    if (!(c > 0) || !(b < 0)) return null;
    const discriminant = b * b - a * c;
    if (!(discriminant >= 0)) return null;
    const t = c / (-b + Math.sqrt(discriminant));
    return { t, face: 0, normal: [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]] };
  }
  if (kind === 'plane') {
    // One-sided: only a camera above it (local +y) sees its front.
    if (!(o[1] > 0) || !(d[1] < 0)) return null;
    const t = -o[1] / d[1];
    const x = o[0] + t * d[0];
    const z = o[2] + t * d[2];
    if (!(Math.abs(x) <= 0.5 && Math.abs(z) <= 0.5)) return null;
    return { t, face: 0, normal: [0, 1, 0] };
  }
  // The box: slabs. The entering face is the one front face the ray crosses; a camera inside
  // (entry behind it, t ≤ 0) sees only back faces.
  let enter = -Infinity;
  let exit = Infinity;
  let enterAxis = -1;
  let enterSign = 0;
  for (let axis = 0; axis < 3; axis++) {
    const oa = o[axis]!;
    const da = d[axis]!;
    if (da === 0) {
      if (!(Math.abs(oa) <= 0.5)) return null;
      continue;
    }
    // Coming from the + side when the ray runs toward −.
    const sign = da < 0 ? 1 : -1;
    const near = (0.5 * sign - oa) / da;
    const far = (-0.5 * sign - oa) / da;
    if (near > enter) {
      enter = near;
      enterAxis = axis;
      enterSign = sign;
    }
    exit = Math.min(exit, far);
  }
  if (enterAxis < 0 || !(enter > 0) || !(enter <= exit)) return null;
  const normal: [number, number, number] = [0, 0, 0];
  normal[enterAxis] = enterSign;
  return { t: enter, face: enterAxis * 2 + (enterSign > 0 ? 0 : 1), normal };
}

/** A shape's bounding sphere's radius, in world units. */
function boundingRadius(shape: RayCastShape): number {
  const [x, y, z] = shape.scale;
  if (shape.kind === 'sphere') return Math.max(x, y, z);
  return shape.kind === 'box' ? Math.hypot(x, y, z) / 2 : Math.hypot(x, z) / 2;
}

/**
 * The pixels [x0, x1] × [y0, y1] outside which no ray can hit the shape: its bounding sphere's
 * bounding cube projected, a pixel of margin around it; the whole image when the cube reaches
 * behind the camera plane. Only which pixels are tried changes, never what a ray hits.
 */
function pixelBounds(camera: RayCastCamera, basis: CameraBasis, width: number, height: number, shape: RayCastShape): [number, number, number, number] {
  const whole: [number, number, number, number] = [0, width - 1, 0, height - 1];
  const r = boundingRadius(shape);
  const offset = sub(shape.position, camera.position);
  const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const depth = dot(offset, basis.forward);
  if (!(depth - r > 1e-9 * (Math.abs(depth) + r))) return whole;
  const along = [dot(offset, basis.right), dot(offset, basis.up)];
  const tanHalf = Math.tan((camera.fovYDegrees * Math.PI) / 360);
  const spans = [tanHalf * (width / height), tanHalf];
  const sizes = [width, height];
  const bounds: number[] = [];
  for (let axis = 0; axis < 2; axis++) {
    let low = Infinity;
    let high = -Infinity;
    for (const side of [along[axis]! - r, along[axis]! + r]) {
      for (const z of [depth - r, depth + r]) {
        // pixelRay's mapping inverted: pixel centre x + 0.5 at ((2(x + 0.5)/size) − 1)·span = side/z.
        const pixel = ((side / z / spans[axis]! + 1) * sizes[axis]!) / 2 - 0.5;
        low = Math.min(low, pixel);
        high = Math.max(high, pixel);
      }
    }
    bounds.push(Math.max(0, Math.floor(low) - 1), Math.min(sizes[axis]! - 1, Math.ceil(high) + 1));
  }
  return bounds as [number, number, number, number];
}

/** Options of rayCast: `cull: false` tries every shape at every pixel (what culling must equal). */
export interface RayCastOptions {
  cull?: boolean;
}

/** The colour of a lit or emissive hit seen from `viewer` (camera-relative, like `point`). */
function shadeHit(scene: RayCastScene, prepared: PreparedShape, hit: Hit, point: Vec3, viewer: Vec3): Vec3 {
  const { shape } = prepared;
  if (shape.emissive) return shape.emissive;
  return shade({ point, normal: worldNormal(prepared, hit), camera: viewer, material: shape.material!, lights: prepared.lights, globalAmbient: scene.globalAmbient });
}

interface ReflectedHit {
  hit: Hit;
  prepared: PreparedShape;
  /** Q, relative to the camera. */
  point: Vec3;
}

/**
 * The nearest front-facing hit of the reflected ray M + s·reflected (s > 0, M = tM·direction on
 * `mirror`, both relative to the camera) among the other shapes, kept only where the mirrored
 * pass draws it: unfolded depth tM + s within [near, far] (|reflected| = |direction|, whose forward
 * component is 1), and on the mirror's front side.
 */
function castReflected(
  shapes: readonly PreparedShape[], mirror: PreparedShape, camera: RayCastCamera, tM: number, m: Vec3, reflected: Vec3, cull: boolean,
): ReflectedHit | null {
  const n = mirror.mirrorNormal!;
  const lengthSquared = reflected[0] * reflected[0] + reflected[1] * reflected[1] + reflected[2] * reflected[2];
  let best: ReflectedHit | null = null;
  for (const prepared of shapes) {
    if (prepared === mirror) continue;
    if (cull) {
      // The bounding sphere's distance from the ray's line, with slack for rounding: this only
      // skips shapes no hit could come from.
      const w = sub(prepared.centre, m);
      const along = w[0] * reflected[0] + w[1] * reflected[1] + w[2] * reflected[2];
      const wSquared = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
      const r = prepared.radius;
      if (wSquared - (along * along) / lengthSquared > r * r * (1 + 1e-6) + 1e-12 * wSquared) continue;
    }
    const local = toLocal(prepared, m);
    const origin: Vec3 = [prepared.origin[0] + local[0], prepared.origin[1] + local[1], prepared.origin[2] + local[2]];
    const hit = intersect(prepared.shape.kind, origin, toLocal(prepared, reflected));
    if (!hit) continue;
    const depth = tM + hit.t;
    if (depth < camera.near || depth > camera.far) continue;
    const offset: Vec3 = [hit.t * reflected[0], hit.t * reflected[1], hit.t * reflected[2]];
    // Below the plane is clipped. The reflected ray leaves upward, so this holds but for rounding.
    if (n[0] * offset[0] + n[1] * offset[1] + n[2] * offset[2] < 0) continue;
    if (!best || hit.t < best.hit.t) best = { hit, prepared, point: [m[0] + offset[0], m[1] + offset[1], m[2] + offset[2]] };
  }
  return best;
}

/**
 * Casts the ray of every pixel centre and shades the nearest front-facing hit within [near, far];
 * a mirror's pixel adds one bounce (see the header).
 */
export function rayCast(scene: RayCastScene, options: RayCastOptions = {}): RayCastImage {
  const { width, height, camera } = scene;
  if (!(Number.isInteger(width) && width > 0 && Number.isInteger(height) && height > 0)) {
    throw new Error(`ray cast: image ${width}×${height}; expected whole numbers > 0`);
  }
  if (!(camera.near > 0 && camera.far > camera.near)) throw new Error(`ray cast: near ${camera.near}, far ${camera.far}; expected 0 < near < far`);
  const basis = cameraBasis(camera);
  // Lights relative to the camera: shade() uses only light − point and camera − point.
  const cameraLights = scene.lights.map((light) => ({ ...light, position: sub(light.position, camera.position) }));
  const shapes = scene.shapes.map((shape) => prepare(scene, shape, cameraLights));
  const pixels = width * height;
  const image: RayCastImage = {
    width,
    height,
    rgb: new Float64Array(pixels * 3),
    entity: new Int32Array(pixels).fill(PROBE_BACKGROUND),
    kind: new Uint8Array(pixels).fill(PROBE_KIND.background),
    face: new Int8Array(pixels).fill(RAY_CAST_FACE.none),
    depth: new Float64Array(pixels).fill(Number.NaN),
    mirror: new Uint8Array(pixels),
    reflectedEntity: new Int32Array(pixels).fill(PROBE_BACKGROUND),
    reflectedFace: new Int8Array(pixels).fill(RAY_CAST_FACE.none),
    clearColor: scene.clearColor,
  };
  const directions: Vec3[] = [];
  for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) directions.push(pixelRay(camera, basis, width, height, x, y));
  // Shape by shape over the pixels it can cover; a pixel keeps its nearest hit (the first shape on a tie).
  const best: (Hit | null)[] = new Array(pixels).fill(null);
  const bestShape: (PreparedShape | null)[] = new Array(pixels).fill(null);
  for (const prepared of shapes) {
    const [x0, x1, y0, y1] = options.cull === false ? [0, width - 1, 0, height - 1] : pixelBounds(camera, basis, width, height, prepared.shape);
    for (let y = y0; y <= y1; y++) {
      for (let x = x0; x <= x1; x++) {
        const pixel = y * width + x;
        const hit = intersect(prepared.shape.kind, prepared.origin, toLocal(prepared, directions[pixel]!));
        // Clipping: a hit outside [near, far] is not drawn, and what lies behind it shows.
        if (!hit || hit.t < camera.near || hit.t > camera.far) continue;
        const held = best[pixel];
        if (!held || hit.t < held.t) {
          best[pixel] = hit;
          bestShape[pixel] = prepared;
        }
      }
    }
  }
  for (let pixel = 0; pixel < pixels; pixel++) {
    const hit = best[pixel];
    const prepared = bestShape[pixel];
    const direction = directions[pixel]!;
    let colour: Vec3 = scene.clearColor;
    if (hit && prepared) {
      const { shape } = prepared;
      image.entity[pixel] = shape.entity;
      image.face[pixel] = hit.face;
      image.depth[pixel] = hit.t;
      image.kind[pixel] = shape.emissive ? PROBE_KIND.emitter : PROBE_KIND.lit;
      const point: Vec3 = [hit.t * direction[0], hit.t * direction[1], hit.t * direction[2]];
      colour = shadeHit(scene, prepared, hit, point, [0, 0, 0]);
      if (prepared.reflectance > 0) {
        const n = prepared.mirrorNormal!;
        const along = 2 * (n[0] * direction[0] + n[1] * direction[1] + n[2] * direction[2]);
        const reflected: Vec3 = [direction[0] - along * n[0], direction[1] - along * n[1], direction[2] - along * n[2]];
        const seen = castReflected(shapes, prepared, camera, hit.t, point, reflected, options.cull !== false);
        image.mirror[pixel] = 1;
        let mirrored: Vec3 = scene.clearColor;
        if (seen) {
          image.reflectedEntity[pixel] = seen.prepared.shape.entity;
          image.reflectedFace[pixel] = seen.hit.face;
          // One bounce: a mirror seen in a mirror shows its own lit colour.
          mirrored = shadeHit(scene, seen.prepared, seen.hit, seen.point, point);
        }
        colour = blendReflection(colour, mirrored, prepared.reflectance);
      }
    }
    image.rgb[pixel * 3] = colour[0];
    image.rgb[pixel * 3 + 1] = colour[1];
    image.rgb[pixel * 3 + 2] = colour[2];
  }
  return image;
}

// ——— Building the scene ———

/**
 * The shape a mesh name stands for: a description's 'box', 'sphere', 'plane', or a library's
 * 'box-faces-…' and 'sphere-RxS' (any tessellation); null for others (custom geometry).
 */
export function shapeKindOfMesh(name: string): RayCastShapeKind | null {
  if (name === 'box' || name.startsWith('box-faces-')) return 'box';
  if (name === 'sphere' || /^sphere-\d+x\d+$/.test(name)) return 'sphere';
  if (name === 'plane') return 'plane';
  return null;
}

/** The world's defaults (ecs/world.ts, ecs/entities.ts) for what a description may leave out. */
export const DESCRIPTION_DEFAULTS = {
  fovYDegrees: 60,
  near: 0.05,
  far: 200,
  globalAmbient: [0.05, 0.05, 0.06] as Vec3,
  clearColor: [0, 0, 0] as Vec3,
  specular: [0, 0, 0] as Vec3,
  shininess: 1,
  attenuation: [0, 0, 1] as Vec3,
} as const;

/**
 * The camera a scene shows on its first frame: the follow camera when there is one (it starts in
 * place, target + (sin(yaw)·distance, height, cos(yaw)·distance), looking at its target), else the
 * free camera at the description's position and lookAt.
 */
export function cameraOfDescription(scene: SceneDescription): RayCastCamera {
  const camera: CameraDescription = scene.camera;
  const lens = {
    fovYDegrees: camera.fovY ?? DESCRIPTION_DEFAULTS.fovYDegrees,
    near: camera.near ?? DESCRIPTION_DEFAULTS.near,
    far: camera.far ?? DESCRIPTION_DEFAULTS.far,
  };
  const follow = camera.follow;
  if (!follow) return { position: camera.position, lookAt: camera.lookAt, ...lens };
  const target = scene.entities.find((entity) => entity.name === follow.target);
  if (!target) throw new Error(`rayCastSceneFromDescription: the follow camera's target "${follow.target}" is not an entity of the scene`);
  const yaw = ((follow.yaw ?? 0) * Math.PI) / 180;
  const t = target.position;
  return {
    position: [t[0] + Math.sin(yaw) * follow.distance, t[1] + follow.height, t[2] + Math.cos(yaw) * follow.distance],
    lookAt: t,
    ...lens,
  };
}

export interface FromDescriptionOptions {
  /** The world's entity id per name (what spawnScene returns); default each entity's index in the description. */
  entityIds?: ReadonlyMap<string, number>;
}

/** A description's material with the world's defaults filled in, its reflectance (if any) passed through. */
export function materialOfDescription(m: NonNullable<EntityDescription['material']>): ReferenceMaterial {
  const material: ReferenceMaterial = {
    diffuse: m.diffuse,
    specular: m.specular ?? DESCRIPTION_DEFAULTS.specular,
    ambient: m.ambient ?? m.diffuse,
    shininess: m.shininess ?? DESCRIPTION_DEFAULTS.shininess,
  };
  // Read loosely until the description's material declares the field (issue 16).
  const reflectance = (m as { reflectance?: number }).reflectance;
  if (reflectance !== undefined) material.reflectance = reflectance;
  return material;
}

function scaleOf(entity: EntityDescription): Vec3 {
  const scale = entity.scale ?? 1;
  return typeof scale === 'number' ? [scale, scale, scale] : scale;
}

/**
 * The ray-cast scene of a SceneDescription as spawned, from the description alone (no world, no
 * float32): the world's defaults, Euler angles as setTransformation turns them into a quaternion,
 * the enabled lights in the order the LightSetup ranks them (by max colour / attFactor at the
 * camera, strongest first, ties in entity order; at most SCENE_LIGHT_LIMIT). Built-in meshes only:
 * an entity with geometry of its own is refused with its name.
 */
export function rayCastSceneFromDescription(scene: SceneDescription, width: number, height: number, options: FromDescriptionOptions = {}): RayCastScene {
  const custom = scene.entities.filter((entity) => entity.mesh !== undefined && typeof entity.mesh !== 'string');
  if (custom.length > 0) {
    const names = custom.map((entity) => `"${entity.name}" (${(entity.mesh as { name?: string }).name ?? 'unnamed'})`).join(', ');
    throw new Error(`rayCastSceneFromDescription: ${custom.length} entit${custom.length === 1 ? 'y has' : 'ies have'} geometry of their own, which the ray cast cannot intersect exactly: ${names}; only the built-in box, sphere and plane are known`);
  }
  const camera = cameraOfDescription(scene);
  const idOf = (entity: EntityDescription, index: number): number => options.entityIds?.get(entity.name) ?? index;
  const shapes: RayCastShape[] = [];
  const offered: { influence: number; order: number; light: ReferenceLight }[] = [];
  scene.entities.forEach((entity, index) => {
    const light = entity.light;
    if (light && light.enabled !== false) {
      const attenuation = light.attenuation ?? DESCRIPTION_DEFAULTS.attenuation;
      const d = Math.hypot(...sub(entity.position, camera.position));
      const influence = Math.max(...light.color) / ((attenuation[0] * d + attenuation[1]) * d + attenuation[2]);
      offered.push({ influence, order: index, light: { position: entity.position, color: light.color, attenuation } });
    }
    if (entity.mesh === undefined) return;
    const kind = shapeKindOfMesh(entity.mesh as string);
    if (!kind) throw new Error(`rayCastSceneFromDescription: entity "${entity.name}": mesh ${JSON.stringify(entity.mesh)} is not a built-in mesh`);
    const shape: RayCastShape = {
      entity: idOf(entity, index),
      name: entity.name,
      kind,
      position: entity.position,
      rotation: quatFromEulerDegrees(entity.rotation ?? [0, 0, 0]),
      scale: scaleOf(entity),
    };
    if (entity.material) shape.material = materialOfDescription(entity.material);
    if (entity.emissive) shape.emissive = entity.emissive;
    shapes.push(shape);
  });
  offered.sort((a, b) => b.influence - a.influence || a.order - b.order);
  return {
    camera,
    width,
    height,
    globalAmbient: scene.globalAmbient ?? DESCRIPTION_DEFAULTS.globalAmbient,
    clearColor: scene.clearColor ?? DESCRIPTION_DEFAULTS.clearColor,
    lights: offered.slice(0, SCENE_LIGHT_LIMIT).map((entry) => entry.light),
    shapes,
  };
}

export interface FromInputsOptions {
  /** Shade each lit entity with only the lights it was given (inputs.selections); default all lights. */
  selected?: boolean;
  /**
   * The emitters' transformations, which the shading inputs do not carry (they cover lit entities
   * only). An emitter without one is left out of the scene and listed in `omitted`: the ray cast
   * then shows what lies behind it.
   */
  emitters?: Record<number, { position: Vec3; rotation: Quat; scale: Vec3 }>;
}

/**
 * The ray-cast scene of the world's state as the instruments read it (shadingInputs): lit entities
 * with their transformation, material and drawn mesh; lights in upload order; emitters as far as
 * `options.emitters` places them. The camera's lens (lookAt, fovY, near, far) is not in the
 * inputs, so it is given; its position defaults to the inputs' camera.
 */
export function rayCastSceneFromInputs(
  inputs: ShadingInputsReadback,
  camera: Omit<RayCastCamera, 'position'> & { position?: Vec3 },
  width: number,
  height: number,
  options: FromInputsOptions = {},
): RayCastScene {
  const kindOf = (eid: number): RayCastShapeKind => {
    const mesh = inputs.drawnMeshes[eid] ?? '';
    const kind = shapeKindOfMesh(mesh);
    if (!kind) throw new Error(`rayCastSceneFromInputs: entity ${eid} ("${inputs.names[eid] ?? ''}") is drawn with mesh "${mesh}", not a built-in box, sphere or plane`);
    return kind;
  };
  const shapes: RayCastShape[] = [];
  for (const [key, transformation] of Object.entries(inputs.transformations)) {
    const eid = Number(key);
    const material = inputs.materials[eid];
    if (!material) throw new Error(`rayCastSceneFromInputs: entity ${eid} has a transformation but no material in the inputs`);
    const shape: RayCastShape = { entity: eid, name: inputs.names[eid] ?? '', kind: kindOf(eid), ...transformation, material };
    if (options.selected) {
      const selection = inputs.selections[eid];
      if (!selection) throw new Error(`rayCastSceneFromInputs: no light selection for entity ${eid} in the inputs`);
      shape.lights = selection;
    }
    shapes.push(shape);
  }
  const omitted: { entity: number; reason: string }[] = [];
  for (const [key, colour] of Object.entries(inputs.emissive)) {
    const eid = Number(key);
    const transformation = options.emitters?.[eid];
    if (!transformation) {
      omitted.push({ entity: eid, reason: 'emitter without a transformation (the inputs carry lit entities only)' });
      continue;
    }
    shapes.push({ entity: eid, name: inputs.names[eid] ?? '', kind: kindOf(eid), ...transformation, emissive: colour });
  }
  return {
    camera: { ...camera, position: camera.position ?? inputs.camera },
    width,
    height,
    globalAmbient: inputs.globalAmbient,
    clearColor: inputs.clearColor,
    lights: inputs.lights,
    shapes,
    omitted,
  };
}

// ——— Silhouettes and comparison ———

/** The GPU's entity per pixel from the surface probe (PROBE_BACKGROUND where nothing was drawn). */
export function probeEntityLabels(probe: SurfaceProbeReadback): Int32Array {
  const labels = new Int32Array(probe.width * probe.height);
  for (let pixel = 0; pixel < labels.length; pixel++) labels[pixel] = probe.toCameraAndEntity[pixel * 4 + 3]!;
  return labels;
}

/**
 * 1 for pixels within 1 px (8-neighbourhood) of a change of label: of entity or face in the ray
 * cast, of the entity or face a mirror shows (the reflected image has edges of its own), or of
 * `otherLabels` (e.g. probeEntityLabels of the GPU's frame). There a pixel's colour is decided by
 * which side of an edge its centre falls, so a sub-pixel shift flips it whole; the rest is the
 * interior, where a frame must match closely.
 */
export function silhouetteMask(
  image: Pick<RayCastImage, 'width' | 'height' | 'entity' | 'face'> & Partial<Pick<RayCastImage, 'reflectedEntity' | 'reflectedFace'>>,
  otherLabels?: ArrayLike<number>,
): Uint8Array {
  const { width, height, entity, face, reflectedEntity, reflectedFace } = image;
  if (otherLabels && otherLabels.length !== width * height) {
    throw new Error(`silhouetteMask: ${otherLabels.length} other labels for ${width}×${height} pixels`);
  }
  const mask = new Uint8Array(width * height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const p = y * width + x;
      let edge = false;
      for (let dy = -1; dy <= 1 && !edge; dy++) {
        for (let dx = -1; dx <= 1 && !edge; dx++) {
          const nx = x + dx;
          const ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          const q = ny * width + nx;
          edge =
            entity[q] !== entity[p] ||
            face[q] !== face[p] ||
            (reflectedEntity !== undefined && reflectedEntity[q] !== reflectedEntity[p]) ||
            (reflectedFace !== undefined && reflectedFace[q] !== reflectedFace[p]) ||
            (otherLabels !== undefined && otherLabels[q] !== otherLabels[p]);
        }
      }
      if (edge) mask[p] = 1;
    }
  }
  return mask;
}

export interface RayCastRegionStats extends ErrorStats {
  /** Pixels with some channel more than 2/255 off (over2 is their share). */
  over2Count: number;
}

export interface RayCastComparison {
  /** Pixels away from every edge that show no mirror: the frame must match the ideal image here. */
  interior: RayCastRegionStats;
  /**
   * Pixels away from every edge that show a mirror (RayCastImage.mirror), measured apart: their
   * colour comes through the GPU's second, mirrored pass. None in a scene without reflectance.
   */
  mirror: RayCastRegionStats;
  /** Pixels within 1 px of an edge (silhouetteMask), measured apart. */
  silhouette: RayCastRegionStats;
  /**
   * Interior pixels (mirrors' too) where the frame shows something else than the reference: the clear colour
   * where a surface should be (when their bytes differ by more than 2/255), a colour where the
   * background should be, and with otherLabels, another entity than the one the ray hit.
   */
  mismatches: { backgroundForSurface: number; surfaceForBackground: number; otherEntity: number | null; first: string[] };
  /** The silhouette mask used (1 = silhouette). */
  mask: Uint8Array;
}

interface Accumulator {
  pixels: number;
  worst: number;
  worstAt?: { x: number; y: number; channel: number };
  absoluteSum: number;
  squareSum: number;
  over2: number;
}

function statsOf(a: Accumulator): RayCastRegionStats {
  const values = a.pixels * 3;
  const meanSquare = values === 0 ? 0 : a.squareSum / values;
  const stats: RayCastRegionStats = {
    pixels: a.pixels,
    worst: a.worst,
    mean: values === 0 ? 0 : a.absoluteSum / values,
    psnr: meanSquare === 0 ? Infinity : 10 * Math.log10((255 * 255) / meanSquare),
    over2: a.pixels === 0 ? 0 : a.over2 / a.pixels,
    over2Count: a.over2,
  };
  if (a.worstAt) stats.worstAt = a.worstAt;
  return stats;
}

/**
 * A frame (RGBA8 bytes, bottom row first) against the ray-cast image, as bytes: each reference
 * value through toDisplayByte. Interior, mirror-interior and silhouette pixels are measured apart
 * (see silhouetteMask; otherLabels widens the silhouette by the GPU's own edges); the mismatches
 * count over both interiors.
 */
export function compareToRayCast(frame: PixelReadback, image: RayCastImage, options: { otherLabels?: ArrayLike<number> } = {}): RayCastComparison {
  const { width, height } = image;
  if (frame.width !== width || frame.height !== height) {
    throw new Error(`frame ${frame.width}×${frame.height} and ray-cast image ${width}×${height} differ in size`);
  }
  const { otherLabels } = options;
  const mask = silhouetteMask(image, otherLabels);
  // Interior, silhouette, mirror interior.
  const regions: [Accumulator, Accumulator, Accumulator] = [
    { pixels: 0, worst: 0, absoluteSum: 0, squareSum: 0, over2: 0 },
    { pixels: 0, worst: 0, absoluteSum: 0, squareSum: 0, over2: 0 },
    { pixels: 0, worst: 0, absoluteSum: 0, squareSum: 0, over2: 0 },
  ];
  const mismatches: RayCastComparison['mismatches'] = { backgroundForSurface: 0, surfaceForBackground: 0, otherEntity: otherLabels ? 0 : null, first: [] };
  const note = (text: string): void => {
    if (mismatches.first.length < 5) mismatches.first.push(text);
  };
  // The bytes the clear colour is stored as; 1/255 of slack for how the driver rounds it.
  const clear = image.clearColor.map(toDisplayByte);
  for (let pixel = 0; pixel < width * height; pixel++) {
    const region = regions[mask[pixel] ? 1 : image.mirror[pixel] ? 2 : 0]!;
    region.pixels++;
    let pixelOver2 = false;
    let looksClear = true;
    let referenceFarFromClear = false;
    for (let channel = 0; channel < 3; channel++) {
      const shown = frame.rgba[pixel * 4 + channel]!;
      const reference = toDisplayByte(image.rgb[pixel * 3 + channel]!);
      const error = Math.abs(shown - reference);
      region.absoluteSum += error;
      region.squareSum += error * error;
      if (error > 2) pixelOver2 = true;
      if (error > region.worst) {
        region.worst = error;
        region.worstAt = { x: pixel % width, y: Math.floor(pixel / width), channel };
      }
      if (Math.abs(shown - clear[channel]!) > 1) looksClear = false;
      if (Math.abs(reference - clear[channel]!) > 2) referenceFarFromClear = true;
    }
    if (pixelOver2) region.over2++;
    if (mask[pixel]) continue;
    const at = `(${pixel % width}, ${Math.floor(pixel / width)})`;
    const background = image.kind[pixel] === PROBE_KIND.background;
    if (!background && looksClear && referenceFarFromClear) {
      mismatches.backgroundForSurface++;
      note(`background at ${at} where entity ${image.entity[pixel]} should be`);
    } else if (background && !looksClear) {
      mismatches.surfaceForBackground++;
      note(`a surface at ${at} where the background should be`);
    }
    if (otherLabels && otherLabels[pixel] !== image.entity[pixel]) {
      mismatches.otherEntity!++;
      note(`entity ${otherLabels[pixel]} at ${at} where the ray hits ${image.entity[pixel]}`);
    }
  }
  return { interior: statsOf(regions[0]), mirror: statsOf(regions[2]), silhouette: statsOf(regions[1]), mismatches, mask };
}

export function describeRayCastComparison(label: string, result: RayCastComparison): string {
  const region = (name: string, stats: RayCastRegionStats): string => {
    const at = stats.worstAt ? ` at (${stats.worstAt.x}, ${stats.worstAt.y}) channel ${'RGB'[stats.worstAt.channel]}` : '';
    return `${name} ${stats.pixels} pixels, worst ${stats.worst}/255${at}, mean ${stats.mean.toFixed(3)}/255, ${stats.over2Count} more than 2/255 off`;
  };
  const m = result.mismatches;
  const other = m.otherEntity === null ? '' : `, ${m.otherEntity} another entity`;
  return `${label}: ${region('interior', result.interior)}; ${region('mirror', result.mirror)}; ${region('silhouette', result.silhouette)}; interior mismatches: ${m.backgroundForSurface} background for a surface, ${m.surfaceForBackground} a surface for the background${other}`;
}
