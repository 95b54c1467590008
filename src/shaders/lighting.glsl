// The seed's lighting formula on the GPU. It mirrors src/lighting/model.ts term by term (the two
// places the formula lives); read that file's header for why each guard is there.
//
// Geometry (distances, attenuation) is highp even in the mediump variants: in 16-bit floats a
// to_light component or attFactor passes 65504 at a few hundred units and becomes Infinity, then
// NaN (the emulated study in tests/lighting/emulatedPrecision.test.ts shows where). The [0, 1]
// terms (lambert, phong, the material products) are what mediump is allowed to round.

// |v| with the largest component factored out, so d² never overflows (d up to 1e19 and beyond)
// or underflows (d down to 1e-6, normals of length 1e-30).
highp float safe_length(highp vec3 v) {
  highp float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  if (!(m > 0.0)) return 0.0;
  highp vec3 s = v / m;
  return m * sqrt(dot(s, s));
}

// v / |v|, or the zero vector when v has no direction (instead of 0/0 = NaN).
vec3 safe_normalize(highp vec3 v) {
  highp float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  if (!(m > 0.0)) return vec3(0.0);
  highp vec3 s = v / m;
  return s * inversesqrt(dot(s, s));
}

// attFactor = x·d² + y·d + z in Horner form: an infinite light (x = y = 0) never computes 0·Inf.
highp float att_factor(highp vec3 attenuation, highp float d) {
  return (attenuation.x * d + attenuation.y) * d + attenuation.z;
}

// lambert = max(n·S / (|n|·|S|), 0) for unit n and s.
float lambert_term(vec3 n, vec3 s) {
  return max(dot(n, s), 0.0);
}

// phong = max(n·h / (|n|·|h|), 0) with Blinn's half vector h.
float phong_term(vec3 n, vec3 s, vec3 v) {
  return max(dot(n, safe_normalize(s + v)), 0.0);
}

// phong^f, with 0^0 taken as 1: GLSL leaves pow(0, 0) undefined.
float specular_power(float phong, uint shininess) {
  if (shininess == 0u) return 1.0;
  if (!(phong > 0.0)) return 0.0;
  return pow(phong, float(shininess));
}

// phong^f where the light reaches the surface, else 0: the seed's formula would leak a highlight
// from a light behind the surface, whose half vector can still face the camera. It fades in over
// the light's first few degrees above the horizon instead of switching on at lambert = 0.
float specular_term(vec3 n, vec3 s, vec3 v, float lambert, uint shininess) {
  if (!(lambert > 0.0)) return 0.0;
  return min(lambert * SPECULAR_FADE_SLOPE, 1.0) * specular_power(phong_term(n, s, v), shininess);
}

// What one light adds per unit of its colour:
// material_d · lambert / attFactor + material_s · phong^f / attFactor.
vec3 light_reflection(vec3 n, vec3 v, highp vec3 to_light_vector, highp vec3 attenuation,
                      vec3 material_diffuse, vec3 material_specular, uint material_shininess) {
  highp float d = safe_length(to_light_vector);
  vec3 s = safe_normalize(to_light_vector);
  float lambert = lambert_term(n, s);
  float specular_value = specular_term(n, s, v, lambert, material_shininess);
  highp float att = att_factor(attenuation, d);
  return material_diffuse * (lambert / att) + material_specular * (specular_value / att);
}
