import { specularLobe } from '../../model/phong.ts';
import { angleBetweenDeg, mirrorDirection, reflectGlsl, reflectVector } from '../../model/reflect.ts';
import { cross, dot, length, rad, scale, type Vec3 } from '../../model/vec.ts';
import type { PanelValues } from '../../params/schema.ts';
import type { schema } from './schema.ts';

export const STEPS = [1, 2, 3, 4] as const;
export type Step = (typeof STEPS)[number];

export interface ReflectState {
  /** degrees, angle from N to L, counter-clockwise */
  theta: number;
  /** degrees, tilt of N from +y, counter-clockwise */
  ntilt: number;
  /** |N|: the formula assumes 1 */
  nlen: number;
  step: Step;
  /** n_shiny of the 3D view's lobe */
  n: number;
  gamma: boolean;
}

export type ReflectValues = PanelValues<typeof schema>;

/** The state: the values, with the step (an integer in 1..4: the parser and the controls see to it) as a Step. */
export function stateOf(v: ReflectValues): ReflectState {
  return { theta: v.theta, ntilt: v.ntilt, nlen: v.nlen, step: STEPS[v.step - 1]!, n: v.n, gamma: v.gamma };
}

/**
 * The frame: x right, y up, z out of the page (toward the reader); angles counter-
 * clockwise from +y. N = nlen·(−sin τ, cos τ), L = (−sin(τ+θ), cos(τ+θ)), both in z = 0.
 */
export function normalOf(s: Pick<ReflectState, 'ntilt' | 'nlen'>): Vec3 {
  const t = rad(s.ntilt);
  return [-s.nlen * Math.sin(t), s.nlen * Math.cos(t), 0];
}

export function lightOf(s: Pick<ReflectState, 'ntilt' | 'theta'>): Vec3 {
  const a = rad(s.ntilt + s.theta);
  return [-Math.sin(a), Math.cos(a), 0];
}

/** A unit vector at angle a (degrees, counter-clockwise from +y) in the plane z = 0. */
export function dirAt(aDeg: number): Vec3 {
  const a = rad(aDeg);
  return [-Math.sin(a), Math.cos(a), 0];
}

/**
 * The 3D view's viewer: a point eye in the plane of incidence, 25° to the right of the
 * untilted normal (angle −25°), EYE_DISTANCE from the marked surface point at the origin.
 * At the origin V = VIEWER exactly; elsewhere on the surface V = normalize(eye − p).
 */
export const VIEWER_ANGLE = -25;
export const VIEWER: Vec3 = dirAt(VIEWER_ANGLE);
export const EYE_DISTANCE = 2.4;
export const EYE: Vec3 = scale(VIEWER, EYE_DISTANCE);
/** Material of the 3D view's surface (a grey plastic; the lecture gives no values). */
export const KD: Vec3 = [0.45, 0.5, 0.6];
export const KS = 0.5;

/** Every quantity of the derivation, computed with the formulas exactly as written. */
export interface Derivation {
  N: Vec3;
  L: Vec3;
  /** N·L */
  ndotl: number;
  /** cos θ, from the angle itself */
  cosTheta: number;
  /** step 1 as written: P = N cos θ */
  pCos: Vec3;
  /** step 2 as written: P = N(N·L) (the readouts px, py) */
  P: Vec3;
  twoP: Vec3;
  /** step 4: R = 2N(N·L) − L */
  R: Vec3;
  rlen: number;
  /** degrees between N and L, and between N and R */
  angleIn: number;
  angleOut: number;
  /** the geometric projection of L on the line of N, N̂(N̂·L): P when |N| = 1 */
  trueP: Vec3;
  /** the true mirror direction of L about N̂ (unit): R when |N| = 1 */
  mirror: Vec3;
  /** degrees between R and the true mirror direction */
  rError: number;
  /** R·(N × L): zero when R lies in the plane of N and L */
  coplanar: number;
  /** GLSL's reflect(−L, N), I − 2(N·I)N with I = −L */
  glsl: Vec3;
  /** the 3D view at the marked point: v·r and (v·r)^n, with the formula's R */
  vdotr: number;
  spec: number;
}

export function derive(s: ReflectState): Derivation {
  const N = normalOf(s), L = lightOf(s);
  const ndotl = dot(N, L);
  const cosTheta = Math.cos(rad(s.theta));
  const P = scale(N, ndotl);
  const R = reflectVector(L, N);
  const nHatLen = length(N);
  const nHat = scale(N, 1 / nHatLen);
  const mirror = mirrorDirection(L, N);
  const vdotr = dot(VIEWER, R);
  return {
    N,
    L,
    ndotl,
    cosTheta,
    pCos: scale(N, cosTheta),
    P,
    twoP: scale(P, 2),
    R,
    rlen: length(R),
    angleIn: angleBetweenDeg(N, L),
    angleOut: angleBetweenDeg(N, R),
    trueP: scale(nHat, dot(nHat, L)),
    mirror,
    rError: angleBetweenDeg(R, mirror),
    coplanar: dot(R, cross(N, L)),
    glsl: reflectGlsl(scale(L, -1), N),
    vdotr,
    spec: specularLobe(vdotr, s.n),
  };
}

/** |R| and |L| agree, the angles agree: the tolerance of the live checks (double rounding). */
export const CHECK_TOL = 1e-9;

export function checks(d: Derivation): { angles: boolean; plane: boolean; length: boolean } {
  return {
    angles: Math.abs(d.angleIn - d.angleOut) <= CHECK_TOL * 180,
    plane: Math.abs(d.coplanar) <= CHECK_TOL * Math.max(1, d.rlen * length(d.N)),
    length: Math.abs(d.rlen - length(d.L)) <= CHECK_TOL,
  };
}

/** The line the panel shows is read from the shader itself; this is what it says. */
export const GLSL_LINE = 'vec3 R = reflect(-L, N);';

/** The line of the loaded fragment shader that computes R (so the panel shows the real code). */
export function shaderLine(src: string | undefined): string {
  const line = src?.split('\n').find((l) => /^\s*vec3 R = reflect\(/.test(l));
  return line ? line.trim() : GLSL_LINE;
}

