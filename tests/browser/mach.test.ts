import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { toByte } from '../../src/model/encode.ts';
import { planeColour, planeUAt } from '../../src/panels/mach/plane.ts';
import { meshCamera, meshLighting, meshTilt, QUAD_BRIGHT, QUAD_DARK, STIMULUS, type MeshCamera } from '../../src/panels/mach/scene.ts';
import type { MeshData } from '../../src/mesh/mesh.ts';
import { tJunctionPanel, tJunctionVertex } from '../../src/mesh/tjunction.ts';
import { withCommon } from '../../src/params/schema.ts';
import { defaults } from '../../src/params/url.ts';
import { dogStep } from '../../src/model/mach.ts';
import { builtinShape, stateOf, withNormals, type MachState } from '../../src/panels/mach/model.ts';
import { dirToView, machShade, pickPixel, tJunctionStep, toView, type PixelHit } from '../../src/panels/mach/probe.ts';
import { schema } from '../../src/panels/mach/schema.ts';
import { compareGolden } from './golden.ts';
import { loseAndRestoreContext, navigate, recordingPage, notices, openPage, readout, readView, url, waitReady, type Frame, type OpenPage } from './harness.ts';

interface Profile {
  row: number;
  edges: number[];
  values: number[];
  precision: string;
}

async function profile(p: OpenPage): Promise<Profile> {
  return p.page.$eval('[data-plot="profile"]', (e) => {
    const d = (e as unknown as HTMLElement).dataset;
    return { row: Number(d.row), edges: (d.edges ?? '').split(',').filter(Boolean).map(Number), values: (d.values ?? '').split(',').map(Number), precision: d.precision ?? '' };
  });
}

function rowOf(f: Frame, y: number, c = 0): number[] {
  return Array.from({ length: f.width }, (_, x) => f.data[(y * f.width + x) * 4 + c]!);
}

/** Second difference at pixel i of a row. */
function d2(v: readonly number[], i: number): number {
  return v[i + 1]! - 2 * v[i]! + v[i - 1]!;
}

/** Whether an edge lies between the centres of pixels i − 1 and i + 1 (the second difference's reach). */
function nearEdge(edges: readonly number[], i: number, slack = 0): boolean {
  return edges.some((e) => e >= i - 0.5 - slack && e <= i + 1.5 + slack);
}

/** Pixels well inside the silhouette (6 px in from the outermost edges). */
function interior(edges: readonly number[], width: number): number[] {
  const lo = edges[0]!, hi = edges[edges.length - 1]!;
  const out: number[] = [];
  for (let i = 1; i < width - 1; i++) if (i - 0.5 > lo + 6 && i + 1.5 < hi - 6) out.push(i);
  return out;
}

