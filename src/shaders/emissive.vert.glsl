// Unlit stage for things that are light sources themselves (the player's orb): position only.

in vec3 vertex_position;

uniform mat4 model;
uniform mat4 view_projection;

void main() {
  gl_Position = view_projection * (model * vec4(vertex_position, 1.0));
}
