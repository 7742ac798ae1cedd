import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { compareMarkupGolden } from './golden.ts';
import { navigate, notices, openPage, readout, type OpenPage } from './harness.ts';

type P = [number, number];
/** Slide 15, independently of src/model: p − p3 = α (p1 − p3) + β (p2 − p3), by Cramer's rule. */
function closed(p: P, p1: P, p2: P, p3: P): [number, number, number] {
  const ax = p1[0] - p3[0], ay = p1[1] - p3[1], bx = p2[0] - p3[0], by = p2[1] - p3[1], rx = p[0] - p3[0], ry = p[1] - p3[1];
  const det = ax * by - bx * ay;
  const a = (rx * by - bx * ry) / det, b = (ax * ry - rx * ay) / det;
  return [a, b, 1 - a - b];
}

describe('#/raster', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/raster', { width: 1280, height: 900 });
  });
  afterAll(async () => {
    await p.close();
  });

  const cases: Array<{ p: P; v: [P, P, P] }> = [
    { p: [10.5, 8.25], v: [[3.25, 2.5], [21.5, 5.75], [8.75, 14.5]] },
    { p: [19, 12], v: [[3.25, 2.5], [21.5, 5.75], [8.75, 14.5]] },
    { p: [6.3, 9.1], v: [[1.1, 15.2], [7.7, 0.4], [23.3, 11.9]] },
    { p: [2, 2], v: [[20, 3], [4, 13.5], [15.5, 15]] },
  ];

  it('readouts: barycentrics as area ratios, the colour two ways, the pixels counted', async () => {
    for (const c of cases) {
      await navigate(p.page, `#/raster?p=${c.p}&p1=${c.v[0]}&p2=${c.v[1]}&p3=${c.v[2]}`);
      const want = closed(c.p, ...c.v);
      const [a, b, g] = [await readout(p.page, 'alpha'), await readout(p.page, 'beta'), await readout(p.page, 'gamma')];
      expect(Math.abs(a + b + g - 1)).toBeLessThan(1e-12);
      expect(Math.abs(a - want[0]) + Math.abs(b - want[1]) + Math.abs(g - want[2])).toBeLessThan(1e-12);
      expect(Math.abs(a * c.v[0][0] + b * c.v[1][0] + g * c.v[2][0] - c.p[0])).toBeLessThan(1e-12 * 24);
      expect(await readout(p.page, 'inside')).toBe(want.every((w) => w >= 0) ? 1 : 0);
      // default vertex colours red, green, blue: r, g, b are α, β, γ; the scanline gives the same
      expect(await readout(p.page, 'r')).toBeCloseTo(want[0], 12);
      expect(await readout(p.page, 'g')).toBeCloseTo(want[1], 12);
      expect(await readout(p.page, 'b')).toBeCloseTo(want[2], 12);
      for (const ch of ['r', 'g', 'b']) expect(Math.abs((await readout(p.page, `scan_${ch}`)) - (await readout(p.page, ch)))).toBeLessThan(1e-12);
      // pixel centres strictly inside (no vertex here puts a centre on an edge), over the whole grid
      let covered = 0;
      for (let y = 0; y < 16; y++) for (let x = 0; x < 24; x++) if (closed([x + 0.5, y + 0.5], ...c.v).every((w) => w > 0)) covered++;
      expect(await readout(p.page, 'covered')).toBe(covered);
      const xs = c.v.map((q) => q[0]), ys = c.v.map((q) => q[1]);
      const bw = Math.floor(Math.max(...xs) - 0.5) - Math.ceil(Math.min(...xs) - 0.5) + 1, bh = Math.floor(Math.max(...ys) - 0.5) - Math.ceil(Math.min(...ys) - 0.5) + 1;
      expect(await readout(p.page, 'tested')).toBe(bw * bh);
      const filled = await p.page.$$eval('svg[data-plot="pixels"] .cells rect', (els) => els.filter((e) => !['#ffffff', '#eceef1'].includes(e.getAttribute('fill') ?? '')).length);
      expect(filled).toBe(covered);
    }
    expect(p.errors).toEqual([]);
  });

  it('perspective-correct against affine: equal depths agree, different depths swim', async () => {
    await navigate(p.page, '#/raster?w1=2&w2=2&w3=2');
    for (const ch of ['r', 'g', 'b']) expect(await readout(p.page, `persp_${ch}`)).toBeCloseTo(await readout(p.page, `affine_${ch}`), 12);
    await navigate(p.page, '#/raster?w1=1&w2=4&w3=1');
    const [a, b, g] = [await readout(p.page, 'alpha'), await readout(p.page, 'beta'), await readout(p.page, 'gamma')];
    const d = a / 1 + b / 4 + g / 1;
    expect(await readout(p.page, 'persp_g')).toBeCloseTo(b / 4 / d, 12);
    expect(await readout(p.page, 'affine_g')).toBeCloseTo(b, 12);
    expect(await readout(p.page, 'swim')).toBeGreaterThan(0.05);
  });

  it('a degenerate triangle: a notice in words, finite readouts, nothing covered', async () => {
    await navigate(p.page, '#/raster?p1=1,1&p2=5,5&p3=9,9');
    const n = await notices(p.page);
    expect(n.some((m) => /p1.*p2.*p3.*one line/.test(m) && /zero area/.test(m) && /1\/3/.test(m))).toBe(true);
    const values = await p.page.$$eval('[data-readout]', (els) => els.map((e) => Number((e as HTMLElement).dataset.value)));
    expect(values.every(Number.isFinite)).toBe(true);
    expect(await readout(p.page, 'covered')).toBe(0);
    await navigate(p.page, '#/raster');
    expect((await notices(p.page)).some((m) => /one line/.test(m))).toBe(false);
  });

  it('the bounding-box loop plays only when asked, and pauses', async () => {
    await navigate(p.page, '#/raster');
    const button = 'button[data-animation="the bounding-box loop"]';
    expect(await p.page.$eval(button, (e) => e.getAttribute('aria-pressed'))).toBe('false');
    await p.page.click(button);
    expect(await p.page.$eval(button, (e) => e.getAttribute('aria-pressed'))).toBe('true');
    await p.page.click(button);
    expect(await p.page.$eval(button, (e) => e.getAttribute('aria-pressed'))).toBe('false');
    expect(p.errors).toEqual([]);
  });

  it('the pixel diagram at its defaults matches its markup golden', async () => {
    // a page of its own: the loop played and paused above leaves its pixels part-way (by design)
    const q = await openPage('#/raster');
    const r = compareMarkupGolden('raster-default', await q.page.$eval('svg[data-plot="pixels"]', (e) => e.outerHTML));
    await q.close();
    expect(r.equal, r.message).toBe(true);
  });
});
