// The fully per-fragment variant's vertex stage: only the world position and the normal are
// interpolated (two vectors, against the seed's MAX_LIGHT_COUNT + 2), and the fragment stage forms
// to_light and to_camera from the interpolated position itself.

in vec3 vertex_position;
in vec3 vertex_normal;

uniform mat4 model;
uniform mat3 normal_matrix;
uniform mat4 view_projection;

out vec3 world_position;
out vec3 normal;

void main() {
  vec4 position = model * vec4(vertex_position, 1.0);
  world_position = position.xyz;
  normal = normal_matrix * vertex_normal;
  gl_Position = view_projection * position;
}
