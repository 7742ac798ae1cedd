import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { compareGolden } from './golden.ts';
import { navigate, openPage, readout, readView, type OpenPage } from './harness.ts';

describe('#/normals', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/normals');
  });
  afterAll(async () => {
    await p.close();
  });

  it('the readouts are the cross product of the edges, in closed form', async () => {
    // p0 = (3,4,5), p1 = (10,5,2), p2 = (4,9,3): u = (7,1,−3), v = (1,5,−2), u × v = (13, 11, 34)
    const len = Math.hypot(13, 11, 34);
    expect(await readout(p.page, 'nx')).toBeCloseTo(13 / len, 12);
    expect(await readout(p.page, 'ny')).toBeCloseTo(11 / len, 12);
    expect(await readout(p.page, 'nz')).toBeCloseTo(34 / len, 12);
    expect(await readout(p.page, 'area')).toBeCloseTo(len / 2, 12);
    expect(await readout(p.page, 'facing')).toBe(1);
  });

  it('winding=cw flips the normal and culls the triangle', async () => {
    await navigate(p.page, '#/normals?winding=cw');
    const len = Math.hypot(13, 11, 34);
    expect(await readout(p.page, 'nz')).toBeCloseTo(-34 / len, 12);
    expect(await readout(p.page, 'facing')).toBe(-1);
    const f = await readView(p.page, 'listing');
    const i = (Math.floor(f.height / 2) * f.width + Math.floor(f.width / 2)) * 4;
    // culled: the centre shows the background (0.08, 0.08, 0.1)
    expect([f.data[i], f.data[i + 1], f.data[i + 2]]).toEqual([20, 20, 26]);
  });

  it('per face, every vertex gets the one normal given; per vertex, each its own', async () => {
    await navigate(p.page, '#/normals?spec=face');
    expect(await p.page.$$eval('[data-vertex]', (els) => els.map((e) => e.getAttribute('data-normal')))).toEqual(['1,1,1', '1,1,1', '1,1,1']);
    await navigate(p.page, '#/normals?spec=vertex');
    expect(await p.page.$$eval('[data-vertex]', (els) => els.map((e) => e.getAttribute('data-normal')))).toEqual(['1,1,1', '1,1,0', '0,1,1']);
    await navigate(p.page, '#/normals?spec=none');
    expect(await p.page.$$eval('[data-vertex]', (els) => els.map((e) => e.getAttribute('data-normal')))).toEqual(['0,0,1', '0,0,1', '0,0,1']);
  });

  it('matches its goldens at the defaults', async () => {
    await navigate(p.page, '#/normals');
    for (const v of ['listing', 'facet', 'averaged']) {
      const r = await compareGolden(p.page, `normals-${v}`, await readView(p.page, v));
      expect(r.badPixels, `${v}: ${r.message}`).toBe(0);
    }
    expect(p.errors).toEqual([]);
  });
});
