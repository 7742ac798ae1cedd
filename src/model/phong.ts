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

/** The specular term of Blinn-Phong, slide 75: k_s · I_light · max(0, n·h)^n, masked by n·l > 0. */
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

/**
 * Energy normalisation of the Blinn-Phong lobe, (n + 8) / 8π: the usual close approximation
 * (Akenine-Möller, Haines, Hoffman, Real-Time Rendering, 3rd ed., §7.6).
 */
export function blinnNormalization(n: number): number {
  return (Math.max(0, n) + 8) / (8 * Math.PI);
}

/**
 * Blinn-Phong's lobe in the plane of incidence, as a function of φ (degrees), the angle between
 * v and r: with l at −θ and v at θ + φ from n, h = (l + v)/|l + v| sits φ/2 from n, so the lobe
 * is (cos(φ/2))^n. Zero once φ/2 reaches ±90° (h below the surface).
 */
export function blinnLobeAngle(phiDeg: number, n: number): number {
  return phongLobeAngle(phiDeg / 2, n);
}

/**
 * Half-maximum angle in φ (degrees between v and r) of the current model's in-plane lobe:
 * Phong acos(2^(−1/n)); Blinn-Phong twice that, since its base is cos(φ/2).
 */
export function halfMaxAngleOf(model: 'phong' | 'blinn', n: number): number {
  return model === 'phong' ? halfMaxAngle(n) : 2 * halfMaxAngle(n);
}

/**
 * The Blinn-Phong exponent m that matches Phong's cos^n lobe in the plane of incidence at its
 * half maximum: cos(φ½/2)^m = 1/2 with φ½ = acos(2^(−1/n)), so m = −ln 2 / ln cos(φ½/2).
 * Near the peak ln cos x ≈ −x²/2, so m → 4n as n grows (the tails still differ).
 * n ≤ 0 gives n (no falloff to match).
 */
export function blinnMatchingExponent(n: number): number {
  if (!(n > 0)) return Math.max(0, n || 0);
  const half = (halfMaxAngle(n) * Math.PI) / 180;
  const s = Math.sin(half / 4);
  // ln cos(φ½/2) = log1p(−2 sin²(φ½/4)): accurate when φ½ is tiny (huge n)
  return -Math.LN2 / Math.log1p(-2 * s * s);
}

/**
 * Round x to the nearest half float (IEEE 754 binary16, ties to even), as GLSL's
 * unpackHalf2x16(packHalf2x16(x)) does: 11 significant bits, subnormals below 2⁻¹⁴,
 * ±Infinity beyond 65504. The model of shaders/chunks/fp16.glsl's FP(x).
 */
export function roundHalf(x: number): number {
  if (!Number.isFinite(x) || x === 0) return x;
  const a = Math.abs(x);
  if (a >= 65520) return Math.sign(x) * Infinity; // 65520 = 65504 + half an ulp
  let e = Math.floor(Math.log2(a));
  if (2 ** e > a) e--;
  else if (2 ** (e + 1) <= a) e++;
  if (e < -14) e = -14; // subnormal: fixed spacing 2^−24
  const ulp = 2 ** (e - 10);
  const q = a / ulp;
  let r = Math.round(q);
  if (q - Math.floor(q) === 0.5 && r % 2 !== 0) r -= 1;
  return Math.sign(x) * r * ulp;
}

/**
 * The lobe as the shader computes it with USE_FP16 (shaders/chunks/lobe.glsl): the base and
 * every intermediate rounded to a half float, FP(exp2(FP(n · FP(log2 c)))).
 * Near the peak the base can only be 1 or 1 − 2⁻¹¹, 1 − 2·2⁻¹¹, …, so the lobe takes the steps
 * 1, e^(−n·2⁻¹¹), …: for n above about 8 the first step is more than one level of 255.
 */
export function specularLobeHalf(c: number, n: number): number {
  if (!(n >= 0)) return 0;
  const base = clamp(roundHalf(c), 0, 1);
  if (base <= 0) return 0;
  if (n === 0 || base === 1) return 1;
  return roundHalf(Math.pow(2, roundHalf(n * roundHalf(Math.log2(base)))));
}

/** The first step down from the peak of the fp16 lobe: 1 − (1 − 2⁻¹¹)^n. */
export function halfLobeFirstStep(n: number): number {
  if (!(n > 0)) return 0;
  return -Math.expm1(n * Math.log1p(-(2 ** -11)));
}

/**
 * Robust lobe from x = 1 − c (c the lobe base) computed without cancellation, e.g. from a cross
 * product: 1 − cos φ = sin²φ / (1 + cos φ). (1 − x)^n = exp(n · log1p(−x)).
 * Matches robustLobe() in shaders/chunks/lobe.glsl (USE_ROBUST_LOBE).
 */
export function robustLobe(oneMinusC: number, n: number): number {
  if (!(n >= 0)) return 0;
  const x = clamp(oneMinusC, 0, 1);
  if (x >= 1) return 0;
  if (n === 0 || x === 0) return 1;
  return Math.exp(n * Math.log1p(-x));
}
