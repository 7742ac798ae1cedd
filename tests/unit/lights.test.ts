import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { attenuation, MAX_ATTENUATION, spotCosCutoff, spotExponentUsed, spotFactor } from '../../src/model/lights.ts';
import { MATERIAL_PRESETS, saturationColour, selectTerms, shade } from '../../src/model/lighting.ts';
import { length, sub, type Vec3 } from '../../src/model/vec.ts';
import { validateSchema, withCommon } from '../../src/params/schema.ts';
import { parseQuery } from '../../src/params/url.ts';
import { invertRigid, lookAt, mainView, modelLights, mulMat, placeLights, reconcile, shadePixel, stateOf, transformPoint, usedTerms } from '../../src/panels/lights/model.ts';
import { featuresOf } from '../../src/panels/lights/scene.ts';
import { LIGHT_FIELDS, LIGHT_INDICES, lightPrefix, PRESET_NAMES, schema } from '../../src/panels/lights/schema.ts';
import { assembleStage } from '../../src/shaderlib/assemble.ts';
import { surfaceDefines, type SurfaceFeatures } from '../../src/shaderlib/features.ts';

const SCHEMA = withCommon(schema);
/** The panel's state for an address, as the page opens it: parsed, then reconciled (with every parameter new). */
const state = (q: string) => {
  const v = parseQuery(q, SCHEMA).values;
  const { fixes, notices } = reconcile(v, new Set(Object.keys(v)));
  return { state: stateOf({ ...v, ...fixes }), fixes, notices };
};

describe('attenuation 1 / (k_c + k_l r + k_q r²)', () => {
  it('equals the closed form over a range of distances and coefficients', () => {
    for (const [kc, kl, kq] of [[1, 0, 0], [0.5, 0.1, 0.05], [0, 0, 1], [0, 2, 0], [3, 0.7, 0.01]] as const) {
      for (const r of [0, 0.25, 1, 2.5, 7, 100]) {
        const d = kc + kl * r + kq * r * r;
        if (d > 0) expect(attenuation(r, kq, kl, kc)).toBeCloseTo(1 / d, 15);
      }
    }
  });
  it('has the limits: k_c = 1 alone is no falloff; pure quadratic is the inverse square law', () => {
    for (const r of [0, 1, 10, 1e6]) expect(attenuation(r, 0, 0, 1)).toBe(1);
    expect(attenuation(2, 1, 0, 0) / attenuation(4, 1, 0, 0)).toBeCloseTo(4, 12);
    expect(attenuation(1e200, 1, 0, 0)).toBe(0); // the denominator overflows to ∞: no light, not NaN
  });
  it('uses no attenuation (1) where the denominator is 0: a light on the surface with k_c = 0', () => {
    expect(attenuation(0, 1, 1, 0)).toBe(1);
    expect(attenuation(5, 0, 0, 0)).toBe(1);
  });
  it('stays finite where 1/d overflows a double: a subnormal k_c alone (found by the 5,000-action fuzz)', () => {
    for (const kc of [5e-324, 1e-310]) expect(attenuation(3, 0, 0, kc)).toBe(MAX_ATTENUATION);
    expect(attenuation(3, 0, 0, 1e-300)).toBe(MAX_ATTENUATION); // 1e300 is past float32's range too
    expect(attenuation(3, 0, 0, 1e-30)).toBeCloseTo(1e30, -16); // inside float32's range: 1/d itself
    // the fuzzer's address (seed 20261221, action 4248): every readout at the probe is finite
    const { state: s } = state('lights=6&l3_kc=5e-324&l5_ambient=1&l5_diffuse=0&terms=specular');
    const hit = shadePixel(s, 640, 640, 352, 224)!;
    expect(hit).not.toBeNull();
    for (const l of hit.result.lights) expect(Number.isFinite(l.attenuation), `light attenuation ${l.attenuation}`).toBe(true);
    for (const v of [...hit.result.ambient, ...hit.result.diffuse, ...hit.result.specular, ...hit.result.total]) expect(Number.isFinite(v), String(v)).toBe(true);
  });
});

