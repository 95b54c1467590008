// The seed's formula evaluated per vertex (Gouraud shading, the low-quality preset): the same
// light_reflection sum as lit.frag.glsl, from this vertex's to_light, to_camera and normal, plus
// the global ambient. Only the colour is interpolated, so a highlight or a close light's falloff
// between vertices is lost: that is the price of the cheaper fragment stage.

in vec3 vertex_position;
in vec3 vertex_normal;

uniform mat4 model;
uniform mat3 normal_matrix;
uniform mat4 view_projection;

uniform vec3 light_position[MAX_LIGHT_COUNT];
uniform uint light_count;
uniform int light_index[MAX_LIGHT_COUNT];
uniform vec3 camera_position;

uniform vec3 diffuse;
uniform vec3 specular;
uniform vec3 ambient;
uniform uint shininess;

uniform vec3 light_color[MAX_LIGHT_COUNT];
uniform vec3 light_attenuation[MAX_LIGHT_COUNT];
uniform vec3 global_ambient;

// Unclamped, like the per-fragment sum: the RGBA8 framebuffer clamps after interpolation, so an
// over-saturated vertex still shades its neighbours as the sum says.
out vec3 vertex_intensity;

void main() {
  vec3 world_position = (model * vec4(vertex_position, 1.0)).xyz;
  vec3 n = safe_normalize(normal_matrix * vertex_normal);
  vec3 v = safe_normalize(camera_position - world_position);
  vec3 intensity = vec3(0.0);
  // GLSL needs a static loop end; light_count ends it early (the seed's optimisation).
  for (int i = 0; i < MAX_LIGHT_COUNT; ++i) {
    if (uint(i) >= light_count) break;
    int light = light_index[i];
    intensity += light_color[light] *
      light_reflection(n, v, light_position[light] - world_position, light_attenuation[light], diffuse, specular, shininess);
  }
  vertex_intensity = intensity + global_ambient * ambient;
  gl_Position = view_projection * vec4(world_position, 1.0);
}