describe('#/mach', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/mach');
  });
  afterAll(async () => {
    await p.close();
  });

  it('counts the default mesh: a 12 × 6 UV sphere has 2·12·6 − 2·12 = 120 triangles', async () => {
    expect(await readout(p.page, 'triangles')).toBe(120);
    // 13 × 7 grid with the unused first pole copies dropped by the averaging (2 of them)
    expect(await readout(p.page, 'vertices')).toBe(89);
    await navigate(p.page, '#/mach?shading=flat');
    expect(await readout(p.page, 'vertices')).toBe(360); // de-indexed: three per triangle
    await navigate(p.page, '#/mach?mesh=icosphere&subdiv=2');
    expect(await readout(p.page, 'triangles')).toBe(320);
    await navigate(p.page, '#/mach?mesh=cube');
    expect(await readout(p.page, 'triangles')).toBe(12);
    await navigate(p.page, '#/mach?mesh=cylinder&slices=16&stacks=2');
    expect(await readout(p.page, 'triangles')).toBe(2 * 16 * 2 + 2 * 16);
  });

  for (const shading of ['flat', 'gouraud', 'phong'] as const) {
    it(`matches its golden frame with shading=${shading} (≤ 1 per channel, 0 pixels beyond)`, async () => {
      await navigate(p.page, `#/mach?shading=${shading}`);
      const f = await readView(p.page, 'mesh');
      const r = await compareGolden(p.page, `mach-${shading}`, f);
      expect(r.badPixels, r.message).toBe(0);
    });
  }

  it('draws all nine shading × model combinations, each differently', async () => {
    // on the default 12 × 6 sphere no facet comes within Phong's lobe (flat + phong = flat +
    // lambert there: the highlight is lost, as the lecture warns); 32 × 16 facets catch it
    const frames = new Set<string>();
    for (const shading of ['flat', 'gouraud', 'phong']) {
      for (const model of ['lambert', 'phong', 'blinn']) {
        await navigate(p.page, `#/mach?shading=${shading}&model=${model}&slices=32&stacks=16`);
        const f = await readView(p.page, 'mesh');
        frames.add(Buffer.from(f.data).toString('base64'));
      }
    }
    expect(frames.size).toBe(9);
  });

  it('reads the profile back from the framebuffer: the plotted row is the drawn row', async () => {
    for (const route of ['#/mach?shading=gouraud', '#/mach?shading=phong&row=0.3', '#/mach?shading=flat&mesh=icosphere&row=0.62']) {
      await navigate(p.page, route);
      const f = await readView(p.page, 'mesh');
      const pr = await profile(p);
      expect(pr.values.length).toBe(f.width);
      const drawn = rowOf(f, pr.row);
      for (let x = 0; x < f.width; x++) expect(Math.abs(Math.round(pr.values[x]!) - drawn[x]!), `${route} x=${x}`).toBeLessThanOrEqual(1);
      expect(pr.row).toBe(Math.floor((1 - Number(new URLSearchParams(route.split('?')[1]).get('row') ?? 0.5)) * f.height));
    }
  });

  it('flat shading: the row changes value only where it crosses a polygon edge (steps)', async () => {
    await navigate(p.page, '#/mach?shading=flat');
    const f = await readView(p.page, 'mesh');
    const pr = await profile(p);
    const v = rowOf(f, pr.row);
    let steps = 0;
    for (const i of interior(pr.edges, f.width)) {
      if (v[i + 1] !== v[i]) {
        steps++;
        expect(pr.edges.some((e) => e >= i + 0.5 && e <= i + 1.5), `step between pixels ${i} and ${i + 1} without an edge`).toBe(true);
      }
    }
    expect(steps).toBeGreaterThanOrEqual(3);
    expect(await readout(p.page, 'profile_edges')).toBe(pr.edges.length);
  });

  it('Gouraud: the second difference is zero inside each triangle (to 1 level) and not at the edges', async () => {
    await navigate(p.page, '#/mach?shading=gouraud');
    const f = await readView(p.page, 'mesh');
    const pr = await profile(p);
    const v8 = rowOf(f, pr.row);
    const inside = interior(pr.edges, f.width);
    let checked = 0;
    for (const i of inside) {
      if (nearEdge(pr.edges, i)) continue;
      checked++;
      expect(Math.abs(d2(v8, i)), `8-bit row, pixel ${i}`).toBeLessThanOrEqual(1);
      if (pr.precision === 'float') expect(Math.abs(d2(pr.values, i)), `float row, pixel ${i}`).toBeLessThan(0.01);
    }
    expect(checked).toBeGreaterThan(200);
    // at the edges of the lit part the slope jumps
    const v = pr.precision === 'float' ? pr.values : v8;
    const threshold = pr.precision === 'float' ? 0.1 : 1;
    const jumping = pr.edges.filter((e) => inside.some((i) => e >= i - 0.5 && e <= i + 1.5 && Math.abs(d2(v, i)) > threshold));
    expect(jumping.length).toBeGreaterThanOrEqual(4);
    // and the largest jump of the row is at an edge
    let worst = 0, at = -1;
    for (const i of inside) if (Math.abs(d2(v, i)) > worst) [worst, at] = [Math.abs(d2(v, i)), i];
    expect(nearEdge(pr.edges, at)).toBe(true);
    expect(await readout(p.page, 'max_slope_jump')).toBeCloseTo(worst, 6);
  });

  it('Phong shading has no slope jump above 1 level where Gouraud has one', async () => {
    await navigate(p.page, '#/mach?shading=gouraud');
    const g = await profile(p);
    const gJump = await readout(p.page, 'max_slope_jump');
    expect(gJump).toBeGreaterThan(1);
    const big = interior(g.edges, g.values.length).filter((i) => Math.abs(d2(g.values, i)) > 1);
    expect(big.length).toBeGreaterThan(0);
    await navigate(p.page, '#/mach?shading=phong');
    const ph = await profile(p);
    const f = await readView(p.page, 'mesh');
    const v8 = rowOf(f, ph.row);
    for (const i of big) {
      expect(Math.abs(d2(ph.values, i)), `Phong at Gouraud's jump, pixel ${i}`).toBeLessThanOrEqual(1);
      expect(Math.abs(d2(v8, i))).toBeLessThanOrEqual(1);
    }
    expect(await readout(p.page, 'max_slope_jump')).toBeLessThanOrEqual(1);
  });

  it('Gouraud loses the highlight when it falls between vertices; Phong shading keeps it', async () => {
    const peakAt = async (q: string): Promise<number> => {
      await navigate(p.page, `#/mach?${q}`);
      return readout(p.page, 'row_peak');
    };
    // turn 0: a vertex sits under the highlight; turn 15°: the highlight is midway between two
    const g0 = await peakAt('shading=gouraud&turn=0'), g15 = await peakAt('shading=gouraud&turn=15');
    const p0 = await peakAt('shading=phong&turn=0'), p15 = await peakAt('shading=phong&turn=15');
    expect(g0 - g15).toBeGreaterThan(40);
    expect(Math.abs(p0 - p15)).toBeLessThan(3);
    expect(Math.abs(g0 - p0)).toBeLessThan(3); // on the vertex, both compute the same lighting
  });

  it('a cube keeps flat faces with crease 30° and loses them with 180° (Gouraud, diffuse)', async () => {
    const flatness = async (route: string): Promise<number> => {
      await navigate(p.page, route);
      const pr = await profile(p);
      // the largest slope inside a face, away from every edge
      let worst = 0;
      for (const i of interior(pr.edges, pr.values.length)) if (!nearEdge(pr.edges, i, 1)) worst = Math.max(worst, Math.abs(pr.values[i + 1]! - pr.values[i]!));
      return worst;
    };
    const hard = await flatness('#/mach?mesh=cube&crease=30&model=lambert&turn=30');
    const soft = await flatness('#/mach?mesh=cube&crease=180&model=lambert&turn=30');
    expect(hard).toBeLessThanOrEqual(1e-3 * 255); // a plane lit by a directional light is uniform
    expect(soft).toBeGreaterThan(0.1);
  });

  it('draws the stimulus bands exactly flat and the ramp exactly as stated', async () => {
    const f = await readView(p.page, 'stimulus');
    const { bands, range, rampFrom, rampTo } = STIMULUS;
    const bandOf = (x: number): number => Math.min(bands - 1, Math.floor(((x + 0.5) * bands) / f.width));
    const level = new Map<number, number>();
    const odd: string[] = [];
    for (let y = 0; y < f.height / 2; y++) {
      for (let x = 0; x < f.width; x++) {
        const i = (y * f.width + x) * 4;
        const k = bandOf(x);
        if (!level.has(k)) level.set(k, f.data[i]!);
        // every pixel of a band equal, and grey
        if (f.data[i] !== level.get(k) || f.data[i + 1] !== f.data[i] || f.data[i + 2] !== f.data[i]) odd.push(`${x},${y}`);
      }
    }
    expect(odd, 'pixels that differ from their band').toEqual([]);
    expect(level.size).toBe(bands);
    for (let k = 0; k < bands; k++) expect(Math.abs(level.get(k)! - toByte(range[0] + ((range[1] - range[0]) * k) / (bands - 1)))).toBeLessThanOrEqual(1);
    const a = rampFrom * f.width, b = rampTo * f.width;
    let worst = 0;
    for (let y = Math.ceil(f.height / 2); y < f.height; y++) {
      for (let x = 0; x < f.width; x++) {
        const want = toByte(range[0] + (range[1] - range[0]) * Math.min(1, Math.max(0, (x + 0.5 - a) / (b - a))));
        worst = Math.max(worst, Math.abs(f.data[(y * f.width + x) * 4]! - want));
      }
    }
    expect(worst, 'ramp against its formula').toBeLessThanOrEqual(1);
  });

  it('plots what lateral inhibition makes of the rows read back: each pixel step through the closed form of a DoG step', async () => {
    // The drawn row is a staircase of pixel cells, so R is a sum of the closed-form responses to
    // its steps, R(x) = I₀ + Σⱼ (Iⱼ − Iⱼ₋₁) · dogStep(x + ½ − j) (src/model/mach.ts), with the
    // row's ends held (the panel's blur clamps them). The panel computes R by a pixel-integrated
    // Gaussian FIR instead: two ways to the same numbers, one read from the plot.
    const f = await readView(p.page, 'stimulus');
    const dog = stateFor('#/mach').dog;
    const plotted = await p.page.$eval('[data-plot="perceived"]', (e) => ({ stairs: (e as unknown as HTMLElement).dataset.stairs ?? '', ramp: (e as unknown as HTMLElement).dataset.ramp ?? '' }));
    const rows = { stairs: rowOf(f, 0), ramp: rowOf(f, f.height - 1) };
    const reach = Math.ceil(6 * Math.max(dog.sigmaCentre, dog.sigmaSurround));
    for (const name of ['stairs', 'ramp'] as const) {
      const got = plotted[name].split(',').map(Number);
      const row = rows[name];
      expect(got.length, name).toBe(row.length);
      let worst = 0, at = -1;
      const inner = (x: number): boolean => x >= reach && x < row.length - reach;
      for (let x = 0; x < row.length; x++) {
        let want = row[0]!;
        for (let j = 1; j < row.length; j++) if (row[j] !== row[j - 1]) want += (row[j]! - row[j - 1]!) * dogStep(x + 0.5 - j, dog);
        // near the ends the clamped row is the infinite staircase too, but a step there is
        // within reach of one side only: compared where the whole kernel is inside
        if (inner(x) && Math.abs(got[x]! - want) > worst) [worst, at] = [Math.abs(got[x]! - want), x];
      }
      expect(worst, `${name}: plotted R against the closed form, worst at x = ${at}`).toBeLessThanOrEqual(1e-3);
      // and the bands are there: past each step up (the ramp's upper knee) the eye reports more
      // than is drawn, before it (the ramp's lower knee) less
      const hi = Math.max(...row), lo = Math.min(...row), w = Math.ceil(dog.sigmaSurround);
      const ups = name === 'ramp'
        ? [[row.lastIndexOf(lo) + 1, row.indexOf(hi)]]
        : [...row.keys()].filter((j) => inner(j) && row[j]! > row[j - 1]! + 2).map((j) => [j, j]);
      expect(ups.length, `${name}: steps up inside the row`).toBeGreaterThan(0);
      for (const [foot, top] of ups) {
        expect(Math.max(...got.slice(top, top + w)), `${name}: a bright band after x = ${top}`).toBeGreaterThan(Math.max(...row.slice(top, top + w)) + 1);
        expect(Math.min(...got.slice(foot! - w, foot)), `${name}: a dark band before x = ${foot}`).toBeLessThan(Math.min(...row.slice(foot! - w, foot)) - 1);
      }
    }
  });

  it('interpolates the grazing plane perspective-correctly; affine differs only off the axis of symmetry', async () => {
    await navigate(p.page, '#/mach?interp=perspective');
    const P = await readView(p.page, 'plane');
    expect(P.width % 2, 'odd width: the axis runs through a pixel column').toBe(1);
    // perspective-correct: each pixel shows the colour of the u its ray meets
    let checked = 0, worst = 0;
    for (let j = 0; j < P.height; j += 2) {
      for (let i = 0; i < P.width; i += 2) {
        const u = planeUAt(i, j, P.width, P.height, 0);
        const ux = planeUAt(i + 1, j, P.width, P.height, 0), uy = planeUAt(i, j + 1, P.width, P.height, 0);
        if (u === null || ux === null || uy === null) continue;
        // 2 px inside the plane's outline: whether an edge pixel is covered is the rasteriser's call
        if ([[-2, 0], [2, 0], [0, -2], [0, 2]].some(([a, b]) => planeUAt(i + a!, j + b!, P.width, P.height, 0) === null)) continue;
        const c = planeColour(u), cx = planeColour(ux), cy = planeColour(uy);
        // where the stripes are finer than a few levels per pixel, the rasteriser's sub-pixel
        // snapping of vertices (1/256 px) moves colours by more than a level: compare elsewhere
        if ([0, 1, 2].some((k) => Math.abs(cx[k]! - c[k]!) > 3 / 255 || Math.abs(cy[k]! - c[k]!) > 3 / 255)) continue;
        for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(P.data[(j * P.width + i) * 4 + k]! / 255 - c[k]!));
        checked++;
      }
    }
    expect(checked).toBeGreaterThanOrEqual(100);
    expect(worst).toBeLessThanOrEqual(1 / 255 + 1e-9);
    await navigate(p.page, '#/mach?interp=affine');
    const A = await readView(p.page, 'plane');
    const axis = (P.width - 1) / 2;
    let onAxis = 0, offDiffer = 0;
    for (let j = 0; j < P.height; j++) {
      for (let i = 0; i < P.width; i++) {
        if (planeUAt(i, j, P.width, P.height, 0) === null) continue;
        let m = 0;
        for (let k = 0; k < 3; k++) m = Math.max(m, Math.abs(A.data[(j * P.width + i) * 4 + k]! - P.data[(j * P.width + i) * 4 + k]!));
        if (i === axis) {
          onAxis++;
          expect(m, `axis pixel ${i},${j}`).toBeLessThanOrEqual(1);
        } else if (m > 8) offDiffer++;
      }
    }
    expect(onAxis).toBeGreaterThan(20);
    expect(offDiffer).toBeGreaterThan(1000);
    // back to perspective: the same frame as before
    await navigate(p.page, '#/mach?interp=perspective');
    const P2 = await readView(p.page, 'plane');
    expect(Buffer.from(P2.data).equals(Buffer.from(P.data))).toBe(true);
  });

  it('affine by hand (interpolate u·w and w, divide) draws what the noperspective qualifier draws', async () => {
    await navigate(p.page, '#/mach?interp=affine&pan=0.4');
    const ext = await readView(p.page, 'plane');
    const caption = await p.page.$eval('.mach-plane figcaption', (e) => e.textContent ?? '');
    expect(caption).toContain('noperspective');
    const { page } = await recordingPage();
    await page.evaluateOnNewDocument(() => {
      (globalThis as { __shadingLabNoNoperspective?: boolean }).__shadingLabNoNoperspective = true;
    });
    await page.goto(url('#/mach?interp=affine&pan=0.4'));
    await page.waitForSelector('[data-panel][data-ready]');
    expect(await page.$eval('.mach-plane figcaption', (e) => e.textContent ?? '')).toContain('dividing');
    const manual = await readView(page, 'plane');
    await page.close();
    let worst = 0;
    for (let i = 0; i < ext.data.length; i++) worst = Math.max(worst, Math.abs(ext.data[i]! - manual.data[i]!));
    expect(worst).toBeLessThanOrEqual(1);
  });

  it('shades two quads with the same vertex colours differently by their diagonal', async () => {
    const f = await readView(p.page, 'quads');
    // quad centres in clip space: x = ∓0.5, y = 0
    const px = (x: number): number => Math.floor(((x + 1) / 2) * f.width);
    const y = Math.floor(f.height / 2);
    const left = f.data[(y * f.width + px(-0.5)) * 4]!, right = f.data[(y * f.width + px(0.5)) * 4]!;
    expect(Math.abs(left - toByte(QUAD_BRIGHT))).toBeLessThanOrEqual(2); // on the bright diagonal
    expect(Math.abs(right - toByte(QUAD_DARK))).toBeLessThanOrEqual(2); // on the dark diagonal
  });

  it('moves the row when the view is clicked, and turns the mesh while playing', async () => {
    await navigate(p.page, '#/mach');
    const box = (await p.page.$('canvas[data-view="mesh"]'))!;
    const r = (await box.boundingBox())!;
    await p.page.mouse.click(r.x + r.width / 2, r.y + r.height * 0.25);
    await p.page.waitForFunction(() => /row=0\.75/.test(location.hash));
    await p.page.waitForSelector('[data-panel][data-ready]');
    expect((await profile(p)).row).toBe(Math.floor(0.25 * r.height));
    const button = (): Promise<{ pressed: string | null; text: string | null }> =>
      p.page.$eval('button.mach-play', (b) => ({ pressed: b.getAttribute('aria-pressed'), text: b.textContent }));
    expect(await button()).toEqual({ pressed: 'false', text: '▶ Turn the mesh' });
    await p.page.click('button.mach-play');
    expect(await button()).toEqual({ pressed: 'true', text: '❚❚ Pause' });
    await p.page.waitForFunction(() => /turn=[1-9]/.test(location.hash), { timeout: 20_000 });
    await p.page.click('button.mach-play');
    expect(await button()).toEqual({ pressed: 'false', text: '▶ Turn the mesh' });
    await p.page.waitForSelector('[data-panel][data-ready]');
    // paused, it stays where it stopped (10° a second: a turn would show within 0.3 s)
    const turn = (): Promise<string> => p.page.$eval('input[type="range"][name="turn"]', (e) => (e as HTMLInputElement).value);
    const stopped = await turn();
    expect(Number(stopped)).toBeGreaterThan(0);
    await new Promise((r) => setTimeout(r, 300));
    expect(await turn()).toBe(stopped);
  });

  it('draws the same frame again after the GL context is lost and restored', async () => {
    await navigate(p.page, '#/mach?shading=gouraud');
    await loseAndRestoreContext(p.page, 'mesh');
    await waitReady(p.page);
    const f = await readView(p.page, 'mesh');
    const r = await compareGolden(p.page, 'mach-gouraud', f);
    expect(r.badPixels, r.message).toBe(0);
    expect((await profile(p)).values.length).toBe(f.width);
  });

  it('frees every GL object when the panel closes', async () => {
    await navigate(p.page, '#/mach?wire=1&shownormals=face&shading=flat&interp=affine');
    await p.page.evaluate(() => {
      location.hash = '#/';
    });
    await p.page.waitForSelector('.home[data-ready]');
    const live = await p.page.evaluate(() => (window as unknown as { __shadingLab: { stats: { live: Record<string, number> } } }).__shadingLab.stats.live);
    expect(live).toEqual({ buffer: 0, vertexArray: 0, program: 0, shader: 0, texture: 0, framebuffer: 0, renderbuffer: 0, query: 0 });
  });

});

