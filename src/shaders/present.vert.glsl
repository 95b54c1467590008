// Copies the off-screen frame (render/frameTarget.ts) into the canvas: one triangle that covers the
// whole viewport, from the vertex index alone (no buffer).

void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
