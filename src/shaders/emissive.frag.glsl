// Unlit stage: an emitter shows its own colour, whatever the lights around it.

flat in vec3 emitted;

out vec4 frag_color;

void main() {
#if MIRRORED
  if (mirror_side < 0.0) discard;
#endif
  frag_color = vec4(emitted, 1.0);
}
