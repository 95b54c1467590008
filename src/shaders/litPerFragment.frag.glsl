// The fully per-fragment variant: the same light_reflection sum as lit.frag.glsl, with to_light and
// to_camera formed here from the interpolated world position. Since both are affine in the
// position, the result equals the seed's split up to rounding; what changes is the cost: fewer
// varyings, more fragment arithmetic.

uniform vec3 diffuse;
uniform vec3 specular;
uniform vec3 ambient;
uniform uint shininess;

uniform highp vec3 light_position[MAX_LIGHT_COUNT];
uniform highp vec3 light_color[MAX_LIGHT_COUNT];
uniform highp vec3 light_attenuation[MAX_LIGHT_COUNT];
uniform uint light_count;
uniform int light_index[MAX_LIGHT_COUNT];
uniform highp vec3 camera_position;
uniform vec3 global_ambient;

in highp vec3 world_position;
in highp vec3 normal;

out vec4 frag_color;

void main() {
  vec3 n = safe_normalize(normal);
  vec3 v = safe_normalize(camera_position - world_position);
  vec3 intensity = vec3(0.0);
  for (int i = 0; i < MAX_LIGHT_COUNT; ++i) {
    if (uint(i) >= light_count) break;
    int light = light_index[i];
    intensity += light_color[light] *
      light_reflection(n, v, light_position[light] - world_position, light_attenuation[light], diffuse, specular, shininess);
  }
  intensity += global_ambient * ambient;
  frag_color = vec4(intensity, 1.0);
}
