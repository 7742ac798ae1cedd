/**
 * Side-by-side comparisons (issue 14): `#/mach?compare=shading` (flat | Gouraud | Phong of one
 * mesh), `#/phong?compare=n` (slide 67's n = 1, 5, 10, 30, 100) and `#/mach?focus=bands` (the
 * Mach-band stimulus and its plots as the primary figure). Every view of a row is checked pixel
 * for pixel against the single-view render of the same state at the same size, and the rows
 * against what the lecture says they show.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { toByte } from '../../src/model/encode.ts';
import { STIMULUS } from '../../src/panels/mach/scene.ts';
import { COMPARED_N } from '../../src/panels/phong/schema.ts';
import { LECTURE_STATES } from '../../src/shell/lecture-states.ts';
import { navigate, openPage, readout, readView, type Frame, type OpenPage } from './harness.ts';

/** The largest difference of any channel between two frames of the same size. */
function maxDiff(a: Frame, b: Frame): number {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  let worst = 0;
  for (let i = 0; i < a.data.length; i++) worst = Math.max(worst, Math.abs(a.data[i]! - b.data[i]!));
  return worst;
}

const red = (f: Frame, x: number, y: number): number => f.data[(y * f.width + x) * 4]!;

/**
 * Of the horizontally neighbouring pixel pairs on the mesh (both brighter than the background),
 * the share that are exactly equal: near 1 for one colour per facet, small for interpolation.
 */
function equalNeighbours(f: Frame): number {
  let pairs = 0, equal = 0;
  for (let y = 0; y < f.height; y++) {
    for (let x = 0; x + 1 < f.width; x++) {
      const a = red(f, x, y), b = red(f, x + 1, y);
      if (a <= 30 || b <= 30) continue; // the background (0.08 · 255 = 20) and the unlit side
      pairs++;
      if (a === b) equal++;
    }
  }
  return pairs ? equal / pairs : 0;
}

function peak(f: Frame): number {
  let m = 0;
  for (let i = 0; i < f.data.length; i += 4) m = Math.max(m, f.data[i]!);
  return m;
}

/** Data about the primary figure and the page, in the page. */
async function primaryInfo(p: OpenPage): Promise<{ marks: number; views: string; inViewport: boolean; scrolls: boolean; canvases: string[] }> {
  return p.page.evaluate(() => {
    const marks = document.querySelectorAll('[data-primary]');
    const m = marks[0] as HTMLElement | undefined;
    const inside = (r: DOMRect): boolean => r.left >= -0.5 && r.top >= -0.5 && r.right <= innerWidth + 0.5 && r.bottom <= innerHeight + 0.5;
    const parts = m ? [m, ...m.querySelectorAll('canvas, svg')] : [];
    return {
      marks: marks.length,
      views: m?.dataset.views ?? '',
      inViewport: parts.length > 0 && parts.every((e) => inside(e.getBoundingClientRect())),
      scrolls: document.documentElement.scrollHeight > innerHeight || document.documentElement.scrollWidth > innerWidth,
      canvases: m ? [...(m.matches('canvas[data-view]') ? [m as HTMLCanvasElement] : m.querySelectorAll<HTMLCanvasElement>('canvas[data-view]'))].filter((c) => !c.closest('[hidden]')).map((c) => c.dataset.view!) : [],
    };
  });
}

const controlHidden = (p: OpenPage, name: string): Promise<boolean> => p.page.$eval(`.control[data-param="${name}"]`, (e) => (e as HTMLElement).hidden === true);

