// The fully per-fragment variant: lightSum.glsl's sum at the interpolated world position, with
// to_light and to_camera formed here. Since both are affine in the position, the result equals the
// seed's split up to rounding; what changes is the cost: fewer varyings, more fragment arithmetic.

in highp vec3 world_position;
in highp vec3 normal;
flat in vec3 material_diffuse;
flat in vec3 material_specular;
flat in vec3 material_ambient;
flat in uint material_shininess;
#if REFLECTIVE
flat in float material_reflectance;
#endif

out vec4 frag_color;

void main() {
#if MIRRORED
  if (mirror_side < 0.0) discard;
#endif
  vec3 n = safe_normalize(normal);
  vec3 v = safe_normalize(camera_position - world_position);
  vec3 intensity = lit_intensity(n, v, world_position, material_diffuse, material_specular, material_ambient, material_shininess);
#if REFLECTIVE
  intensity = with_reflection(intensity, material_reflectance);
#endif
  frag_color = vec4(intensity, 1.0);
}
