import { cosDeg } from './lambert.ts';
import { attenuation } from './lights.ts';
import { cross, dot, type Vec3 } from './vec.ts';

/**
 * Guarded forms of the lecture's formulas for stiff and degenerate inputs, the double-precision
 * twins of shaders/chunks/robust.glsl and spot.glsl. None changes an answer where the plain
 * formula is well defined.
 */

/**
 * Unit vector along v, or `fallback` when v has no direction (zero, NaN or infinite
 * components). Divides by the largest component first, as the shader must in fp16.
 */
export function safeNormalize(v: Vec3, fallback: Vec3 = [0, 0, 0]): Vec3 {
  const m = Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));
  if (!(m > 0) || !Number.isFinite(m)) return fallback;
  const w: Vec3 = [v[0] / m, v[1] / m, v[2] / m];
  const len = Math.sqrt(dot(w, w));
  return [w[0] / len, w[1] / len, w[2] / len];
}

/**
 * The smallest attenuation denominator a renderer should use: attenuation capped at 10⁴.
 * A documented change of the model near r = 0: the slide's 1/(a r² + b r + c) grows without
 * bound as the light touches the surface with c = 0, and in single precision a denominator
 * below ~1e-38 makes it infinite (∞ times a zero colour channel is NaN). A factor above 10⁴
 * saturates every lit channel anyway, so the cap changes no displayed colour.
 */
export const ATTENUATION_MIN_DENOMINATOR = 1e-4;

/**
 * attenuation() with the renderer's cap: 1 / max(a r² + b r + c, 10⁻⁴). It is continuous at
 * r = 0: where attenuation() jumps to "no attenuation" (d = 0 with c = 0) the cap gives its
 * limit, 10⁴, also when fp32 flushes a tiny d to 0. Coefficients that are not valid (negative,
 * NaN or all 0: rejected at input) give no attenuation, as in attenuation().
 * Matches cappedAttenuationFactor() in shaders/chunks/robust.glsl.
 */
export function cappedAttenuation(r: number, a: number, b: number, c: number): number {
  if (!(a >= 0 && b >= 0 && c >= 0) || a + b + c === 0) return 1;
  const d = a * r * r + b * r + c;
  if (!(d >= 0)) return attenuation(r, a, b, c); // r NaN
  if (d < ATTENUATION_MIN_DENOMINATOR) return 1 / ATTENUATION_MIN_DENOMINATOR;
  return attenuation(r, a, b, c);
}

/**
 * √n for the shader's robust lobe (u_sqrtShininess), computed here because n up to 10⁶ does
 * not fit in fp16. −1 marks "not a lobe" (n < 0 or NaN, rejected at input).
 */
export function lobeSqrtN(n: number): number {
  return n >= 0 ? Math.sqrt(n) : -1;
}

/**
 * (cos φ)^n for the angle φ between unit vectors a and b, accurate for stiff n:
 * 1 − cos φ = |a × b|² / (1 + cos φ) has no cancellation near the peak, and
 * (cos φ)^n = exp(n · log1p(−(1 − cos φ))). Same limits as specularLobe(): 0 where cos φ ≤ 0,
 * 1 at n = 0 inside the lobe, 0 for n < 0.
 */
export function angleLobe(a: Vec3, b: Vec3, n: number): number {
  if (!(n >= 0)) return 0;
  const c = dot(a, b);
  if (!(c > 0)) return 0;
  if (n === 0) return 1;
  const x = cross(a, b);
  const s = Math.min(1, dot(x, x) / (1 + Math.min(c, 1)));
  return Math.exp(n * Math.log1p(-s));
}

/**
 * smoothstep(e0, e1, x) for e0 < e1, and a hard step at e0 when the edges meet or cross
 * (GLSL leaves smoothstep undefined for e0 ≥ e1: a zero-width soft edge).
 */
export function softEdge(e0: number, e1: number, x: number): number {
  if (!(e1 > e0)) return x >= e0 ? 1 : 0;
  const t = Math.min(1, Math.max(0, (x - e0) / (e1 - e0)));
  return t * t * (3 - 2 * t);
}

/**
 * cos of a spot cutoff for the shader's cosCutoff uniform, in double with cos 90° = 0 exactly
 * (single-precision cos(radians(90.0)) is −4.4e-8, which lets light through behind the
 * spot's plane). 180° (no cone) gives −2, which the shader reads as "no cone". The same rule
 * as spotCosCutoff() on the lights branch.
 */
export function cosCutoffForShader(cutoffDeg: number): number {
  if (cutoffDeg >= 180) return -2;
  return cutoffDeg >= 90 ? 0 : cosDeg(cutoffDeg);
}

/** A 3×3 matrix, column-major like GLSL's mat3 (m[3c + r] is row r of column c). */
export type Mat3 = readonly [number, number, number, number, number, number, number, number, number];

/**
 * The normal matrix: inverse transpose of the model-view's upper 3×3, column-major. Under a
 * non-uniform scale the matrix itself tilts normals off their surface; the inverse transpose
 * keeps them perpendicular. A singular matrix (a scale of 0) has no normal matrix: the
 * identity is returned.
 */
export function normalMatrix(m: Mat3): Mat3 {
  const M = (r: number, c: number): number => m[3 * c + r]!;
  const minor = (r: number, c: number): number => {
    const rs = [0, 1, 2].filter((k) => k !== r), cs = [0, 1, 2].filter((k) => k !== c);
    return M(rs[0]!, cs[0]!) * M(rs[1]!, cs[1]!) - M(rs[0]!, cs[1]!) * M(rs[1]!, cs[0]!);
  };
  const cof = (r: number, c: number): number => ((r + c) % 2 ? -1 : 1) * minor(r, c);
  const det = M(0, 0) * cof(0, 0) + M(0, 1) * cof(0, 1) + M(0, 2) * cof(0, 2);
  if (!(Math.abs(det) > 0) || !Number.isFinite(det)) return [1, 0, 0, 0, 1, 0, 0, 0, 1];
  // (M⁻¹)ᵀ = cofactor matrix / det; written column-major
  const out: number[] = [];
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) out.push(cof(r, c) / det);
  return out as unknown as Mat3;
}