describe('#/mach?compare=shading', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/mach?compare=shading');
  });
  afterAll(async () => {
    await p.close();
  });

  it('is one primary row of three views, flat | Gouraud | Phong, and the shading control is hidden', async () => {
    const info = await primaryInfo(p);
    expect(info.marks).toBe(1);
    expect(info.views).toBe('3');
    expect(info.canvases).toEqual(['mesh-flat', 'mesh', 'mesh-phong']);
    const captions = await p.page.$$eval('[data-primary] .mach-compare-label', (els) => els.map((e) => e.textContent ?? ''));
    expect(captions.map((c) => c.split(':')[0])).toEqual(['Flat', 'Gouraud', 'Phong']);
    expect(await controlHidden(p, 'shading')).toBe(true);
  });

  for (const turn of [0, 15]) {
    it(`draws each view as the single view of its shading draws it, pixel for pixel (turn ${turn}°)`, async () => {
      await navigate(p.page, `#/mach?compare=shading&turn=${turn}`);
      const row = { flat: await readView(p.page, 'mesh-flat'), gouraud: await readView(p.page, 'mesh'), phong: await readView(p.page, 'mesh-phong') };
      for (const shading of ['flat', 'gouraud', 'phong'] as const) {
        await navigate(p.page, `#/mach?shading=${shading}&turn=${turn}`);
        expect(maxDiff(row[shading], await readView(p.page, 'mesh')), shading).toBeLessThanOrEqual(1);
      }
    });
  }

  it('differs as the lecture says: flat is constant per facet; turned 15°, Phong keeps the highlight Gouraud loses', async () => {
    await navigate(p.page, '#/mach?compare=shading&turn=15');
    const flat = await readView(p.page, 'mesh-flat'), gouraud = await readView(p.page, 'mesh'), phong = await readView(p.page, 'mesh-phong');
    // one colour per facet: a change only where the pair straddles an edge
    expect(equalNeighbours(flat)).toBeGreaterThan(0.9);
    expect(equalNeighbours(gouraud)).toBeLessThan(0.6);
    expect(equalNeighbours(phong)).toBeLessThan(0.6);
    // the highlight midway between two vertices: Gouraud averages it away (slide 90)
    expect(peak(phong) - peak(gouraud)).toBeGreaterThan(40);
    // and the readouts still describe the main (Gouraud) view: its row peak is its pixels'
    expect(Math.abs((await readout(p.page, 'row_peak')) - peak(gouraud))).toBeLessThanOrEqual(1);
  });

  it('ignores shading= while comparing: the main view and its readouts stay Gouraud', async () => {
    await navigate(p.page, '#/mach?compare=shading&shading=flat');
    expect(await readout(p.page, 'vertices')).toBe(89); // indexed, as Gouraud sends it (flat: 360)
    const main = await readView(p.page, 'mesh');
    await navigate(p.page, '#/mach?shading=gouraud');
    expect(maxDiff(main, await readView(p.page, 'mesh'))).toBeLessThanOrEqual(1);
  });

  it('off again: the mesh view is the primary, the other two hidden and kept (no new contexts)', async () => {
    await navigate(p.page, '#/mach');
    let info = await primaryInfo(p);
    expect(info.marks).toBe(1);
    expect(await p.page.$eval('[data-primary]', (e) => (e as HTMLElement).dataset.view)).toBe('mesh');
    expect(info.canvases).toEqual(['mesh']);
    expect(await controlHidden(p, 'shading')).toBe(false);
    const count = await p.page.$$eval('canvas[data-view]', (els) => els.length);
    await navigate(p.page, '#/mach?compare=shading');
    info = await primaryInfo(p);
    expect(info.canvases).toEqual(['mesh-flat', 'mesh', 'mesh-phong']);
    expect(await p.page.$$eval('canvas[data-view]', (els) => els.length)).toBe(count);
  });

  it('reads the profile from the middle view only: the other two hold no float target', async () => {
    // each in a page of its own: a page that has shown the row keeps its views (hidden)
    const live = async (route: string): Promise<Record<string, number>> => {
      const q = await openPage(route);
      const r = await q.page.evaluate(() => ({ ...(window as unknown as { __shadingLab: { stats: { live: Record<string, number> } } }).__shadingLab.stats.live }));
      expect(q.errors).toEqual([]);
      await q.close();
      return r;
    };
    const alone = await live('#/mach');
    const compared = await live('#/mach?compare=shading');
    expect(alone.framebuffer, 'the mesh view reads its profile from a float target').toBeGreaterThan(0);
    for (const k of ['framebuffer', 'texture', 'renderbuffer'] as const) expect(compared[k], k).toBe(alone[k]);
  });

  it('has no console errors', () => {
    expect(p.errors).toEqual([]);
  });
});

