import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { compareGolden, compareMarkupGolden } from './golden.ts';
import { watchDraws, navigate, openPage, readout, readView, shownPicture, type OpenPage } from './harness.ts';

describe('#/colour', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/colour', { width: 1280, height: 900 });
  });
  afterAll(async () => {
    await p.close();
  });

  it('CMY, HSV and YIQ readouts against the slides’ formulas', async () => {
    for (const [R, G, B] of [[0.2, 0.5, 0.9], [0.9, 0.55, 0.15], [0.33, 0.71, 0.05], [0, 1, 0], [0.4, 0.4, 0.4]]) {
      await navigate(p.page, `#/colour?rgb=${R},${G},${B}`);
      expect(await readout(p.page, 'c')).toBeCloseTo(1 - R!, 14);
      expect(await readout(p.page, 'm')).toBeCloseTo(1 - G!, 14);
      expect(await readout(p.page, 'y')).toBeCloseTo(1 - B!, 14);
      expect(await readout(p.page, 'yiq_y')).toBeCloseTo(0.3 * R! + 0.59 * G! + 0.11 * B!, 14);
      expect(await readout(p.page, 'yiq_i')).toBeCloseTo(0.6 * R! - 0.28 * G! - 0.32 * B!, 14);
      expect(await readout(p.page, 'yiq_q')).toBeCloseTo(0.21 * R! - 0.52 * G! + 0.31 * B!, 14);
      const max = Math.max(R!, G!, B!), min = Math.min(R!, G!, B!);
      expect(await readout(p.page, 'v')).toBeCloseTo(max, 14);
      expect(await readout(p.page, 's')).toBeCloseTo(max > 0 ? (max - min) / max : 0, 14);
      // hue by the atan2 form of the hexcone angle (Hanbury's), not the sextant formula of src/model
      if (max > min) {
        const hue = (Math.atan2(Math.sqrt(3) * (G! - B!), 2 * R! - G! - B!) * 180) / Math.PI;
        const h = await readout(p.page, 'h');
        // atan2's angle is the hexagon's polar angle; it equals the hexcone hue at the sextant borders and
        // within 2.1° inside (the hexagon is not a circle)
        const d = Math.abs(((h - (hue + 360)) % 360 + 540) % 360 - 180);
        expect(d).toBeLessThan(2.2);
      }
    }
  });

  it('the monitor: displayed = a^γ, and the gradient view’s pixels within 1/255 of the formula', async () => {
    for (const g of [1, 2.2, 3]) {
      await navigate(p.page, `#/colour?monitor_gamma=${g}&a=0.37`);
      expect(await readout(p.page, 'displayed')).toBeCloseTo(0.37 ** g, 14);
      expect(await readout(p.page, 'corrected')).toBeCloseTo(0.37 ** (1 / g), 14);
      const f = await readView(p.page, 'gradient');
      let worst = 0;
      for (const [row, shown] of [[Math.floor(f.height / 4), (a: number) => a ** g], [Math.floor((3 * f.height) / 4), (a: number) => a]] as const) {
        for (let x = 0; x < f.width; x++) {
          const a = (x + 0.5) / f.width;
          const want = Math.round(shown(a) * 255);
          worst = Math.max(worst, Math.abs(f.data[(row * f.width + x) * 4]! - want));
        }
      }
      expect(worst).toBeLessThanOrEqual(1);
      // the falloff view: n·l at a pixel centre near each sphere's middle (the shader's geometry:
      // centres at a quarter and three quarters of the width, radius 0.45 · min(width/2, height))
      const s = await readView(p.page, 'falloff');
      const l = [-0.6, 0.5, 0.62].map((k) => k / Math.hypot(-0.6, 0.5, 0.62));
      const radius = 0.45 * Math.min(s.width / 2, s.height);
      for (const [fx, shown] of [[0.25, (c: number) => c ** g], [0.75, (c: number) => c]] as const) {
        const x = Math.floor(fx * s.width) + 5, y = Math.floor(s.height / 2) - 7; // rows top to bottom
        const qx = (x + 0.5 - fx * s.width) / radius, qy = (s.height - y - 0.5 - 0.5 * s.height) / radius;
        const n = [qx, qy, Math.sqrt(1 - qx * qx - qy * qy)];
        const NoL = Math.max(0, n[0]! * l[0]! + n[1]! * l[1]! + n[2]! * l[2]!);
        expect(Math.abs(s.data[(y * s.width + x) * 4]! - Math.round(shown(NoL) * 255))).toBeLessThanOrEqual(1);
      }
    }
    expect(p.errors).toEqual([]);
  });

  it('a metameric pair: different spectra, the same X, Y, Z', async () => {
    for (const q of ['peak=590&width=40', 'peak=450&width=15', 'peak=520&width=100']) {
      await navigate(p.page, `#/colour?${q}`);
      expect(await readout(p.page, 'metamer_dxyz')).toBeLessThan(1e-12);
      expect(await readout(p.page, 'metamer_diff')).toBeGreaterThan(0.1);
      const [x, y, z] = [await readout(p.page, 'cie_x'), await readout(p.page, 'cie_y'), await readout(p.page, 'cie_z')];
      expect(await readout(p.page, 'chroma_x')).toBeCloseTo(x / (x + y + z), 12);
      expect(await readout(p.page, 'chroma_y')).toBeCloseTo(y / (x + y + z), 12);
    }
  });

  it('only γ redraws the monitor views: a colour or an a leaves their pictures on screen', async () => {
    await navigate(p.page, '#/colour?rgb=0.2,0.4,0.6&a=0.5&monitor_gamma=2.2');
    const drawn = await watchDraws(p.page);
    const before = [await shownPicture(p.page, 'gradient'), await shownPicture(p.page, 'falloff')];
    await navigate(p.page, '#/colour?rgb=0.9,0.1,0.3&a=0.25&monitor_gamma=2.2');
    expect(await drawn()).toEqual([]);
    expect([await shownPicture(p.page, 'gradient'), await shownPicture(p.page, 'falloff')]).toEqual(before);
    await navigate(p.page, '#/colour?rgb=0.9,0.1,0.3&a=0.25&monitor_gamma=1.8');
    expect(await drawn()).toEqual(['falloff', 'gradient']);
  });

  it('goldens at the defaults: the gradient and the falloff views, the cube’s markup', async () => {
    await navigate(p.page, '#/colour');
    for (const name of ['gradient', 'falloff']) {
      const r = await compareGolden(p.page, `colour-${name}`, await readView(p.page, name));
      expect(r.badPixels, r.message).toBe(0);
    }
    const m = compareMarkupGolden('colour-cube', await p.page.$eval('svg[data-plot="cube"]', (e) => e.outerHTML));
    expect(m.equal, m.message).toBe(true);
  });
});
