// The bench scene's mirror floor: one plane under every object, reflectance r, and how each peer's
// own planar mirror is set up to show what Ghostlight's does. Pure data, no DOM.
//
// Ghostlight (src/lighting/model.ts, blendReflection): shown = (1 − r)·lit + r·clamp(mirrored, 0, 1),
// the mirrored scene drawn from the camera mirrored in the plane into an RGBA8 picture (so clamped),
// at full resolution for reflection 'full', the floor itself left out of it.
//
// The peers, each with the engine's own planar mirror (bench/pages/*.ts):
//   three.js    Reflector (examples/jsm/objects/Reflector.js) laid over the lit floor, the same plane
//               drawn second (transparent, so after the opaque floor; the same triangles, so its depth
//               passes LessEqual), normal blending with opacity r: r·mirror + (1 − r)·lit floor. Its
//               shader is ReflectorShader with one line changed: the picture is clamped to [0, 1] and
//               written with alpha r instead of its overlay with `color` at alpha 1 (Reflector renders
//               into a half-float target, which would not clamp as Ghostlight's RGBA8 does). No
//               multisampling (Reflector's default is 4), the lit floor hidden while it renders.
//   Babylon.js  MirrorTexture (RGBA8, full size) as the floor StandardMaterial's reflectionTexture,
//               mirrorPlane the floor's, renderList the objects, level r. StandardMaterial adds the
//               reflection to the lit colour, so the floor's lit colours (diffuse, specular, ambient)
//               are scaled by (1 − r): lit·(1 − r) + r·mirror, the same but where Babylon clamps its
//               diffuse sum before the (1 − r) (a floor never lit past 1 here).
//   PlayCanvas  a second camera, mirrored in the floor by the page each frame, rendering the world
//               layer (not the floor's own layer) to an sRGB8 texture of the canvas's size (linear
//               values stored sRGB-encoded by the hardware: clamped as Ghostlight's, rounded
//               finer in the darks, coarser in the brights; PlayCanvas decodes a plain RGBA8 one
//               as sRGB, which darkened the first try's reflection to a fifth), applied
//               as the floor StandardMaterial's planarReflectionMap with its view-projection as
//               planarReflectionMatrix (PlayCanvas's planar-reflection path). StandardMaterial adds
//               the reflection × specularity × reflectivity (fresnelModel NONE), so the lit colours
//               are scaled by (1 − r) and reflectivity = r / specular': lit·(1 − r) + r·mirror.
//               No oblique clip plane: nothing lies below the floor.

import type { Vec3 } from '../../src/lighting/model';

export interface BenchMirrorFloorOptions {
  /** r, above 0 and at most 1. */
  reflectance: number;
}

export interface BenchMirrorFloor {
  reflectance: number;
  /** The plane's centre: the floor is the unit plane scaled by `size` in x and z, facing +y. */
  position: Vec3;
  /** Side in x, side in z. */
  size: [number, number];
  /** Lit as the objects are (diffuse, specular, shininess; ambient = diffuse), then blended with the mirror. */
  material: { diffuse: Vec3; specular: Vec3; shininess: number };
}

/** How far under the lowest object's bottom the floor lies: clear of the boxes' bottom faces at every depth. */
export const FLOOR_GAP = 0.05;
/** The floor's side: wider than the view's footprint (the field's 36 × 26 fills it) and within the camera's far (100). */
export const FLOOR_SIDE = 120;

const FLOOR_MATERIAL: BenchMirrorFloor['material'] = { diffuse: [0.3, 0.3, 0.33], specular: [0.25, 0.25, 0.25], shininess: 16 };

/** The floor under objects whose lowest bottom is `lowest` (y), centred under the camera's lookAt. */
export function mirrorFloor(options: BenchMirrorFloorOptions, lowest: number, lookAt: Vec3): BenchMirrorFloor {
  const r = options.reflectance;
  if (!(r > 0 && r <= 1)) throw new RangeError(`mirrorFloor: reflectance is ${r}; expected above 0, at most 1`);
  return { reflectance: r, position: [lookAt[0], lowest - FLOOR_GAP, lookAt[2]], size: [FLOOR_SIDE, FLOOR_SIDE], material: FLOOR_MATERIAL };
}

/** The factor the peers that add their reflection (Babylon, PlayCanvas) scale the floor's lit colours by. */
export const litShareOf = (floor: BenchMirrorFloor): number => 1 - floor.reflectance;
