import { toByte, encodeColour } from './encode.ts';
import { halfMaxAngle } from './phong.ts';

/**
 * When a view cannot show a parameter honestly. Pure functions for the panels: each returns
 * a number a test can check, and honestyNotes() turns them into sentences for the notice next
 * to the control (not role="alert": nothing was replaced, the picture is only limited).
 */

export type LobeModel = 'phong' | 'blinn';
export type Precision = 'highp' | 'mediump';

/**
 * Spacing of representable numbers just below 1, where a lobe base cos φ lives near the
 * peak: 2⁻²⁴ in single precision (highp), 2⁻¹¹ in half precision (mediump, fp16).
 */
export function ulpBelowOne(p: Precision): number {
  return p === 'highp' ? 2 ** -24 : 2 ** -11;
}

/**
 * Full width at half maximum, in pixels, of the highlight of the lobe cos^n on a sphere of
 * radius radiusPx seen head-on with light and eye along the view axis (the widest, most
 * central highlight). Phong's r turns twice as fast as the normal, so its highlight is half
 * the angular width of Blinn-Phong's: the normal's half-max angle is θ½/2 for Phong and θ½ for
 * Blinn-Phong, θ½ = halfMaxAngle(n). On screen the width is 2 R sin(normal angle).
 */
export function highlightWidthPx(model: LobeModel, n: number, radiusPx: number): number {
  const half = halfMaxAngle(n) * (Math.PI / 180);
  const normalAngle = model === 'phong' ? half / 2 : half;
  return 2 * radiusPx * Math.sin(Math.min(normalAngle, Math.PI / 2));
}

/**
 * True when a positive lighting value shows as 8-bit level 0 (below half a level, 1/510):
 * the light is there, the frame shows black. With gamma on the encoding lifts small values.
 */
export function belowOneLevel(value: number, gamma = false): boolean {
  if (!(value > 0)) return false;
  return toByte(encodeColour([value, value, value], { gamma })[0]) === 0;
}

/**
 * The largest step between neighbouring lobe values near the half maximum, as a fraction of
 * the peak, for a lobe evaluated in precision p:
 * - plain pow(c, n): c moves in steps of ulpBelowOne(p), so the lobe moves by about
 *   lobe · n · ulp = n · ulp / 2 at the half maximum (the staircase of the issue: at n = 10⁶
 *   in highp, 0.03 per step, a dozen levels across the highlight).
 * - the robust lobe: the angle itself is resolved to about ulp (a direction rounded to p), and
 *   |d lobe/dφ| = lobe · n tan φ ≈ n φ / 2 at the half maximum, φ = √(2 ln 2 / n).
 */
export function lobeStep(n: number, p: Precision, robust: boolean): number {
  if (!(n > 0)) return 0;
  const u = ulpBelowOne(p);
  if (!robust) return Math.min(1, (n * u) / 2);
  const phi = Math.sqrt((2 * Math.LN2) / n);
  return Math.min(1, 0.5 * n * phi * u);
}

/** Whether precision p resolves the lobe cos^n to better than one 8-bit level (1/255). */
export function resolvesLobe(n: number, p: Precision, robust: boolean): boolean {
  if (p === 'mediump' && !robust && n > 65504) return false; // n itself is not an fp16 number
  return lobeStep(n, p, robust) <= 1 / 255;
}

/**
 * Whether a scene needs the robust lobe (shaders/chunks/robust.glsl): only where plain pow
 * cannot resolve the lobe and the robust one can do better. Leave it out otherwise.
 */
export function needsRobustLobe(n: number, p: Precision): boolean {
  return !resolvesLobe(n, p, false);
}

export interface HonestyInput {
  model: LobeModel;
  /** n_shiny */
  n: number;
  /** radius of the sphere in device pixels */
  radiusPx: number;
  precision: Precision;
  /** whether the scene evaluates the robust lobe */
  robust: boolean;
  /** the brightest value the highlight reaches, k_s · I (before encoding) */
  peak?: number;
  gamma?: boolean;
}

export interface HonestyNote {
  /** the parameter the note belongs next to */
  param: string;
  kind: 'subpixel' | 'below-8bit' | 'precision';
  message: string;
}

/** Sentences for the notices next to the controls; empty when the view is honest. */
export function honestyNotes(o: HonestyInput, param = 'n'): HonestyNote[] {
  const out: HonestyNote[] = [];
  const w = highlightWidthPx(o.model, o.n, o.radiusPx);
  if (w < 1) {
    out.push({ param, kind: 'subpixel', message: `At n = ${o.n} the highlight is ${w.toPrecision(2)} pixels wide: narrower than one pixel at this size, so the view can miss it or show it as a single dot.` });
  }
  if (o.peak !== undefined && belowOneLevel(o.peak, o.gamma)) {
    out.push({ param, kind: 'below-8bit', message: `The highlight's peak (${o.peak.toPrecision(2)}) is below one 8-bit level: the screen shows black where there is light.` });
  }
  if (!resolvesLobe(o.n, o.precision, o.robust)) {
    const what = o.precision === 'mediump' ? 'mediump (a phone’s half precision)' : 'highp (single precision)';
    out.push({ param, kind: 'precision', message: `In ${what} the lobe at n = ${o.n} is drawn in visible steps${o.robust ? '' : ' (the plain pow)'}: the picture is not the formula.` });
  }
  return out;
}

/**
 * A note for a value the frame cannot show: light that encodes to 8-bit level 0. `value` is
 * the brightest channel of the lit colour; `what` says where (e.g. "the centre").
 */
export function belowOneLevelNote(param: string, value: number, what: string, gamma = false): HonestyNote | null {
  if (!belowOneLevel(value, gamma)) return null;
  return { param, kind: 'below-8bit', message: `${what} receives ${value.toPrecision(2)}: below one 8-bit level (1/255), so the screen shows black where there is light.` };
}