describe('spot factor (cos α)^e inside the cutoff, 0 beyond', () => {
  it('equals cos^e inside the cone and is exactly 0 just beyond it', () => {
    for (const cut of [10, 30, 45, 89]) {
      for (const e of [1, 2, 8, 64, 128]) {
        for (const a of [0, cut / 3, cut * 0.99]) expect(spotFactor(Math.cos((a * Math.PI) / 180), cut, e)).toBeCloseTo(Math.pow(Math.cos((a * Math.PI) / 180), e), 12);
        expect(spotFactor(Math.cos(((cut * 1.01) * Math.PI) / 180), cut, e)).toBe(0);
      }
    }
  });
  it('cutoff 180 means no cone: 1 in every direction, whatever the exponent', () => {
    for (const c of [1, 0.5, 0, -0.5, -1]) for (const e of [0, 10, 128]) expect(spotFactor(c, 180, e)).toBe(1);
  });
  it('exponent 0 means uniform light inside the cone', () => {
    for (const c of [1, 0.9, 0.8661]) expect(spotFactor(c, 30, 0)).toBe(1);
    expect(spotFactor(0.86, 30, 0)).toBe(0);
  });
  it('passes cos(cutoff) computed in double, and the exponent OpenGL uses, to the renderer', () => {
    expect(spotCosCutoff(60)).toBeCloseTo(0.5, 15);
    expect(spotCosCutoff(0)).toBe(1);
    expect(spotCosCutoff(90)).toBe(0);
    expect(spotCosCutoff(180)).toBeLessThan(-1);
    expect(spotExponentUsed(180, 50)).toBe(0);
    expect(spotExponentUsed(30, 50)).toBe(50);
    // the renderer's rule (c < cosCut → 0, e = 0 → 1, c ≤ 0 → 0, else c^e) is spotFactor
    const gpu = (c: number, cut: number, e: number): number => {
      const cc = spotCosCutoff(cut), ee = spotExponentUsed(cut, e);
      if (c < cc) return 0;
      if (ee === 0) return 1;
      if (c <= 0) return 0;
      return Math.pow(c, ee);
    };
    for (const cut of [0, 5, 30, 90, 180]) for (const e of [0, 3, 100]) for (const c of [-1, -0.2, 0, 0.3, 0.99, 1]) expect(gpu(c, cut, e), `${cut} ${e} ${c}`).toBeCloseTo(spotFactor(c, cut, e), 12);
  });
});

/**
 * Table 7 of McReynolds & Blythe, SIGGRAPH '99 course notes, transcribed a second time here so
 * that a typing slip in either copy fails.
 */
const TABLE_7: Record<string, [number[], number[], number[], number]> = {
  brass: [[0.329412, 0.223529, 0.027451], [0.780392, 0.568627, 0.113725], [0.992157, 0.941176, 0.807843], 27.8974],
  bronze: [[0.2125, 0.1275, 0.054], [0.714, 0.4284, 0.18144], [0.393548, 0.271906, 0.166721], 25.6],
  polished_bronze: [[0.25, 0.148, 0.06475], [0.4, 0.2368, 0.1036], [0.774597, 0.458561, 0.200621], 76.8],
  chrome: [[0.25, 0.25, 0.25], [0.4, 0.4, 0.4], [0.774597, 0.774597, 0.774597], 76.8],
  copper: [[0.19125, 0.0735, 0.0225], [0.7038, 0.27048, 0.0828], [0.256777, 0.137622, 0.086014], 12.8],
  polished_copper: [[0.2295, 0.08825, 0.0275], [0.5508, 0.2118, 0.066], [0.580594, 0.223257, 0.0695701], 51.2],
  gold: [[0.24725, 0.1995, 0.0745], [0.75164, 0.60648, 0.22648], [0.628281, 0.555802, 0.366065], 51.2],
  polished_gold: [[0.24725, 0.2245, 0.0645], [0.34615, 0.3143, 0.0903], [0.797357, 0.723991, 0.208006], 83.2],
  pewter: [[0.105882, 0.058824, 0.113725], [0.427451, 0.470588, 0.541176], [0.333333, 0.333333, 0.521569], 9.84615],
  silver: [[0.19225, 0.19225, 0.19225], [0.50754, 0.50754, 0.50754], [0.508273, 0.508273, 0.508273], 51.2],
  polished_silver: [[0.23125, 0.23125, 0.23125], [0.2775, 0.2775, 0.2775], [0.773911, 0.773911, 0.773911], 89.6],
  emerald: [[0.0215, 0.1745, 0.0215], [0.07568, 0.61424, 0.07568], [0.633, 0.727811, 0.633], 76.8],
  jade: [[0.135, 0.2225, 0.1575], [0.54, 0.89, 0.63], [0.316228, 0.316228, 0.316228], 12.8],
  obsidian: [[0.05375, 0.05, 0.06625], [0.18275, 0.17, 0.22525], [0.332741, 0.328634, 0.346435], 38.4],
  pearl: [[0.25, 0.20725, 0.20725], [1, 0.829, 0.829], [0.296648, 0.296648, 0.296648], 11.264],
  ruby: [[0.1745, 0.01175, 0.01175], [0.61424, 0.04136, 0.04136], [0.727811, 0.626959, 0.626959], 76.8],
  turquoise: [[0.1, 0.18725, 0.1745], [0.396, 0.74151, 0.69102], [0.297254, 0.30829, 0.306678], 12.8],
  black_plastic: [[0, 0, 0], [0.01, 0.01, 0.01], [0.5, 0.5, 0.5], 32],
  black_rubber: [[0.02, 0.02, 0.02], [0.01, 0.01, 0.01], [0.4, 0.4, 0.4], 10],
};

