import { describe, expect, it } from 'vitest';
import { attenuation, spotFactor } from '../../src/model/lights.ts';
import { cosDeg, lambertDiffuse, lambertRatio } from '../../src/model/lambert.ts';
import { shade, type Light, type Material } from '../../src/model/lighting.ts';
import { blinnSpecular, halfMaxAngle, halfVector, phongLobeAngle, phongNormalization, phongSpecular, specularLobe } from '../../src/model/phong.ts';
import { reflectGlsl, reflectVector } from '../../src/model/reflect.ts';
import { encodeColour, toByte } from '../../src/model/encode.ts';
import { dot, length, normalize, scale, type Vec3 } from '../../src/model/vec.ts';

describe('Lambert (slides 53–57)', () => {
  it('reproduces the lecture table to its rounding', () => {
    for (const [deg, pct] of [[0, 100], [30, 87], [60, 50], [85, 9]] as const) expect(Math.round(lambertRatio(deg) * 100)).toBe(pct);
  });
  it('is exact at the landmarks and zero at grazing light', () => {
    expect(lambertRatio(0)).toBe(1);
    expect(lambertRatio(90)).toBe(0);
    expect(lambertRatio(-90)).toBe(0);
    expect(lambertRatio(60)).toBeCloseTo(0.5, 15);
    expect(cosDeg(270)).toBe(0);
    expect(cosDeg(180)).toBe(-1);
  });
  it('clamps light from behind to zero, and keeps the sign without the clamp', () => {
    expect(lambertRatio(120)).toBe(0);
    expect(lambertRatio(120, false)).toBeCloseTo(-0.5, 15);
    expect(lambertRatio(180, false)).toBe(-1);
    expect(lambertRatio(-135, false)).toBeCloseTo(-Math.SQRT1_2, 15);
    expect(lambertRatio(89.999)).toBeGreaterThan(0);
    expect(lambertRatio(90.001)).toBe(0);
  });
  it('I_diffuse = k_d I_light (n·l), zero for zero intensity or coefficient', () => {
    expect(lambertDiffuse(0.8, 1.5, 0.5)).toBeCloseTo(0.6, 15);
    expect(lambertDiffuse(0.8, 0, 0.5)).toBe(0);
    expect(lambertDiffuse(0, 1, 1)).toBe(0);
    expect(lambertDiffuse(1, 1, -0.3)).toBe(0);
    expect(lambertDiffuse(1, 1, -0.3, false)).toBe(-0.3);
  });
});

describe('specular lobes (slides 64–75)', () => {
  it('max(0, c)^n at landmark values', () => {
    expect(specularLobe(0.5, 2)).toBeCloseTo(0.25, 15);
    expect(specularLobe(Math.cos(Math.PI / 3), 10)).toBeCloseTo(Math.pow(0.5, 10), 15);
    expect(specularLobe(1, 1e6)).toBe(1);
  });
  it('n = 0 is the limit n → 0⁺, never pow(0, 0)', () => {
    expect(specularLobe(0.3, 0)).toBe(1);
    expect(specularLobe(0, 0)).toBe(0);
    expect(specularLobe(-0.2, 0)).toBe(0);
  });
  it('clamps a base a rounding error above 1 and rejects negative bases and exponents', () => {
    expect(specularLobe(1 + 2 ** -23, 1e6)).toBe(1);
    expect(specularLobe(-1e-17, 10)).toBe(0);
    expect(specularLobe(0.5, -1)).toBe(0);
    expect(specularLobe(NaN, 10)).toBe(0);
  });
  it('phongLobeAngle agrees with cos^n and stays accurate for stiff exponents', () => {
    for (const n of [0.5, 1, 10, 100, 1e4]) for (const phi of [0, 1, 10, 45, 80]) expect(phongLobeAngle(phi, n)).toBeCloseTo(Math.pow(Math.cos((phi * Math.PI) / 180), n), 12);
    // at n = 1e6 and φ = 0.01°, (cos φ)^n = exp(−n φ²/2 · (1 + O(φ²)))
    const phi = (0.01 * Math.PI) / 180;
    expect(phongLobeAngle(0.01, 1e6)).toBeCloseTo(Math.exp((-1e6 * phi * phi) / 2), 9);
    expect(phongLobeAngle(90, 10)).toBe(0);
    expect(phongLobeAngle(-95, 0)).toBe(0);
  });
  it('half-maximum angle: (cos φ½)^n = 1/2', () => {
    for (const n of [0.5, 1, 10, 1000, 1e6]) expect(phongLobeAngle(halfMaxAngle(n), n)).toBeCloseTo(0.5, 10);
    expect(halfMaxAngle(1)).toBeCloseTo(60, 12);
    // the needle of issue 3: at n = 1e6 the lobe falls to half at φ ≈ √(2 ln 2 / n) = 0.0675°
    expect(halfMaxAngle(1e6)).toBeCloseTo((Math.sqrt((2 * Math.LN2) / 1e6) * 180) / Math.PI, 7);
    expect(halfMaxAngle(0)).toBe(90);
  });
  it('the halfway vector is normalised and l = −v has none', () => {
    const l = normalize([1, 1, 0]), v: Vec3 = [0, 1, 0];
    expect(length(halfVector(l, v))).toBeCloseTo(1, 15);
    expect(halfVector([0, 0, 1], [0, 0, -1])).toEqual([0, 0, 0]);
    expect(blinnSpecular(1, 1, [0, 0, 1], [0, 0, 1], [0, 0, -1], 10)).toBe(0);
  });
  it('no highlight from a light below the horizon', () => {
    const n: Vec3 = [0, 0, 1], l = normalize([0.3, 0, -0.1]), v = reflectVector(l, n);
    expect(phongSpecular(1, 1, v, reflectVector(l, n), dot(n, l), 10)).toBe(0);
    expect(blinnSpecular(1, 1, n, l, v, 10)).toBe(0);
  });
  it('energy normalisation (n + 2)/2π', () => {
    expect(phongNormalization(0)).toBeCloseTo(1 / Math.PI, 15);
    expect(phongNormalization(98)).toBeCloseTo(100 / (2 * Math.PI), 13);
  });
});