describe('#/mach with bad addresses', () => {
  for (const [route, param] of [
    ['#/mach?shading=gourad', 'shading'],
    ['#/mach?slices=1000', 'slices'],
    ['#/mach?crease=abc', 'crease'],
  ] as const) {
    it(`${route} gives a notice naming ${param} and a working panel`, async () => {
      const q = await openPage(route);
      expect((await notices(q.page)).some((n) => n.includes(param))).toBe(true);
      expect(Number.isFinite(await readout(q.page, 'max_slope_jump'))).toBe(true);
      await q.close();
    });
  }
});

// ---------------------------------------------------------------------------------------------
// Slides 86–87, 100, 102–104: a near light and eye, per-pixel facet lighting, the T-junction,
// and the loaded models. Pixels are checked against the model (src/panels/mach/probe.ts runs
// shade() of src/model/lighting.ts in double precision) at ≤ 1 level of 255.

function stateFor(route: string): MachState {
  const q = new URLSearchParams(route.split('?')[1] ?? '');
  return stateOf({ ...defaults(withCommon(schema)), ...Object.fromEntries([...q].map(([k, v]) => [k, /^-?[\d.]+(e-?\d+)?$/.test(v) ? Number(v) : v === '1' && k === 'wire' ? true : v])) } as never);
}

