import { add, clamp, dot, length, scale, type Vec3 } from './vec.ts';

/**
 * The specular lobe shared by Phong and Blinn-Phong: max(0, c)^n for a lobe base c
 * (c = v·r for Phong, slide 68; c = n·h for Blinn-Phong, slide 75).
 *
 * Defined for every input:
 * - c is clamped to [0, 1]: a base a rounding error above 1 would otherwise grow without
 *   bound at large n ((1 + 2⁻²³)^10⁶ ≈ 1.13), and pow of a negative base is undefined.
 * - n = 0 is the limit n → 0⁺: 1 where c > 0, 0 where c ≤ 0 (never pow(0, 0)).
 * - n < 0 is not a lobe; it is rejected at input, and returns 0 here.
 * - evaluated as exp(n · ln c), which stays accurate for n up to 10⁶ and beyond in double.
 *
 * @param c lobe base (cosine), any real
 * @param n n_shiny, ≥ 0, dimensionless
 * @returns the lobe value in [0, 1]
 */
export function specularLobe(c: number, n: number): number {
  if (!(n >= 0)) return 0;
  const base = clamp(c, 0, 1);
  if (base <= 0) return 0;
  if (n === 0 || base === 1) return 1;
  return Math.exp(n * Math.log(base));
}

/**
 * Phong's (cos φ)^n_shiny with φ the angle between v and r, in degrees (slide 65).
 * Uses 1 − cos φ = 2 sin²(φ/2) so that the lobe near the peak is accurate for huge n.
 */
export function phongLobeAngle(phiDeg: number, n: number): number {
  const phi = (phiDeg * Math.PI) / 180;
  if (Math.abs(phiDeg) >= 90) return 0; // cos φ ≤ 0: the viewer is outside the lobe
  if (!(n >= 0)) return 0;
  if (n === 0) return 1;
  const s = Math.sin(phi / 2);
  // ln(cos φ) = ln(1 − 2 sin²(φ/2)) = log1p(−2 sin²(φ/2)): no cancellation near φ = 0.
  return Math.exp(n * Math.log1p(-2 * s * s));
}

/**
 * The half-maximum angle of the lobe cos^n: the φ (degrees) where (cos φ)^n = 1/2,
 * φ = acos(2^(−1/n)) computed as 2·asin(sqrt((1 − 2^(−1/n)) / 2)) to keep precision at huge n.
 * n = 0 has no falloff: 90° (the lobe is 1 on the whole hemisphere).
 */
export function halfMaxAngle(n: number): number {
  if (!(n > 0)) return 90;
  const oneMinusCos = -Math.expm1(-Math.LN2 / n); // 1 − 2^(−1/n)
  return (2 * Math.asin(Math.sqrt(oneMinusCos / 2)) * 180) / Math.PI;
}

/**
 * Halfway vector of Blinn-Phong (slide 75): h = (l + v) / |l + v|. The lecture writes
 * (l + v) / 2, which is not unit length: it must still be normalised.
 * l = −v has no halfway direction: the zero vector is returned and the lobe is 0.
 */
export function halfVector(l: Vec3, v: Vec3): Vec3 {
  const s = add(l, v);
  const len = length(s);
  if (!(len > 1e-12)) return [0, 0, 0]; // 1e-12: l and v are opposite to double rounding
  return scale(s, 1 / len);
}

/** Phong specular term, slide 68: k_s · I_light · max(0, v·r)^n, masked by n·l > 0. */
export function phongSpecular(ks: number, intensity: number, v: Vec3, r: Vec3, nDotL: number, n: number): number {
  if (!(nDotL > 0)) return 0;
  return ks * intensity * specularLobe(dot(v, r), n);
}

/** Blinn-Phong specular term, slide 75: k_s · I_light · max(0, n·h)^n, masked by n·l > 0. */
export function blinnSpecular(ks: number, intensity: number, normal: Vec3, l: Vec3, v: Vec3, n: number): number {
  if (!(dot(normal, l) > 0)) return 0;
  return ks * intensity * specularLobe(dot(normal, halfVector(l, v)), n);
}

/**
 * Energy normalisation of the Phong lobe, (n + 2) / 2π: the factor that makes the cosine-
 * weighted integral of the lobe over the hemisphere equal 1 (Lewis 1994). Physically based
 * highlights grow brighter as they grow narrower.
 */
export function phongNormalization(n: number): number {
  return (Math.max(0, n) + 2) / (2 * Math.PI);
}
