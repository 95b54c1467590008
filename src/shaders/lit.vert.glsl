// The seed's vertex stage: world position, then S (to_light) per uploaded light and v (to_camera)
// per vertex, and the normal, all interpolated for the fragment stage.

in vec3 vertex_position;
in vec3 vertex_normal;

uniform mat4 model;
uniform mat3 normal_matrix;
uniform mat4 view_projection;

uniform vec3 light_position[MAX_LIGHT_COUNT];
uniform uint light_count;
// Which uploaded lights this object uses, strongest-at-the-object first cut by the light budget and
// cut-off (see render/lightSelection.ts); slot i of the varyings is light light_index[i].
uniform int light_index[MAX_LIGHT_COUNT];
uniform vec3 camera_position;

out vec3 to_light[MAX_LIGHT_COUNT];
out vec3 to_camera;
out vec3 normal;

void main() {
  vec3 world_position = (model * vec4(vertex_position, 1.0)).xyz;
  // GLSL needs a static loop end; light_count ends it early (the seed's optimisation).
  for (int i = 0; i < MAX_LIGHT_COUNT; ++i) {
    if (uint(i) >= light_count) break;
    to_light[i] = light_position[light_index[i]] - world_position;
  }
  to_camera = camera_position - world_position;
  normal = normal_matrix * vertex_normal;
  gl_Position = view_projection * vec4(world_position, 1.0);
#if MIRRORED
  mirror_side = mirror_distance(world_position);
#endif
}
