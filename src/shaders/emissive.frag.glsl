// Unlit stage: an emitter shows its own colour, whatever the lights around it.

uniform vec3 emission;

out vec4 frag_color;

void main() {
  frag_color = vec4(emission, 1.0);
}
