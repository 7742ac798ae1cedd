import { converter, displayable } from 'culori';
import { chromaticity, cmf, cmyOf, gammaCorrect, hsvOf, metamerOf, monitorDisplayed, smoothSpectrum, tristimulus, WAVELENGTHS, yiqOf, type Hsv, type Rgb } from '../../model/colour.ts';
import type { PanelValues } from '../../params/schema.ts';
import type { schema } from './schema.ts';

// culori (not the slides' formulas): sRGB ↔ CIE XYZ with the D65 white
const toRgb = converter('rgb');
const toXyz = converter('xyz65');

export interface ColourState {
  rgb: Rgb;
  gamma: number;
  a: number;
  peak: number;
  width: number;
}

export type ColourValues = PanelValues<typeof schema>;

/** The state: the values, with the monitor's γ by its name in the model (gamma is the lab's switch). */
export function stateOf(v: ColourValues): ColourState {
  return { rgb: v.rgb, gamma: v.monitor_gamma, a: v.a, peak: v.peak, width: v.width };
}

/** sRGB's white in XYZ (D65, Y = 1), from culori. */
const WHITE = toXyz({ mode: 'rgb', r: 1, g: 1, b: 1 });

/**
 * The sRGB colour (0..1, display-encoded) of tristimulus values computed under an equal-energy
 * light: first scaled channel by channel so that the perfect white reflector becomes sRGB's
 * white (a plain "XYZ scaling" chromatic adaptation), then converted by culori. Out-of-gamut
 * colours are clamped for showing, and say so.
 */
export function srgbOfXyz(xyz: readonly [number, number, number]): { rgb: [number, number, number]; inGamut: boolean } {
  const c = toRgb({ mode: 'xyz65', x: xyz[0] * WHITE.x, y: xyz[1] * WHITE.y, z: xyz[2] * WHITE.z });
  const inGamut = displayable(c);
  const k = (x: number): number => Math.min(1, Math.max(0, Number.isFinite(x) ? x : 0));
  return { rgb: [k(c.r), k(c.g), k(c.b)], inGamut };
}

/** Chromaticity (x, y) of an sRGB colour (display-encoded, 0..1), by culori's sRGB → XYZ. */
export function xyOfSrgb(rgb: Rgb): [number, number] {
  const c = toXyz({ mode: 'rgb', r: rgb[0], g: rgb[1], b: rgb[2] });
  return chromaticity([c.x, c.y, c.z]);
}

/** The spectral locus (x, y of monochromatic light, 400–700 nm) by the CIE fit. */
export const LOCUS: ReadonlyArray<readonly [number, number, number]> = WAVELENGTHS.filter((l) => l >= 400 && l <= 700).map((l) => {
  const [x, y] = chromaticity(cmf(l));
  return [l, x, y] as const;
});

/** The sRGB primaries' chromaticities (the gamut triangle). */
export const SRGB_PRIMARIES: ReadonlyArray<readonly [number, number]> = [xyOfSrgb([1, 0, 0]), xyOfSrgb([0, 1, 0]), xyOfSrgb([0, 0, 1])];

export interface ColourResult {
  cmy: [number, number, number];
  hsv: Hsv;
  yiq: [number, number, number];
  displayed: number;
  corrected: number;
  spectrum: number[];
  metamer: number[];
  xyz: [number, number, number];
  xyzMetamer: [number, number, number];
  xy: [number, number];
  srgb: { rgb: [number, number, number]; inGamut: boolean };
  xyColour: [number, number];
}

export function compute(s: ColourState): ColourResult {
  const spectrum = smoothSpectrum(s.peak, s.width);
  const metamer = metamerOf(spectrum);
  const xyz = tristimulus(spectrum);
  return {
    cmy: cmyOf(s.rgb),
    hsv: hsvOf(s.rgb),
    yiq: yiqOf(s.rgb),
    displayed: monitorDisplayed(s.a, s.gamma),
    corrected: gammaCorrect(s.a, s.gamma),
    spectrum,
    metamer,
    xyz,
    xyzMetamer: tristimulus(metamer),
    xy: chromaticity(xyz),
    srgb: srgbOfXyz(xyz),
    xyColour: xyOfSrgb(s.rgb),
  };
}
