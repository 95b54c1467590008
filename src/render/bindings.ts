// Where the programs' inputs are bound, shared by every program and by the code that fills them.

/**
 * Attribute slots shared by every program, so one vertex array object serves them all: the mesh's
 * vertices, and which copy of the mesh a vertex belongs to in a batch's replicated geometry
 * (gpuMesh.ts), which picks its object's record in the Instances block (instance.glsl).
 */
export const ATTRIBUTE_LOCATIONS = { vertex_position: 0, vertex_normal: 1, instance_copy: 2 } as const;

/**
 * The uniform blocks and the binding points their buffers are bound to: the frame's camera and
 * ambient (render/frameBlock.ts), one draw's packed lights (render/lightSets.ts), and one draw's
 * per-object records (render/instanceStream.ts).
 */
export const UNIFORM_BLOCK_BINDINGS = { Frame: 0, Lights: 1, Instances: 2 } as const;

/**
 * The Instances block: a record is 16 uvec4s, 256 bytes, so that every record may start a bound
 * range (UNIFORM_BUFFER_OFFSET_ALIGNMENT is at most 256 in WebGL2), and a draw binds 64 of them:
 * 16,384 bytes, the smallest MAX_UNIFORM_BLOCK_SIZE WebGL2 allows.
 */
export const INSTANCE_RECORD_VEC4S = 16;
export const INSTANCE_RECORD_BYTES = INSTANCE_RECORD_VEC4S * 16;
export const INSTANCES_PER_DRAW = 64;
export type UniformBlockName = keyof typeof UNIFORM_BLOCK_BINDINGS;