/**
 * Every mesh pixel well inside a triangle (its 2-pixel neighbours see the same triangle) against
 * `want(hit)`, the colour the model gives it (0..1, grey). Returns the worst error in levels and
 * how many pixels were compared.
 */
function compareWithModel(f: Frame, route: string, want: (hit: PixelHit, mesh: MeshData, cam: MeshCamera) => number, step = 3): { worst: number; at: string; checked: number } {
  const s = stateFor(route);
  const mesh = withNormals(builtinShape(s), s);
  const cam = meshCamera(f.width, f.height, s.turn, meshTilt(s.mesh), s.camera === 'perspective' ? s.eyeDist : null);
  let worst = 0, at = '', checked = 0;
  for (let y = 2; y < f.height - 2; y += step) {
    for (let x = 2; x < f.width - 2; x += step) {
      const hit = pickPixel(mesh, cam, x, y, f.width, f.height);
      if (!hit) continue;
      if ([[-2, 0], [2, 0], [0, -2], [0, 2]].some(([dx, dy]) => pickPixel(mesh, cam, x + dx!, y + dy!, f.width, f.height)?.triangle !== hit.triangle)) continue;
      const got = f.data[(y * f.width + x) * 4]!;
      const e = Math.abs(got - toByte(want(hit, mesh, cam)));
      checked++;
      if (e > worst) [worst, at] = [e, `${x},${y} got ${got} want ${toByte(want(hit, mesh, cam))}`];
    }
  }
  return { worst, at, checked };
}

