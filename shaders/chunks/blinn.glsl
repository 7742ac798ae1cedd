// The specular term of Blinn-Phong, slide 75: (n·h)^n with h the normalised halfway vector.
// The lecture writes h = (l + v) / 2; that is not unit length, so h is normalised here.
// Matches blinnSpecular() in src/model/phong.ts.
#include <lobe>

float specularTerm(vec3 N, vec3 V, vec3 L) {
  vec3 s = FP(L + V);
  float len2 = FP(dot(s, s));
  if (len2 < 1e-12) return 0.0;     // l = −v: no halfway direction, no highlight
  vec3 Hv = FP(s * inversesqrt(len2));
  float NoH = FP(dot(N, Hv));
#if defined(USE_ROBUST_LOBE)
  float lobe = NoH > 0.0 ? robustLobe(oneMinusCos(N, Hv, NoH), u_shininess) : 0.0;
#else
  float lobe = specularLobe(NoH, u_shininess);
#endif
  return normalizeLobe(lobe);
}
