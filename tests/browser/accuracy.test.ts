import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { encodeColour, toByte } from '../../src/model/encode.ts';
import { cross, dot, normalize, sub, type Vec3 } from '../../src/model/vec.ts';
import { KD, KS, lightDirView, meshData, meshSpec, pixelToView, referenceShade } from '../../src/panels/accuracy/model.ts';
import { navigate, notices, openPage, readout, readView, recordingPage, url, waitReady, type OpenPage } from './harness.ts';

/** The panel's inspection hook (src/panels/accuracy/hook.ts), loaded on its first call. */
type Hook = { __accuracy(): Promise<{ read(size: number, what: 'reference' | { method: string; mesh: string }): number[] | null; time(gpu: boolean): Promise<{ source: string; samples: number[] } | null> }> };

async function readFloat(p: OpenPage, size: number, what: 'reference' | { method: string; mesh: string }): Promise<Float32Array> {
  const a = await p.page.evaluate(async (s, w) => (await (window as unknown as Hook).__accuracy()).read(s, w), size, what);
  if (!a) throw new Error('no float readback');
  return Float32Array.from(a);
}

const SIZE = 48; // small renders: the sweep is 39 points, each measured and timed

/** Wait until every point of the sweep is measured (data-ready comes after the selected one). */
async function swept(p: OpenPage): Promise<void> {
  await p.page.waitForFunction(() => !!document.querySelector('[data-panel="accuracy"][data-ready][data-sweep="done"]'), { polling: 'mutation', timeout: 120_000 });
}

/**
 * A point's readouts, computed here from two read-back pictures (the point's and the exact
 * sphere's, RGBA, rows bottom to top), independently of the panel: the interior's RMSE, largest
 * and 99th-percentile error (nearest rank, by sorting), the silhouette's area, and the largest
 * error in the highlight, whose mask comes from the lecture's vectors (r = 2n(n·l) − l, or
 * h = (l + v)/|l + v|) and Math.pow at each pixel centre (0 without the state `s`).
 */
function expectedReadouts(img: Float32Array, ref: Float32Array, size: number, s?: { model: string; n: number; light: number }): { rmse: number; maxerr: number; p99: number; silhouette: number; highlight: number } {
  const spec = new Float64Array(size * size);
  let peak = 0;
  if (s) {
    const l = lightDirView(s.light), v: Vec3 = [0, 0, 1];
    for (let j = 0; j < size; j++) {
      for (let i = 0; i < size; i++) {
        const [x, y] = pixelToView(i, j, size, size);
        if (x * x + y * y > 1 || s.model === 'lambert') continue;
        const nrm: Vec3 = [x, y, Math.sqrt(1 - x * x - y * y)];
        const nl = dot(nrm, l);
        if (nl <= 0) continue;
        const c = s.model === 'phong' ? dot(sub([2 * nl * nrm[0], 2 * nl * nrm[1], 2 * nl * nrm[2]], l), v) : dot(nrm, normalize([l[0], l[1], l[2] + 1]));
        const k = j * size + i;
        spec[k] = KS * Math.pow(Math.max(0, c), s.n);
        peak = Math.max(peak, spec[k]!);
      }
    }
  }
  const errs: number[] = [];
  let sil = 0, highlight = 0;
  for (let k = 0; k < size * size; k++) {
    const a = img[4 * k + 3]! > 0.5, b = ref[4 * k + 3]! > 0.5;
    if (a !== b) sil++;
    if (!(a && b)) continue;
    let e = 0;
    for (let c = 0; c < 3; c++) e = Math.max(e, Math.abs(img[4 * k + c]! - ref[4 * k + c]!));
    errs.push(e);
    if (peak > 0 && spec[k]! > 0.01 * peak) highlight = Math.max(highlight, e);
  }
  const sorted = [...errs].sort((a, b) => a - b);
  return { rmse: Math.sqrt(errs.reduce((t, e) => t + e * e, 0) / errs.length), maxerr: sorted[sorted.length - 1]!, p99: sorted[Math.ceil(0.99 * sorted.length) - 1]!, silhouette: sil, highlight };
}

