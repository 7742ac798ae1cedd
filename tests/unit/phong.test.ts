import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { blinnLobeAngle, blinnMatchingExponent, blinnSpecular, halfLobeFirstStep, halfMaxAngle, halfMaxAngleOf, halfVector, phongLobeAngle, phongSpecular, robustLobe, roundHalf, specularLobe, specularLobeHalf } from '../../src/model/phong.ts';
import { cosDeg } from '../../src/model/lambert.ts';
import { reflectVector } from '../../src/model/reflect.ts';
import { dot, type Vec3 } from '../../src/model/vec.ts';
import { validateSchema, withCommon } from '../../src/params/schema.ts';
import { defaults, parseQuery } from '../../src/params/url.ts';
import { lobeOf, planeDir, readouts, useRobust } from '../../src/panels/phong/model.ts';
import { schema } from '../../src/panels/phong/schema.ts';
import { crossings, samplePeaked } from '../../src/plot/sample.ts';
import { assembleStage } from '../../src/shaderlib/assemble.ts';
import { surfaceDefines, type SurfaceFeatures } from '../../src/shaderlib/features.ts';

const NS = [0.5, 1, 2, 5, 10, 33.3, 100, 1000, 1e4, 1e5, 1e6];
const PHIS = [0, 1e-3, 0.01, 0.1, 1, 5, 10, 30, 45, 60, 89, 89.999, 90];
const rad = (d: number): number => (d * Math.PI) / 180;
const state = (q: string) => parseQuery(q, withCommon(schema)).values;

function close(a: number, b: number, rel: number, abs = 0): boolean {
  return Math.abs(a - b) <= Math.max(abs, rel * Math.max(Math.abs(a), Math.abs(b)));
}

describe('phong schema', () => {
  it('is valid and has the defaults of the issue', () => {
    expect(validateSchema(withCommon(schema))).toEqual([]);
    const d = defaults(schema);
    expect([d.n, d.phi, d.theta, d.model, d.normalized, d.precision]).toEqual([10, 10, 45, 'phong', false, 'highp']);
  });
  it('rejects n < 0 with a notice naming n, and uses 0', () => {
    const r = parseQuery('n=-3', withCommon(schema));
    expect(r.values.n).toBe(0);
    expect(r.notices.some((x) => x.param === 'n' && x.message.includes('-3'))).toBe(true);
  });
});

