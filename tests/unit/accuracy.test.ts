import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { summarize } from '../../src/gl/timer.ts';
import { facetNormals } from '../../src/mesh/mesh.ts';
import { encodeColour } from '../../src/model/encode.ts';
import { shade, type Light, type Material } from '../../src/model/lighting.ts';
import { dot, length, normalize, scale, sub, type Vec3 } from '../../src/model/vec.ts';
import { validateSchema, withCommon } from '../../src/params/schema.ts';
import { faceted } from '../../src/panels/accuracy/faceted.ts';
import { compareImages, errorCodes, errorStats, falseColour, NEITHER, paretoFront, percentile, maxErrorByEdgeDistance, SILHOUETTE } from '../../src/panels/accuracy/metrics.ts';
import { highlightMask, KD, KS, LIGHT_ELEVATION, lightDirView, MESH_IDS, meshData, meshSpec, pixelToView, referenceImage, referenceShade, triangles, type LightingModel } from '../../src/panels/accuracy/model.ts';
import { schema } from '../../src/panels/accuracy/schema.ts';
import { defines } from '../../src/panels/accuracy/scene.ts';

const light = (l: readonly [number, number, number]): Light => ({ kind: 'directional', ambient: [0, 0, 0], diffuse: [1, 1, 1], specular: [1, 1, 1], position: [0, 0, 0], direction: l, kc: 1, kl: 0, kq: 0, cutoff: 180, exponent: 0 });
const material = (model: LightingModel, n: number): Material => ({ ka: [0, 0, 0], kd: [KD, KD, KD], ks: model === 'lambert' ? [0, 0, 0] : [KS, KS, KS], shininess: n, emission: [0, 0, 0] });