const lit = (s: MachState, cam: MeshCamera) => meshLighting(s.light, s.lightDist, cam);

describe('#/mach: a near light and eye (slide 86), facet normals per pixel (87), the T-junction (100)', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/mach');
  });
  afterAll(async () => {
    await p.close();
  });

  it('per-pixel lighting with facet normals, point light, perspective eye: every pixel is shade() at its own point with the facet normal', async () => {
    for (const route of ['#/mach?shading=phong&normals=facet&light=point&light_dist=1.6&camera=perspective&eye_dist=2.5', '#/mach?shading=phong&normals=facet&light=point&light_dist=1.4&model=lambert&mesh=cube&turn=30']) {
      await navigate(p.page, route);
      const f = await readView(p.page, 'mesh');
      const s = stateFor(route);
      const r = compareWithModel(f, route, (hit, _m, cam) => machShade(hit.posView, hit.facetView, cam, lit(s, cam), s.light, s.model, s.n)[0]);
      expect(r.checked, route).toBeGreaterThan(500);
      expect(r.worst, `${route}: ${r.at}`).toBeLessThanOrEqual(1);
      // and a facet is not uniform: n·l changes across it
      expect(await readout(p.page, 'ndotl_spread')).toBeGreaterThan(0.02);
    }
  });

  it('Gouraud with a point light and a perspective eye: each pixel interpolates the corners’ lighting (perspective-correct)', async () => {
    const route = '#/mach?shading=gouraud&light=point&light_dist=1.5&camera=perspective&eye_dist=2';
    await navigate(p.page, route);
    const f = await readView(p.page, 'mesh');
    const s = stateFor(route);
    const r = compareWithModel(f, route, (hit, mesh, cam) => {
      let c = 0;
      for (let k = 0; k < 3; k++) {
        const i = mesh.indices[3 * hit.triangle + k]!;
        const pv = toView(cam, [mesh.positions[3 * i]!, mesh.positions[3 * i + 1]!, mesh.positions[3 * i + 2]!]);
        const nv = dirToView(cam, [mesh.normals[3 * i]!, mesh.normals[3 * i + 1]!, mesh.normals[3 * i + 2]!]);
        c += hit.weights[k]! * machShade(pv, nv, cam, lit(s, cam), s.light, s.model, s.n)[0];
      }
      return c;
    });
    expect(r.checked).toBeGreaterThan(500);
    expect(r.worst, r.at).toBeLessThanOrEqual(1);
  });

  it('flat shading with a point light: each facet one colour, lit at its last (provoking) corner', async () => {
    const route = '#/mach?shading=flat&light=point&light_dist=1.5&model=lambert';
    await navigate(p.page, route);
    const f = await readView(p.page, 'mesh');
    const s = stateFor(route);
    const r = compareWithModel(f, route, (hit, _mesh, cam) => machShade(hit.corners[2], hit.facetView, cam, lit(s, cam), s.light, s.model, s.n)[0]);
    expect(r.checked).toBeGreaterThan(500);
    expect(r.worst, r.at).toBeLessThanOrEqual(1);
  });

  it('n·l over the marked facet: one value with a directional light, a spread with a point light that shrinks as it recedes', async () => {
    await navigate(p.page, '#/mach?light=directional');
    expect(await readout(p.page, 'ndotl_spread')).toBe(0);
    expect(await readout(p.page, 'view_spread')).toBe(0);
    const spreads: number[] = [];
    for (const d of [1.3, 2, 5, 50]) {
      await navigate(p.page, `#/mach?light=point&light_dist=${d}`);
      const lo = await readout(p.page, 'ndotl_min'), hi = await readout(p.page, 'ndotl_max');
      expect(await readout(p.page, 'ndotl_spread')).toBeCloseTo(hi - lo, 15);
      spreads.push(hi - lo);
    }
    for (let i = 1; i < spreads.length; i++) expect(spreads[i]).toBeLessThan(spreads[i - 1]!);
    expect(spreads[0]).toBeGreaterThan(0.05);
    await navigate(p.page, '#/mach?camera=perspective&eye_dist=1.6');
    expect(await readout(p.page, 'view_spread')).toBeGreaterThan(5);
    const note = await p.page.$eval('[data-note="facet"]', (e) => e.textContent ?? '');
    expect(note).toMatch(/flat shading is wrong/);
  });

  it('matches its golden frames: point light + perspective (Phong, facet normals), the T-junction (Gouraud)', async () => {
    for (const [name, route] of [['mach-near-facet', '#/mach?shading=phong&normals=facet&light=point&light_dist=1.6&camera=perspective&eye_dist=2.5'], ['mach-tjunction', '#/mach?mesh=tjunction&normals=analytic&model=lambert']] as const) {
      await navigate(p.page, route);
      const r = await compareGolden(p.page, name, await readView(p.page, 'mesh'));
      expect(r.badPixels, r.message).toBe(0);
    }
  });

  it('the T-junction cracks: along the shared edge the two sides differ by the step the model gives', async () => {
    for (const q of ['mesh=tjunction&normals=analytic&model=lambert', 'mesh=tjunction&normals=average&light=point&light_dist=1.5']) {
      await navigate(p.page, `#/mach?${q}`);
      const f = await readView(p.page, 'mesh');
      const step = await readout(p.page, 'tjunction_step');
      const s = stateFor(`#/mach?${q}`);
      const cam = meshCamera(f.width, f.height, 0, 0, null);
      const base = tJunctionPanel(), v = tJunctionVertex();
      const P = (i: number): [number, number, number] => [base.positions[3 * i]!, base.positions[3 * i + 1]!, base.positions[3 * i + 2]!];
      expect(step).toBeCloseTo(tJunctionStep(withNormals(base, s), 1, 2, P(v.m), [P(v.top), P(v.bottom)], cam, lit(s, cam), s.light, s.model, s.n, 'gouraud'), 9);
      expect(Math.abs(step)).toBeGreaterThan(5);
      // M projects to the centre column x = W/2 at y = H/2 (orthographic, no turn): the pixels two to
      // the left and right of the edge differ by the step (the slopes on each side add < 1 level)
      const [x, y] = [Math.round(f.width / 2), Math.floor(f.height / 2)];
      const left = f.data[(y * f.width + x - 3) * 4]!, right = f.data[(y * f.width + x + 2) * 4]!;
      expect(Math.abs(right - left - step), `left ${left} right ${right} step ${step}`).toBeLessThanOrEqual(2);
      expect(await p.page.$eval('[data-note="tjunction"]', (e) => (e as HTMLElement).hidden)).toBe(false);
    }
  });
});

