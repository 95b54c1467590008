// The seed's fragment stage: the sum over the lights up to light_count, plus the global ambient.
// The sum is written unclamped: like the seed, the RGBA8 framebuffer clamps an over-saturated
// colour to white.

uniform vec3 diffuse;
uniform vec3 specular;
uniform vec3 ambient;
uniform uint shininess;

uniform highp vec3 light_color[MAX_LIGHT_COUNT];
uniform highp vec3 light_attenuation[MAX_LIGHT_COUNT];
uniform uint light_count;
uniform int light_index[MAX_LIGHT_COUNT];
uniform vec3 global_ambient;

in highp vec3 to_light[MAX_LIGHT_COUNT];
in highp vec3 to_camera;
in highp vec3 normal;

#if REFLECTIVE
uniform float reflectance;
#endif

out vec4 frag_color;

void main() {
#if MIRRORED
  if (mirror_side < 0.0) discard;
#endif
  vec3 n = safe_normalize(normal);
  vec3 v = safe_normalize(to_camera);
  highp vec3 diffuse_sum = vec3(0.0);
  highp vec3 specular_sum = vec3(0.0);
  for (int i = 0; i < MAX_LIGHT_COUNT; ++i) {
    // Slots past light_count hold nothing uploaded this frame and are never read.
    if (uint(i) >= light_count) break;
    int light = light_index[i];
    highp vec2 weights = light_weights(n, v, to_light[i], light_attenuation[light], shininess);
    diffuse_sum += light_color[light] * weights.x;
    specular_sum += light_color[light] * weights.y;
  }
  vec3 intensity = diffuse * diffuse_sum + specular * specular_sum + global_ambient * ambient;
#if REFLECTIVE
  intensity = with_reflection(intensity, reflectance);
#endif
  frag_color = vec4(intensity, 1.0);
}
