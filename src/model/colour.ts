/**
 * Colour models of the lecture's review (slides 17–27), in double precision.
 *
 * Colours are (r, g, b) amounts in 0..1, the slides' RGB cube (slide 23). Nothing here knows of a
 * display: the monitor's response is its own function (slide 27). Conversions that are not the
 * slides' formulas (XYZ → sRGB) live in the colour panel, done by culori.
 */
export type Rgb = readonly [number, number, number];

/** Slide 24: subtractive primaries, [C, M, Y] = [1, 1, 1] − [R, G, B]. */
export function cmyOf(rgb: Rgb): [number, number, number] {
  return [1 - rgb[0], 1 - rgb[1], 1 - rgb[2]];
}

export interface Hsv {
  /** hue, degrees in [0, 360); 0 for a grey (hue is undefined there) */
  h: number;
  /** saturation: how far from grey, 0..1; 0 for black */
  s: number;
  /** value: how far from black, 0..1 */
  v: number;
}

/**
 * Slide 25: hue, saturation, value, the hexcone model (A. R. Smith, "Color gamut transform pairs",
 * SIGGRAPH 1978). v = max, s = (max − min)/max, and the hue is an angle around the grey axis,
 * measured in the sextant of the largest channel. The max, the division and the case split by
 * the largest channel are why "no matrix alone" converts RGB to HSV.
 */
export function hsvOf(rgb: Rgb): Hsv {
  const [r, g, b] = rgb;
  const max = Math.max(r, g, b), min = Math.min(r, g, b), chroma = max - min;
  const v = max;
  const s = max > 0 ? chroma / max : 0;
  if (chroma === 0) return { h: 0, s, v };
  let sextant: number; // hue / 60°, from the largest channel
  if (max === r) sextant = (g - b) / chroma;
  else if (max === g) sextant = 2 + (b - r) / chroma;
  else sextant = 4 + (r - g) / chroma;
  const h = (sextant * 60 + 360) % 360;
  return { h, s, v };
}

/** The inverse of hsvOf: the hexcone walked back from the hue's sextant. */
export function rgbOfHsv(hsv: Hsv): [number, number, number] {
  const { s, v } = hsv;
  const h = (((hsv.h % 360) + 360) % 360) / 60;
  const i = Math.floor(h), f = h - i;
  const p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (i) {
    case 0: return [v, t, p];
    case 1: return [q, v, p];
    case 2: return [p, v, t];
    case 3: return [p, q, v];
    case 4: return [t, p, v];
    default: return [v, p, q];
  }
}

/** Slide 26: the lecture's RGB → YIQ matrix, rows Y, I, Q (NTSC colour television). */
export const YIQ_MATRIX: readonly (readonly [number, number, number])[] = [
  [0.3, 0.59, 0.11],
  [0.6, -0.28, -0.32],
  [0.21, -0.52, 0.31],
];

/** Slide 26: [Y, I, Q] = YIQ_MATRIX · [R, G, B]. Y is the luminance a black-and-white set shows. */
export function yiqOf(rgb: Rgb): [number, number, number] {
  const row = (k: number): number => YIQ_MATRIX[k]![0] * rgb[0] + YIQ_MATRIX[k]![1] * rgb[1] + YIQ_MATRIX[k]![2] * rgb[2];
  return [row(0), row(1), row(2)];
}

/**
 * Slide 27: a monitor's response, displayedIntensity = a^γ · maxIntensity, for a framebuffer
 * value a in 0..1 and the monitor's exponent γ (≥ 1; CRTs about 2.2–2.5).
 */
export function monitorDisplayed(a: number, gamma: number, maxIntensity = 1): number {
  return Math.pow(Math.min(1, Math.max(0, a)), gamma) * maxIntensity;
}

/** Slide 27: gamma correction writes a^(1/γ), so that the monitor shows (a^(1/γ))^γ = a. */
export function gammaCorrect(a: number, gamma: number): number {
  return Math.pow(Math.min(1, Math.max(0, a)), 1 / gamma);
}

// ---------------------------------------------------------------------------------------------
// Spectra and tristimulus values (slides 18, 21–22)

/** Wavelengths the spectra are sampled at: 380..780 nm in steps of 1 nm. */
export const LAMBDA_MIN = 380;
export const LAMBDA_MAX = 780;
export const LAMBDA_STEP = 1;
export const WAVELENGTHS: readonly number[] = Array.from({ length: (LAMBDA_MAX - LAMBDA_MIN) / LAMBDA_STEP + 1 }, (_, i) => LAMBDA_MIN + i * LAMBDA_STEP);

/** A Gaussian with a different width below and above its peak. */
function piecewiseGaussian(x: number, mu: number, sigmaBelow: number, sigmaAbove: number): number {
  const t = (x - mu) / (x < mu ? sigmaBelow : sigmaAbove);
  return Math.exp(-0.5 * t * t);
}

/**
 * The CIE 1931 2° colour-matching functions x̄, ȳ, z̄ at wavelength λ (nm), by the multi-lobe
 * piecewise-Gaussian fit of C. Wyman, P.-P. Sloan and P. Shirley, "Simple Analytic
 * Approximations to the CIE XYZ Color Matching Functions", Journal of Computer Graphics
 * Techniques 2(2), 2013, pp. 1–11: x̄ a sum of three lobes (one negative), ȳ and z̄ of two,
 * each lobe a Gaussian with its own width on either side of its mean. Its error against the
 * tabulated CIE functions is below the variation between real observers.
 */
