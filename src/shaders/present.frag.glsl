// Each canvas pixel takes the off-screen frame's pixel at the same place, as stored (no filtering).

uniform sampler2D frame_color;

out vec4 frag_color;

void main() {
  frag_color = texelFetch(frame_color, ivec2(gl_FragCoord.xy), 0);
}