describe('material presets', () => {
  it('hold the published values of every entry, and the panel offers each', () => {
    expect(Object.keys(MATERIAL_PRESETS).sort()).toEqual(Object.keys(TABLE_7).sort());
    for (const [name, [ka, kd, ks, n]] of Object.entries(TABLE_7)) {
      const p = MATERIAL_PRESETS[name as keyof typeof MATERIAL_PRESETS];
      expect([...p.ka], name).toEqual(ka);
      expect([...p.kd], name).toEqual(kd);
      expect([...p.ks], name).toEqual(ks);
      expect(p.shininess, name).toBe(n);
      expect(PRESET_NAMES).toContain(name);
    }
    for (const need of ['brass', 'chrome', 'jade', 'pearl', 'ruby', 'black_rubber']) expect(PRESET_NAMES).toContain(need);
  });
  it('a preset in the address is the material the panel uses; emission stays the user’s', () => {
    const s = state('preset=pearl&kd=0.1,0.1,0.1&emission=0.1,0,0').state;
    expect(s.material.kd).toEqual(MATERIAL_PRESETS.pearl.kd);
    expect(s.material.emission).toEqual([0.1, 0, 0]);
    expect(state('kd=0.1,0.2,0.3').state.material.kd).toEqual([0.1, 0.2, 0.3]);
  });
});

describe('the lights schema', () => {
  it('is valid, with light 0 unprefixed and l1_..l7_ for the others', () => {
    expect(validateSchema(SCHEMA)).toEqual([]);
    for (const k of LIGHT_INDICES) for (const f of LIGHT_FIELDS) expect(schema.some((p) => p.name === lightPrefix(k) + f), lightPrefix(k) + f).toBe(true);
    for (const name of ['ka', 'kd', 'ks', 'shininess', 'emission', 'preset', 'space', 'terms', 'probe']) expect(schema.some((p) => p.name === name), name).toBe(true);
  });
  it('fixes what a single parameter cannot say is wrong, naming it', () => {
    const a = state('type=spot&cutoff=120');
    expect(a.state.lights[0]!.cutoff).toBe(90);
    expect(a.fixes).toEqual({ cutoff: 90 });
    expect(a.notices[0]!.message).toContain('cutoff');
    expect(state('l1_type=spot&l1_cutoff=170').state.lights[1]!.cutoff).toBe(180);
    const b = state('l1_kc=0&l1_kl=0&l1_kq=0');
    expect(b.state.lights[1]!.kc).toBe(1);
    expect(b.notices[0]!.message).toContain('l1_kc');
    expect(state('eye=0,0,1').state.eye).toEqual([0, 0, 1.5]);
    expect(state('').notices).toEqual([]);
  });
});

describe('light-type presets (slides 44–46)', () => {
  it('name only real parameters with valid values, and each light type they stand for', async () => {
    const { LIGHT_PRESETS } = await import('../../src/panels/lights/model.ts');
    const { coerce, formatValue } = await import('../../src/params/url.ts');
    for (const [key, p] of Object.entries(LIGHT_PRESETS)) {
      for (const [name, v] of Object.entries(p.values)) {
        const spec = SCHEMA.find((q) => q.name === name);
        expect(spec, `${key}: ${name}`).toBeDefined();
        expect(coerce(spec!, formatValue(spec!, v)).notice, `${key}: ${name}`).toBeUndefined();
      }
      expect(p.values.type).toBe(key);
    }
    // directional and point come with an ambient light, as on the slides
    expect(LIGHT_PRESETS.directional.values.l1_type).toBe('ambient');
    expect(LIGHT_PRESETS.point.values.l1_type).toBe('ambient');
    expect(LIGHT_PRESETS.ambient.values.lights).toBe(1);
  });
});