describe('accuracy: the double-precision reference', () => {
  it('equals the lab model shade() at sphere points, for every lighting model', () => {
    let checked = 0;
    for (const model of ['lambert', 'phong', 'blinn'] as const) {
      for (const theta of [-60, 0, 30, 75]) {
        const l = lightDirView(theta);
        for (let i = 0; i < 400; i++) {
          const x = Math.cos(i * 0.37) * Math.sqrt((i % 97) / 97), y = Math.sin(i * 0.37) * Math.sqrt((i % 97) / 97) * 0.999;
          const r = referenceShade(x, y, { model, n: 20, l });
          if (!r) continue;
          const nrm = [x, y, Math.sqrt(1 - x * x - y * y)] as const;
          const s = shade(nrm, nrm, [0, 0, 1], [light(l)], material(model, 20), { specular: model === 'lambert' ? 'none' : model, clampNdotL: true });
          expect(r.value).toBeCloseTo(encodeColour(s.total, { gamma: false })[0], 12);
          expect(r.specular).toBeCloseTo(s.specular[0], 12);
          checked++;
        }
      }
    }
    expect(checked).toBeGreaterThan(4000);
  });

  it('misses outside the unit disc', () => {
    expect(referenceShade(0.8, 0.61, { model: 'phong', n: 8, l: [0, 0, 1] })).toBeNull();
    expect(referenceShade(0.8, 0.59, { model: 'phong', n: 8, l: [0, 0, 1] })).not.toBeNull();
  });

  it('puts the light θ from the view axis and LIGHT_ELEVATION above the horizon, unit length', () => {
    const l = lightDirView(30);
    expect(length(l)).toBeCloseTo(1, 15);
    expect(Math.asin(l[1]) * 180 / Math.PI).toBeCloseTo(LIGHT_ELEVATION, 12);
    expect(Math.atan2(l[0], l[2]) * 180 / Math.PI).toBeCloseTo(30, 12);
  });

  it('marks the highlight where the reference specular exceeds 1 % of its peak', () => {
    const ref = referenceImage(48, 48, { model: 'phong', n: 32, l: lightDirView(30) });
    let inside = 0, outside = 0;
    for (let k = 0; k < ref.value.length; k++) {
      if (Number.isNaN(ref.value[k]!)) expect(ref.highlight[k]).toBe(0);
      else if (ref.highlight[k]) inside++;
      else outside++;
    }
    expect(inside).toBeGreaterThan(5);
    expect(outside).toBeGreaterThan(inside);
    const diffuseOnly = referenceImage(48, 48, { model: 'lambert', n: 32, l: lightDirView(30) });
    expect(diffuseOnly.highlight.some((x) => x)).toBe(false);
  });

  it('marks, pixel by pixel, where k_s (r·v)^n or k_s (n·h)^n exceeds 1 % of its largest value on the picture', () => {
    // the lecture's vectors at each pixel centre, and Math.pow: not the model's algebra
    for (const [model, n, theta] of [['phong', 32, 30], ['phong', 200, -70], ['blinn', 8, 50], ['blinn', 1, 0]] as const) {
      const l = lightDirView(theta), v: Vec3 = [0, 0, 1], size = 40;
      const spec = new Float64Array(size * size);
      for (let j = 0; j < size; j++) {
        for (let i = 0; i < size; i++) {
          const [x, y] = pixelToView(i, j, size, size);
          if (x * x + y * y > 1) continue;
          const nrm: Vec3 = [x, y, Math.sqrt(1 - x * x - y * y)];
          const nl = dot(nrm, l);
          if (nl <= 0) continue;
          const c = model === 'phong' ? dot(sub(scale(nrm, 2 * nl), l), v) : dot(nrm, normalize([l[0] + v[0], l[1] + v[1], l[2] + v[2]]));
          spec[j * size + i] = KS * Math.pow(Math.max(0, c), n);
        }
      }
      const peak = Math.max(...spec);
      const mask = highlightMask(size, size, { model, n, l });
      let inside = 0;
      for (let k = 0; k < spec.length; k++) {
        // a pixel within 1e-9 of the threshold may fall either way
        if (Math.abs(spec[k]! - 0.01 * peak) > 1e-9) expect(mask[k], `${model} n=${n} θ=${theta}, pixel ${k}`).toBe(spec[k]! > 0.01 * peak ? 1 : 0);
        inside += mask[k]!;
      }
      expect(inside, `${model} n=${n}`).toBeGreaterThan(0);
    }
    expect(highlightMask(20, 20, { model: 'lambert', n: 32, l: lightDirView(30) }).some((x) => x)).toBe(false);
  });

  it('maps pixel centres to view space with the sphere filling 0.9 of the half-size', () => {
    const [x, y] = pixelToView(0, 0, 100, 100);
    expect(x).toBeCloseTo((0.005 * 2 - 1) / 0.9, 12);
    expect(y).toBeCloseTo((0.005 * 2 - 1) / 0.9, 12);
    const [x2] = pixelToView(199, 0, 200, 100); // wide: x is scaled by the aspect
    expect(x2).toBeCloseTo(((199.5 / 200) * 2 - 1) / (0.9 / 2), 12);
  });
});

describe('accuracy: meshes', () => {
  it('counts the triangles of every swept mesh without building it wrongly', () => {
    for (const id of MESH_IDS) expect(triangles(meshSpec(id)), id).toBe(meshData(meshSpec(id)).indices.length / 3);
    expect(triangles(meshSpec('uv64'))).toBe(3968);
    expect(triangles(meshSpec('ico6'))).toBe(81920);
  });

  it('de-indexes a mesh for flat shading: each corner carries its facet normal', () => {
    const m = meshData(meshSpec('ico1'));
    const f = faceted(m);
    const fn = facetNormals(m);
    expect(f.indices.length).toBe(m.indices.length);
    for (let t = 0; t < m.indices.length / 3; t++) {
      for (let k = 0; k < 3; k++) {
        const v = m.indices[3 * t + k]!;
        for (let c = 0; c < 3; c++) {
          expect(f.positions[9 * t + 3 * k + c]).toBe(m.positions[3 * v + c]);
          expect(f.normals[9 * t + 3 * k + c]).toBe(fn[3 * t + c]);
        }
      }
      const n = [f.normals[9 * t]!, f.normals[9 * t + 1]!, f.normals[9 * t + 2]!] as const;
      const p = [f.positions[9 * t]!, f.positions[9 * t + 1]!, f.positions[9 * t + 2]!] as const;
      expect(length(n)).toBeCloseTo(1, 12);
      expect(dot(n, p)).toBeGreaterThan(0.7); // outward: counter-clockwise winding seen from outside
    }
  });

  it('rejects an unknown mesh id', () => {
    expect(() => meshSpec('cube3')).toThrow(/unknown mesh/);
  });
});

