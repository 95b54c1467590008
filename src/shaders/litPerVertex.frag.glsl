// Gouraud shading's fragment stage: the colour the vertex stage computed, interpolated.

in vec3 vertex_intensity;
#if REFLECTIVE
flat in float material_reflectance;
#endif

out vec4 frag_color;

void main() {
#if MIRRORED
  if (mirror_side < 0.0) discard;
#endif
#if REFLECTIVE
  frag_color = vec4(with_reflection(vertex_intensity, material_reflectance), 1.0);
#else
  frag_color = vec4(vertex_intensity, 1.0);
#endif
}