describe('world and camera space (slide 47)', () => {
  it('a camera-space light is the same eye-space light for every eye; a world-space one is not', () => {
    const eyeSpace = (q: string): Vec3 => {
      const s = state(q).state;
      return modelLights(placeLights(s), mainView(s))[0]!.position;
    };
    const a = eyeSpace('space=camera&pos=1,2,3&eye=0,0,5');
    const b = eyeSpace('space=camera&pos=1,2,3&eye=3,1,4');
    for (let i = 0; i < 3; i++) expect(b[i]).toBeCloseTo(a[i]!, 12);
    for (let i = 0; i < 3; i++) expect(a[i]).toBeCloseTo([1, 2, 3][i]!, 12);
    const w1 = eyeSpace('pos=1,2,3&eye=0,0,5'), w2 = eyeSpace('pos=1,2,3&eye=3,1,4');
    expect(length(sub(w1, w2))).toBeGreaterThan(0.5);
    // the distance to the light does not depend on the camera
    expect(length(sub(w2, transformPoint(lookAt([3, 1, 4], [0, 0, 0]), [0, 0, 0])))).toBeCloseTo(Math.hypot(1, 2, 3), 12);
  });
  it('invertRigid inverts a lookAt', () => {
    const m = lookAt([3, -1, 4], [0, 0, 0]);
    const i = mulMat(invertRigid(m), m);
    for (let k = 0; k < 16; k++) expect(i[k]).toBeCloseTo(k % 5 === 0 ? 1 : 0, 12);
  });
});

describe('the probe', () => {
  it('hits the sphere at the centre pixel at distance |eye| − 1 and shades it with shade()', () => {
    const s = state('eye=0,0,5').state;
    const hit = shadePixel(s, 360, 360, 180, 180)!;
    expect(length(hit.p)).toBeCloseTo(4, 2);
    expect(hit.n[2]).toBeCloseTo(1, 4);
    const again = shade(hit.p, hit.n, hit.v, modelLights(placeLights(s), mainView(s)), s.material, { specular: 'blinn', clampNdotL: true });
    expect(hit.result.total).toEqual(again.total);
    expect(shadePixel(s, 360, 360, 2, 2)).toBeNull();
  });
  it('red light on a green surface is black (slide 79)', () => {
    const s = state('lights=1&color=1,0,0&ka=0,1,0&kd=0,1,0&ks=0,1,0&probe=0.5,0.5').state;
    expect(shadePixel(s, 360, 360, 180, 180)!.result.total).toEqual([0, 0, 0]);
  });
});

describe('terms and saturation', () => {
  const s = state('').state;
  const hit = shadePixel(s, 360, 360, 150, 140)!;
  it('selects each term alone, or the total', () => {
    expect(selectTerms(hit.result, 'ambient')).toEqual(hit.result.ambient);
    expect(selectTerms(hit.result, 'specular')).toEqual(hit.result.specular);
    expect(selectTerms(hit.result, 'all')).toEqual(hit.result.total);
  });
  it('marks values above 1 from magenta to yellow and shows the rest as grey', () => {
    expect(saturationColour([0.3, 0.6, 0.9])).toEqual([0.6, 0.6, 0.6].map((x) => expect.closeTo(x, 12)));
    expect(saturationColour([1, 1, 1])).toEqual([1, 1, 1]);
    expect(saturationColour([1.5, 0.2, 0])).toEqual([1, 0.5, 0.5]);
    expect(saturationColour([3, 0, 0])).toEqual([1, 1, 0]);
  });
});

const BASE: SurfaceFeatures = { diffuse: true, specular: 'phong', shading: 'phong', ambient: true, lights: { directional: 1, point: 1, spot: 0 }, attenuation: true, clampNdotL: true, precision: 'highp', gamma: false, projection: 'perspective' };