describe('accuracy: error statistics', () => {
  const rgba = (vals: Array<number | null>): Float32Array => {
    const a = new Float32Array(vals.length * 4);
    vals.forEach((v, k) => {
      if (v === null) return;
      a[4 * k] = a[4 * k + 1] = a[4 * k + 2] = v;
      a[4 * k + 3] = 1;
    });
    return a;
  };

  it('measures the interior, counts the silhouette apart and reports the highlight', () => {
    const ref = rgba([0.5, 0.5, 0.5, 0.5, null, 0.2]);
    const mesh = rgba([0.5, 0.6, 0.2, 0.5, 0.9, null]);
    const e = compareImages(mesh, ref, 3, 2, Uint8Array.from([0, 1, 0, 0, 0, 0]));
    expect(e.interior).toBe(4);
    expect(e.silhouette).toBe(2);
    expect(e.maxerr).toBeCloseTo(0.3, 6);
    expect(e.rmse).toBeCloseTo(Math.sqrt((0.01 + 0.09) / 4), 6);
    expect(e.highlightMax).toBeCloseTo(0.1, 6);
    expect(Number.isNaN(e.image[4]!)).toBe(true);
    expect(e.image[2]).toBeCloseTo(0.3, 6);
  });

  it('codes an error image as the GPU does: the error inside, SILHOUETTE where one covers, NEITHER where none does', () => {
    const ref = rgba([0.5, null, 0.5, null]);
    const mesh = rgba([0.25, 0.5, null, null]);
    expect(Array.from(errorCodes(mesh, ref, 2, 2))).toEqual([0.25, SILHOUETTE, SILHOUETTE, NEITHER]);
    expect(SILHOUETTE).toBeLessThan(0);
    expect(NEITHER).toBeLessThan(0);
    expect(SILHOUETTE).not.toBe(NEITHER);
  });

  it('gives the same statistics from codes as from the two pictures', () => {
    const codes = Float32Array.from([0, 0.1, SILHOUETTE, NEITHER, 0.4, 0.2, NEITHER, 0]);
    const hl = Uint8Array.from([0, 1, 1, 0, 0, 1, 0, 0]);
    const e = errorStats(codes, hl);
    expect(e.interior).toBe(5);
    expect(e.silhouette).toBe(1);
    expect(e.maxerr).toBeCloseTo(0.4, 6);
    expect(e.rmse).toBeCloseTo(Math.sqrt((0.01 + 0.16 + 0.04) / 5), 6);
    expect(e.p99).toBeCloseTo(0.4, 6);
    expect(e.highlightMax).toBeCloseTo(0.2, 6); // the silhouette pixel in the mask does not count
    expect(Array.from(e.image, (x) => (Number.isNaN(x) ? 'out' : Math.round(x * 10)))).toEqual([0, 1, 'out', 'out', 4, 2, 'out', 0]);
    const ref = rgba([0.5, 0.5, null, 0.2]), mesh = rgba([0.6, 0.5, 0.9, 0.2]);
    expect(compareImages(mesh, ref, 2, 2, null)).toEqual(errorStats(errorCodes(mesh, ref, 2, 2), null));
  });

  it('takes the largest channel difference of a pixel', () => {
    const ref = new Float32Array([0.5, 0.5, 0.5, 1]);
    const mesh = new Float32Array([0.5, 0.25, 0.6, 1]);
    expect(compareImages(mesh, ref, 1, 1, null).maxerr).toBeCloseTo(0.25, 6);
  });

  it('has nearest-rank percentiles and a Pareto front of non-dominated points', () => {
    expect(percentile([1, 2, 3, 4, 5, 6, 7, 8, 9, 10], 0.99)).toBe(10);
    expect(percentile([1, 2, 3, 4, 5, 6, 7, 8, 9, 10], 0.5)).toBe(5);
    expect(percentile([], 0.99)).toBe(0);
    // selection, not sorting: the same rank as a sorted copy, with ties, zeros and NaN (last)
    let seed = 7;
    const r = (): number => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    for (const [n, zeros, nan] of [[1, 0, 0], [2, 1, 0], [1000, 0.6, 0], [4097, 0.2, 0.005], [300, 0, 0.5], [50, 1, 0]] as const) {
      const xs = Array.from({ length: n }, () => (r() < nan ? NaN : r() < zeros ? 0 : Math.round(r() * 50) / 7));
      const sorted = Float64Array.from(xs).sort();
      for (const p of [0, 0.01, 0.5, 0.9, 0.99, 1]) {
        const want = sorted[Math.min(n - 1, Math.max(0, Math.ceil(p * n) - 1))]!;
        expect(percentile(xs, p), `n=${n} p=${p}`).toBe(want);
      }
    }
    const pts = [{ ms: 1, err: 0.1 }, { ms: 2, err: 0.2 }, { ms: 3, err: 0.01 }, { ms: 0.5, err: 0.5 }, { ms: 3, err: 0.01 }];
    expect(paretoFront(pts)).toEqual([3, 0, 2, 4]);
  });

  it('summarises samples by median and interquartile range', () => {
    const s = summarize([5, 1, 4, 2, 3]);
    expect(s.median).toBe(3);
    expect(s.iqr).toBe(2);
    expect(summarize([]).median).toBe(0);
  });

  it('has a false-colour ramp from black to yellow', () => {
    expect(falseColour(0)).toEqual([0, 0, 0]);
    expect(falseColour(1)).toEqual([255, 240, 80]);
    expect(falseColour(2)).toEqual([255, 240, 80]);
  });
});

