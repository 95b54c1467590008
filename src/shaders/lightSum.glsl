// The lit sum at one point, for the variants that form to_light from a position themselves (per
// vertex, and fully per fragment): every selected light's reflection plus the global ambient,
// unclamped (the RGBA8 framebuffer clamps, as in the seed). The seed's split cannot use it: its
// to_light comes interpolated from the vertex stage. Follows lighting.glsl, which it calls.

uniform vec3 diffuse;
uniform vec3 specular;
uniform vec3 ambient;
uniform uint shininess;

uniform highp vec3 light_position[MAX_LIGHT_COUNT];
uniform highp vec3 light_color[MAX_LIGHT_COUNT];
uniform highp vec3 light_attenuation[MAX_LIGHT_COUNT];
uniform uint light_count;
uniform int light_index[MAX_LIGHT_COUNT];
uniform vec3 global_ambient;

vec3 lit_intensity(vec3 n, vec3 v, highp vec3 position) {
  vec3 intensity = vec3(0.0);
  // GLSL needs a static loop end; light_count ends it early (the seed's optimisation).
  for (int i = 0; i < MAX_LIGHT_COUNT; ++i) {
    if (uint(i) >= light_count) break;
    int light = light_index[i];
    intensity += light_color[light] *
      light_reflection(n, v, light_position[light] - position, light_attenuation[light], diffuse, specular, shininess);
  }
  return intensity + global_ambient * ambient;
}