describe('surfaceDefines additions', () => {
  it('gives existing callers exactly the defines they had', () => {
    expect(surfaceDefines(BASE)).toEqual({ SHADING_FREQUENCY: 'SHADING_PHONG', SPECULAR_MODEL: 'SPECULAR_PHONG', USE_DIFFUSE: true, NUM_DIR_LIGHTS: 1, NUM_POINT_LIGHTS: 1, NUM_SPOT_LIGHTS: 0, EACH_LIGHT: 'DIR_LIGHT(0) POINT_LIGHT(0)', USE_AMBIENT: 1, USE_ATTENUATION: 1 });
  });
  it('unrolls one block per light, in the order directional, point, spot', () => {
    expect(surfaceDefines({ ...BASE, lights: { directional: 2, point: 0, spot: 3 } }).EACH_LIGHT).toBe('DIR_LIGHT(0) DIR_LIGHT(1) SPOT_LIGHT(0) SPOT_LIGHT(1) SPOT_LIGHT(2)');
    expect(surfaceDefines({ ...BASE, lights: { directional: 0, point: 0, spot: 0 } }).EACH_LIGHT).toBeUndefined();
  });
  it('a one-term view compiles only that term', () => {
    const d = surfaceDefines({ ...BASE, terms: 'diffuse', emission: true });
    expect(d.SPECULAR_MODEL).toBe('SPECULAR_NONE');
    expect(d.USE_AMBIENT).toBeUndefined();
    expect(d.USE_EMISSION).toBeUndefined();
    expect(d.TERMS_MODEL).toBe('TERMS_DIFFUSE');
    expect(surfaceDefines({ ...BASE, terms: 'all', emission: true, saturation: true })).toMatchObject({ USE_EMISSION: 1, TERMS_MODEL: 'TERMS_ALL', USE_SATURATION: 1 });
  });
});

describe('the compiled source holds only what the scene uses', () => {
  const lookup = (name: string): string | undefined => {
    try {
      return readFileSync(resolve(import.meta.dirname, '../../shaders', name), 'utf8');
    } catch {
      return undefined;
    }
  };
  const frag = (q: string): string => {
    const s = state(q).state;
    return assembleStage({ name: 'surface', entry: 'programs/surface.frag', defines: surfaceDefines(featuresOf(s, false, s.saturation)), lookup }).source;
  };
  it('a diffuse-only material has no specular code, and no spot code without a spot light', () => {
    const src = frag('ks=0,0,0');
    for (const absent of ['specularTerm', 'specularLobe', 'vec3 specular;', 'u_shininess', 'reflect(', 'u_spotLight', 'u_emission', 'saturationColour']) expect(src, absent).not.toContain(absent);
    expect(src).toContain('lambertTerm');
  });
  it('spot lights, emission and the saturation view appear when used', () => {
    const src = frag('type=spot&cutoff=30&emission=0.1,0,0&saturation=1');
    for (const present of ['u_spotLightCosCutoff', 'spotFactor(', 'u_emission', 'saturationColour(', '#define NUM_SPOT_LIGHTS 1', '#define USE_EMISSION 1']) expect(src, present).toContain(present);
  });
  it('TERMS_MODEL alone selects the term, even with every feature defined', () => {
    const defines = { ...surfaceDefines({ ...BASE, emission: true }), TERMS_MODEL: 'TERMS_DIFFUSE' };
    const src = assembleStage({ name: 'surface', entry: 'programs/surface.frag', defines, lookup }).source;
    const body = src.slice(src.indexOf('vec3 lightTerm('));
    expect(body).toContain('lp.diffuse * lambertTerm');
    for (const absent of ['c += lp.ambient', 'lp.specular * specularTerm', 'c += u_ambientProduct', 'c += u_emission']) expect(body, absent).not.toContain(absent);
    // without TERMS_MODEL every term is there, as before
    const all = assembleStage({ name: 'surface', entry: 'programs/surface.frag', defines: surfaceDefines({ ...BASE, emission: true }), lookup }).source;
    for (const present of ['c += lp.ambient', 'lp.diffuse * lambertTerm', 'lp.specular * specularTerm', 'c += u_ambientProduct', 'c += u_emission']) expect(all, present).toContain(present);
  });
  it('an unknown TERMS_MODEL is a compile error, not a silent default', () => {
    expect(() => assembleStage({ name: 'surface', entry: 'programs/surface.frag', defines: { ...surfaceDefines(BASE), TERMS_MODEL: 7 }, lookup })).toThrow(/TERMS_MODEL/);
  });
  it('used terms follow the material and lights', () => {
    expect(usedTerms(state('ks=0,0,0').state).specular).toBe(false);
    expect(usedTerms(state('').state).attenuation).toBe(false);
    expect(usedTerms(state('kq=0.1').state).attenuation).toBe(true);
    expect(usedTerms(state('lights=1').state).ambient).toBe(false);
  });
});