describe('phong readouts against closed forms', () => {
  it('phong = max(0, cos φ)^n for n in 0.5..1e6 and φ in 0..90°', () => {
    for (const n of NS) {
      for (const phi of PHIS) {
        const r = readouts(state(`n=${n}&phi=${phi}`));
        const want = Math.pow(Math.max(0, cosDeg(phi)), n);
        expect(close(r.phong, want, 1e-9, 1e-300), `n=${n} φ=${phi}: ${r.phong} vs ${want}`).toBe(true);
        expect(close(readouts(state(`n=${n}&phi=${-phi}`)).phong, r.phong, 0)).toBe(true);
      }
    }
  });

  it('blinn = (n·h)^n with h = normalise(l + v) built from vectors (h sits φ/2 from n)', () => {
    for (const n of NS) {
      for (const theta of [0, 30, 45, 80]) {
        for (const phi of PHIS) {
          const r = readouts(state(`n=${n}&phi=${phi}&theta=${theta}&model=blinn`));
          const l = planeDir(-theta), v = planeDir(theta + phi);
          const h = halfVector(l, v);
          const want = Math.pow(Math.max(0, dot([0, 1, 0], h)), n);
          // relative 1e-6 (at n = 1e6, vector rounding of 1e-16 in n·h is 1e-10 of ln)
          expect(close(r.blinn, want, 1e-6, 1e-300), `n=${n} θ=${theta} φ=${phi}: ${r.blinn} vs ${want}`).toBe(true);
        }
      }
    }
  });

  it('blinn is 0 where v = −l (h has zero length) and beyond, never NaN', () => {
    expect(readouts(state('model=blinn&theta=45&phi=90&n=0.5')).blinn).toBe(0);
    expect(readouts(state('model=blinn&theta=45&phi=90&n=0')).blinn).toBe(0);
    expect(readouts(state('model=blinn&theta=60&phi=70&n=1')).blinn).toBe(0);
    expect(readouts(state('model=blinn&theta=60&phi=59&n=1')).blinn).toBeGreaterThan(0);
  });

  it('phong also equals (v·r)^n from vectors, r = 2n(n·l) − l', () => {
    for (const n of [1, 10, 1000]) {
      for (const phi of [0, 10, 45]) {
        const l = planeDir(-45), v = planeDir(45 + phi);
        const r = reflectVector(l, [0, 1, 0]);
        expect(readouts(state(`n=${n}&phi=${phi}`)).phong).toBeCloseTo(Math.pow(dot(v, r), n), 12);
      }
    }
  });

  it('halfmax: the current model falls to exactly one half there', () => {
    for (const n of NS) {
      const p = readouts(state(`n=${n}`)).halfmax;
      expect(Math.pow(Math.cos(rad(p)), n)).toBeCloseTo(0.5, 9);
      expect(p).toBeCloseTo((Math.acos(Math.pow(2, -1 / n)) * 180) / Math.PI, n > 1e4 ? 6 : 10);
      const b = readouts(state(`n=${n}&model=blinn`)).halfmax;
      expect(b).toBeCloseTo(2 * p, 12);
      expect(blinnLobeAngle(b, n)).toBeCloseTo(0.5, 9);
    }
    // n = 1e6: the needle of the issue, 0.07° wide at half height (half width 0.0675°)
    expect(2 * halfMaxAngle(1e6)).toBeGreaterThan(0.13);
    expect(2 * halfMaxAngle(1e6)).toBeLessThan(0.14);
  });

  it('specular = k_s · lobe, times (n+2)/2π or (n+8)/8π when normalised', () => {
    for (const n of [0.5, 10, 1e6]) {
      const p = readouts(state(`n=${n}&phi=0.01&ks=0.7`));
      expect(p.specular).toBe(0.7 * p.phong);
      const pn = readouts(state(`n=${n}&phi=0.01&ks=0.7&normalized=1`));
      expect(pn.specular).toBeCloseTo(0.7 * p.phong * ((n + 2) / (2 * Math.PI)), 9);
      const bn = readouts(state(`n=${n}&phi=0.01&ks=0.7&normalized=1&model=blinn`));
      expect(bn.specular).toBeCloseTo(0.7 * bn.blinn * ((n + 8) / (8 * Math.PI)), 9);
    }
  });

  it('n = 0 is the limit n → 0⁺: 1 where the base is positive, 0 elsewhere; never pow(0, 0)', () => {
    expect(readouts(state('n=0&phi=89.9')).phong).toBe(1);
    expect(readouts(state('n=0&phi=90')).phong).toBe(0);
    expect(readouts(state('n=0&phi=90&theta=30&model=blinn')).blinn).toBe(1); // h still 45° from n
    expect(specularLobe(0, 0)).toBe(0);
    expect(specularLobe(-0.5, 0)).toBe(0);
    expect(specularLobe(1e-300, 0)).toBe(1);
    expect(readouts(state('n=0')).halfmax).toBe(90);
  });

  it('a light below the horizon gives no specular; grazing light none either', () => {
    const nrm: Vec3 = [0, 1, 0];
    const l = planeDir(100), v = planeDir(-80); // l below the surface, v at its mirror: r·v = 1
    expect(phongSpecular(1, 1, v, reflectVector(l, nrm), dot(nrm, l), 10)).toBe(0);
    expect(blinnSpecular(1, 1, nrm, l, planeDir(-20), 1)).toBe(0);
    expect(readouts(state('theta=90&phi=0&ks=1')).specular).toBe(0);
    expect(readouts(state('theta=89&phi=0&ks=1')).specular).toBe(1);
  });

  it('l = −v gives 0, never NaN', () => {
    const l = planeDir(30);
    const v: Vec3 = [-l[0], -l[1], -l[2]];
    expect(halfVector(l, v)).toEqual([0, 0, 0]);
    expect(blinnSpecular(1, 1, [0, 1, 0], l, v, 10)).toBe(0);
    expect(blinnSpecular(1, 1, [0, 1, 0], l, v, 0)).toBe(0);
  });

  it('a lobe base a rounding error above 1 is clamped', () => {
    expect(specularLobe(1 + 2 ** -52, 1e6)).toBe(1);
    expect(specularLobe(1 + 1e-7, 1e6)).toBe(1);
    expect(robustLobe(-1e-9, 1e6)).toBe(1);
  });

  it('readouts are finite at every extreme of every parameter', () => {
    for (const n of [0, 1e-300, 0.1, 1e6]) {
      for (const phi of [-90, 0, 90]) {
        for (const theta of [0, 90]) {
          for (const model of ['phong', 'blinn']) {
            for (const normalized of [0, 1]) {
              const r = readouts(state(`n=${n}&phi=${phi}&theta=${theta}&model=${model}&normalized=${normalized}&ka=1&kd=1&ks=1`));
              for (const [k, x] of Object.entries(r)) expect(Number.isFinite(x), `${k} at n=${n} φ=${phi} θ=${theta} ${model}`).toBe(true);
            }
          }
        }
      }
    }
  });
});

