// The specular lobe max(0, c)^n shared by Phong (c = r·v) and Blinn-Phong (c = n·h).
// Matches specularLobe() in src/model/phong.ts.
uniform float u_shininess;
#if defined(USE_NORMALIZED_LOBE)
// (n + 2) / 2π for Phong, (n + 8) / 8π for Blinn-Phong, computed once on the CPU:
// a narrower lobe must be brighter if it is to reflect the same energy.
uniform float u_lobeNormalization;
#endif

// Written as one selection rather than early returns: a GPU runs both sides of a branch for
// every pixel anyway, and SwiftShader pays for each comparison that a return would need.
float specularLobe(float c, float n) {
  float base = clamp(c, 0.0, 1.0);  // a base a rounding error above 1 grows without bound at large n
#if defined(USE_FP16)
  // n·log2(c) beyond −65504 is −∞ in a half float, and exp2(−∞) is NaN on some GPUs
  // (SwiftShader among them): a black pixel. −126: exp2 is then 0 in any precision.
  float lobe = FP(exp2(max(FP(n * FP(log2(base))), -126.0)));
#else
  float lobe = FP(exp2(FP(n * FP(log2(base)))));
#endif
  // a negative (or NaN) n is no lobe (rejected at input; 1/c otherwise); pow of a base ≤ 0 is
  // undefined (never pow(0, 0)); a base of 1 is 1 even for n = ∞ (∞ · 0 is NaN). n = 0 gives
  // exp2(0) = 1 for any base > 0: the n → 0⁺ limit.
  return n >= 0.0 && base > 0.0 ? (base < 1.0 ? lobe : 1.0) : 0.0;
}

#if defined(USE_ROBUST_LOBE)
// The same lobe from x = 1 − c, which the caller computes without cancellation
// (1 − cos φ = sin²φ / (1 + cos φ), with sin φ from a cross product). Near the peak a float c
// can only be 1, 1 − 6e-8, 1 − 1.2e-7, …, so pow(c, n) moves in steps of about n · 6e-8:
// 6 % per step at n = 10⁶. ln(1 − x) from its series for small x keeps every bit of x.
// Matches robustLobe() in src/model/phong.ts.
float robustLobe(float x, float n) {
  x = clamp(x, 0.0, 1.0);
  if (x >= 1.0) return 0.0;
  if (n == 0.0 || x == 0.0) return 1.0;
  // 0.01: the series' first left-out term, x⁵/5, is then below float's resolution of ln(1 − x)
  float lg = x < 0.01 ? -x * (1.0 + x * (0.5 + x * (1.0 / 3.0 + x * 0.25))) : log(1.0 - x);
  return FP(exp(max(FP(n * FP(lg)), -126.0)));   // −126: never exp(−∞) (see above)
}

// 1 − a·b for unit a, b with a·b > 0, from |a × b|² = sin² of their angle.
float oneMinusCos(vec3 a, vec3 b, float c) {
  vec3 s = FP(cross(a, b));
  return FP(FP(dot(s, s)) / (1.0 + c));
}
#endif

// The lobe scaled by its normalisation factor when the scene asks for it.
float normalizeLobe(float lobe) {
#if defined(USE_NORMALIZED_LOBE)
  return FP(lobe * u_lobeNormalization);
#else
  return lobe;
#endif
}