describe('#/mach with the loaded models (slides 102–104)', () => {
  it('loads the teapot only when chosen, draws it with every shading, and shows the model’s triangle count', async () => {
    const q = await recordingPage();
    const fetched: string[] = [];
    q.page.on('request', (r) => {
      if (/models\/\w+\.bin/.test(r.url())) fetched.push(r.url());
    });
    await q.page.goto(url('#/mach'));
    await waitReady(q.page);
    expect(fetched).toEqual([]);
    const frames = new Set<string>();
    for (const shading of ['flat', 'gouraud', 'phong']) {
      await navigate(q.page, `#/mach?mesh=teapot&shading=${shading}`);
      expect(await readout(q.page, 'triangles')).toBe(6320);
      frames.add(Buffer.from((await readView(q.page, 'mesh')).data).toString('base64'));
    }
    expect(frames.size).toBe(3);
    expect(fetched.filter((u) => u.includes('teapot')).length).toBe(1);
    await navigate(q.page, '#/mach?mesh=teapot&shading=gouraud');
    const r = await compareGolden(q.page, 'mach-teapot-gouraud', await readView(q.page, 'mesh'));
    expect(r.badPixels, r.message).toBe(0);
    await navigate(q.page, '#/mach?mesh=bunny');
    expect(await readout(q.page, 'triangles')).toBeGreaterThan(1000);
    expect(await notices(q.page)).toEqual([]);
    await q.page.close();
  });

  it('a model that cannot be fetched: a notice naming it, and the UV sphere drawn instead', async () => {
    const q = await recordingPage();
    await q.page.setRequestInterception(true);
    q.page.on('request', (r) => {
      if (/models\/teapot\.bin/.test(r.url())) void r.respond({ status: 404, body: 'gone' });
      else void r.continue();
    });
    const fetches = (): number => q.requests.filter((u) => /models\/teapot\.bin/.test(u)).length;
    q.expectErrors(); // the browser logs the 404 itself
    await q.page.goto(url('#/mach?mesh=teapot'));
    await waitReady(q.page);
    const n = await notices(q.page);
    expect(n.some((m) => /teapot/.test(m) && /404/.test(m) && /UV sphere/.test(m)), n.join(' | ')).toBe(true);
    expect(await readout(q.page, 'triangles')).toBe(120);
    // redrawing (another shading) does not fetch again; choosing the teapot again does
    const once = fetches();
    await q.page.select('select[name="shading"]', 'phong');
    await waitReady(q.page);
    expect(fetches()).toBe(once);
    expect(await readout(q.page, 'triangles')).toBe(120);
    await q.page.select('select[name="mesh"]', 'cube');
    await waitReady(q.page);
    expect((await notices(q.page)).some((m) => /teapot/.test(m))).toBe(false);
    await q.page.select('select[name="mesh"]', 'teapot');
    await waitReady(q.page);
    expect(fetches()).toBe(once + 1);
    await q.page.close();
  });

  it('latest state wins: a control changed while the model loads leaves the later state drawn', async () => {
    const q = await recordingPage();
    await q.page.setRequestInterception(true);
    let release: () => void = () => {};
    const gate = new Promise<void>((r) => (release = r));
    q.page.on('request', (r) => {
      if (/models\/bunny\.bin/.test(r.url())) void gate.then(() => r.continue());
      else void r.continue();
    });
    await q.page.goto(url('#/mach?mesh=cube&shading=flat'));
    await waitReady(q.page);
    const cube = Buffer.from((await readView(q.page, 'mesh')).data);
    // choose the bunny (held back), then the cube again while it loads, and change the stimulus too
    await q.page.evaluate(() => (location.hash = '#/mach?mesh=bunny&shading=flat'));
    await q.page.waitForFunction(() => !document.querySelector('[data-panel]')?.hasAttribute('data-ready'));
    await q.page.select('select[name="mesh"]', 'cube');
    expect(await q.page.$eval('[data-panel]', (e) => e.hasAttribute('data-ready'))).toBe(false);
    release();
    await waitReady(q.page);
    expect(await readout(q.page, 'triangles')).toBe(12);
    expect(Buffer.from((await readView(q.page, 'mesh')).data).equals(cube)).toBe(true);
    await q.page.close();
  });
});