describe('Blinn-matching exponent', () => {
  it('matches Phong at half maximum exactly and tends to 4n', () => {
    for (const n of NS) {
      const m = blinnMatchingExponent(n);
      const half = halfMaxAngle(n);
      expect(blinnLobeAngle(half, m), `n=${n}`).toBeCloseTo(0.5, 9);
      expect(m).toBeGreaterThan(4 * n); // ln cos x < −x²/2: Blinn needs a bit more than 4n
    }
    expect(blinnMatchingExponent(1) / 4).toBeGreaterThan(1.1);
    expect(Math.abs(blinnMatchingExponent(1e6) / 4e6 - 1)).toBeLessThan(1e-6);
    expect(Math.abs(blinnMatchingExponent(100) / 400 - 1)).toBeLessThan(0.01);
  });
  it('agrees with Phong near the peak and differs in the tails', () => {
    const n = 50, m = blinnMatchingExponent(n);
    expect(Math.abs(phongLobeAngle(2, n) - blinnLobeAngle(2, m))).toBeLessThan(2e-3);
    // far out Phong falls faster: (cos φ)^n vs (cos φ/2)^4n
    expect(blinnLobeAngle(60, m) / Math.max(phongLobeAngle(60, n), 1e-300)).toBeGreaterThan(100);
  });
});

describe('stiff-lobe sampler', () => {
  for (const model of ['phong', 'blinn'] as const) {
    it(`${model}: contains the exact peak and reproduces the half-max width within 1 % for n in 0.5..1e6`, () => {
      for (const n of [...NS, 0.7, 3.7, 250, 12345, 654321]) {
        const halfmax = halfMaxAngleOf(model, n);
        const pts = samplePeaked((phi) => lobeOf(model, phi, n), -90, 90, { peak: 0, width: halfmax });
        const peak = pts.find(([x]) => x === 0);
        expect(peak, `n=${n}`).toBeDefined();
        expect(peak![1]).toBe(1);
        for (let i = 1; i < pts.length; i++) expect(pts[i]![0]).toBeGreaterThan(pts[i - 1]![0]);
        expect(pts[0]![0]).toBe(-90);
        expect(pts[pts.length - 1]![0]).toBe(90);
        expect(pts.length).toBeLessThan(1200);
        const c = crossings(pts, 0.5);
        if (halfmax > 90 - 1e-9) {
          expect(c.length).toBeLessThanOrEqual(2); // Blinn at n ≤ 2: one half is reached at ±90° or not at all
          continue;
        }
        expect(c.length, `n=${n}`).toBe(2);
        const width = c[1]! - c[0]!;
        expect(Math.abs(width / (2 * halfmax) - 1), `n=${n} width ${width} vs ${2 * halfmax}`).toBeLessThan(0.01);
      }
    });
  }
  it('a uniform grid gets the needle at n = 1e6 wrong (why the sampler exists)', () => {
    const shifted = Array.from({ length: 360 }, (_, i) => -90 + (i + 0.5) * 0.5); // 0.5° apart, none at 0
    expect(Math.max(...shifted.map((x) => phongLobeAngle(x, 1e6)))).toBeLessThan(1e-3);
    const grid = Array.from({ length: 721 }, (_, i): [number, number] => [-90 + i * 0.25, phongLobeAngle(-90 + i * 0.25, 1e6)]);
    const c = crossings(grid, 0.5);
    expect((c[1]! - c[0]!) / (2 * halfMaxAngle(1e6))).toBeGreaterThan(1.5);
  });
});

