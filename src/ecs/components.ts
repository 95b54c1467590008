// The components: data only, one array slot per entity id (bitecs' structure of arrays).
// Vectors are small Float32Arrays created when the component is added, so gl-matrix can write
// into them in place instead of systems creating vectors per frame. Created per world, so that two games
// embedded in one page never share an entity's storage.

import type { mat3, mat4, quat, vec3 } from 'gl-matrix';

/**
 * A position in float64: far from the origin float32 keeps too few digits (a unit step at 1e7),
 * and the draw subtracts the camera in float64 before anything becomes float32 (docs/precision.md).
 */
export function createPosition(from?: ArrayLike<number>): vec3 {
  const position = new Float64Array(3);
  if (from) position.set([from[0]!, from[1]!, from[2]!]);
  return position as unknown as vec3;
}

/** A model matrix in float64, identity: its translation is an absolute position (createPosition). */
export function createWorldMatrix(): mat4 {
  const matrix = new Float64Array(16);
  matrix[0] = matrix[5] = matrix[10] = matrix[15] = 1;
  return matrix as unknown as mat4;
}

export function createComponents() {
  return {
    /** A readable name, used by error messages ("entity 12 ("ghost-2")"). */
    Name: [] as string[],
    /** Where a thing is: position (float64, createPosition), rotation (a quaternion) and scale. */
    Transformation: { position: [] as vec3[], rotation: [] as quat[], scale: [] as vec3[] },
    /** World units per second. */
    Velocity: { linear: [] as vec3[] },
    /** A velocity to approach (set by game control or AI), and how quickly, per second. */
    Steering: { desired: [] as vec3[], responsiveness: [] as number[] },
    /** The seed's ObjectMaterial; ambient is the material_a factor and defaults to diffuse. */
    ObjectMaterial: {
      diffuse: [] as vec3[],
      specular: [] as vec3[],
      ambient: [] as vec3[],
      shininess: [] as number[],
      /** How much of what it mirrors a plane shows, 0 (none, the default) to 1 (lighting/model.ts, the reflection blend). */
      reflectance: [] as number[],
    },
    /** The seed's Light: colour, attenuation (x, y, z) of attFactor, and whether it shines now. */
    Light: { color: [] as vec3[], attenuation: [] as vec3[], enabled: [] as boolean[] },
    /** Drawn unlit in its own colour: a thing that is a light source itself (the player's orb). */
    Emissive: { color: [] as vec3[] },
    /**
     * The model matrix (float64, absolute: createWorldMatrix) and its normal matrix, rebuilt from
     * Transformation every frame; the draw uploads the model matrix relative to the camera.
     */
    TransformationMatrix: { model: [] as mat4[], normal: [] as mat3[] },
    /** Which geometry of the world's mesh library the entity is drawn with. */
    MeshRef: { mesh: [] as number[] },
    /** A moving sphere that collides with static boxes; it slides along them, or bounces off. */
    Collider: { radius: [] as number[], bounce: [] as boolean[] },
    /** An immovable axis-aligned box around the entity's position. */
    StaticCollider: { halfExtents: [] as vec3[] },
    /** The entity the player steers; speed in world units per second. */
    Player: { speed: [] as number[] },
    /** A ghost: its Light is switched by the GhostSystem. */
    Ghost: {},
    /** A perspective camera: vertical field of view (radians) and clip distances. */
    Camera: { fovY: [] as number[], near: [] as number[], far: [] as number[] },
    /** Third-person camera: stays behind and above its target, looking at it. */
    FollowCamera: {
      target: [] as number[],
      distance: [] as number[],
      height: [] as number[],
      yaw: [] as number[],
      /** How quickly it catches up, per second (larger is stiffer). */
      stiffness: [] as number[],
    },
    /**
     * Taken out of the frame for good: a value of it went bad while the world ran (NaN, Infinity,
     * out of its limits; see ecs/isolation.ts). Every query leaves it out, so it is no longer drawn,
     * lit or simulated; its report is in the world's `isolated`.
     */
    Isolated: {},
    /** Free-look camera driven by the movement keys while it is the active camera. */
    FreeCamera: { yaw: [] as number[], pitch: [] as number[], speed: [] as number[], turnSpeed: [] as number[] },
  };
}

export type Components = ReturnType<typeof createComponents>;