describe('#/phong?compare=n', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/phong?compare=n');
  });
  afterAll(async () => {
    await p.close();
  });
  const viewOf = (n: number): string => (n === 10 ? 'sphere' : `sphere-n${n}`);

  it('is one primary row of five spheres, captioned n = 1, 5, 10, 30, 100; the n control is hidden', async () => {
    const info = await primaryInfo(p);
    expect(info.marks).toBe(1);
    expect(info.views).toBe('5');
    expect(info.canvases).toEqual(COMPARED_N.map(viewOf));
    const captions = await p.page.$$eval('[data-primary] .phong-compare-label', (els) => els.map((e) => e.textContent ?? ''));
    expect(captions).toEqual(COMPARED_N.map((n) => `n = ${n}`));
    expect(await controlHidden(p, 'n')).toBe(true);
  });

  it('highlights shrink as n grows; each sphere is the single view of its n, pixel for pixel', async () => {
    // brighter than ambient + diffuse can be ((0.1 + 0.5) · 255 = 153): the highlight
    const frames = new Map<number, Frame>();
    for (const n of COMPARED_N) frames.set(n, await readView(p.page, viewOf(n)));
    const bright = COMPARED_N.map((n) => {
      const f = frames.get(n)!;
      let c = 0;
      for (let i = 0; i < f.data.length; i += 4) if (f.data[i]! > 170) c++;
      return c;
    });
    for (let i = 1; i < bright.length; i++) expect(bright[i], `n = ${COMPARED_N[i]} against n = ${COMPARED_N[i - 1]}`).toBeLessThan(bright[i - 1]!);
    expect(bright[bright.length - 1]).toBeGreaterThan(0);
    for (const n of COMPARED_N) {
      await navigate(p.page, `#/phong?n=${n}`);
      const single = await readView(p.page, 'sphere');
      const f = frames.get(n)!;
      const c = [Math.floor(f.width / 2), Math.floor(f.height / 2)] as const;
      expect(Math.abs(red(f, c[0], c[1]) - red(single, c[0], c[1])), `centre, n = ${n}`).toBeLessThanOrEqual(1);
      expect(maxDiff(f, single), `whole frame, n = ${n}`).toBeLessThanOrEqual(1);
    }
  });

  it('ignores n= while comparing: the readouts are those of the middle sphere, n = 10', async () => {
    await navigate(p.page, '#/phong?n=10');
    const want = await readout(p.page, 'phong');
    await navigate(p.page, '#/phong?compare=n&n=500');
    expect(await readout(p.page, 'phong')).toBe(want);
    await navigate(p.page, '#/phong?n=500');
    expect(await readout(p.page, 'phong')).not.toBe(want);
  });

  it('has no console errors', () => {
    expect(p.errors).toEqual([]);
  });
});

describe('#/mach?focus=bands', () => {
  it('makes the stimulus and its drawn and perceived plots the primary figure; the stimulus as its formula', async () => {
    const p = await openPage('#/mach?focus=bands');
    const info = await primaryInfo(p);
    expect(info.marks).toBe(1);
    expect(info.canvases).toEqual(['stimulus']);
    const plots = await p.page.$$eval('[data-primary] [data-plot]', (els) => els.map((e) => e.getAttribute('data-plot')));
    expect(plots.sort()).toEqual(['drawn', 'perceived']);
    // the square stimulus: each band uniform at its stated level (the staircase row, ≤ 1 level)
    const f = await readView(p.page, 'stimulus');
    const { bands, range } = STIMULUS;
    const y = Math.floor(f.height / 4);
    for (let x = 0; x < f.width; x++) {
      const k = Math.min(bands - 1, Math.floor(((x + 0.5) * bands) / f.width));
      expect(Math.abs(red(f, x, y) - toByte(range[0] + ((range[1] - range[0]) * k) / (bands - 1))), `x = ${x}`).toBeLessThanOrEqual(1);
    }
    // back to the mesh: the stimulus returns among the other figures
    await navigate(p.page, '#/mach');
    expect(await p.page.$eval('[data-primary]', (e) => (e as HTMLElement).dataset.view)).toBe('mesh');
    expect(await p.page.$eval('canvas[data-view="stimulus"]', (e) => !!e.closest('.figures'))).toBe(true);
    expect(p.errors).toEqual([]);
    await p.close();
  });
});

describe('compared rows on a projected screen (layout=stage)', () => {
  // the Mach-band step (slide 91) asks first; its answer state shows the stimulus and its profile
  const bands = LECTURE_STATES.find((s) => s.panel === 'mach' && s.slide === 91)!;
  const bandsStep = { query: bands.question?.reveal ?? bands.query };
  const routes = ['#/mach?compare=shading&layout=stage', '#/phong?compare=n&layout=stage', `#/mach?${bandsStep.query}&layout=stage`];
  for (const [width, height] of [[1920, 1080], [1280, 720]] as const) {
    for (const route of routes) {
      it(`${route} at ${width}×${height}: the primary figure wholly on screen, with its key controls; no scrolling`, async () => {
        const p = await openPage(route, { width, height });
        const info = await primaryInfo(p);
        expect(info.marks).toBe(1);
        expect(info.inViewport).toBe(true);
        expect(info.scrolls).toBe(false);
        if (route.includes(bandsStep.query)) expect(info.canvases, 'the lecture step shows the stimulus').toEqual(['stimulus']);
        const keyOff = await p.page.$$eval('.key-controls .control:not([hidden])', (els) => els.filter((e) => {
          const r = e.getBoundingClientRect();
          return r.bottom > innerHeight + 0.5 || r.right > innerWidth + 0.5 || r.top < -0.5 || r.left < -0.5;
        }).map((e) => (e as HTMLElement).dataset.param));
        expect(keyOff).toEqual([]);
        expect(p.errors).toEqual([]);
        await p.close();
      });
    }
  }
});
