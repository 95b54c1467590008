// Where the programs' inputs are bound, shared by every program and by the code that fills them.

/**
 * Attribute slots shared by every program, so one vertex array object serves them all: the mesh's
 * vertices (0, 1), then the instanced programs' per-instance record (render/instanceStream.ts). A
 * mat4 takes four slots, a mat3 three. `emission` shares diffuse's slot: the record's colour, read
 * as the one or the other (no program has both).
 */
export const ATTRIBUTE_LOCATIONS = {
  vertex_position: 0, vertex_normal: 1,
  model: 2, normal_matrix: 6, diffuse: 9, emission: 9, specular: 10, ambient: 11, shininess: 12,
} as const;

/**
 * The uniform blocks and the binding points their buffers are bound to: the frame's camera and
 * ambient (render/frameBlock.ts), and one draw's packed lights (render/lightSets.ts).
 */
export const UNIFORM_BLOCK_BINDINGS = { Frame: 0, Lights: 1 } as const;
export type UniformBlockName = keyof typeof UNIFORM_BLOCK_BINDINGS;