describe('reflection vector (slides 68–72)', () => {
  it('R = 2N(N·L) − L mirrors L about N for unit N', () => {
    const n = normalize([0.2, 1, 0.1]), l = normalize([-0.7, 0.4, 0.3]);
    const r = reflectVector(l, n);
    expect(length(r)).toBeCloseTo(1, 14);
    expect(dot(r, n)).toBeCloseTo(dot(l, n), 14);
  });
  it("GLSL's reflect(−L, N) equals R", () => {
    const n = normalize([0.1, 0.9, -0.3]), l = normalize([0.5, 0.5, 0.2]);
    const a = reflectVector(l, n), b = reflectGlsl(scale(l, -1), n);
    for (let i = 0; i < 3; i++) expect(b[i]).toBeCloseTo(a[i]!, 15);
  });
});

describe('light falloff (slides 41, 77)', () => {
  it('1 / (a r² + b r + c)', () => {
    expect(attenuation(2, 1, 0, 0)).toBe(0.25);
    expect(attenuation(2, 0.5, 1, 1)).toBeCloseTo(1 / 5, 15);
    expect(attenuation(5, 0, 0, 1)).toBe(1);
  });
  it('has a defined value where the denominator vanishes', () => {
    expect(attenuation(0, 1, 1, 0)).toBe(1);
    expect(attenuation(3, 0, 0, 0)).toBe(1);
    expect(attenuation(1e300, 1, 0, 0)).toBe(0);
  });
  it('spot: (cos α)^e inside the cone, 0 outside, 180 means none', () => {
    const c = Math.cos((20 * Math.PI) / 180);
    expect(spotFactor(c, 30, 2)).toBeCloseTo(c * c, 15);
    expect(spotFactor(Math.cos((40 * Math.PI) / 180), 30, 2)).toBe(0);
    expect(spotFactor(-1, 180, 10)).toBe(1);
    expect(spotFactor(c, 30, 0)).toBe(1);
    expect(spotFactor(0, 90, 0)).toBe(1);
    expect(spotFactor(0, 90, 5)).toBe(0);
  });
});

describe('the full model (slide 73, k_a on the ambient term)', () => {
  const m: Material = { ka: [0.2, 0.2, 0.2], kd: [0.5, 0.6, 0.7], ks: [1, 1, 1], shininess: 10, emission: [0, 0, 0] };
  const base: Omit<Light, 'kind'> = { ambient: [0, 0, 0], diffuse: [1, 1, 1], specular: [1, 1, 1], position: [0, 0, 0], direction: [0, 0, 1], kc: 1, kl: 0, kq: 0, cutoff: 180, exponent: 0 };
  it('sums ambient, diffuse and specular per channel', () => {
    const lights: Light[] = [{ ...base, kind: 'ambient', ambient: [0.5, 0.5, 0.5] }, { ...base, kind: 'directional', direction: [0, 0, 1] }];
    const r = shade([0, 0, 0], [0, 0, 1], [0, 0, 1], lights, m, { specular: 'phong', clampNdotL: true });
    expect(r.ambient).toEqual([0.1, 0.1, 0.1]);
    expect(r.diffuse).toEqual([0.5, 0.6, 0.7]);
    expect(r.specular).toEqual([1, 1, 1]);
    expect(r.total[1]).toBeCloseTo(0.1 + 0.6 + 1, 15);
  });
  it('red light on a green surface is black (slide 79)', () => {
    const green: Material = { ...m, ka: [0, 1, 0], kd: [0, 1, 0], ks: [0, 0, 0] };
    const r = shade([0, 0, 0], [0, 0, 1], [0, 0, 1], [{ ...base, kind: 'directional', diffuse: [1, 0, 0], specular: [1, 0, 0] }], green, { specular: 'phong', clampNdotL: true });
    expect(r.total).toEqual([0, 0, 0]);
  });
});

describe('output encoding', () => {
  it('writes values as they are, clamped, and marks negative light', () => {
    expect(encodeColour([0.5, 0.25, 2], { gamma: false })).toEqual([0.5, 0.25, 1]);
    expect(encodeColour([-0.5, -0.5, -0.5], { gamma: false })).toEqual([0, 0.25, 0.5]);
    expect(encodeColour([0.5, 0.5, 0.5], { gamma: true })[0]).toBeCloseTo(Math.pow(0.5, 1 / 2.2), 15);
    expect(toByte(0.5)).toBe(128);
    expect(toByte(-1)).toBe(0);
    expect(toByte(7)).toBe(255);
  });
});
