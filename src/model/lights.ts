import { clamp } from './vec.ts';

/**
 * The smallest denominator the renderer uses, so attenuation is capped at 10⁴. A documented
 * change of the model near r = 0: the slide's 1/(a r² + b r + c) grows without bound as the
 * light touches the surface with c = 0 (and overflows single precision to infinity, which
 * times a zero colour channel is NaN). Any factor above 10⁴ saturates every lit channel
 * anyway, so the cap changes no displayed colour.
 */
export const ATTENUATION_MIN_DENOMINATOR = 1e-4;

/**
 * Distance attenuation of a point or spot light, slide 77: 1 / (a r² + b r + c),
 * with r the distance from the light to the shaded point in scene units.
 * OpenGL's names: k_q = a, k_l = b, k_c = c. Coefficients are ≥ 0 and not all zero (checked at
 * input); coefficients that are not (all zero, negative, NaN) give no attenuation (factor 1),
 * and the panel says so. The denominator is capped below at ATTENUATION_MIN_DENOMINATOR; an
 * infinite one (r → ∞) gives 0.
 */
export function attenuation(r: number, a: number, b: number, c: number): number {
  if (!(a >= 0 && b >= 0 && c >= 0) || a + b + c === 0) return 1;
  const d = a * r * r + b * r + c;
  if (d === Infinity) return 0;
  if (!(d >= 0)) return 1; // r was NaN
  return 1 / Math.max(d, ATTENUATION_MIN_DENOMINATOR);
}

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
  const cosCut = cutoffDeg >= 90 ? 0 : Math.cos((cutoffDeg * Math.PI) / 180);
  if (c < cosCut) return 0;
  if (exponent === 0) return 1;
  if (c <= 0) return 0;
  return Math.exp(exponent * Math.log(c));
}
