import type { Vec3 } from './vec.ts';

/**
 * Cool-to-warm ("Gooch") shading, slide 105, after Gooch, Gooch, Shirley and Cohen, "A
 * Non-Photorealistic Lighting Model for Automatic Technical Illustration", SIGGRAPH 1998.
 *
 * Conventions (README): `n` is the unit surface normal, `l` the unit direction from the surface
 * toward the light, both in the same space. n·l is used as it is, never clamped: the side facing
 * away from the light (n·l < 0) still changes colour with its orientation, which is the point of
 * the model. Colours are linear RGB in 0..1, written to the framebuffer as computed (clamped).
 */

/**
 * The warm weight k_w = (1 + n·l) / 2 of slide 105: 1 where the surface faces the light, 1/2
 * where the light grazes it, 0 where it faces exactly away. `nDotL` in −1..1 (unclamped).
 */
export function warmWeight(nDotL: number): number {
  return (1 + nDotL) / 2;
}

/** c = k_w·c_w + (1 − k_w)·c_c, slide 105, per channel. */
export function coolToWarm(nDotL: number, cool: Vec3, warm: Vec3): Vec3 {
  const kw = warmWeight(nDotL);
  return [kw * warm[0] + (1 - kw) * cool[0], kw * warm[1] + (1 - kw) * cool[1], kw * warm[2] + (1 - kw) * cool[2]];
}

/** The paper's parameters (its section 4.2): a blue and a yellow tone and how much of k_d each takes. */
export interface GoochPaperParams {
  /** k_blue = (0, 0, b), 0..1 */
  b: number;
  /** k_yellow = (y, y, 0), 0..1 */
  y: number;
  /** share of the surface colour k_d in the cool colour, 0..1 */
  alpha: number;
  /** share of the surface colour k_d in the warm colour, 0..1 */
  beta: number;
  /** the surface's diffuse colour k_d */
  kd: Vec3;
}

/**
 * The paper's cool and warm colours: k_cool = k_blue + α·k_d, k_warm = k_yellow + β·k_d with
 * k_blue = (0, 0, b) and k_yellow = (y, y, 0). They may exceed 1 in a channel (b + α·k_d);
 * the frame clamps, the readouts do not.
 */
export function goochPaperColours(p: GoochPaperParams): { cool: Vec3; warm: Vec3 } {
  return {
    cool: [p.alpha * p.kd[0], p.alpha * p.kd[1], p.b + p.alpha * p.kd[2]],
    warm: [p.y + p.beta * p.kd[0], p.y + p.beta * p.kd[1], p.beta * p.kd[2]],
  };
}

/**
 * The paper's shading with its own colours, blended by the slide's k_w: warm toward the light.
 * (The paper prints I = ((1 + l·n)/2)·k_cool + (1 − (1 + l·n)/2)·k_warm; its figures have the
 * warm colour toward the light, which is the slide's form with l toward the light. The lab
 * follows the figures and the slide, and says so on screen.)
 */
export function goochPaper(nDotL: number, p: GoochPaperParams): Vec3 {
  const { cool, warm } = goochPaperColours(p);
  return coolToWarm(nDotL, cool, warm);
}
