// Unlit stage for things that are light sources themselves (the player's orb): position only, the
// model matrix and emission colour from the emitter's record (instance.glsl). Follows frame.glsl and
// instance.glsl.

in vec3 vertex_position;

flat out vec3 emitted;

void main() {
  emitted = instance_diffuse();
  gl_Position = view_projection * (instance_model() * vec4(vertex_position, 1.0));
#if MIRRORED
  mirror_side = mirror_distance((instance_model() * vec4(vertex_position, 1.0)).xyz);
#endif
}
