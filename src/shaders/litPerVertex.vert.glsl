// The seed's formula evaluated per vertex (Gouraud shading): lightSum.glsl's sum at this vertex,
// from its world position, normal and to_camera. Only the colour is interpolated, so a highlight or
// a close light's falloff between vertices is lost: that is the price of the cheaper fragment stage.
// Follows frame.glsl, instance.glsl, lighting.glsl and lightSum.glsl.

in vec3 vertex_position;
in vec3 vertex_normal;

// Unclamped, like the per-fragment sum: the RGBA8 framebuffer clamps after interpolation, so an
// over-saturated vertex still shades its neighbours as the sum says.
out vec3 vertex_intensity;
#if REFLECTIVE
flat out float material_reflectance;
#endif

void main() {
  vec3 world_position = (instance_model() * vec4(vertex_position, 1.0)).xyz;
  vec3 n = safe_normalize(instance_normal_matrix() * vertex_normal);
  vec3 v = safe_normalize(camera_position - world_position);
  vertex_intensity = lit_intensity(n, v, world_position, instance_diffuse(), instance_specular(), instance_ambient(), instance_shininess());
  gl_Position = view_projection * vec4(world_position, 1.0);
#if MIRRORED
  mirror_side = mirror_distance(world_position);
#endif
#if REFLECTIVE
  material_reflectance = instance_reflectance();
#endif
}
