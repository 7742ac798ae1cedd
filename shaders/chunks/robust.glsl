// Guarded building blocks for stiff and degenerate inputs. Matches src/model/robust.ts.
// Use them where a scene needs them; each costs a few instructions more than the plain form.

// Unit vector along v, or `fallback` when v has no direction (zero, NaN, infinite).
// Dividing by the largest component first keeps the squared length in [1, 3]: in mediump
// (fp16, largest value 65504) the plain dot(v, v) of a vector 300 units long overflows to
// infinity, inversesqrt gives 0, and the light silently vanishes; a vector 1e-4 long
// underflows to 0 and normalize() returns NaN.
// Whether x is a finite number, read from its bits: compilers may fold isinf()/isnan() away.
bool isFiniteFloat(float x) { return (floatBitsToUint(x) & 0x7f800000u) != 0x7f800000u; }
bool isFiniteVec(vec3 v) { return isFiniteFloat(v.x) && isFiniteFloat(v.y) && isFiniteFloat(v.z); }

vec3 safeNormalize(vec3 v, vec3 fallback) {
  if (!isFiniteVec(v)) return fallback;        // max() may drop a NaN component
  vec3 a = abs(v);
  float m = FP(max(a.x, max(a.y, a.z)));
  if (!(m > 0.0) || !isFiniteFloat(m)) return fallback;   // no direction (fp16 under/overflow)
  vec3 w = FP(v / m);
  return FP(w * inversesqrt(FP(dot(w, w))));
}

// The specular lobe (cos φ)^n for the angle φ between two unit vectors a and b, in a form
// that also fits mediump: lobe.glsl's robustLobe (USE_ROBUST_LOBE, where present) fixes fp32
// but multiplies by n itself, which is not an fp16 number beyond 65504.
// (Phong: a = r, b = v; Blinn-Phong: a = n, b = h), accurate for stiff exponents.
// Matches angleLobe() in src/model/robust.ts.
//
// Plain pow(a·b, n) loses the lobe near its peak: a·b is rounded to a step of 2⁻²⁴ in highp
// (at n = 10⁶ the lobe becomes a staircase of about a dozen levels) and of 2⁻¹¹ in mediump
// (cos φ rounds to exactly 1 within about 1.3°, and the highlight collapses into a flat disc).
// Here 1 − cos φ comes from the cross product, |a × b|² / (1 + cos φ), which has no
// cancellation, and the exponent from n·ln(cos φ) = −n(1 − cos φ)·g with g = −ln(1 − s)/s.
// sqrtN = √n is computed on the CPU (n itself does not fit in fp16 beyond 65504); scaling the
// cross product by √n keeps every intermediate near 1 where the lobe is visible.
// sqrtN < 0 means "not a lobe" (negative n, rejected at input): 0.
float angleLobe(vec3 a, vec3 b, float sqrtN) {
  if (sqrtN < 0.0) return 0.0;
  float c = FP(dot(a, b));
  if (!(c > 0.0)) return 0.0;                 // the viewer is outside the lobe (and NaN)
  vec3 x = FP(cross(a, b));
  float onePlusC = FP(1.0 + min(c, 1.0));
  float s = FP(dot(x, x) / onePlusC);         // 1 − cos φ, without cancellation
  vec3 y = FP(sqrtN * x);
  float e = FP(dot(y, y) / onePlusC);         // n (1 − cos φ)
  // g = −ln(1 − s)/s = 1 + s/2 + s²/3 + …; the series is exact to 1e-6 below s = 1/64
  float g = s < 0.015625 ? FP(1.0 + s * (0.5 + s * (1.0 / 3.0))) : FP(-log(max(1.0 - s, 1e-30)) / s);
  return FP(exp(-FP(e * g)));
}

// Phong's (r·v)^n and Blinn-Phong's (n·h)^n through angleLobe. N, V, L unit vectors.
float anglePhongLobe(vec3 N, vec3 V, vec3 L, float sqrtN) {
  vec3 R = FP(reflect(-L, N));
  return angleLobe(R, V, sqrtN);
}

float angleBlinnLobe(vec3 N, vec3 V, vec3 L, float sqrtN) {
  vec3 Hv = safeNormalize(FP(L + V), vec3(0.0));   // l = −v: no halfway vector, no highlight
  return angleLobe(N, Hv, sqrtN);
}

// 1 / max(k_c + k_l r + k_q r², 1e-4): attenuationFactor() with the documented cap near r = 0
// (ATTENUATION_MIN_DENOMINATOR in src/model/robust.ts). Without it a light touching the
// surface with k_c = 0 divides by a denormal or 0: ∞, and ∞ · 0 = NaN in a zero colour channel.
// Continuous at r = 0 (d = 0, or a d flushed to 0, gives the cap). Coefficients that are not
// valid (negative or all 0, rejected at input) give no attenuation. Matches cappedAttenuation().
float cappedAttenuationFactor(vec3 kclq, float r) {
  if (!(kclq.x >= 0.0 && kclq.y >= 0.0 && kclq.z >= 0.0) || kclq.x + kclq.y + kclq.z == 0.0) return 1.0;
  float d = kclq.x + r * (kclq.y + r * kclq.z);
  return 1.0 / max(d, 1e-4);
}
