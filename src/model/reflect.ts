import { dot, scale, sub, type Vec3 } from './vec.ts';

/**
 * The reflection vector of slides 68–72: R = 2N(N·L) − L.
 * L points from the surface toward the light, N is the surface normal; both should be unit
 * length ("always normalize"): with |N| ≠ 1 this formula, exactly as written, gives a vector of
 * the wrong length and direction, which the reflect panel shows on purpose.
 */
export function reflectVector(l: Vec3, n: Vec3): Vec3 {
  return sub(scale(n, 2 * dot(n, l)), l);
}

/**
 * GLSL's reflect(I, N) = I − 2(N·I)N, for the incident direction I pointing at the surface.
 * reflectGlsl(−L, N) equals reflectVector(L, N) for unit N.
 */
export function reflectGlsl(i: Vec3, n: Vec3): Vec3 {
  return sub(i, scale(n, 2 * dot(n, i)));
}

/**
 * The true mirror direction of L about the line of N, whatever |N|: 2N̂(N̂·L) − L with
 * N̂ = N/|N|. Equals reflectVector(l, n) when |N| = 1; a zero N has no mirror (zero vector).
 */
export function mirrorDirection(l: Vec3, n: Vec3): Vec3 {
  const len = Math.hypot(n[0], n[1], n[2]);
  if (!(len > 0) || !Number.isFinite(len)) return [0, 0, 0];
  return reflectVector(l, scale(n, 1 / len));
}

/**
 * Angle between a and b in degrees (0..180), from atan2(|a×b|, a·b): accurate near 0° and
 * 180°, where acos of the normalised dot product loses half its digits. 0 when either is zero.
 */
export function angleBetweenDeg(a: Vec3, b: Vec3): number {
  const cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2], cz = a[0] * b[1] - a[1] * b[0];
  const s = Math.hypot(cx, cy, cz), c = dot(a, b);
  if (s === 0 && c === 0) return 0;
  return (Math.atan2(s, c) * 180) / Math.PI;
}