/** Every readPixels call from now on, as [width, height, format, type], in window.__reads. */
function spyReadPixels(): void {
  const w = window as unknown as { __reads: number[][] };
  w.__reads = [];
  const proto = WebGL2RenderingContext.prototype as unknown as { readPixels(...a: unknown[]): void };
  const read = proto.readPixels;
  proto.readPixels = function (this: unknown, ...a: unknown[]) {
    w.__reads.push([a[2], a[3], a[4], a[5]] as number[]);
    return read.apply(this, a);
  };
}

describe('#/accuracy', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage(`#/accuracy?size=${SIZE}&model=phong&n=32&light=30`);
  });
  afterAll(async () => {
    await p.close();
  });

  it('renders the exact sphere as the double-precision model says, at every pixel centre', async () => {
    for (const [model, n, theta] of [['phong', 32, 30], ['blinn', 100, -50], ['lambert', 1, 70]] as const) {
      await navigate(p.page, `#/accuracy?size=${SIZE}&model=${model}&n=${n}&light=${theta}`);
      const ref = await readFloat(p, SIZE, 'reference');
      let checked = 0, maxDiff = 0;
      for (let j = 0; j < SIZE; j++) {
        for (let i = 0; i < SIZE; i++) {
          const [x, y] = pixelToView(i, j, SIZE, SIZE);
          const r = referenceShade(x, y, { model, n, l: lightDirView(theta) });
          const k = 4 * (j * SIZE + i);
          const rim = Math.abs(x * x + y * y - 1) < 1e-4;
          if (rim) continue;
          expect(ref[k + 3], `coverage of (${i}, ${j})`).toBe(r ? 1 : 0);
          if (!r) continue;
          for (let c = 0; c < 3; c++) maxDiff = Math.max(maxDiff, Math.abs(ref[k + c]! - r.value));
          checked++;
        }
      }
      expect(checked, model).toBeGreaterThan(1000);
      expect(maxDiff, model).toBeLessThan(2e-4); // highp float against double: far below 1/255
    }
  });

  it('shows readouts of the selected point, consistent with its table row and plot point', async () => {
    await navigate(p.page, `#/accuracy?size=${SIZE}&method=phong&mesh=uv64`);
    await swept(p);
    const rmse = await readout(p.page, 'rmse'), maxerr = await readout(p.page, 'maxerr'), ms = await readout(p.page, 'ms');
    const p99 = await readout(p.page, 'p99');
    expect(rmse).toBeGreaterThan(0);
    expect(rmse).toBeLessThanOrEqual(p99);
    expect(p99).toBeLessThanOrEqual(maxerr);
    expect(ms).toBeGreaterThanOrEqual(0);
    expect(await readout(p.page, 'triangles')).toBe(3968);
    expect(await p.page.$$eval('table[data-table="points"] tr[data-method]', (r) => r.length)).toBe(39);
    expect(await p.page.$$eval('[data-plot="error-time"] [data-point]', (r) => r.length)).toBe(39);
    expect(await p.page.$$eval('[data-plot="error-time"] [data-pareto="1"]', (r) => r.length)).toBeGreaterThan(0);
    expect(await p.page.$eval('tr.selected', (r) => `${r.getAttribute('data-method')}:${r.getAttribute('data-mesh')}`)).toBe('phong:uv64');
  });

  /** RMSE, max and silhouette of a point, from fresh float readbacks of it and of the reference */
  async function errorsOf(method: string, mesh: string): Promise<{ rmse: number; max: number; silhouette: number }> {
    const e = expectedReadouts(await readFloat(p, SIZE, { method, mesh }), await readFloat(p, SIZE, 'reference'), SIZE);
    return { rmse: e.rmse, max: e.maxerr, silhouette: e.silhouette };
  }

  it('computes the readouts from the float readbacks (RMSE and max over the interior)', async () => {
    const e = await errorsOf('gouraud', 'uv16');
    await navigate(p.page, `#/accuracy?size=${SIZE}&method=gouraud&mesh=uv16`);
    expect(await readout(p.page, 'rmse')).toBeCloseTo(e.rmse, 6);
    expect(await readout(p.page, 'maxerr')).toBeCloseTo(e.max, 6);
    expect(await readout(p.page, 'silhouette')).toBe(e.silhouette);
    expect(e.silhouette).toBeGreaterThan(0); // 16 segments: the polygonal silhouette shows
  });

  it('measures each state against its own reference: n or the light changed, the errors are new', async () => {
    // the panel keeps the last reference for the points of a sweep: a change must not reuse it
    const seen: number[] = [];
    for (const q of ['n=32&light=30', 'n=4&light=30', 'n=4&light=-40', 'n=32&light=30']) {
      await navigate(p.page, `#/accuracy?size=${SIZE}&model=phong&${q}&method=gouraud&mesh=uv16`);
      const e = await errorsOf('gouraud', 'uv16');
      expect(await readout(p.page, 'rmse'), q).toBeCloseTo(e.rmse, 6);
      expect(await readout(p.page, 'maxerr'), q).toBeCloseTo(e.max, 6);
      seen.push(e.rmse);
    }
    expect(new Set(seen.slice(0, 3).map((x) => x.toFixed(6))).size).toBe(3); // three different pictures
  });

  it('orders the methods as the lecture says: flat worst, Phong best, and finer meshes help', async () => {
    const rmseOf = async (method: string, mesh: string): Promise<number> => {
      await navigate(p.page, `#/accuracy?size=${SIZE}&method=${method}&mesh=${mesh}`);
      return readout(p.page, 'rmse');
    };
    const flat = await rmseOf('flat', 'uv32'), gouraud = await rmseOf('gouraud', 'uv32'), phong = await rmseOf('phong', 'uv32');
    expect(flat).toBeGreaterThan(gouraud);
    expect(gouraud).toBeGreaterThan(phong);
    expect(await rmseOf('phong', 'uv8')).toBeGreaterThan(await rmseOf('phong', 'uv128'));
    expect(await rmseOf('flat', 'ico1')).toBeGreaterThan(await rmseOf('flat', 'ico5'));
  });

  it('draws the selected Phong-shaded sphere within 1/255 of the model away from the rim', async () => {
    await navigate(p.page, `#/accuracy?size=${SIZE}&method=phong&mesh=ico6`);
    const f = await readView(p.page, 'shaded');
    let count = 0, maxErr = 0;
    for (let gy = 1; gy < 20; gy++) {
      for (let gx = 1; gx < 20; gx++) {
        const x = Math.floor((f.width * gx) / 20), y = Math.floor((f.height * gy) / 20);
        const [vx, vy] = pixelToView(x, f.height - 1 - y, f.width, f.height);
        if (vx * vx + vy * vy > 0.8 * 0.8) continue;
        const r = referenceShade(vx, vy, { model: 'phong', n: 32, l: lightDirView(30) })!;
        count++;
        for (let c = 0; c < 3; c++) maxErr = Math.max(maxErr, Math.abs(f.data[(y * f.width + x) * 4 + c]! - toByte(r.value)));
      }
    }
    expect(count).toBeGreaterThanOrEqual(100);
    expect(maxErr).toBeLessThanOrEqual(1);
  });

  it('lights flat shading once per facet with the facet’s own normal (slide 84), not a vertex normal', async () => {
    // ico1: 80 big facets. Each pixel's facet is found by casting its view ray (orthographic,
    // along −z) against the mesh built here, independently of the panel's drawing code
    await navigate(p.page, `#/accuracy?size=${SIZE}&model=lambert&method=flat&mesh=ico1`);
    const f = await readView(p.page, 'shaded');
    const m = meshData(meshSpec('ico1'));
    const l = lightDirView(30);
    const P = (i: number): Vec3 => [m.positions[3 * i]!, m.positions[3 * i + 1]!, m.positions[3 * i + 2]!];
    let count = 0, maxErr = 0;
    for (let gy = 1; gy < 24; gy++) {
      for (let gx = 1; gx < 24; gx++) {
        const x = Math.floor((f.width * gx) / 24), y = Math.floor((f.height * gy) / 24);
        const [vx, vy] = pixelToView(x, f.height - 1 - y, f.width, f.height);
        let best: { z: number; n: Vec3; inner: number } | null = null;
        for (let t = 0; t < m.indices.length; t += 3) {
          const a = P(m.indices[t]!), b = P(m.indices[t + 1]!), c = P(m.indices[t + 2]!);
          const n = normalize(cross(sub(b, a), sub(c, a)));
          if (n[2] <= 0) continue; // facing away
          // barycentrics of (vx, vy) in the triangle's xy projection
          const d = (b[1] - c[1]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[1] - c[1]);
          const w0 = ((b[1] - c[1]) * (vx - c[0]) + (c[0] - b[0]) * (vy - c[1])) / d;
          const w1 = ((c[1] - a[1]) * (vx - c[0]) + (a[0] - c[0]) * (vy - c[1])) / d;
          const w2 = 1 - w0 - w1;
          if (Math.min(w0, w1, w2) < 0) continue;
          const z = w0 * a[2] + w1 * b[2] + w2 * c[2];
          if (!best || z > best.z) best = { z, n, inner: Math.min(w0, w1, w2) };
        }
        // well inside one facet: no rasterisation tie at an edge
        if (!best || best.inner < 0.08) continue;
        const expected = toByte(encodeColour([KD * Math.max(0, dot(best.n, l)), 0, 0], { gamma: false })[0]);
        count++;
        for (let ch = 0; ch < 3; ch++) maxErr = Math.max(maxErr, Math.abs(f.data[(y * f.width + x) * 4 + ch]! - expected));
      }
    }
    expect(count).toBeGreaterThanOrEqual(100);
    expect(maxErr).toBeLessThanOrEqual(1);
  });

  it('selects a point by clicking it in the plot, and the address follows', async () => {
    await navigate(p.page, `#/accuracy?size=${SIZE}&method=phong&mesh=uv64`);
    await swept(p);
    await p.page.click('[data-plot="error-time"] [data-point="flat:ico2"] circle');
    await p.page.waitForFunction(() => location.hash.includes('method=flat') && location.hash.includes('mesh=ico2') && !!document.querySelector('[data-panel][data-ready]'), { polling: 'raf' });
    expect(await readout(p.page, 'triangles')).toBe(320);
    expect(await p.page.$eval('tr.selected', (r) => r.getAttribute('data-mesh'))).toBe('ico2');
  });

  it('times with the GPU timer where the browser has one, and otherwise on the CPU, saying which', async () => {
    const hasTimer = await p.page.evaluate(() => !!document.createElement('canvas').getContext('webgl2')?.getExtension('EXT_disjoint_timer_query_webgl2'));
    const gpu = await p.page.evaluate(async () => (await (window as unknown as Hook).__accuracy()).time(true));
    const cpu = await p.page.evaluate(async () => (await (window as unknown as Hook).__accuracy()).time(false));
    expect(gpu!.source).toBe(hasTimer ? 'gpu-timer' : 'cpu-readpixels');
    expect(cpu!.source).toBe('cpu-readpixels');
    expect(cpu!.samples.length).toBe(5);
    for (const t of [...gpu!.samples, ...cpu!.samples]) expect(t).toBeGreaterThanOrEqual(0);
    const status = await p.page.$eval('[data-status]', (e) => e.textContent ?? '');
    expect(status).toContain(hasTimer ? 'GPU time' : 'CPU time around a batch of draws ended by a 1-pixel readPixels');
    expect(status).toContain('32-bit float readback');
  });

  it('says who wins where, from the Pareto front', async () => {
    await swept(p);
    const lesson = await p.page.$eval('[data-lesson]', (e) => e.textContent ?? '');
    expect(lesson).toMatch(/^Who wins where, on this renderer \(least error for the time\): (flat|gouraud|phong) /);
    expect(lesson).toContain('Gouraud shading and');
  });

  it('keeps q1 ≤ median ≤ q3 for the selected point, and says whether its spread is narrow', async () => {
    await navigate(p.page, `#/accuracy?size=${SIZE}&method=gouraud&mesh=uv32`);
    const [lo, med, hi, n] = [await readout(p.page, 'ms-q1'), await readout(p.page, 'ms'), await readout(p.page, 'ms-q3'), await readout(p.page, 'samples')];
    expect(lo).toBeLessThanOrEqual(med);
    expect(med).toBeLessThanOrEqual(hi);
    expect(n).toBeGreaterThanOrEqual(1);
    expect(n).toBeLessThanOrEqual(20); // at most ROUNDS × REPEATS
    const el = await p.page.$eval('[data-readout="spread"]', (e) => ({ hidden: (e as HTMLElement).hidden, value: e.getAttribute('data-value'), narrow: e.getAttribute('data-narrow'), text: e.textContent ?? '' }));
    if (el.hidden) {
      expect(med).toBe(0); // IQR / median has no value only at a median of 0
      return;
    }
    const rel = Number(el.value);
    expect(rel).toBeCloseTo((hi - lo) / med, 12);
    expect(el.narrow).toBe(rel <= 0.15 ? '1' : '0');
    if (el.narrow === '0') {
      expect(n).toBeGreaterThanOrEqual(16); // the cap was reached: 4 rounds
      expect(el.text).toContain('not narrow');
    }
  });

  it('draws every point’s interquartile bar on the time axis from q1 to q3, dashed where not narrow', async () => {
    await swept(p);
    const bars = await p.page.$$eval('[data-plot="error-time"] [data-iqr]', (gs) =>
      gs.map((g) => {
        const id = g.getAttribute('data-iqr')!;
        const bar = g.querySelector('line[data-part="bar"]')!;
        const dot = document.querySelector(`[data-plot="error-time"] [data-point="${id}"] circle`)!;
        const num = (e: Element, a: string): number => Number(e.getAttribute(a));
        return { id, q1: num(g, 'data-q1'), q3: num(g, 'data-q3'), spread: g.getAttribute('data-spread'), pointSpread: dot.parentElement!.getAttribute('data-spread'), x1: num(bar, 'x1'), x2: num(bar, 'x2'), y1: num(bar, 'y1'), y2: num(bar, 'y2'), dash: bar.getAttribute('stroke-dasharray'), caps: g.querySelectorAll('line[data-part="cap"]').length, cx: num(dot, 'cx'), cy: num(dot, 'cy') };
      }),
    );
    expect(bars.length).toBe(39);
    // the x axis is logarithmic: x = a + b·log10(t); two bars' ends give a and b, every other end must fit
    const t = (v: number): number => Math.log10(Math.max(v, 1e-3));
    const ends = bars.flatMap((b) => [[t(b.q1), b.x1], [t(b.q3), b.x2]] as const);
    const [[u0, x0], [u1, x1]] = [ends.reduce((m, e) => (e[0] < m[0] ? e : m)), ends.reduce((m, e) => (e[0] > m[0] ? e : m))];
    expect(u1).toBeGreaterThan(u0);
    const slope = (x1 - x0) / (u1 - u0);
    expect(slope).toBeGreaterThan(0); // time grows to the right: the bars are horizontal, on x
    for (const b of bars) {
      expect(b.q1, b.id).toBeLessThanOrEqual(b.q3);
      expect(b.x1, `${b.id} q1 end`).toBeCloseTo(x0 + slope * (t(b.q1) - u0), 1);
      expect(b.x2, `${b.id} q3 end`).toBeCloseTo(x0 + slope * (t(b.q3) - u0), 1);
      expect(b.x1, b.id).toBeLessThanOrEqual(b.cx + 0.01); // the median's point lies on its bar
      expect(b.cx, b.id).toBeLessThanOrEqual(b.x2 + 0.01);
      expect(b.y1).toBe(b.y2);
      expect(b.y1).toBeCloseTo(b.cy, 1);
      expect(b.caps).toBe(2);
      expect(b.pointSpread).toBe(b.spread);
      expect(b.dash, b.id).toBe(b.spread === 'wide' ? '4 2' : null);
    }
  });

  it('ranks Gouraud against Phong only where their bars do not overlap, and names the renderer', async () => {
    await swept(p);
    const lesson = await p.page.$eval('[data-lesson]', (e) => e.textContent ?? '');
    const bars = new Map(await p.page.$$eval('[data-plot="error-time"] [data-iqr]', (gs) => gs.map((g) => [g.getAttribute('data-iqr')!, [Number(g.getAttribute('data-q1')), Number(g.getAttribute('data-q3'))]] as [string, [number, number]])));
    const want: Record<string, string[]> = { 'Gouraud faster': [], 'Phong faster': [], 'indistinguishable at this precision': [] };
    for (const mesh of ['uv8', 'uv16', 'uv32', 'uv64', 'uv128', 'uv256', 'ico0', 'ico1', 'ico2', 'ico3', 'ico4', 'ico5', 'ico6']) {
      const [g1, g3] = bars.get(`gouraud:${mesh}`)!, [p1, p3] = bars.get(`phong:${mesh}`)!;
      want[g3 < p1 ? 'Gouraud faster' : p3 < g1 ? 'Phong faster' : 'indistinguishable at this precision']!.push(mesh);
    }
    const said = /mesh by mesh \(faster only where the interquartile ranges of the draw times do not overlap\): (.*?)\./.exec(lesson);
    expect(said, lesson).not.toBeNull();
    const got: Record<string, string> = {};
    for (const part of said![1]!.split('; ')) {
      const m = /^(Gouraud faster|Phong faster|indistinguishable at this precision) at (.*)$/.exec(part)!;
      got[m[1]!] = m[2]!;
    }
    for (const [k, list] of Object.entries(want)) {
      const text = list.length === 13 ? 'all 13 meshes' : list.length > 4 ? `${list.length} meshes` : list.join(', ');
      expect(got[k], k).toBe(list.length ? text : undefined);
    }
    // UNMASKED_RENDERER_WEBGL where the browser gives it, else RENDERER
    const renderer = await p.page.evaluate(() => {
      const gl = document.createElement('canvas').getContext('webgl2')!;
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      return String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
    });
    const note = await p.page.$eval('[data-renderer]', (e) => e.textContent ?? '');
    expect(note.startsWith(`Renderer: ${renderer}.`), note).toBe(true);
    expect(renderer).toMatch(/SwiftShader/);
    expect(note).toContain('This is a software rasteriser');
    expect(note).toContain('Gouraud and Phong shading can come out in either order here');
  });

  it('never blocks on its sweep: the selected point is ready first, the other points follow, and a change cancels them', async () => {
    // record what the sweep was doing at the moment data-ready came back
    const watch = (): Promise<void> =>
      p.page.evaluate(() => {
        const w = window as unknown as { __sweepAtReady?: string };
        delete w.__sweepAtReady;
        const root = document.querySelector('[data-panel="accuracy"]')!;
        const mo = new MutationObserver(() => {
          if (root.hasAttribute('data-ready') && w.__sweepAtReady === undefined) {
            w.__sweepAtReady = `${root.getAttribute('data-sweep')}:${document.querySelectorAll('[data-plot="error-time"] [data-point]').length}`;
            mo.disconnect();
          }
        });
        mo.observe(root, { attributes: true });
      });
    await navigate(p.page, `#/accuracy?size=256&n=77&method=gouraud&mesh=uv32`);
    await watch();
    await p.page.evaluate(() => {
      location.hash = '#/accuracy?size=256&n=78&method=gouraud&mesh=uv32';
    });
    await p.page.waitForFunction(() => (window as unknown as { __sweepAtReady?: string }).__sweepAtReady !== undefined, { polling: 100, timeout: 120_000 });
    const [state, points] = (await p.page.evaluate(() => (window as unknown as { __sweepAtReady: string }).__sweepAtReady)).split(':');
    expect(state).toBe('running');
    expect(Number(points)).toBeLessThan(39);
    expect(await readout(p.page, 'triangles')).toBe(960); // the selected point's readouts are there at once
    // the rest arrive without another change
    await swept(p);
    expect(await p.page.$$eval('[data-plot="error-time"] [data-point]', (r) => r.length)).toBe(39);
    // back to a finished state: immediate, from the cache
    await navigate(p.page, `#/accuracy?size=256&n=77&method=gouraud&mesh=uv32`);
    await navigate(p.page, `#/accuracy?size=256&n=78&method=phong&mesh=ico1`);
    expect(await p.page.$eval('[data-panel="accuracy"]', (e) => e.getAttribute('data-sweep'))).toBe('done');
  });

  it('measures a point on the GPU: one R32F readback, the numbers of two float pictures compared here', async () => {
    for (const [q, st] of [
      // states no other test opens: their errors are measured here, not taken from a finished sweep
      ['model=phong&n=37&light=30&method=gouraud&mesh=uv16', { model: 'phong', n: 37, light: 30 }],
      ['model=blinn&n=200&light=-61&method=flat&mesh=ico2', { model: 'blinn', n: 200, light: -61 }],
      ['model=lambert&n=1&light=73&method=phong&mesh=uv8', { model: 'lambert', n: 1, light: 73 }],
    ] as const) {
      await p.page.evaluate(spyReadPixels);
      await navigate(p.page, `#/accuracy?size=${SIZE}&${q}`);
      const reads = await p.page.evaluate(() => {
        const w = window as unknown as { __reads: number[][] };
        const r = w.__reads;
        w.__reads = [];
        return r;
      });
      const GL_RED = 0x1903, GL_RGBA = 0x1908, GL_FLOAT = 0x1406;
      const whole = reads.filter(([w, h]) => w === SIZE && h === SIZE);
      // the selected point's errors: a picture-sized read of one float a pixel (a point of the old state
      // may finish behind it: at least one), and no RGBA picture read back
      expect(whole.filter(([, , f, t]) => f === GL_RED && t === GL_FLOAT).length, q).toBeGreaterThanOrEqual(1);
      expect(whole.filter(([, , f]) => f === GL_RGBA).length, q).toBe(0);
      const e = expectedReadouts(await readFloat(p, SIZE, { method: q.match(/method=(\w+)/)![1]!, mesh: q.match(/mesh=(\w+)/)![1]! }), await readFloat(p, SIZE, 'reference'), SIZE, st);
      for (const [name, want] of [['rmse', e.rmse], ['maxerr', e.maxerr], ['p99', e.p99], ['highlight', e.highlight]] as const) expect(await readout(p.page, name), `${q}: ${name}`).toBeCloseTo(want, 6);
      expect(await readout(p.page, 'silhouette'), q).toBe(e.silhouette);
      if (st.model !== 'lambert') expect(e.highlight, q).toBeGreaterThan(0);
    }
  });

  it('paints the error image in false colour from the errors of the two pictures, in screen orientation', async () => {
    // the ramp's stops as the panel's caption describes it: black, blue, magenta, orange, yellow,
    // from 0 to the 99th percentile (or the largest error where that is 0); grey outside the interior
    const STOPS = [[0, 0, 0], [30, 40, 160], [170, 40, 150], [240, 120, 30], [255, 240, 80]];
    const ramp = (t: number): number[] => {
      const x = Math.max(0, Math.min(1, t)) * 4, i = Math.min(3, Math.floor(x)), f = x - i;
      return [0, 1, 2].map((c) => STOPS[i]![c]! + (STOPS[i + 1]![c]! - STOPS[i]![c]!) * f);
    };
    // the same size twice (the picture's buffer is reused), then another size
    for (const [size, q] of [[SIZE, 'n=41&method=gouraud&mesh=uv16'], [SIZE, 'n=9&method=flat&mesh=ico2'], [40, 'n=9&method=flat&mesh=ico2']] as const) {
      await navigate(p.page, `#/accuracy?size=${size}&model=phong&light=30&${q}`);
      const method = q.match(/method=(\w+)/)![1]!, mesh = q.match(/mesh=(\w+)/)![1]!;
      const img = await readFloat(p, size, { method, mesh }), ref = await readFloat(p, size, 'reference');
      const p99 = await readout(p.page, 'p99'), top = p99 > 0 ? p99 : await readout(p.page, 'maxerr');
      const shown = await p.page.$eval('canvas[data-plot="error-image"]', (c) => {
        const e = c as HTMLCanvasElement;
        return { width: e.width, height: e.height, data: Array.from(e.getContext('2d')!.getImageData(0, 0, e.width, e.height).data) };
      });
      expect([shown.width, shown.height], q).toEqual([size, size]);
      let worst = 0, interior = 0;
      for (let y = 0; y < size; y++) {
        for (let x = 0; x < size; x++) {
          const k = (size - 1 - y) * size + x; // GL rows run bottom to top, the canvas's top to bottom
          const inside = img[4 * k + 3]! > 0.5 && ref[4 * k + 3]! > 0.5;
          const e = Math.max(...[0, 1, 2].map((c) => Math.abs(img[4 * k + c]! - ref[4 * k + c]!)));
          const want = inside ? ramp(e / top) : [96, 96, 96];
          if (inside) interior++;
          for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(shown.data[4 * (y * size + x) + c]! - want[c]!));
          expect(shown.data[4 * (y * size + x) + 3], q).toBe(255);
        }
      }
      expect(interior, q).toBeGreaterThan(size * size * 0.5);
      expect(worst, q).toBeLessThanOrEqual(1); // a byte's rounding
    }
  });

  it('has no console errors, and leaves no GL objects behind when closed', async () => {
    await navigate(p.page, '#/');
    const live = await p.page.evaluate(() => (window as unknown as { __shadingLab: { stats: { live: Record<string, number> } } }).__shadingLab.stats.live);
    for (const [k, v] of Object.entries(live)) expect(v, k).toBe(0);
  });
});

