import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { encodeColour } from '../../src/model/encode.ts';
import { halfVector, roundHalf, specularLobe, specularLobeHalf } from '../../src/model/phong.ts';
import { reflectVector } from '../../src/model/reflect.ts';
import { dot, normalize, type Vec3 } from '../../src/model/vec.ts';
import { lightDirView, normalizationOf, readouts, viewCentre, type Model, type PhongState } from '../../src/panels/phong/model.ts';
import { schema } from '../../src/panels/phong/schema.ts';
import { SPHERE_FILL } from '../../src/panels/phong/scene.ts';
import { withCommon } from '../../src/params/schema.ts';
import { parseQuery } from '../../src/params/url.ts';
import { compareGolden } from './golden.ts';
import { navigate, notices, openPage, readout, readView, waitReady, type Frame, type OpenPage } from './harness.ts';

const V: Vec3 = [0, 0, 1];
const state = (q: string): PhongState => parseQuery(q, withCommon(schema)).values;

/** The analytic unit normal under a pixel centre, or null outside the sphere's interior. */
function normalAt(f: Frame, x: number, y: number, rMax = 0.85): Vec3 | null {
  const half = Math.min(f.width, f.height) / 2;
  const nx = (x + 0.5 - f.width / 2) / (half * SPHERE_FILL);
  const ny = -(y + 0.5 - f.height / 2) / (half * SPHERE_FILL);
  const r2 = nx * nx + ny * ny;
  if (r2 > rMax * rMax) return null;
  return normalize([nx, ny, Math.sqrt(1 - r2)]);
}

/** The lobe base the shader computes: r·v (Phong) or n·h (Blinn-Phong). */
function lobeBase(model: Model, n: Vec3, l: Vec3): number {
  return model === 'phong' ? dot(reflectVector(l, n), V) : dot(n, halfVector(l, V));
}

/** The double-precision model of one grey sphere pixel (one white light, ambient 1·k_a). */
function expected(s: PhongState, n: Vec3, lobe: (c: number) => number = (c) => specularLobe(c, s.n)): number {
  const l = lightDirView(s.theta, s.phi);
  const NoL = dot(n, l);
  const spec = NoL > 0 ? s.ks * lobe(lobeBase(s.model, n, l)) * (s.normalized ? normalizationOf(s.model, s.n) : 1) : 0;
  return encodeColour([s.ka + s.kd * Math.max(0, NoL) + spec, 0, 0], { gamma: false })[0];
}

/** ulp of a half float at |x| (normal range). */
function halfUlp(x: number): number {
  return 2 ** (Math.floor(Math.log2(Math.abs(x))) - 10);
}

/** x rounded to a half float, or null when x lies within 0.15 ulp of a rounding midpoint. */
function halfSure(x: number): number | null {
  const f = x / halfUlp(x) - Math.floor(x / halfUlp(x));
  return Math.abs(f - 0.5) < 0.15 ? null : roundHalf(x);
}

/**
 * The lobe base as the USE_FP16 shader computes it (shaders/chunks/phong.glsl, blinn.glsl):
 * Phong RoV = FP(FP(reflect(−L, N)) · V) with V = +z; Blinn-Phong Hv = FP(s · inversesqrt(FP(s·s)))
 * with s = FP(L + V), then FP(N · Hv). null where the rounding could go either way.
 */
function halfBase(model: Model, n: Vec3, l: Vec3): number | null {
  if (model === 'phong') return halfSure(reflectVector(l, n)[2]);
  const sv = [roundHalf(l[0]), roundHalf(l[1]), roundHalf(l[2] + 1)] as const;
  const len2 = roundHalf(sv[0] * sv[0] + sv[1] * sv[1] + sv[2] * sv[2]);
  const hv: Vec3 = [roundHalf(sv[0] / Math.sqrt(len2)), roundHalf(sv[1] / Math.sqrt(len2)), roundHalf(sv[2] / Math.sqrt(len2))];
  return halfSure(dot(n, hv));
}

function grid(f: Frame, each: (x: number, y: number, n: Vec3, px: number) => void, count = 24): void {
  for (let i = 0; i < count; i++) {
    for (let j = 0; j < count; j++) {
      const x = Math.floor((f.width * (i + 1)) / (count + 1)), y = Math.floor((f.height * (j + 1)) / (count + 1));
      const n = normalAt(f, x, y);
      if (n) each(x, y, n, f.data[(y * f.width + x) * 4]!);
    }
  }
}

