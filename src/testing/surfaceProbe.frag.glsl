// Test instrument, paired with the lit vertex stage: writes, per pixel, exactly the interpolated
// varyings the lit fragment stage receives (to_camera, the normal, and the to_light of slot
// probe_slot), which entity drew it and whether lit or emissive, so the float64 reference can
// shade the very same inputs.
// Run once per uploaded light slot; needs float colour attachments.

uniform float probe_entity;
// What drew the pixel: 1 a lit object, 2 an emitter (unlit); the cleared background keeps 0.
uniform float probe_kind;
uniform int probe_slot;

in vec3 to_light[MAX_LIGHT_COUNT];
in vec3 to_camera;
in vec3 normal;

layout(location = 0) out vec4 probe_to_camera;
layout(location = 1) out vec4 probe_normal;
layout(location = 2) out vec4 probe_to_light;

void main() {
  probe_to_camera = vec4(to_camera, probe_entity);
  probe_normal = vec4(normal, probe_kind);
  // Picked with constant indices: the slot a uniform names, among the ones this frame wrote.
  vec3 selected = vec3(0.0);
  for (int i = 0; i < MAX_LIGHT_COUNT; ++i) {
    if (i == probe_slot) selected = to_light[i];
  }
  probe_to_light = vec4(selected, 1.0);
}
