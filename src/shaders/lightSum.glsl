// The lit sum at one point, for the variants that form to_light from a position themselves (per
// vertex, and fully per fragment): every selected light's reflection plus the global ambient,
// unclamped (the RGBA8 framebuffer clamps, as in the seed). The seed's split cannot use it: its
// to_light comes interpolated from the vertex stage. Follows frame.glsl and lighting.glsl.
//
// A program is built per light count (LIGHT_SLOTS, with FOR_EACH_LIGHT from the prelude). The
// render system packs each draw's selected lights, in LightSetup order, into one range of a
// uniform buffer (render/lightSets.ts) and binds it as Lights: vec4s, std140's stride for a vec3
// array. The sum is unrolled, every array read at a constant index: no run-time loop end (the
// seed's light_count) and no run-time index.

#if LIGHT_SLOTS > 0
layout(std140) uniform Lights {
  highp vec4 light_position[LIGHT_ARRAY_SIZE];
  highp vec4 light_color[LIGHT_ARRAY_SIZE];
  highp vec4 light_attenuation[LIGHT_ARRAY_SIZE];
};
#endif

#if HAS_SPECULAR
#define ADD_SPECULAR(slot) specular_sum += light_color[slot].rgb * weights.y;
#else
#define ADD_SPECULAR(slot)
#endif

#define ADD_LIGHT(slot) { \
    highp vec2 weights = light_weights(n, v, light_position[slot].xyz - position, light_attenuation[slot].xyz, material_f); \
    diffuse_sum += light_color[slot].rgb * weights.x; \
    ADD_SPECULAR(slot) \
  }

// material_d, _s, _a, _f: the object's ObjectMaterial (diffuse, specular, ambient, shininess).
vec3 lit_intensity(vec3 n, vec3 v, highp vec3 position, vec3 material_d, vec3 material_s, vec3 material_a, uint material_f) {
  highp vec3 diffuse_sum = vec3(0.0);
  highp vec3 specular_sum = vec3(0.0);
  FOR_EACH_LIGHT(ADD_LIGHT)
#if HAS_SPECULAR
  return material_d * diffuse_sum + material_s * specular_sum + global_ambient * material_a;
#else
  return material_d * diffuse_sum + global_ambient * material_a;
#endif
}
