// The fragment side of planar reflections (render/litVariant.ts, MirrorRole): the mirrored pass's
// cut at the mirror's plane, and a reflective surface's blend with the mirror image, which the
// mirrored pass drew for this frame's view: the pixel under this fragment in it is what the surface
// mirrors here. The blend is lighting/model.ts's: (1 − r)·I + r·I_mirror, where the RGBA8 mirror
// image holds I_mirror clamped to [0, 1].

#if MIRRORED
in highp float mirror_side;
#endif

#if REFLECTIVE
uniform mediump sampler2D reflection;
// 1 / the frame's size in pixels: the mirror image covers the frame, at whatever resolution.
uniform highp vec2 reflection_scale;

vec3 with_reflection(vec3 lit, float reflectance) {
  vec3 reflected = texture(reflection, gl_FragCoord.xy * reflection_scale).rgb;
  return lit * (1.0 - reflectance) + reflected * reflectance;
}
#endif
