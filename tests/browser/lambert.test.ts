import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { lambertRatio } from '../../src/model/lambert.ts';
import { toByte } from '../../src/model/encode.ts';
import type { Vec3 } from '../../src/model/vec.ts';
import { compareGolden } from './golden.ts';
import { comparePixels, expectedPixel } from './lambert-pixels.ts';
import { address, navigate, notices, openPage, type OpenPage, readout, readView, waitReady } from './harness.ts';

describe('#/lambert', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/lambert');
  });
  afterAll(async () => {
    await p.close();
  });

  it('shows the readouts of the default state (θ = 30°)', async () => {
    expect(await readout(p.page, 'ratio')).toBeCloseTo(Math.cos(Math.PI / 6), 15);
    expect(await readout(p.page, 'diffuse')).toBeCloseTo(0.8 * Math.cos(Math.PI / 6), 15);
  });

  it('matches its golden frame (≤ 1 per channel, 0 pixels beyond)', async () => {
    const f = await readView(p.page, 'sphere');
    const r = await compareGolden(p.page, 'lambert-default', f);
    expect(r.badPixels, r.message).toBe(0);
  });

  it('draws k_d · I · cos θ at the centre pixel and ≥ 100 sphere pixels within 1/255 of the model', async () => {
    for (const [route, theta, kd, intensity, light, surface, clamp] of [
      ['#/lambert', 30, 0.8, 1, [1, 1, 1], [1, 1, 1], true],
      ['#/lambert?theta=60&kd=1&intensity=1', 60, 1, 1, [1, 1, 1], [1, 1, 1], true],
      ['#/lambert?theta=-75&kd=0.5&intensity=1.7&light=1,0.5,0.25&surface=0.2,1,0.6', -75, 0.5, 1.7, [1, 0.5, 0.25], [0.2, 1, 0.6], true],
      ['#/lambert?theta=150&clamp=0&kd=1', 150, 1, 1, [1, 1, 1], [1, 1, 1], false],
    ] as const) {
      await navigate(p.page, route);
      const f = await readView(p.page, 'sphere');
      const cx = f.width / 2, cy = f.height / 2;
      const centre = expectedPixel(f, cx, cy, theta, kd, intensity, light as Vec3, surface as Vec3, clamp)!;
      for (let c = 0; c < 3; c++) expect(Math.abs(f.data[(cy * f.width + cx) * 4 + c]! - toByte(centre[c]!)), `${route} centre channel ${c}`).toBeLessThanOrEqual(1);
      const r = comparePixels(f, (x, y) => expectedPixel(f, x, y, theta, kd, intensity, light as Vec3, surface as Vec3, clamp));
      expect(r.count, route).toBeGreaterThanOrEqual(100);
      expect(r.maxErr, route).toBeLessThanOrEqual(1 / 255);
    }
  });

  it('red light on a green surface is black (slide 79)', async () => {
    await navigate(p.page, '#/lambert?theta=0&light=1,0,0&surface=0,1,0&kd=1');
    const f = await readView(p.page, 'sphere');
    const i = ((f.height / 2) * f.width + f.width / 2) * 4;
    expect([f.data[i], f.data[i + 1], f.data[i + 2]]).toEqual([0, 0, 0]);
  });

  it('shows negative light in false colour, not black, when the clamp is off', async () => {
    await navigate(p.page, '#/lambert?theta=180&clamp=0&kd=1');
    expect(await readout(p.page, 'ratio')).toBe(-1);
    const f = await readView(p.page, 'sphere');
    const i = ((f.height / 2) * f.width + f.width / 2) * 4;
    expect(f.data[i + 2]).toBeGreaterThan(200);
    expect(lambertRatio(180, false)).toBe(-1);
  });

  it('dragging the light in the diagram, or its arrow keys, changes θ', async () => {
    await navigate(p.page, '#/lambert');
    await p.page.$eval('[data-plot="beam"]', (e) => e.scrollIntoView({ block: 'center' })); // the primary figure and key controls come first
    const svgBox = (await (await p.page.$('[data-plot="beam"]'))!.boundingBox())!;
    const handle = (await (await p.page.$('[data-plot="beam"] .handle circle'))!.boundingBox())!;
    await p.page.mouse.move(handle.x + handle.width / 2, handle.y + handle.height / 2);
    await p.page.mouse.down();
    // drag to straight above the beam's foot: θ = 0 (the foot is at x = 190/380, y = 210/300 of the diagram)
    await p.page.mouse.move(svgBox.x + svgBox.width / 2, svgBox.y + svgBox.height * 0.1, { steps: 5 });
    await p.page.mouse.up();
    await waitReady(p.page);
    expect(await readout(p.page, 'ratio')).toBe(1);
    expect(await address(p.page)).toBe('#/lambert?theta=0');
    await p.page.$eval('[data-plot="beam"] .handle', (e) => (e as SVGGElement).focus());
    await p.page.keyboard.press('ArrowRight');
    await waitReady(p.page);
    expect(await readout(p.page, 'ratio')).toBeCloseTo(Math.cos((5 * Math.PI) / 180), 14);
  });

});

describe('#/lambert with bad addresses', () => {
  for (const [route, param] of [
    ['#/lambert?theta=abc', 'theta'],
    ['#/lambert?theta=1e999', 'theta'],
    ['#/lambert?kd=-1', 'kd'],
    ['#/lambert?nosuch=3', 'nosuch'],
  ] as const) {
    it(`${route} gives a notice naming ${param} and a working panel`, async () => {
      const p = await openPage(route);
      const ns = await notices(p.page);
      expect(ns.some((n) => n.includes(param))).toBe(true);
      expect(Number.isFinite(await readout(p.page, 'ratio'))).toBe(true);
      await p.close();
    });
  }
  it('#/nosuchpanel gives a notice and the home page', async () => {
    const p = await openPage('#/nosuchpanel');
    expect((await notices(p.page)).some((n) => n.includes('nosuchpanel'))).toBe(true);
    expect(await p.page.$('a[href="#/lambert"]')).not.toBeNull();
    await p.close();
  });
});