describe('#/phong', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/phong');
  });
  afterAll(async () => {
    await p.close();
  });

  it('shows the readouts of the default state against closed forms', async () => {
    const c = Math.cos((10 * Math.PI) / 180);
    expect(await readout(p.page, 'phong')).toBeCloseTo(Math.pow(c, 10), 14);
    expect(await readout(p.page, 'blinn')).toBeCloseTo(Math.pow(Math.cos((5 * Math.PI) / 180), 10), 14);
    expect(await readout(p.page, 'halfmax')).toBeCloseTo((Math.acos(Math.pow(2, -1 / 10)) * 180) / Math.PI, 12);
    expect(await readout(p.page, 'specular')).toBeCloseTo(0.5 * Math.pow(c, 10), 14);
    for (const name of ['falloff', 'reflection', 'intensity']) expect(await p.page.$(`[data-plot="${name}"]`), name).not.toBeNull();
  });

  for (const model of ['phong', 'blinn'] as const) {
    it(`${model}: matches its goldens for n = 1, 10, 100, 1000, 10⁴ (≤ 1 per channel, 0 pixels beyond)`, async () => {
      for (const n of [1, 10, 100, 1000, 1e4]) {
        await navigate(p.page, `#/phong?model=${model}&n=${n}`);
        const f = await readView(p.page, 'sphere');
        const r = await compareGolden(p.page, `phong-${model}-n${n}`, f);
        expect(r.badPixels, r.message).toBe(0);
      }
    });
  }

  it('highp: ≥ 100 sphere pixels within 1/255 of the double-precision model', async () => {
    for (const q of ['n=1', 'n=10', 'n=100&theta=30&ka=0&kd=0.3&ks=1', 'model=blinn&n=1', 'model=blinn&n=10', 'model=blinn&n=100&theta=70&phi=-60', 'n=5&normalized=1&ks=0.3', 'model=blinn&n=0&theta=80&phi=-80&ks=0.2', 'n=10&lobe=robust', 'model=blinn&n=40&lobe=robust', 'n=10&theta=30&phi=-30', 'model=blinn&n=20&theta=20&phi=40']) {
      await navigate(p.page, `#/phong?${q}`);
      const s = state(q);
      const f = await readView(p.page, 'sphere');
      let count = 0, maxErr = 0, lit = 0;
      grid(f, (_x, _y, n, px) => {
        // the mask n·l > 0 is a step: where the mesh's normal and the analytic one straddle it
        // the two may disagree by the whole highlight, so the terminator itself is left out
        if (Math.abs(dot(n, lightDirView(s.theta, s.phi))) < 0.02) return;
        count++;
        const e = expected(s, n);
        if (e > s.ka + 0.05) lit++;
        maxErr = Math.max(maxErr, Math.abs(px / 255 - e));
      });
      expect(count, q).toBeGreaterThanOrEqual(100);
      expect(lit, q).toBeGreaterThan(20);
      expect(maxErr * 255, q).toBeLessThanOrEqual(1);
    }
  });

  it('mediump matches highp at small n, where the half-float model says it must', async () => {
    for (const model of ['phong', 'blinn'] as const) {
      const q = `model=${model}&n=1&ks=1`;
      const s = state(q);
      // the model: rounding the base and each step to a half float changes no pixel by a level
      await navigate(p.page, `#/phong?${q}`);
      const hi = await readView(p.page, 'sphere');
      await navigate(p.page, `#/phong?${q}&precision=mediump`);
      const lo = await readView(p.page, 'sphere');
      let count = 0, modelMax = 0, frameMax = 0;
      grid(hi, (x, y, n) => {
        count++;
        const l = lightDirView(s.theta, s.phi);
        const c = lobeBase(model, n, l);
        modelMax = Math.max(modelMax, Math.abs(specularLobe(roundHalf(c), 1) - specularLobe(c, 1)));
        const i = (y * hi.width + x) * 4;
        frameMax = Math.max(frameMax, Math.abs(hi.data[i]! - lo.data[i]!));
      });
      expect(count).toBeGreaterThanOrEqual(100);
      expect(modelMax * 255).toBeLessThan(0.5);
      expect(frameMax, model).toBeLessThanOrEqual(1);
    }
  });

  it('mediump differs from highp at large n, pixel by pixel as the half-float model predicts', async () => {
    for (const model of ['phong', 'blinn'] as const) {
      const q = `model=${model}&n=1000&ka=0&kd=0.2&ks=0.8`;
      const s = state(q);
      const l = lightDirView(s.theta, s.phi);
      await navigate(p.page, `#/phong?${q}`);
      const hi = await readView(p.page, 'sphere');
      await navigate(p.page, `#/phong?${q}&precision=mediump`);
      const lo = await readView(p.page, 'sphere');
      // every pixel, not a grid: the highlight is a few pixels across
      let sure = 0, differ = 0, looked = 0;
      for (let y = 0; y < hi.height; y++) {
        for (let x = 0; x < hi.width; x++) {
          const n = normalAt(hi, x, y);
          if (!n) continue;
          const c = halfBase(model, n, l);
          if (c === null) continue; // too close to a rounding boundary to say which way it goes
          looked++;
          const dbl = expected(s, n), half = expected(s, n, () => specularLobeHalf(c, s.n));
          if (Math.abs(half - dbl) < 8 / 255) continue; // the model says these must differ by ≥ 8 levels
          sure++;
          const i = (y * hi.width + x) * 4;
          // 3 levels: the mesh's interpolated normal is ~1e-4 rad off the analytic one, which at
          // n = 1000 moves a steep flank by up to 2 levels; the fp16 difference is ≥ 8
          expect(Math.abs(hi.data[i]! / 255 - dbl) * 255, `highp ${model} (${x}, ${y})`).toBeLessThanOrEqual(3);
          expect(Math.abs(lo.data[i]! / 255 - half) * 255, `mediump ${model} (${x}, ${y})`).toBeLessThanOrEqual(3);
          if (Math.abs(lo.data[i]! - hi.data[i]!) >= 6) differ++;
        }
      }
      expect(looked, model).toBeGreaterThan(10_000);
      expect(sure, model).toBeGreaterThanOrEqual(3);
      expect(differ, model).toBe(sure);
    }
  });

  it('the robust lobe survives mediump at n = 10⁴ where pow collapses', async () => {
    const q = 'n=1e4&ka=0&kd=0.2&ks=0.8&theta=30';
    await navigate(p.page, `#/phong?${q}&lobe=robust`);
    const hi = await readView(p.page, 'sphere');
    await navigate(p.page, `#/phong?${q}&lobe=robust&precision=mediump`);
    const robust = await readView(p.page, 'sphere');
    await navigate(p.page, `#/phong?${q}&lobe=pow&precision=mediump`);
    const pow = await readView(p.page, 'sphere');
    let robustMax = 0, powBad = 0, lit = 0, holes = 0;
    for (let i = 0; i < hi.data.length; i += 4) {
      if (hi.data[i]! > 0.2 * 255 + 20) lit++;
      // exp2(−∞) is NaN on SwiftShader: a half float's −∞ exponent must never reach it
      if (hi.data[i]! > 10 && (robust.data[i] === 0 || pow.data[i] === 0)) holes++;
      robustMax = Math.max(robustMax, Math.abs(robust.data[i]! - hi.data[i]!));
      if (Math.abs(pow.data[i]! - hi.data[i]!) > 20) powBad++;
    }
    expect(holes).toBe(0);
    expect(lit).toBeGreaterThan(5); // there is a highlight to compare
    expect(robustMax).toBeLessThanOrEqual(4);
    expect(powBad).toBeGreaterThan(5);
  });

  it('n = 10⁶ magnified 200×: robust is the model’s needle, pow steps, mediump pow is a flat disc', async () => {
    const q = 'n=1e6&magnify=200&ka=0.1&kd=0.5&ks=0.3';
    const s = state(q);
    const frame = async (extra: string): Promise<Frame> => {
      await navigate(p.page, `#/phong?${q}&${extra}`);
      return readView(p.page, 'sphere');
    };
    const robust = await frame('lobe=robust'), pow = await frame('lobe=pow');
    const halfRobust = await frame('lobe=robust&precision=mediump'), halfPow = await frame('lobe=pow&precision=mediump');
    const [cx, cy] = viewCentre(s.theta, s.phi, s.magnify);
    const l = lightDirView(s.theta, s.phi);
    let modelHalf = 0, robustHalf = 0, powSteps = 0, flat = 0, robustHalfMax = 0, total = 0;
    for (let y = 0; y < robust.height; y++) {
      for (let x = 0; x < robust.width; x++) {
        const half = Math.min(robust.width, robust.height) / 2;
        const nx = cx + (x + 0.5 - robust.width / 2) / (half * SPHERE_FILL * s.magnify);
        const ny = cy - (y + 0.5 - robust.height / 2) / (half * SPHERE_FILL * s.magnify);
        const n = normalize([nx, ny, Math.sqrt(1 - nx * nx - ny * ny)]);
        const base = s.ka + s.kd * dot(n, l);
        const i = (y * robust.width + x) * 4;
        total++;
        if (specularLobe(lobeBase('phong', n, l), s.n) >= 0.5) modelHalf++;
        if (robust.data[i]! / 255 - base >= 0.5 * s.ks) robustHalf++;
        if (Math.abs(pow.data[i]! - robust.data[i]!) > 8) powSteps++;
        if (Math.abs(halfPow.data[i]! / 255 - (base + s.ks)) * 255 <= 2) flat++;
        robustHalfMax = Math.max(robustHalfMax, Math.abs(halfRobust.data[i]! - robust.data[i]!));
      }
    }
    if (process.env.PHONG_REPORT) console.log('PHONG_REPORT', JSON.stringify({ modelHalf, robustHalf, powSteps, flat, total, robustHalfMax }));
    // the needle: ~0.07° wide, here a disc of some 20 px across; its area at half height
    expect(modelHalf).toBeGreaterThan(100);
    expect(Math.abs(robustHalf / modelHalf - 1), `${robustHalf} vs ${modelHalf} pixels`).toBeLessThan(0.1);
    // float's steps of 1 − c (6e-8, 6 % of the lobe at n = 10⁶: 5 levels of k_s = 0.3)
    expect(powSteps).toBeGreaterThan(20);
    // fp16 rounds every base in view to 1: flat at k_a + k_d n·l + k_s
    expect(flat / total).toBeGreaterThan(0.99);
    expect(robustHalfMax).toBeLessThanOrEqual(4);
  });

  it('a light below the horizon leaks no highlight (specular masked by n·l > 0)', async () => {
    for (const model of ['phong', 'blinn'] as const) {
      // θ = 90°, φ = −90°: the eye looks along the diagram's normal, the light grazes from the left
      await navigate(p.page, `#/phong?model=${model}&theta=90&phi=-90&n=1&ka=0&kd=0&ks=1`);
      const f = await readView(p.page, 'sphere');
      let dark = 0, bright = 0;
      grid(f, (_x, _y, n, px) => {
        const NoL = dot(n, lightDirView(90, -90));
        if (NoL < -0.02) {
          dark++;
          expect(px, `${model} n·l = ${NoL}`).toBe(0);
        } else if (NoL > 0.2 && lobeBase(model, n, lightDirView(90, -90)) > 0.3) {
          bright++;
          expect(px).toBeGreaterThan(50);
        }
      });
      expect(dark).toBeGreaterThan(50);
      expect(bright).toBeGreaterThan(10);
    }
  });

  it('θ and φ mean in the sphere what they mean in the diagram: the light on the left, φ moves the eye', async () => {
    // v along the diagram's normal (θ + φ = 0): the light 30° left of the view axis lights the
    // left of the sphere; the right half beyond the terminator is ambient only
    await navigate(p.page, '#/phong?theta=30&phi=-30&ka=0&kd=1&ks=0');
    const f = await readView(p.page, 'sphere');
    const at = (fx: number): number => f.data[(Math.floor(f.height / 2) * f.width + Math.floor(f.width * fx)) * 4]!;
    expect(at(0.3)).toBeGreaterThan(at(0.7) + 30);
    // the same light with φ = 0: the eye moved, so the picture did (the light stays on the sphere)
    await navigate(p.page, '#/phong?theta=30&phi=0&ka=0&kd=1&ks=0');
    const g = await readView(p.page, 'sphere');
    let changed = 0;
    for (let i = 0; i < f.data.length; i += 4) if (Math.abs(f.data[i]! - g.data[i]!) > 4) changed++;
    expect(changed).toBeGreaterThan(1000);
  });

  it('a viewer below the surface (θ = 85°, φ = 20°) sees nothing: specular 0, and the panel says why', async () => {
    const q = 'theta=85&phi=20';
    await navigate(p.page, `#/phong?${q}`);
    expect(await readout(p.page, 'specular')).toBe(0);
    expect(readouts(state(q)).specular).toBe(0);
    // the lobe itself is not zero: it is what a viewer there would get
    expect(await readout(p.page, 'phong')).toBeGreaterThan(0.2);
    const note = await p.page.$eval('[data-note="viewer-below"]', (e) => ((e as HTMLElement).hidden ? '' : e.textContent ?? ''));
    expect(note).toContain('below the surface');
    const caption = await p.page.$eval('[data-plot="reflection"]', (e) => e.closest('figure')?.querySelector('figcaption')?.textContent ?? '');
    expect(caption).toContain('I_specular = 0');
    // no lobe under the ground (the surface line is at y = 240 of the diagram)
    const d = await p.page.$eval('[data-plot="reflection"] [data-layer="lobe"]', (e) => e.getAttribute('d') ?? '');
    const ys = [...d.matchAll(/[ML][-\d.]+,([-\d.]+)/g)].map((m) => Number(m[1]));
    expect(ys.length).toBeGreaterThan(10);
    expect(Math.max(...ys)).toBeLessThanOrEqual(240.01);
    // the light is 190° from this eye: every sphere pixel is ambient only, no highlight
    const f = await readView(p.page, 'sphere');
    let sphere = 0;
    grid(f, (_x, _y, _n, px) => {
      sphere++;
      expect(Math.abs(px - 0.1 * 255)).toBeLessThanOrEqual(1);
    });
    expect(sphere).toBeGreaterThan(100);
    // above the surface again: the note goes, the specular comes back
    await navigate(p.page, '#/phong?theta=45&phi=10');
    expect(await readout(p.page, 'specular')).toBeGreaterThan(0.3);
    expect(await p.page.$eval('[data-note="viewer-below"]', (e) => (e as HTMLElement).hidden)).toBe(true);
  });

  it('shows slide 73’s model with this state’s numbers; the specular term is 0 for a viewer below the surface', async () => {
    await navigate(p.page, '#/phong?theta=60&phi=10&n=10&ka=0.1&kd=0.5&ks=0.5');
    const text = async (): Promise<string> => p.page.$eval('[data-equation="numbers"] .katex-html', (e) => e.textContent ?? '');
    const three = (v: number): string => String(Number(v.toPrecision(3)));
    const c = Math.cos((10 * Math.PI) / 180);
    for (const want of ['0.1', '0.5', three(Math.cos(Math.PI / 3)), three(c), three(0.1 + 0.5 * 0.5 + 0.5 * c ** 10)]) expect(await text(), want).toContain(want);
    await navigate(p.page, '#/phong?theta=85&phi=20&n=10&ka=0.1&kd=0.5&ks=0.5');
    const below = await text();
    expect(below).not.toContain(three(Math.cos((20 * Math.PI) / 180))); // no lobe base: the term is masked
    expect(below).toContain(three(0.1 + 0.5 * Math.cos((85 * Math.PI) / 180)));
  });

  it('a change that moves only the numbers rewrites their text in place, identical to typesetting the line afresh', async () => {
    // the page's own KaTeX chunk (equation.ts imports it by its export name, render)
    const fresh = async (): Promise<{ patched: string; typeset: string; same: boolean; tex: string }> => p.page.evaluate(async () => {
      const url = performance.getEntriesByType('resource').map((e) => e.name).find((n) => /katex-render-[\w-]+\.js$/.test(n))!;
      // a Function, not import(): vitest rewrites import() in this file's source
      const load = new Function('u', 'return import(u)') as (u: string) => Promise<{ render: (tex: string, el: HTMLElement, o: object) => void }>;
      const { render } = await load(url);
      const line = document.querySelector<HTMLElement>('[data-equation="numbers"]')!;
      const tex = line.querySelector('annotation')!.textContent!;
      const div = document.createElement('div');
      render(tex, div, { output: 'htmlAndMathml', throwOnError: false, displayMode: true, trust: true, strict: 'ignore' });
      const katex = line.querySelector('.katex') as HTMLElement & { __seen?: boolean };
      const same = katex.__seen === true;
      katex.__seen = true;
      return { patched: line.innerHTML, typeset: div.innerHTML, same, tex };
    });
    const routes = ['n=10&theta=60&phi=10', 'n=20&theta=60&phi=10', 'n=1000&theta=30&phi=5&ka=0.25', 'n=3.5&theta=12.5&phi=-40&kd=0.125', 'n=10&theta=60&phi=10&normalized=1', 'n=400&theta=45&phi=2&normalized=1', 'n=10&theta=60&phi=10&model=blinn', 'n=77&theta=20&phi=30&model=blinn'];
    const seen: boolean[] = [];
    for (const q of routes) {
      await navigate(p.page, `#/phong?${q}`);
      const r = await fresh();
      expect(r.patched, q).toBe(r.typeset);
      expect(r.tex, q).toContain('htmlData{n=');
      seen.push(r.same);
    }
    // the same shape: the typeset line stays and only its numbers change; normalized adds a
    // factor and blinn another lobe base, each a new shape, typeset once
    expect(seen).toEqual([false, true, true, true, false, true, false, true]);
  });

  it('the grey family of lobes stays as drawn while n moves, and is drawn again for another model or axis', async () => {
    await navigate(p.page, '#/phong?n=10&model=phong');
    const family = '[data-plot="falloff"] [data-layer="family3"]';
    const d = (): Promise<string | null> => p.page.$eval(family, (e) => e.getAttribute('d'));
    const phong = await d();
    await p.page.$eval(family, (e) => {
      const w = window as unknown as { __familyWrites: number };
      w.__familyWrites = 0;
      new MutationObserver((m) => void (w.__familyWrites += m.length)).observe(e, { attributes: true });
    });
    const writes = (): Promise<number> => p.page.evaluate(() => {
      const w = window as unknown as { __familyWrites: number };
      const n = w.__familyWrites;
      w.__familyWrites = 0;
      return n;
    });
    for (const n of [20, 200, 5000]) await navigate(p.page, `#/phong?n=${n}&model=phong`);
    expect(await writes()).toBe(0);
    await navigate(p.page, '#/phong?n=5000&model=blinn');
    expect(await writes()).toBeGreaterThan(0);
    expect(await d()).not.toBe(phong);
    await navigate(p.page, '#/phong?n=5000&model=blinn&logy=1');
    expect(await writes()).toBeGreaterThan(0);
    await navigate(p.page, '#/phong?n=50&model=phong');
    expect(await d()).toBe(phong);
  });

  it('readouts equal the model at extremes of every parameter, with no console errors', async () => {
    const routes = [
      'n=0', 'n=1e6', 'n=1e6&precision=mediump', 'n=1e6&model=blinn', 'n=1e6&model=blinn&precision=mediump', 'n=1e6&lobe=pow', 'n=1e6&normalized=1',
      'n=1e6&normalized=1&precision=mediump&model=blinn', 'n=0&model=blinn&phi=90&theta=45', 'phi=-90&theta=0', 'phi=90&theta=90&model=blinn',
      'ka=0&kd=0&ks=0', 'ka=1&kd=1&ks=1&normalized=1&n=0', 'n=0.1&logy=1&zoom=1', 'n=1e6&logy=1&zoom=1&precision=mediump', 'theta=0&phi=0&n=1e6&lobe=robust', 'gamma=1&n=50',
    ];
    for (const q of routes) {
      await navigate(p.page, `#/phong?${q}`);
      const want = readouts(state(q));
      for (const k of ['phong', 'blinn', 'halfmax', 'specular'] as const) {
        const v = await readout(p.page, k);
        expect(Number.isFinite(v), `${q} ${k}`).toBe(true);
        expect(v, `${q} ${k}`).toBe(want[k]);
      }
      const f = await readView(p.page, 'sphere');
      expect(f.width).toBeGreaterThan(0);
      const d = await p.page.$eval('[data-plot="falloff"] [data-layer="current"]', (e) => e.getAttribute('d') ?? '');
      expect(d, q).not.toContain('NaN');
      expect(d.length, q).toBeGreaterThan(10);
    }
  });

  it('draws the n = 10⁶ needle in the falloff plot, with the exact peak', async () => {
    await navigate(p.page, '#/phong?n=1e6&zoom=1');
    const d = await p.page.$eval('[data-plot="falloff"] [data-layer="current"]', (e) => e.getAttribute('d') ?? '');
    const ys = [...d.matchAll(/[ML][-\d.]+,([-\d.]+)/g)].map((m) => Number(m[1]));
    // the top of the curve reaches y = 1 (the plot's scale puts 1.05 at the top edge 12 px)
    expect(Math.min(...ys)).toBeLessThan(30);
  });

  it('the viewer handle moves φ from the keyboard, and the address follows', async () => {
    await navigate(p.page, '#/phong?phi=10&n=20');
    await p.page.$eval('[data-plot="reflection"] .handle', (e) => (e as SVGElement).focus());
    await p.page.keyboard.press('ArrowRight');
    await p.page.waitForFunction(() => document.querySelector('[data-readout="phong"]')?.getAttribute('data-value') !== null && location.hash.includes('phi=12'), { polling: 'raf' });
    await waitReady(p.page);
    expect(await readout(p.page, 'phong')).toBe(readouts(state('phi=12&n=20')).phong);
  });

  it('the matching button switches to Blinn-Phong with the exponent of the same half width', async () => {
    await navigate(p.page, '#/phong?n=25');
    const m = readouts(state('n=25')).blinnmatch;
    await p.page.click('button.match');
    await p.page.waitForFunction(() => location.hash.includes('model=blinn'), { polling: 100 });
    await waitReady(p.page);
    const n = Number(new URL((await p.page.url()).replace('#/phong?', '?')).searchParams.get('n'));
    expect(n).toBe(Number(m.toPrecision(3)));
    // n′ is rounded to 3 digits for the address: the half width moves by under 0.5 %
    expect(Math.abs((await readout(p.page, 'halfmax')) / readouts(state('n=25')).halfmax - 1)).toBeLessThan(0.005);
  });

  it('compiles a program per model and lobe form, never per slider value; draws nothing while idle', async () => {
    type Stats = { draws: number; compiles: number; live: Record<string, number> };
    const fresh = await openPage('#/phong?n=10&model=phong'); // a fresh program cache
    const page = fresh.page;
    const stats = (): Promise<Stats> => page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { __shadingLab: { stats: unknown } }).__shadingLab.stats)) as Stats);
    await navigate(page, '#/phong?n=10&model=phong');
    const a = await stats();
    for (const q of ['n=20', 'n=300&ks=0.2', 'n=4000&phi=3', 'n=40&theta=10&ka=0.3']) await navigate(page, `#/phong?${q}`);
    const b = await stats();
    expect(b.compiles - a.compiles, 'n, φ, θ, k within one lobe form').toBe(0);
    expect(b.draws).toBeGreaterThan(a.draws);
    await navigate(page, '#/phong?n=5000');
    const c = await stats();
    expect(c.compiles - b.compiles, 'n crosses into the robust lobe: new defines').toBe(2);
    await navigate(page, '#/phong?n=5000&model=blinn');
    const d = await stats();
    expect(d.compiles - c.compiles, 'another model: new defines').toBe(2);
    await new Promise((r) => setTimeout(r, 400));
    expect((await stats()).draws, 'nothing drawn while nothing changes').toBe(d.draws);
    await navigate(page, '#/');
    const e = await stats();
    for (const [k, v] of Object.entries(e.live)) expect(v, `live ${k} after leaving the panel`).toBe(0);
    await fresh.close();
  });

  it('says next to the n control when the view cannot show the lobe honestly', async () => {
    const notes = (): Promise<string[]> => p.page.$$eval('.control[data-param="n"] .honesty-note', (els) => els.map((e) => (e as HTMLElement).dataset.honesty ?? ''));
    await navigate(p.page, '#/phong?n=10');
    expect(await notes()).toEqual([]);
    await navigate(p.page, '#/phong?n=1e6');
    expect(await notes()).toContain('subpixel');
    await navigate(p.page, '#/phong?n=1e6&magnify=1000');
    expect(await notes()).not.toContain('subpixel');
    await navigate(p.page, '#/phong?n=1000&precision=mediump&lobe=pow');
    expect(await notes()).toContain('precision');
    await navigate(p.page, '#/phong?n=10&ks=0.001');
    expect(await notes()).toContain('below-8bit');
  });

});

describe('#/phong with bad addresses', () => {
  for (const [route, param] of [
    ['#/phong?n=-1', 'n'],
    ['#/phong?n=abc', 'n'],
    ['#/phong?model=cook', 'model'],
    ['#/phong?precision=lowp', 'precision'],
    ['#/phong?phi=400', 'phi'],
  ] as const) {
    it(`${route} gives a notice naming ${param} and a working panel`, async () => {
      const p = await openPage(route);
      const ns = await notices(p.page);
      expect(ns.some((n) => n.includes(param)), ns.join(' | ')).toBe(true);
      expect(Number.isFinite(await readout(p.page, 'phong'))).toBe(true);
      await p.close();
    });
  }
});
