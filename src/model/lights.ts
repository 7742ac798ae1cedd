import { clamp } from './vec.ts';

/**
 * Distance attenuation, slide 77, of a point or spot light: 1 / (a r² + b r + c),
 * with r the distance from the light to the shaded point in scene units.
 * OpenGL's names: k_q = a, k_l = b, k_c = c. Coefficients are ≥ 0 and not all zero (checked at
 * input). A denominator that reaches 0 (all zero, or r = 0 with c = 0) has no finite value; the
 * renderer then uses no attenuation (factor 1), and the panel says so. A denominator so small
 * that 1/d overflows a double (below 2⁻¹⁰²⁴: a subnormal k_c with k_l = k_q = 0, as the 5,000-action
 * fuzz typed, 5e-324) gives MAX_ATTENUATION instead of ∞, whose product with a zero colour
 * channel was NaN in every readout.
 */
export function attenuation(r: number, a: number, b: number, c: number): number {
  const d = a * r * r + b * r + c;
  if (!(d > 0) || !Number.isFinite(d)) return d === Infinity ? 0 : 1;
  return Math.min(1 / d, MAX_ATTENUATION);
}

/**
 * The largest attenuation factor: float32's largest value, the most the shader's 1/d can be
 * before it is infinite (any factor near it saturates every lit channel anyway). Finite times
 * every colour and coefficient, and summed over eight lights, it stays finite in a double.
 */
export const MAX_ATTENUATION = 3.4028234663852886e38;

/**
 * Spot light factor (slide 41, OpenGL's GL_SPOT_CUTOFF and GL_SPOT_EXPONENT):
 * (cos α)^e inside the cone, 0 outside, with α the angle between the spot axis and the
 * direction from the light to the point.
 *
 * @param cosAngle cos α
 * @param cutoffDeg cone half-angle in degrees, 0..90; 180 means no cone (a point light)
 * @param exponent e, 0..128; 0 gives uniform light inside the cone
 */
export function spotFactor(cosAngle: number, cutoffDeg: number, exponent: number): number {
  if (cutoffDeg >= 180) return 1;
  const c = clamp(cosAngle, -1, 1);
  if (c < spotCosCutoff(cutoffDeg)) return 0;
  if (exponent === 0) return 1;
  if (c <= 0) return 0;
  return Math.exp(exponent * Math.log(c));
}

/**
 * cos(cutoff) of a spot cone, as the renderer receives it (computed here in double, never in
 * the shader). 90° and beyond give exactly 0 (a half-space); 180 means no cone: −2, below every
 * cosine, so nothing is cut off.
 */
export function spotCosCutoff(cutoffDeg: number): number {
  if (cutoffDeg >= 180) return -2;
  if (cutoffDeg >= 90) return 0;
  return Math.cos((cutoffDeg * Math.PI) / 180);
}

/**
 * The exponent the renderer receives: with no cone (cutoff 180) OpenGL ignores the exponent and
 * the light is uniform, so 0 is passed.
 */
export function spotExponentUsed(cutoffDeg: number, exponent: number): number {
  return cutoffDeg >= 180 ? 0 : exponent;
}
