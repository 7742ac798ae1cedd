import { clamp, dot, rad, type Vec3 } from './vec.ts';

/**
 * Lambert's cosine law (lecture slides 53–56): the energy arriving per unit area of a surface
 * lit by a parallel beam at angle θ from the normal is E₀ = E · cos θ (slide 55's letters: E what the beam
 * carries per unit of its cross-section, E₀ what the surface receives), because the beam's
 * footprint grows as 1 / cos θ.
 *
 * @param thetaDeg angle between the surface normal and the direction toward the light, degrees
 *   (any real value; −180..180 at the interface).
 * @param clampNegative true applies the renderer's max(0, ·): light from behind the surface
 *   contributes nothing (slide 57, "why only 0° to 90°").
 * @returns E₀ / E, dimensionless: in [0, 1] with the clamp, in [−1, 1] without.
 */
export function lambertRatio(thetaDeg: number, clampNegative = true): number {
  const c = cosDeg(thetaDeg);
  return clampNegative ? Math.max(0, c) : c;
}

/**
 * cos of an angle in degrees, exact at the landmarks (±90° gives 0, not 6.1e-17), so that a
 * grazing light gives exactly no light rather than a rounding error.
 */
export function cosDeg(thetaDeg: number): number {
  const r = ((thetaDeg % 360) + 360) % 360;
  if (r === 90 || r === 270) return 0;
  if (r === 0) return 1;
  if (r === 180) return -1;
  return Math.cos(rad(thetaDeg));
}

/**
 * Diffuse reflection, slide 56: I_diffuse = k_d · I_light · (n · l).
 * n and l are unit vectors in the same space; l points from the surface toward the light.
 * No 1/π: the lecture's model, as OpenGL computed it.
 *
 * @param kd diffuse coefficient, 0..1 (per channel when used per channel)
 * @param intensity I_light, the light's intensity, ≥ 0 (0..2 at the interface)
 * @param nDotL cosine of the angle of incidence
 * @param clampNegative apply max(0, n·l)
 */
export function lambertDiffuse(kd: number, intensity: number, nDotL: number, clampNegative = true): number {
  const c = clampNegative ? Math.max(0, nDotL) : nDotL;
  return kd * intensity * c;
}

/** n · l for unit vectors, clamped to [−1, 1] so that rounding never produces |cos| > 1. */
export function cosIncidence(n: Vec3, l: Vec3): number {
  return clamp(dot(n, l), -1, 1);
}
