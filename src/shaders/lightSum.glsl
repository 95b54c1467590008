// The lit sum at one point, for the variants that form to_light from a position themselves (per
// vertex, and fully per fragment): every selected light's reflection plus the global ambient,
// unclamped (the RGBA8 framebuffer clamps, as in the seed). The seed's split cannot use it: its
// to_light comes interpolated from the vertex stage. Follows lighting.glsl, which it calls.
//
// A program is built per light count (LIGHT_SLOTS, with FOR_EACH_LIGHT from the prelude): the
// render system uploads each object's selected lights into slots 0 to LIGHT_SLOTS - 1, in LightSetup
// order, and draws it with the program of that many slots. The sum is unrolled, every array read at
// a constant index: no run-time loop end (the seed's light_count) and no run-time index.

uniform vec3 diffuse;
uniform vec3 specular;
uniform vec3 ambient;
uniform uint shininess;

uniform highp vec3 light_position[LIGHT_ARRAY_SIZE];
uniform highp vec3 light_color[LIGHT_ARRAY_SIZE];
uniform highp vec3 light_attenuation[LIGHT_ARRAY_SIZE];
uniform vec3 global_ambient;

#define ADD_LIGHT(slot) { \
    highp vec2 weights = light_weights(n, v, light_position[slot] - position, light_attenuation[slot], shininess); \
    diffuse_sum += light_color[slot] * weights.x; \
    specular_sum += light_color[slot] * weights.y; \
  }

vec3 lit_intensity(vec3 n, vec3 v, highp vec3 position) {
  highp vec3 diffuse_sum = vec3(0.0);
  highp vec3 specular_sum = vec3(0.0);
  FOR_EACH_LIGHT(ADD_LIGHT)
  return diffuse * diffuse_sum + specular * specular_sum + global_ambient * ambient;
}
