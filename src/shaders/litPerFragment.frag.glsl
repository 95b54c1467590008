// The fully per-fragment variant: lightSum.glsl's sum at the interpolated world position, with
// to_light and to_camera formed here. Since both are affine in the position, the result equals the
// seed's split up to rounding; what changes is the cost: fewer varyings, more fragment arithmetic.

in highp vec3 world_position;
in highp vec3 normal;
flat in vec3 material_diffuse;
flat in vec3 material_specular;
flat in vec3 material_ambient;
flat in uint material_shininess;

out vec4 frag_color;

void main() {
  vec3 n = safe_normalize(normal);
  vec3 v = safe_normalize(camera_position - world_position);
  frag_color = vec4(lit_intensity(n, v, world_position, material_diffuse, material_specular, material_ambient, material_shininess), 1.0);
}
