import { converter } from 'culori';
import { describe, expect, it } from 'vitest';
import { chromaticity, cmf, cmyOf, gammaCorrect, hsvOf, metamerOf, monitorDisplayed, rgbOfHsv, smoothSpectrum, tristimulus, yiqOf, type Rgb } from '../../src/model/colour.ts';

function rng(seed: number): () => number {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const r = rng(1726);
const colours: Rgb[] = [...Array.from({ length: 1000 }, (): Rgb => [r(), r(), r()]), [0, 0, 0], [1, 1, 1], [0.5, 0.5, 0.5], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1], [1, 0, 1], [0.2, 0.2, 0.9]];

describe('CMY = 1 − RGB (slide 24)', () => {
  it('each ink and its light add up to 1', () => {
    for (const c of colours) cmyOf(c).forEach((k, i) => expect(k + c[i]!).toBeCloseTo(1, 15));
  });
});

describe('YIQ by the slide’s matrix (slide 26)', () => {
  it('matches the slide’s three equations', () => {
    for (const [R, G, B] of colours) {
      const [y, i, q] = yiqOf([R, G, B]);
      expect(y).toBeCloseTo(0.3 * R + 0.59 * G + 0.11 * B, 14);
      expect(i).toBeCloseTo(0.6 * R - 0.28 * G - 0.32 * B, 14);
      expect(q).toBeCloseTo(0.21 * R - 0.52 * G + 0.31 * B, 14);
    }
  });
  it('green is much lighter than red, and red lighter than blue; white has Y = 1 and no colour', () => {
    const [yr] = yiqOf([1, 0, 0]), [yg] = yiqOf([0, 1, 0]), [yb] = yiqOf([0, 0, 1]);
    expect(yg).toBeGreaterThan(1.5 * yr);
    expect(yr).toBeGreaterThan(2 * yb);
    const w = yiqOf([1, 1, 1]);
    expect(w[0]).toBeCloseTo(1, 14);
    expect(w[1]).toBeCloseTo(0, 14);
    expect(w[2]).toBeCloseTo(0, 14);
  });
});

describe('HSV hexcone (slide 25)', () => {
  const hsv = converter('hsv');
  it('agrees with culori’s HSV', () => {
    for (const c of colours) {
      const mine = hsvOf(c);
      const theirs = hsv({ mode: 'rgb', r: c[0], g: c[1], b: c[2] });
      expect(mine.v).toBeCloseTo(theirs.v, 12);
      expect(mine.s).toBeCloseTo(theirs.s, 12);
      if (mine.s > 1e-9) {
        const dh = Math.abs(mine.h - (theirs.h ?? 0));
        expect(Math.min(dh, 360 - dh)).toBeLessThan(1e-9);
      }
    }
  });
  it('round trips RGB → HSV → RGB', () => {
    for (const c of colours) rgbOfHsv(hsvOf(c)).forEach((k, i) => expect(k).toBeCloseTo(c[i]!, 12));
  });
  it('is not linear: no matrix maps RGB to HSV', () => {
    // a linear map has f(a + b) = f(a) + f(b); red + green is yellow, hue 60°, not 0° + 120°
    expect(hsvOf([1, 1, 0]).h).toBeCloseTo(60, 12);
    expect(hsvOf([1, 0, 0]).h + hsvOf([0, 1, 0]).h).toBeCloseTo(120, 12);
  });
});

describe('the monitor (slide 27)', () => {
  it('shows a^γ, and gamma correction undoes it', () => {
    for (const g of [1, 1.8, 2.2, 2.5, 3]) {
      for (let k = 0; k <= 20; k++) {
        const a = k / 20;
        expect(monitorDisplayed(a, g)).toBeCloseTo(Math.exp(g * Math.log(a)), 14);
        expect(monitorDisplayed(gammaCorrect(a, g), g)).toBeCloseTo(a, 14);
      }
      expect(monitorDisplayed(0.5, g, 200)).toBeCloseTo(200 * 0.5 ** g, 12);
    }
  });
});

describe('the CIE 1931 colour-matching functions (Wyman, Sloan and Shirley 2013)', () => {
  // CIE 1931 2° standard observer, tabulated (CIE 015:2004, Table T.4)
  const table: Array<[number, number, number, number]> = [
    [450, 0.3362, 0.038, 1.77211],
    [500, 0.0049, 0.323, 0.272],
    [555, 0.51205, 1.0, 0.00575],
    [600, 1.0622, 0.631, 0.0008],
    [650, 0.2835, 0.107, 0.00002],
  ];
  it('the fit is within 0.03 of the table', () => {
    for (const [l, x, y, z] of table) {
      const f = cmf(l);
      expect(Math.abs(f[0] - x), `x̄(${l})`).toBeLessThan(0.03);
      expect(Math.abs(f[1] - y), `ȳ(${l})`).toBeLessThan(0.03);
      expect(Math.abs(f[2] - z), `z̄(${l})`).toBeLessThan(0.03);
    }
  });
  it('the white reflector has Y = 1, and chromaticities sum to 1 with z', () => {
    expect(tristimulus(Array(401).fill(1))[1]).toBeCloseTo(1, 12);
    const s = smoothSpectrum(600, 40);
    const xyz = tristimulus(s);
    const [x, y] = chromaticity(xyz);
    expect(x + y + xyz[2] / (xyz[0] + xyz[1] + xyz[2])).toBeCloseTo(1, 14);
    expect(x).toBeGreaterThan(0.4); // an orange-red bump: reddish
  });
});

describe('metamers (slide 18)', () => {
  it('very different spectra, the same X, Y, Z', () => {
    for (const [peak, width] of [[450, 20], [520, 60], [600, 35], [560, 120], [680, 15]] as const) {
      const s1 = smoothSpectrum(peak, width);
      const s2 = metamerOf(s1);
      const a = tristimulus(s1), b = tristimulus(s2);
      for (let k = 0; k < 3; k++) expect(Math.abs(a[k]! - b[k]!)).toBeLessThan(1e-12);
      expect(Math.max(...s1.map((v, i) => Math.abs(v - s2[i]!)))).toBeGreaterThan(0.1);
      expect(Math.min(...s2)).toBeGreaterThanOrEqual(0);
      expect(Math.max(...s2)).toBeLessThanOrEqual(1);
    }
  });
});
