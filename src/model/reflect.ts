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
