// The specular lobe max(0, c)^n shared by Phong (c = r·v) and Blinn-Phong (c = n·h).
// Matches specularLobe() in src/model/phong.ts.
uniform float u_shininess;

float specularLobe(float c, float n) {
  float base = clamp(c, 0.0, 1.0);  // a base a rounding error above 1 grows without bound at large n
  if (base <= 0.0) return 0.0;      // pow of a negative base is undefined
  if (n == 0.0 || base == 1.0) return 1.0;  // the n → 0⁺ limit; never pow(0, 0)
  return FP(exp2(FP(n * FP(log2(base)))));
}
