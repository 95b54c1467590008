// The seed's lighting formula on the GPU. It mirrors src/lighting/model.ts term by term (the two
// places the formula lives); read that file's header for why each guard is there.
//
// Geometry (distances, attenuation) is highp even in the mediump variants: in 16-bit floats a
// to_light component or attFactor passes 65504 at a few hundred units and becomes Infinity, then
// NaN (the emulated study in tests/lighting/emulatedPrecision.test.ts shows where). The [0, 1]
// terms (lambert, phong, the material products) are what mediump is allowed to round.

// Written for SwiftShader, which shades a quad's pixels together: no branch (pixels that disagree
// make it run both ways; a select picks between two values already computed), one
// reciprocal for a division that repeats, and to_light's length and direction from one scaling.

// The largest |component| of v: dividing by it keeps every square in [0, 3], so d² never overflows
// (d up to 1e19 and beyond) or underflows (d down to 1e-6, normals of length 1e-30).
highp float largest_component(highp vec3 v) {
  return max(max(abs(v.x), abs(v.y)), abs(v.z));
}

// v / |v|, or the zero vector when v has no direction (instead of 0/0 = NaN). Once per pixel (the
// normal, to_camera), so it divides by m: a reciprocal 1/m would overflow 16-bit floats for
// components under 2^-16 (tests/lighting/emulatedPrecision.test.ts), where v / m does not.
vec3 safe_normalize(highp vec3 v) {
  highp float m = largest_component(v);
  highp vec3 scaled = v / m;
  return m > 0.0 ? scaled * inversesqrt(dot(scaled, scaled)) : vec3(0.0);
}

// |v|, with v / |v| in direction (zero when v is): the two share the scaling and the square root.
// Per light, so the scaling is one reciprocal and three products; to_light is highp in every
// variant, where 1/m stays finite down to m = 3e-39.
highp float length_and_direction(highp vec3 v, out highp vec3 direction) {
  highp float m = largest_component(v);
  highp vec3 scaled = v * (1.0 / m);
  highp float square = dot(scaled, scaled);
  highp float inverse_root = inversesqrt(square);
  bool has_direction = m > 0.0;
  direction = has_direction ? scaled * inverse_root : vec3(0.0);
  return has_direction ? m * (square * inverse_root) : 0.0;
}

// attFactor = x·d² + y·d + z in Horner form: an infinite light (x = y = 0) never computes 0·Inf.
highp float att_factor(highp vec3 attenuation, highp float d) {
  return (attenuation.x * d + attenuation.y) * d + attenuation.z;
}

// phong = max(n·h / (|n|·|h|), 0) with Blinn's half vector h = s + v of unit s and v: |h| <= 2, so
// it needs no scaling; a zero h (light straight behind the surface from the camera) gives 0.
float phong_term(vec3 n, vec3 s, vec3 v) {
  vec3 h = s + v;
  float square = dot(h, h);
  return max(dot(n, h), 0.0) * (square > 0.0 ? inversesqrt(square) : 0.0);
}

// fade · phong^f: the seed's specular where the light reaches the surface, 0 where it does not (the
// seed's formula would leak a highlight from a light behind the surface, whose half vector can
// still face the camera). fade = min(lambert · SPECULAR_FADE_SLOPE, 1) brings it in over the
// light's first few degrees above the horizon instead of switching it on at lambert = 0, and is 0
// for lambert = 0. phong^0 is 1 by a select: GLSL leaves pow(0, 0) undefined (pow(0, f) for f > 0
// is 0), and a value the select drops cannot reach the colour.
float specular_term(vec3 n, vec3 s, vec3 v, float lambert, uint shininess) {
  float power = pow(phong_term(n, s, v), float(shininess));
  return min(lambert * SPECULAR_FADE_SLOPE, 1.0) * (shininess == 0u ? 1.0 : power);
}

// What one light adds per unit of its colour, before the material's colours: lambert / attFactor
// (for material_d) and fade · phong^f / attFactor (for material_s), in .xy. Summing these and
// multiplying by the material once at the end saves two vec3 products per light. A variant for
// materials of zero specular leaves the specular out (HAS_SPECULAR 0), one for lights at
// attenuation (0, 0, 1) the division by attFactor = 1 (HAS_ATTENUATION 0): both exact there.
highp vec2 light_weights(vec3 n, vec3 v, highp vec3 to_light_vector, highp vec3 attenuation, uint material_shininess) {
  highp vec3 s;
  highp float d = length_and_direction(to_light_vector, s);
  float lambert = max(dot(n, s), 0.0);
#if HAS_SPECULAR
  float specular_value = specular_term(n, s, v, lambert, material_shininess);
#else
  float specular_value = 0.0;
#endif
#if HAS_ATTENUATION
  return vec2(lambert, specular_value) * (1.0 / att_factor(attenuation, d));
#else
  return vec2(lambert, specular_value);
#endif
}
