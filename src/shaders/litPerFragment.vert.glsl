// The fully per-fragment variant's vertex stage: only the world position and the normal are
// interpolated (two vectors, against the seed's MAX_LIGHT_COUNT + 2), and the fragment stage forms
// to_light and to_camera from the interpolated position itself. The instance's material passes
// through unchanged (flat: one value per triangle, nothing to interpolate). Follows frame.glsl and
// instance.glsl.

in vec3 vertex_position;
in vec3 vertex_normal;

out vec3 world_position;
out vec3 normal;
flat out vec3 material_diffuse;
flat out vec3 material_specular;
flat out vec3 material_ambient;
flat out uint material_shininess;
#if REFLECTIVE
flat out float material_reflectance;
#endif

void main() {
  vec4 position = instance_model() * vec4(vertex_position, 1.0);
  world_position = position.xyz;
  normal = instance_normal_matrix() * vertex_normal;
  material_diffuse = instance_diffuse();
  material_specular = instance_specular();
  material_ambient = instance_ambient();
  material_shininess = instance_shininess();
  gl_Position = view_projection * position;
#if MIRRORED
  mirror_side = mirror_distance(world_position);
#endif
#if REFLECTIVE
  material_reflectance = instance_reflectance();
#endif
}