describe('accuracy: schema and programs', () => {
  it('has a valid schema with the parameters of the issue', () => {
    expect(validateSchema(withCommon(schema))).toEqual([]);
    for (const name of ['model', 'n', 'light', 'size', 'metric']) expect(schema.some((p) => p.name === name), name).toBe(true);
  });

  it('compiles only what the scene uses: one directional light, no ambient, orthographic', () => {
    const d = defines('lambert', 'gouraud');
    expect(d.SPECULAR_MODEL).toBe('SPECULAR_NONE');
    expect(d.SHADING_FREQUENCY).toBe('SHADING_GOURAUD');
    expect(d.NUM_DIR_LIGHTS).toBe(1);
    expect(d.USE_AMBIENT).toBeUndefined();
    expect(defines('blinn', 'phong').USE_ORTHOGRAPHIC).toBe(1);
  });
});

describe('three.js stays out of the shipped code', () => {
  it('is never imported under src/', () => {
    const root = resolve(import.meta.dirname, '../../src');
    const files: string[] = [];
    const walk = (d: string): void => {
      for (const f of readdirSync(d)) {
        const p = join(d, f);
        if (statSync(p).isDirectory()) walk(p);
        else if (/\.(ts|js|mjs)$/.test(f)) files.push(p);
      }
    };
    walk(root);
    expect(files.length).toBeGreaterThan(20);
    for (const f of files) expect(readFileSync(f, 'utf8'), f).not.toMatch(/from\s+['"]three(\/[^'"]*)?['"]|import\(\s*['"]three/);
  });
});

describe('maxErrorByEdgeDistance', () => {
  it('gives the largest error at each distance from the interior’s edge', () => {
    // a 9 × 9 image whose border is outside the interior; rings at distance 1, 2, 3 and the centre
    const w = 9, img = new Float32Array(w * w).fill(NaN);
    const ringErr = [0.5, 0.2, 0.05, 0.3];
    for (let y = 1; y < 8; y++) for (let x = 1; x < 8; x++) img[y * w + x] = ringErr[Math.min(x, y, 8 - x, 8 - y) - 1]!;
    expect(maxErrorByEdgeDistance(img, w, w, 5)).toEqual([0.5, 0.3, 0.3, 0.3, 0].map(Math.fround));
    // a hole in the interior is an edge too: the centre pixel now touches it, and no pixel is 3 from every edge
    img[3 * w + 4] = NaN;
    expect(maxErrorByEdgeDistance(img, w, w, 3)).toEqual([0.5, 0.2, 0].map(Math.fround));
  });
});
