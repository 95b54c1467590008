// Unlit stage for things that are light sources themselves (the player's orb): position only, one
// instance per emitter, its model matrix and colour per instance (render/instanceStream.ts).
// Follows frame.glsl.

in vec3 vertex_position;
in mat4 model;
in vec3 emission;

flat out vec3 emitted;

void main() {
  emitted = emission;
  gl_Position = view_projection * (model * vec4(vertex_position, 1.0));
}
