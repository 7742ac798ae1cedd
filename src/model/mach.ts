/**
 * Mach bands (slides 91–92): the eye reports bright and dark bands where the *slope* of the
 * intensity changes, although the light there is not brighter or darker. A classic account is
 * lateral inhibition: each receptor's signal is its centre's light minus a fraction of its
 * surround's, a difference of Gaussians (DoG) applied along a row:
 *
 *   R(x) = [ (G_σc ∗ I)(x) − k (G_σs ∗ I)(x) ] / (1 − k)
 *
 * with G_σ the unit-area Gaussian of standard deviation σ (pixels), 0 ≤ k < 1 the inhibition,
 * and the division by 1 − k so that a uniform field is reported as its own value. A model of
 * the effect, not of a particular retina: σc, σs and k are shown and adjustable.
 */
export interface DogParams {
  /** centre σ, pixels, > 0 */
  sigmaCentre: number;
  /** surround σ, pixels, > sigmaCentre for inhibition from around */
  sigmaSurround: number;
  /** surround weight k, 0 ≤ k < 1 */
  inhibition: number;
}

/**
 * The Gaussian integrated over each pixel, taps −r..r with r = ⌈6σ⌉ (the tail beyond is below
 * 2·10⁻⁹): tap j = Φ((j + ½)/σ) − Φ((j − ½)/σ). A row of pixels is a staircase of uniform
 * cells, and this is what the continuous Gaussian makes of it at the pixel centres, exactly.
 */
export function gaussianKernel(sigma: number): Float64Array {
  const s = Math.max(1e-3, sigma);
  const r = Math.ceil(6 * s);
  const k = new Float64Array(2 * r + 1);
  let sum = 0;
  for (let i = -r; i <= r; i++) sum += k[i + r] = normalCdf((i + 0.5) / s) - normalCdf((i - 0.5) / s);
  for (let i = 0; i < k.length; i++) k[i]! /= sum;
  return k;
}

/** Convolve a row with a Gaussian; beyond the ends the row continues at its end values. */
export function blur(row: ArrayLike<number>, sigma: number): Float64Array {
  const k = gaussianKernel(sigma);
  const r = (k.length - 1) / 2;
  const n = row.length;
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let acc = 0;
    for (let j = -r; j <= r; j++) acc += k[j + r]! * row[Math.min(n - 1, Math.max(0, i - j))]!;
    out[i] = acc;
  }
  return out;
}

/** What the eye reports along a row, R(x) above; the row in any unit (8-bit levels, 0..1). */
export function lateralInhibition(row: ArrayLike<number>, p: DogParams): Float64Array {
  const k = Math.min(0.99, Math.max(0, p.inhibition));
  const c = blur(row, p.sigmaCentre);
  const s = blur(row, p.sigmaSurround);
  const out = new Float64Array(row.length);
  for (let i = 0; i < out.length; i++) out[i] = (c[i]! - k * s[i]!) / (1 - k);
  return out;
}

/** erf(x) to about 1e-15: e^(−x²) Σ 2ⁿ x^(2n+1) / (1·3·…·(2n+1)), all terms positive. */
export function erf(x: number): number {
  if (Number.isNaN(x)) return NaN;
  const a = Math.abs(x);
  if (a > 6) return Math.sign(x); // erfc(6) ≈ 2·10⁻¹⁷
  let term = a, sum = a;
  for (let n = 1; n < 200 && term > 1e-17 * sum; n++) {
    term *= (2 * a * a) / (2 * n + 1);
    sum += term;
  }
  return Math.sign(x) * ((2 / Math.sqrt(Math.PI)) * Math.exp(-a * a) * sum);
}

/** Standard normal cumulative distribution Φ(z). */
export function normalCdf(z: number): number {
  return 0.5 * (1 + erf(z / Math.SQRT2));
}

/** Standard normal density φ(z). */
export function normalPdf(z: number): number {
  return Math.exp(-0.5 * z * z) / Math.sqrt(2 * Math.PI);
}

/** Closed form of R for a unit step at x = 0 (0 left, 1 right): [Φ(x/σc) − k Φ(x/σs)] / (1 − k). */
export function dogStep(x: number, p: DogParams): number {
  const k = Math.min(0.99, Math.max(0, p.inhibition));
  return (normalCdf(x / p.sigmaCentre) - k * normalCdf(x / p.sigmaSurround)) / (1 - k);
}

/**
 * Closed form of R for a ramp from 0 at x = 0 to 1 at x = L (flat outside): G_σ ∗ ramp is
 * [ψ(x) − ψ(x − L)] / L with ψ(x) = x Φ(x/σ) + σ φ(x/σ). Where k σs > σc the reported value
 * overshoots 1 just past the upper knee (a bright Mach band) and undershoots 0 before the lower
 * one (a dark band).
 */
export function dogRamp(x: number, length: number, p: DogParams): number {
  const k = Math.min(0.99, Math.max(0, p.inhibition));
  const g = (s: number): number => {
    const psi = (t: number): number => t * normalCdf(t / s) + s * normalPdf(t / s);
    return (psi(x) - psi(x - length)) / length;
  };
  return (g(p.sigmaCentre) - k * g(p.sigmaSurround)) / (1 - k);
}
