// Gouraud shading's fragment stage: the colour the vertex stage computed, interpolated.

in vec3 vertex_intensity;

out vec4 frag_color;

void main() {
  frag_color = vec4(vertex_intensity, 1.0);
}
