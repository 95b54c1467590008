// What the renderer reads of a frame: the view, the global ambient, the mesh library and, per
// object id, its matrices, mesh and material, as plain arrays. The renderer declares this shape and
// imports nothing of the ECS; the ECS world has it (ecs/systems/render.ts hands the world over as
// it is, so nothing is copied per frame), and so can any other scene store.

import type { mat3, mat4, quat, vec3 } from 'gl-matrix';
import type { MeshLibrary } from './geometry.js';

export interface FrameView {
  /** The camera's rotation alone (the frame is drawn relative to the camera). */
  readonly view: mat4;
  readonly projection: mat4;
  /** Takes a point's offset from the camera (p − cameraPosition, in float64) to clip space. */
  readonly viewProjection: mat4;
  /** The seed's camera_position, absolute, float64. */
  readonly cameraPosition: vec3;
  readonly near: number;
  /** May be Infinity. */
  readonly far: number;
}

type PerObject<T> = { readonly [id: number]: T | undefined };

/** Per object id. Vectors and matrices are float64 where they hold absolute positions. */
export interface ObjectArrays {
  readonly Transformation: { readonly position: PerObject<vec3>; readonly rotation: PerObject<quat>; readonly scale: PerObject<vec3> };
  /** The model matrix, absolute (float64), and its normal matrix; the draw uploads the model relative to the camera. */
  readonly TransformationMatrix: { readonly model: PerObject<mat4>; readonly normal: PerObject<mat3> };
  /** Which geometry of the mesh library the object is drawn with. */
  readonly MeshRef: { readonly mesh: PerObject<number> };
  readonly ObjectMaterial: {
    readonly diffuse: PerObject<vec3>;
    readonly specular: PerObject<vec3>;
    readonly ambient: PerObject<vec3>;
    readonly shininess: PerObject<number>;
    /** 0 to 1; a plane above 0 shows the scene mirrored in it. */
    readonly reflectance: PerObject<number>;
  };
  /** An emitter's colour, drawn unlit. */
  readonly Emissive: { readonly color: PerObject<vec3> };
}

export interface FrameInputs {
  readonly view: FrameView;
  /** The seed's global_ambient (I_gaf). */
  readonly globalAmbient: vec3;
  readonly meshes: MeshLibrary;
  readonly components: ObjectArrays;
}
