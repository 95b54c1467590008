// What every instanced program reads once per frame, from one uniform buffer the render system
// fills once a frame (render/frameBlock.ts holds the byte offsets; the program test checks them
// against the driver's). highp in every stage: a block shared by two stages must match in both.

layout(std140) uniform Frame {
  highp mat4 view_projection;
  highp vec3 camera_position;
  highp vec3 global_ambient;
};