describe('#/mach redraws only what a change moves', () => {
  it('the profile plot keeps its axis while the slices change, and lays it out again for a new width', async () => {
    const p = await openPage('#/mach');
    const tick = '[data-plot="profile"] .axis text';
    const mark = (): Promise<void> => p.page.$eval(tick, (e) => void ((e as unknown as { __mark: number }).__mark = 1));
    const marked = (): Promise<boolean> => p.page.$eval(tick, (e) => (e as unknown as { __mark?: number }).__mark === 1);
    const curve = (): Promise<string | null> => p.page.$eval('[data-plot="profile"] [data-layer]', (e) => e.getAttribute('d') ?? e.innerHTML);
    await mark();
    const before = await curve();
    for (const n of [5, 40]) {
      await p.page.evaluate((n) => {
        const el = document.querySelector<HTMLInputElement>('form.controls input[type=range][name="slices"]')!;
        el.value = String(n);
        el.dispatchEvent(new Event('input', { bubbles: true }));
      }, n);
      await waitReady(p.page);
    }
    expect(await curve(), 'the profile followed the slices').not.toBe(before);
    expect(await marked(), 'the axis was rebuilt though its domain did not change').toBe(true);
    await p.page.setViewport({ width: 900, height: 900, deviceScaleFactor: 1 });
    await p.page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
    await waitReady(p.page);
    expect(await marked(), 'a new width is a new axis').toBe(false);
    await p.close();
  });
});