export function cmf(lambda: number): [number, number, number] {
  const g = piecewiseGaussian;
  const x = 1.056 * g(lambda, 599.8, 37.9, 31.0) + 0.362 * g(lambda, 442.0, 16.0, 26.7) - 0.065 * g(lambda, 501.1, 20.4, 26.2);
  const y = 0.821 * g(lambda, 568.8, 46.9, 40.5) + 0.286 * g(lambda, 530.9, 16.3, 31.1);
  const z = 1.217 * g(lambda, 437.0, 11.8, 36.0) + 0.681 * g(lambda, 459.0, 26.0, 13.8);
  return [x, y, z];
}

/** A spectrum sampled at WAVELENGTHS (reflectance 0..1 under an equal-energy light). */
export type Spectrum = readonly number[];

export function sampleSpectrum(f: (lambda: number) => number): number[] {
  return WAVELENGTHS.map(f);
}

/**
 * A smooth reflectance between 0.2 and 0.8: a bump of the given peak and width (nm, a standard
 * deviation). It stays 0.2 away from 0 and 1 so that a metamer has room on either side.
 */
export function smoothSpectrum(peak: number, width: number): number[] {
  return sampleSpectrum((l) => 0.2 + 0.6 * Math.exp(-0.5 * ((l - peak) / width) ** 2));
}

const CMF_SAMPLES = WAVELENGTHS.map(cmf);
/** Σ ȳ Δλ: so that the perfect white reflector (1 everywhere) has Y = 1. */
const Y_WHITE = CMF_SAMPLES.reduce((s, c) => s + c[1], 0);

/**
 * Tristimulus values X, Y, Z of a spectrum (slide 21: the CIE basis, Y the luminance):
 * X = Σ S(λ) x̄(λ) Δλ / Σ ȳ(λ) Δλ, likewise Y and Z.
 */
export function tristimulus(s: Spectrum): [number, number, number] {
  let X = 0, Y = 0, Z = 0;
  for (let i = 0; i < CMF_SAMPLES.length; i++) {
    const v = s[i] ?? 0, c = CMF_SAMPLES[i]!;
    X += v * c[0];
    Y += v * c[1];
    Z += v * c[2];
  }
  return [X / Y_WHITE, Y / Y_WHITE, Z / Y_WHITE];
}

/** Chromaticity (x, y) = (X, Y) / (X + Y + Z); black (sum 0) is given the white point E, (1/3, 1/3). */
export function chromaticity(xyz: readonly [number, number, number]): [number, number] {
  const sum = xyz[0] + xyz[1] + xyz[2];
  if (!(sum > 1e-12)) return [1 / 3, 1 / 3];
  return [xyz[0] / sum, xyz[1] / sum];
}

/** The 3×3 solve of a symmetric positive-definite system (Cramer's rule: the Gram matrix of x̄, ȳ, z̄). */
function solve3(m: number[][], b: number[]): [number, number, number] {
  const det = (a: number[][]): number => a[0]![0]! * (a[1]![1]! * a[2]![2]! - a[1]![2]! * a[2]![1]!) - a[0]![1]! * (a[1]![0]! * a[2]![2]! - a[1]![2]! * a[2]![0]!) + a[0]![2]! * (a[1]![0]! * a[2]![1]! - a[1]![1]! * a[2]![0]!);
  const d = det(m);
  const col = (k: number): number[][] => m.map((row, i) => row.map((v, j) => (j === k ? b[i]! : v)));
  return [det(col(0)) / d, det(col(1)) / d, det(col(2)) / d];
}

/**
 * A metameric black: a spectrum that is invisible to the standard observer (X = Y = Z = 0) but
 * not zero: a wave of period 60 nm with its projection onto x̄, ȳ, z̄ removed, scaled to a
 * largest magnitude of 1.
 */
export function metamericBlack(): number[] {
  const wave = WAVELENGTHS.map((l) => Math.sin((2 * Math.PI * (l - LAMBDA_MIN)) / 60));
  const dot = (a: readonly number[], k: number): number => a.reduce((s, v, i) => s + v * CMF_SAMPLES[i]![k]!, 0);
  const gram = [0, 1, 2].map((i) => [0, 1, 2].map((j) => CMF_SAMPLES.reduce((s, c) => s + c[i]! * c[j]!, 0)));
  const coef = solve3(gram, [dot(wave, 0), dot(wave, 1), dot(wave, 2)]);
  const black = wave.map((v, i) => v - coef[0] * CMF_SAMPLES[i]![0] - coef[1] * CMF_SAMPLES[i]![1] - coef[2] * CMF_SAMPLES[i]![2]);
  const peak = Math.max(...black.map(Math.abs));
  return black.map((v) => v / peak);
}

const BLACK = metamericBlack();

/**
 * Slide 18: a metamer of s, a very different spectrum with the same X, Y, Z, hence the same RGB:
 * s + t·(metameric black), with the largest t ≤ 1 that keeps it a reflectance in 0..1.
 */
export function metamerOf(s: Spectrum): number[] {
  let t = 1;
  for (let i = 0; i < s.length; i++) {
    const v = s[i]!, b = BLACK[i]!;
    if (b < 0) t = Math.min(t, v / -b);
    if (b > 0) t = Math.min(t, (1 - v) / b);
  }
  t = Math.max(0, t);
  return s.map((v, i) => v + t * BLACK[i]!);
}
