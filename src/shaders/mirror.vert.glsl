// The vertex side of planar reflections (render/litVariant.ts, MirrorRole). The mirrored pass draws
// the scene as seen in the mirror, and must not show what lies behind the mirror's plane: each
// vertex passes on its signed distance from the plane, and the fragment stage cuts away the negative
// side (exact for a plane: the distance is affine, so interpolating it is exact too). mirror_plane
// is (n, n·camera − h) for the plane n·p = h, taking the camera-relative positions the pass draws.

#if MIRRORED
uniform highp vec4 mirror_plane;
out highp float mirror_side;

highp float mirror_distance(highp vec3 position) {
  return dot(mirror_plane.xyz, position) + mirror_plane.w;
}
#endif
