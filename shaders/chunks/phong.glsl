// Phong's specular term, slide 68: (r·v)^n with r = 2n(n·l) − l.
// GLSL's reflect() takes the incident direction (pointing at the surface): reflect(-l, n) == r.
// Matches reflectVector() in src/model/reflect.ts and phongSpecular() in src/model/phong.ts.
#include <lobe>

float specularTerm(vec3 N, vec3 V, vec3 L) {
  vec3 R = FP(reflect(-L, N));
  float RoV = FP(dot(R, V));
#if defined(USE_ROBUST_LOBE)
  float lobe = RoV > 0.0 ? robustLobe(oneMinusCos(R, V, RoV), u_shininess) : 0.0;
#else
  float lobe = specularLobe(RoV, u_shininess);
#endif
  return normalizeLobe(lobe);
}
