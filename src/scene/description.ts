// A scene as plain data (what an embedding page or a test hands over), so a whole scene can be
// checked, sent to a page, or stored as JSON.

import type { Vec3 } from '../lighting/model.js';

export type BuiltInMesh = 'box' | 'sphere' | 'plane';

/** Geometry given inline: three numbers per vertex, counter-clockwise triangles. */
export interface GeometryDescription {
  /** Unique per geometry; entities sharing a name share the upload. */
  name: string;
  positions: number[];
  /** One per vertex; may be zero-length (the surface then reflects no light, only ambient). */
  normals: number[];
  indices: number[];
}

export interface EntityDescription {
  /** Unique in the scene; errors and the follow camera refer to it. */
  name: string;
  position: Vec3;
  /** Euler angles in degrees. */
  rotation?: Vec3;
  /** Uniform or per-axis scale of the unit mesh (box side 1, sphere radius 1, plane side 1). */
  scale?: Vec3 | number;
  /** A built-in unit mesh, or geometry of its own. */
  mesh?: BuiltInMesh | GeometryDescription;
  /** Drawn lit with the seed's ObjectMaterial. */
  material?: {
    diffuse: Vec3; specular?: Vec3; ambient?: Vec3; shininess?: number;
    /** A flat mesh (a plane) mirrors what is above it this much, 0 to 1 (lighting/model.ts); default 0. */
    reflectance?: number;
  };
  /** Drawn unlit in this colour instead (a light source's body). */
  emissive?: Vec3;
  /** The seed's Light, at this entity's position. */
  light?: { color: Vec3; attenuation?: Vec3; enabled?: boolean };
  velocity?: Vec3;
  /** A moving sphere that collides with solid boxes. */
  collider?: { radius: number; bounce?: boolean };
  /** An immovable box collider the size of the entity's scaled unit box. */
  solid?: boolean;
  /** Steered by the player's input at this speed (units per second). */
  player?: { speed: number; responsiveness?: number };
  /** A ghost: its light flickers under the GhostSystem. */
  ghost?: boolean;
}

export interface CameraDescription {
  /** Where the camera starts (and where the free camera is). */
  position: Vec3;
  lookAt: Vec3;
  /** Degrees; default 60. */
  fovY?: number;
  /** Default 0.05; at least MIN_NEAR (1e-6). */
  near?: number;
  /** Default 200; Infinity for no far plane (reversed-Z depth keeps its precision to infinity). */
  far?: number;
  /** A third-person camera following the named entity; it is the active camera when given. */
  follow?: { target: string; distance: number; height: number; yaw?: number; stiffness?: number };
}

export interface SceneDescription {
  /** The seed's global_ambient. */
  globalAmbient?: Vec3;
  clearColor?: Vec3;
  camera: CameraDescription;
  /** The GhostSystem's settings. */
  ghostFlicker?: { budget?: number; minInterval?: number; maxInterval?: number };
  entities: EntityDescription[];
}