describe('fp16 model (precision=mediump)', () => {
  it('rounds like binary16', () => {
    expect(roundHalf(1)).toBe(1);
    expect(roundHalf(1 + 2 ** -11)).toBe(1); // a tie: to even
    expect(roundHalf(1 + 3 * 2 ** -11)).toBe(1 + 2 ** -9);
    expect(roundHalf(1 - 2 ** -11)).toBe(1 - 2 ** -11);
    expect(roundHalf(1 - 2 ** -12)).toBe(1); // a tie between 1 − 2^−11 (odd) and 1 (even)
    expect(roundHalf(65504)).toBe(65504);
    expect(roundHalf(1e6)).toBe(Infinity);
    expect(roundHalf(2 ** -24)).toBe(2 ** -24);
    expect(roundHalf(0.1)).toBeCloseTo(0.0999755859375, 15);
  });
  it('the fp16 lobe steps where the model says it must and matches at small n', () => {
    // base just below 1: in half floats it is 1 or 1 − 2^−11
    expect(specularLobeHalf(Math.cos(rad(1)), 1e4)).toBe(1);
    expect(specularLobe(Math.cos(rad(1)), 1e4)).toBeLessThan(0.5);
    expect(halfLobeFirstStep(1000)).toBeGreaterThan(0.3);
    expect(halfLobeFirstStep(1)).toBeLessThan(0.5 / 255);
    for (let c = 0.05; c < 1; c += 0.01) expect(Math.abs(specularLobeHalf(c, 1) - specularLobe(c, 1))).toBeLessThan(1 / 255);
  });
});

describe('surfaceDefines for the phong panel', () => {
  const base: SurfaceFeatures = { diffuse: true, specular: 'phong', shading: 'phong', ambient: true, lights: { directional: 1, point: 0, spot: 0 }, attenuation: false, clampNdotL: true, precision: 'highp', gamma: false, projection: 'orthographic' };
  it('adds USE_NORMALIZED_LOBE and USE_ROBUST_LOBE only when asked, and never without specular', () => {
    expect(surfaceDefines(base).USE_NORMALIZED_LOBE).toBeUndefined();
    expect(surfaceDefines(base).USE_ROBUST_LOBE).toBeUndefined();
    expect(surfaceDefines({ ...base, normalizedLobe: true, robustLobe: true })).toMatchObject({ USE_NORMALIZED_LOBE: 1, USE_ROBUST_LOBE: 1 });
    expect(surfaceDefines({ ...base, specular: 'none', normalizedLobe: true, robustLobe: true }).USE_ROBUST_LOBE).toBeUndefined();
  });
  it('lobe=auto switches to the robust lobe for stiff exponents', () => {
    expect(useRobust(state('n=100'))).toBe(false);
    expect(useRobust(state('n=1e4'))).toBe(true);
    expect(useRobust(state('n=1e4&lobe=pow'))).toBe(false);
    expect(useRobust(state('n=1&lobe=robust'))).toBe(true);
  });
});

describe('lobe chunks: the new defines add code only when set', () => {
  const read = (name: string): string | undefined => {
    try {
      return readFileSync(resolve(import.meta.dirname, '../../shaders', name), 'utf8');
    } catch {
      return undefined;
    }
  };
  const base: SurfaceFeatures = { diffuse: true, specular: 'phong', shading: 'phong', ambient: true, lights: { directional: 1, point: 0, spot: 0 }, attenuation: false, clampNdotL: true, precision: 'highp', gamma: false, projection: 'orthographic' };
  const frag = (f: SurfaceFeatures): string => assembleStage({ name: 'surface', entry: 'programs/surface.frag', defines: surfaceDefines(f), lookup: read }).source;
  for (const specular of ['phong', 'blinn'] as const) {
    it(`${specular}: off, the lobe is the plain pow form with no normalisation uniform`, () => {
      const s = frag({ ...base, specular });
      expect(s).toContain(`specularLobe(${specular === 'phong' ? 'RoV' : 'NoH'}, u_shininess)`);
      expect(s).not.toContain('robustLobe');
      expect(s).not.toContain('u_lobeNormalization');
      expect(s).not.toContain('max(FP(n * FP(log2(base))), -126.0)'); // the fp16 guard is fp16-only
    });
    it(`${specular}: on, the robust lobe and the normalisation are compiled in`, () => {
      const s = frag({ ...base, specular, robustLobe: true, normalizedLobe: true, precision: 'mediump' });
      expect(s).toContain('robustLobe(oneMinusCos(');
      expect(s).toContain('uniform float u_lobeNormalization;');
      expect(s).toContain('-126.0');
    });
  }
});