describe('#/accuracy with bad addresses', () => {
  it('names the parameter, what was given and what was used, and still works', async () => {
    const p = await openPage('#/accuracy?size=-5&mesh=uv7&metric=median&n=1e999');
    const ns = await notices(p.page);
    for (const param of ['size', 'mesh', 'metric', 'n']) expect(ns.some((n) => n.toLowerCase().includes(param) || n.includes(param === 'n' ? 'Shininess' : param)), param).toBe(true);
    expect(Number.isFinite(await readout(p.page, 'rmse'))).toBe(true);
    await p.close();
  });
});

describe('#/accuracy without EXT_color_buffer_float', () => {
  it('compares two 8-bit pictures on the CPU instead, and says so', async () => {
    const p = await recordingPage();
    // a GPU that cannot render to float targets: no R32F error image, no RGBA32F pictures
    await p.page.evaluateOnNewDocument(() => {
      const proto = WebGL2RenderingContext.prototype as unknown as { getExtension(name: string): unknown };
      const get = proto.getExtension;
      proto.getExtension = function (this: unknown, name: string) {
        return name === 'EXT_color_buffer_float' ? null : get.call(this, name);
      };
    });
    const st = { model: 'phong', n: 32, light: 30 };
    await p.page.goto(url(`#/accuracy?size=${SIZE}&model=phong&n=32&light=30&method=gouraud&mesh=uv16`), { waitUntil: 'load' });
    await waitReady(p.page);
    expect(await p.page.$eval('[data-panel="accuracy"]', (e) => e.textContent)).toContain('Errors from an 8-bit readback');
    const img = await readFloat(p, SIZE, { method: 'gouraud', mesh: 'uv16' });
    // 8 bits: every channel a multiple of 1/255
    expect(img.every((x) => Math.abs(x * 255 - Math.round(x * 255)) < 1e-4)).toBe(true);
    const e = expectedReadouts(img, await readFloat(p, SIZE, 'reference'), SIZE, st);
    for (const [name, want] of [['rmse', e.rmse], ['maxerr', e.maxerr], ['p99', e.p99], ['highlight', e.highlight]] as const) expect(await readout(p.page, name), name).toBeCloseTo(want, 6);
    expect(await readout(p.page, 'silhouette')).toBe(e.silhouette);
    await p.close();
  });
});

describe('#/accuracy without WebGL2', () => {
  it('is ready, says that nothing can be measured, and sweeps nothing', async () => {
    const p = await recordingPage();
    await p.page.evaluateOnNewDocument(() => {
      const orig = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
        if (type === 'webgl2' || type === 'webgl') return null;
        return (orig as (...a: unknown[]) => unknown).call(this, type, ...rest);
      } as typeof orig;
    });
    await p.page.goto(url(`#/accuracy?size=${SIZE}`), { waitUntil: 'load' });
    await waitReady(p.page);
    const root = await p.page.$eval('[data-panel="accuracy"]', (e) => ({ sweep: e.getAttribute('data-sweep'), text: e.textContent ?? '' }));
    expect(root.sweep).toBe('none');
    expect(root.text).toContain('Nothing can be measured without WebGL2.');
    await p.close();
  });
});
