import { describe, expect, it } from 'vitest';
import { blur, dogRamp, dogStep, erf, gaussianKernel, lateralInhibition, type DogParams } from '../../src/model/mach.ts';

const P: DogParams = { sigmaCentre: 2, sigmaSurround: 10, inhibition: 0.5 };

describe('difference of Gaussians (lateral inhibition, slides 90–91)', () => {
  it('erf matches tabulated values', () => {
    // Abramowitz & Stegun table 7.1
    expect(erf(0)).toBe(0);
    expect(erf(0.5)).toBeCloseTo(0.520499877813047, 14);
    expect(erf(1)).toBeCloseTo(0.842700792949715, 14);
    expect(erf(2)).toBeCloseTo(0.995322265018953, 14);
    expect(erf(-1)).toBeCloseTo(-0.842700792949715, 14);
  });

  it('kernels have unit sum; a uniform row is reported as itself', () => {
    for (const s of [0.5, 2, 7.3]) expect(gaussianKernel(s).reduce((a, b) => a + b, 0)).toBeCloseTo(1, 14);
    const flat = new Float64Array(100).fill(0.37);
    for (const v of lateralInhibition(flat, P)) expect(v).toBeCloseTo(0.37, 14);
  });

  it('a sampled step matches the closed form [Φ(x/σc) − kΦ(x/σs)]/(1 − k) to 1e-8', () => {
    for (const p of [P, { sigmaCentre: 1.5, sigmaSurround: 6, inhibition: 0.8 }, { sigmaCentre: 3, sigmaSurround: 3, inhibition: 0 }]) {
      const n = 400, edge = 200;
      const row = Array.from({ length: n }, (_, i) => (i >= edge ? 1 : 0));
      const r = lateralInhibition(row, p);
      let worst = 0;
      for (let i = 100; i < 300; i++) worst = Math.max(worst, Math.abs(r[i]! - dogStep(i + 0.5 - edge, p)));
      expect(worst).toBeLessThan(1e-8);
    }
  });

  it('a sampled ramp matches its closed form, and shows both Mach bands', () => {
    const n = 600, a = 200, L = 200;
    // pixel i covers [i, i + 1): its centre's value of the ramp from a to a + L
    const row = Array.from({ length: n }, (_, i) => Math.min(1, Math.max(0, (i + 0.5 - a) / L)));
    const r = lateralInhibition(row, P);
    let worst = 0;
    for (let i = 100; i < 500; i++) worst = Math.max(worst, Math.abs(r[i]! - dogRamp(i + 0.5 - a, L, P)));
    // the row is a staircase of 1/L steps, not the ramp itself: near the knees the two
    // differ, after blurring, by a few per cent of one step (1/L = 0.005 here)
    expect(worst).toBeLessThan(0.05 / L);
    const max = Math.max(...r.slice(100, 500)), min = Math.min(...r.slice(100, 500));
    expect(max).toBeGreaterThan(1.01); // bright band past the upper knee
    expect(min).toBeLessThan(-0.01); // dark band before the lower knee
    // with no surround (k = 0) there is no band: the reported row stays within the drawn range
    const plain = lateralInhibition(row, { ...P, inhibition: 0 });
    expect(Math.max(...plain)).toBeLessThanOrEqual(1 + 1e-12);
    expect(Math.min(...plain)).toBeGreaterThanOrEqual(-1e-12);
  });

  it('blur keeps the end values (replicated edges)', () => {
    const r = blur([1, 1, 1, 5, 5, 5], 0.8);
    expect(r[0]).toBeGreaterThan(0.999);
    expect(r[5]).toBeLessThan(5.001);
  });
});
