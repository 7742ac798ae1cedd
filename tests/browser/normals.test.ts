import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { compareGolden } from './golden.ts';
import { watchDraws, navigate, openPage, readout, readView, shownPicture, type OpenPage } from './harness.ts';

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

  it('a change redraws only the views it changes, and the others keep their picture on screen', async () => {
    await navigate(p.page, '#/normals?crease=180&turn=30');
    const drawn = await watchDraws(p.page);
    const shot = (v: string): Promise<string> => shownPicture(p.page, v);
    const facet = await shot('facet'), listing = await shot('listing');
    await navigate(p.page, '#/normals?crease=40&turn=30');
    expect(await drawn()).toEqual(['averaged']);
    expect(await shot('facet')).toBe(facet);
    expect(await shot('listing')).toBe(listing);
    await navigate(p.page, '#/normals?crease=40&turn=50');
    expect(await drawn()).toEqual(['averaged', 'facet']);
    await navigate(p.page, '#/normals?crease=40&turn=50&p0=3,4.5,5');
    expect(await drawn()).toEqual(['listing']);
    await navigate(p.page, '#/normals?crease=40&turn=50&p0=3,4.5,5&gamma=1');
    expect(await drawn()).toEqual(['averaged', 'facet', 'listing']);
    // a new size is a new frame, whatever the state
    const size = p.page.viewport()!;
    const width = async (): Promise<number> => p.page.$eval('canvas[data-view="facet"]', (c) => (c as HTMLCanvasElement).width);
    const wide = await width();
    await p.page.setViewport({ ...size, width: 800 });
    await p.page.waitForFunction((w) => (document.querySelector('canvas[data-view="facet"]') as HTMLCanvasElement).width !== w && !!document.querySelector('[data-panel][data-ready]'), { polling: 'raf' }, wide);
    expect(await drawn()).toEqual(['averaged', 'facet', 'listing']);
    await p.page.setViewport(size);
    await p.page.waitForFunction((w) => (document.querySelector('canvas[data-view="facet"]') as HTMLCanvasElement).width === w && !!document.querySelector('[data-panel][data-ready]'), { polling: 'raf' }, wide);
    // what is on screen is this state's picture: the same as drawing the views afresh
    await navigate(p.page, '#/normals?crease=40&turn=50');
    await drawn();
    for (const v of ['facet', 'averaged', 'listing']) {
      const before = await shot(v);
      await p.page.evaluate((name) => (window as unknown as { __shadingLab: { panel: () => { views: Map<string, { draw(): boolean }> } } }).__shadingLab.panel().views.get(name)!.draw(), v);
      await p.page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      expect(await shot(v), v).toBe(before);
    }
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
