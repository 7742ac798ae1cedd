import type { Vec3 } from './vec.ts';

/**
 * How a lighting value becomes a displayed colour.
 *
 * Default: the value is written to the framebuffer as it is, clamped to [0, 1] (what OpenGL and
 * the lecture's percentages do). With gamma on, each channel is raised to 1/γ with γ = 2.2,
 * the display gamma correction of the lecture's review of monitors ("a^(1/γ)").
 */
export const DISPLAY_GAMMA = 2.2;

/**
 * The false colour for negative light (clamp off, slide 57): the magnitude shown in blue-cyan,
 * never silently black. Channels stay in the order r, g, b.
 */
export const NEGATIVE_COLOUR: Vec3 = [0, 0.5, 1];

export interface EncodeOptions {
  gamma: boolean;
}

/**
 * Displayed colour (0..1 per channel) of a lighting value c. A value with any negative channel
 * (possible only with the clamp off) is drawn in NEGATIVE_COLOUR scaled by its largest
 * magnitude.
 */
export function encodeColour(value: Vec3, o: EncodeOptions): Vec3 {
  // a NaN channel (a formula without a guard upstream) is shown as 0, never passed on
  const c: Vec3 = [value[0] === value[0] ? value[0] : 0, value[1] === value[1] ? value[1] : 0, value[2] === value[2] ? value[2] : 0];
  let out: Vec3;
  if (c[0] < 0 || c[1] < 0 || c[2] < 0) {
    const m = Math.min(1, Math.max(Math.abs(Math.min(c[0], 0)), Math.abs(Math.min(c[1], 0)), Math.abs(Math.min(c[2], 0))));
    out = [NEGATIVE_COLOUR[0] * m, NEGATIVE_COLOUR[1] * m, NEGATIVE_COLOUR[2] * m];
  } else {
    out = [Math.min(1, c[0]), Math.min(1, c[1]), Math.min(1, c[2])];
  }
  if (o.gamma) out = [Math.pow(out[0], 1 / DISPLAY_GAMMA), Math.pow(out[1], 1 / DISPLAY_GAMMA), Math.pow(out[2], 1 / DISPLAY_GAMMA)];
  return out;
}

/** The 8-bit level a framebuffer stores for x in [0, 1] (round to nearest). */
export function toByte(x: number): number {
  return Math.round(Math.min(1, Math.max(0, x)) * 255);
}
