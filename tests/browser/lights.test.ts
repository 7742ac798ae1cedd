import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { toByte } from '../../src/model/encode.ts';
import { MATERIAL_PRESETS, saturationColour } from '../../src/model/lighting.ts';
import { dot, type Vec3 } from '../../src/model/vec.ts';
import { withCommon, type ParamValues } from '../../src/params/schema.ts';
import { parseQuery, splitQuery } from '../../src/params/url.ts';
import { LIGHT_PRESETS, probePixel, reconcile, shadePixel, stateOf, type LightsState } from '../../src/panels/lights/model.ts';
import { schema } from '../../src/panels/lights/schema.ts';
import { compareGolden } from './golden.ts';
import { address, type Frame, navigate, notices, openPage, type OpenPage, readout, readView, shownPicture, waitReady, watchDraws } from './harness.ts';

const SCHEMA = withCommon(schema);

/** The panel's state for a route, computed in Node the way the page computes it. */
function stateFor(route: string): LightsState {
  const q = route.includes('?') ? route.slice(route.indexOf('?') + 1) : '';
  const v = parseQuery(q, SCHEMA).values;
  return stateOf({ ...v, ...reconcile(v, new Set(Object.keys(v))).fixes });
}

function px(f: Frame, x: number, y: number): Vec3 {
  const i = (y * f.width + x) * 4;
  return [f.data[i]!, f.data[i + 1]!, f.data[i + 2]!];
}

/**
 * Compare a 24 × 24 grid of pixel centres with the model. Pixels near the silhouette are left out
 * (the mesh is polygonal there), and so are pixels where `skip` says the value sits on a
 * discontinuity (the saturation view's threshold).
 */
function compareGrid(f: Frame, s: LightsState, expected: (shown: Vec3) => Vec3, skip?: (shown: Vec3) => boolean): { count: number; maxErr: number; worst: string } {
  let count = 0, maxErr = 0, worst = '';
  for (let i = 0; i < 24; i++) {
    for (let j = 0; j < 24; j++) {
      const x = Math.floor((f.width * (i + 1)) / 25), y = Math.floor((f.height * (j + 1)) / 25);
      const hit = shadePixel(s, f.width, f.height, x, y);
      if (!hit || dot(hit.n, hit.v) < 0.3) continue; // near the rim
      if (skip?.(hit.shown)) continue;
      const e = expected(hit.shown);
      const got = px(f, x, y);
      count++;
      for (let c = 0; c < 3; c++) {
        const err = Math.abs(got[c]! / 255 - e[c]!);
        if (err > maxErr) {
          maxErr = err;
          worst = `(${x},${y}) channel ${c}: got ${got[c]}, model ${(e[c]! * 255).toFixed(2)}`;
        }
      }
    }
  }
  return { count, maxErr, worst };
}

const clamp01 = (c: Vec3): Vec3 => [Math.min(1, Math.max(0, c[0])), Math.min(1, Math.max(0, c[1])), Math.min(1, Math.max(0, c[2]))];

function presetRoute(key: keyof typeof LIGHT_PRESETS): string {
  const q = Object.entries(LIGHT_PRESETS[key].values)
    .map(([k, v]) => `${k}=${Array.isArray(v) ? v.join(',') : String(v)}`)
    .join('&');
  return `#/lights?${q}`;
}

/** Brightest pixel's position (the highlight), over pixels with luminance ≥ 250 on average. */
function highlight(f: Frame): [number, number] {
  let sx = 0, sy = 0, n = 0, best = 0;
  for (let i = 0; i < f.width * f.height; i++) best = Math.max(best, f.data[i * 4]! + f.data[i * 4 + 1]! + f.data[i * 4 + 2]!);
  for (let y = 0; y < f.height; y++) {
    for (let x = 0; x < f.width; x++) {
      const i = (y * f.width + x) * 4;
      if (f.data[i]! + f.data[i + 1]! + f.data[i + 2]! >= best - 6) {
        sx += x;
        sy += y;
        n++;
      }
    }
  }
  return [sx / n, sy / n];
}

describe('#/lights', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/lights');
  });
  afterAll(async () => {
    await p.close();
  });

  for (const key of ['ambient', 'directional', 'point'] as const) {
    it(`matches the golden of the ${key} light-type preset (≤ 1 per channel, 0 pixels beyond)`, async () => {
      await navigate(p.page, presetRoute(key));
      const f = await readView(p.page, 'scene');
      expect(f.width).toBe(360);
      const r = await compareGolden(p.page, `lights-${key}`, f);
      expect(r.badPixels, r.message).toBe(0);
    });
  }

  it('the preset buttons set the same state as the preset routes', async () => {
    await navigate(p.page, '#/lights?lights=5&type=spot&l1_type=point');
    await p.page.click('button[data-preset="directional"]');
    await p.page.waitForFunction(() => !!document.querySelector('[data-panel][data-ready]'), { polling: 'mutation' });
    const hash = await address(p.page);
    const values: ParamValues = parseQuery(hash.slice(hash.indexOf('?') + 1), SCHEMA).values;
    for (const [k, v] of Object.entries(LIGHT_PRESETS.directional.values)) expect(values[k], k).toEqual(v);
  });

  const probeRoutes = [
    '#/lights',
    '#/lights?probe=0.55,0.35',
    '#/lights?lights=3&type=spot&pos=0,2.5,2.5&dir=0,-1,-1&cutoff=25&exponent=12&kc=0.5&kl=0.1&kq=0.05&l2_type=directional&l2_pos=-1,0.3,1&l2_color=0.2,0.3,1&probe=0.5,0.45',
    '#/lights?preset=brass&space=camera&pos=1,1,2&probe=0.47,0.42&eye=2,1,4',
    '#/lights?preset=jade&model=phong&kq=0.08&emission=0.1,0,0.05&probe=0.62,0.6',
    '#/lights?lights=2&type=spot&cutoff=180&exponent=50&pos=0,0,3&dir=0,0,-1&probe=0.5,0.5',
  ];

  it('a 16:9 slide export (renderAt 1920×1080) of the scene is the model’s picture at that size (≤ 1/255)', async () => {
    // the on-screen view is square on most layouts: a wide drawing buffer is where the camera's
    // aspect shows (a sphere squashed by a swapped aspect passed every test drawn square)
    const route = '#/lights?probe=0.55,0.35';
    await navigate(p.page, route);
    const r = await p.page.evaluate(() => {
      const lab = (window as unknown as { __shadingLab: { panel(): { views: Map<string, { canvas: HTMLCanvasElement; renderAt(w: number, h: number): { width: number; height: number; data: Uint8Array } | null }> } } }).__shadingLab;
      const v = [...lab.panel().views.values()].find((x) => x.canvas.dataset.view === 'scene');
      const px = v?.renderAt(1920, 1080);
      if (!px) return null;
      let bin = '';
      for (let i = 0; i < px.data.length; i += 0x8000) bin += String.fromCharCode(...px.data.subarray(i, i + 0x8000));
      return { width: px.width, height: px.height, base64: btoa(bin) };
    });
    expect(r, 'the scene view rendered at 1920×1080').not.toBeNull();
    const f: Frame = { width: r!.width, height: r!.height, data: new Uint8Array(Buffer.from(r!.base64, 'base64')) };
    expect([f.width, f.height]).toEqual([1920, 1080]);
    const g = compareGrid(f, stateFor(route), clamp01);
    expect(g.count).toBeGreaterThanOrEqual(100);
    expect(g.maxErr, g.worst).toBeLessThanOrEqual(1 / 255);
  });

  it('probe readouts equal the model at the probed pixel, and the pixel is the clamped total (≤ 1/255)', async () => {
    for (const route of probeRoutes) {
      await navigate(p.page, route);
      const f = await readView(p.page, 'scene');
      const s = stateFor(route);
      const [x, y] = probePixel(s, f.width, f.height);
      const hit = shadePixel(s, f.width, f.height, x, y)!;
      expect(hit, route).not.toBeNull();
      expect(await readout(p.page, 'hit')).toBe(1);
      const l0 = hit.result.lights[0]!;
      if (Number.isFinite(l0.distance)) expect(await readout(p.page, 'distance'), route).toBeCloseTo(l0.distance, 12);
      else expect(await p.page.$eval('[data-readout="distance"]', (e) => (e as HTMLElement).hidden && !('value' in (e as HTMLElement).dataset)), route).toBe(true);
      expect(await readout(p.page, 'attenuation'), route).toBeCloseTo(l0.attenuation, 12);
      expect(await readout(p.page, 'spot'), route).toBeCloseTo(l0.spot, 12);
      expect(await readout(p.page, 'ndotl'), route).toBeCloseTo(l0.nDotL, 12);
      expect(await readout(p.page, 'rdotv'), route).toBeCloseTo(l0.rDotV, 12);
      const total: Vec3 = [await readout(p.page, 'r'), await readout(p.page, 'g'), await readout(p.page, 'b')];
      for (let c = 0; c < 3; c++) expect(total[c], `${route} total ${c}`).toBeCloseTo(hit.result.total[c]!, 12);
      const got = px(f, x, y);
      const want = clamp01(total);
      for (let c = 0; c < 3; c++) expect(Math.abs(got[c]! - toByte(want[c]!)), `${route} pixel channel ${c}: ${got[c]} vs ${want[c]! * 255}`).toBeLessThanOrEqual(1);
      const g = compareGrid(f, s, clamp01);
      expect(g.count, route).toBeGreaterThanOrEqual(100);
      expect(g.maxErr, `${route}: ${g.worst}`).toBeLessThanOrEqual(1 / 255);
    }
  });

  it('the probed light’s spot factor is 0 beyond the cutoff and the readouts show it', async () => {
    const route = '#/lights?lights=1&type=spot&pos=0,0,3&dir=0,0,-1&cutoff=5&exponent=0&probe=0.2,0.5';
    await navigate(p.page, route);
    expect(await readout(p.page, 'spot')).toBe(0);
    const f = await readView(p.page, 'scene');
    const [x, y] = probePixel(stateFor(route), f.width, f.height);
    expect(px(f, x, y)).toEqual([0, 0, 0]);
  });

  it('a light in camera space moves the highlight with the eye; in world space it stays with the scene', async () => {
    const eyes = ['0,0,5', '2.5,0,4.33'];
    const spots: Record<string, Array<[number, number]>> = { camera: [], world: [] };
    for (const space of ['camera', 'world'] as const) {
      for (const eye of eyes) {
        await navigate(p.page, `#/lights?space=${space}&eye=${eye}&pos=1,1,4&shininess=60`);
        spots[space]!.push(highlight(await readView(p.page, 'scene')));
      }
    }
    const d = (a: [number, number], b: [number, number]): number => Math.hypot(a[0] - b[0], a[1] - b[1]);
    expect(d(spots.camera![0]!, spots.camera![1]!), JSON.stringify(spots)).toBeLessThan(1.5);
    expect(d(spots.world![0]!, spots.world![1]!), JSON.stringify(spots)).toBeGreaterThan(20);
  });

  it('a diffuse-only material compiles no specular code; a scene with no spot light no spot code', async () => {
    await navigate(p.page, '#/lights');
    const full = await p.page.$eval('pre[data-shader="fragment"]', (e) => e.textContent ?? '');
    expect(full).toContain('specularTerm');
    expect(full).toContain('SPECULAR_MODEL SPECULAR_BLINN');
    expect(full).not.toContain('u_spotLight');
    await navigate(p.page, '#/lights?ks=0,0,0');
    const diffuseOnly = await p.page.$eval('pre[data-shader="fragment"]', (e) => e.textContent ?? '');
    for (const absent of ['specularTerm', 'specularLobe', 'vec3 specular;', 'u_shininess', 'reflect(', 'pow(', 'exp2(']) expect(diffuseOnly, absent).not.toContain(absent);
    expect(diffuseOnly).toContain('lambertTerm');
    await navigate(p.page, '#/lights?type=spot&cutoff=30');
    const withSpot = await p.page.$eval('pre[data-shader="fragment"]', (e) => e.textContent ?? '');
    expect(withSpot).toContain('u_spotLightCosCutoff');
    expect(withSpot).toContain('#define NUM_SPOT_LIGHTS 1');
  });

  it('shows one term at a time, and marks clamped pixels in false colour, as the model says', async () => {
    for (const terms of ['ambient', 'diffuse', 'specular'] as const) {
      const route = `#/lights?terms=${terms}&l1_color=0.6,0.6,0.6&probe=0.55,0.4`;
      await navigate(p.page, route);
      const f = await readView(p.page, 'scene');
      const g = compareGrid(f, stateFor(route), clamp01);
      expect(g.count).toBeGreaterThanOrEqual(100);
      expect(g.maxErr, `${terms}: ${g.worst}`).toBeLessThanOrEqual(1 / 255);
    }
    const route = '#/lights?saturation=1&color=1,1,1&kd=1,0.8,0.6&ks=1,1,1&l1_color=0.5,0.5,0.5';
    await navigate(p.page, route);
    const f = await readView(p.page, 'scene');
    const s = stateFor(route);
    const near = (c: Vec3): boolean => Math.abs(Math.max(...c) - 1) < 0.01;
    const g = compareGrid(f, s, (c) => clamp01(saturationColour(c)), near);
    expect(g.count).toBeGreaterThanOrEqual(100);
    expect(g.maxErr, g.worst).toBeLessThanOrEqual(1 / 255);
    // the marks are really there: some grid pixels are saturated in this scene
    let marked = 0;
    for (let y = 0; y < f.height; y += 4) {
      for (let x = 0; x < f.width; x += 4) {
        const c = px(f, x, y);
        if (c[0] === 255 && (c[1] !== 255 || c[2] !== 255)) marked++; // (1, t, 1 − t): not grey
      }
    }
    expect(marked).toBeGreaterThan(10);
  });

  it('dragging or keying a number in the GL code changes the parameter', async () => {
    await navigate(p.page, '#/lights?shininess=32');
    const before = await readout(p.page, 'b');
    await p.page.focus('[data-code="opengl"] [data-bind="shininess."]');
    await p.page.keyboard.press('ArrowUp');
    await p.page.waitForFunction(() => !!document.querySelector('[data-panel][data-ready]'), { polling: 'mutation' });
    let hash = await address(p.page);
    const after = Number(new Map(splitQuery(hash.slice(hash.indexOf('?') + 1))).get('shininess'));
    expect(after).toBeGreaterThan(32);
    expect(await p.page.$eval('[data-bind="shininess."]', (e) => Number(e.textContent))).toBeCloseTo(after, 3);
    expect(await readout(p.page, 'b')).not.toBe(before);
    // a drag to the right on the light's x position
    const box = (await (await p.page.$('[data-code="opengl"] [data-bind="pos.0"]'))!.boundingBox())!;
    await p.page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await p.page.mouse.down();
    await p.page.mouse.move(box.x + box.width / 2 + 40, box.y + box.height / 2, { steps: 4 });
    await p.page.mouse.up();
    await p.page.waitForFunction(() => !!document.querySelector('[data-panel][data-ready]'), { polling: 'mutation' });
    hash = await address(p.page);
    const pos = new Map(splitQuery(hash.slice(hash.indexOf('?') + 1))).get('pos')!.split(',').map(Number);
    expect(pos[0]).toBeGreaterThan(2);
    expect(pos.slice(1)).toEqual([2, 3]);
  });

  it('clicking the view moves the probe there', async () => {
    await navigate(p.page, '#/lights');
    const canvas = (await p.page.$('canvas[data-view="scene"]'))!;
    const box = (await canvas.boundingBox())!;
    await canvas.click({ offset: { x: box.width * 0.3, y: box.height * 0.6 } }); // scrolls it into view first
    await p.page.waitForFunction(() => !!document.querySelector('[data-panel][data-ready]'), { polling: 'mutation' });
    const hash = await address(p.page);
    const probe = new Map(splitQuery(hash.slice(hash.indexOf('?') + 1))).get('probe')!.split(',').map(Number);
    expect(probe[0]).toBeCloseTo(0.3, 2);
    expect(probe[1]).toBeCloseTo(0.6, 2);
  });

  it('a probe moved keeps both views’ frames; a light moved redraws both', async () => {
    const route = '#/lights?lights=1&type=point&pos=1,1,2&shininess=20';
    await navigate(p.page, `${route}&probe=0.45,0.45`);
    const drawn = await watchDraws(p.page);
    // the canvases' own pictures: the probe's marks and the gizmos (SVG over them) hidden
    const hide = await p.page.addStyleTag({ content: '.view-overlay { visibility: hidden !important; }' });
    const before = [await shownPicture(p.page, 'scene'), await shownPicture(p.page, 'outside')];
    await navigate(p.page, `${route}&probe=0.6,0.3`);
    expect(await drawn()).toEqual([]);
    expect([await shownPicture(p.page, 'scene'), await shownPicture(p.page, 'outside')]).toEqual(before);
    await hide.evaluate((e) => e.remove());
    // the readouts follow the probe all the same
    const s = stateFor(`${route}&probe=0.6,0.3`);
    const f = await readView(p.page, 'scene');
    const [x, y] = probePixel(s, f.width, f.height);
    expect(await readout(p.page, 'diffuse_r')).toBe(shadePixel(s, f.width, f.height, x, y)!.result.diffuse[0]);
    await drawn();
    await navigate(p.page, `${route.replace('pos=1,1,2', 'pos=-1,1,2')}&probe=0.6,0.3`);
    expect(await drawn()).toEqual(['outside', 'scene']);
  });

  it('a material preset sets the material controls; changing one makes it custom', async () => {
    await navigate(p.page, '#/lights?preset=ruby');
    let hash = await address(p.page);
    expect(hash).toContain('preset=ruby');
    expect(hash).toContain('kd=0.61424,0.04136,0.04136');
    await navigate(p.page, `${hash.replace('kd=0.61424,0.04136,0.04136', 'kd=0.5,0.04136,0.04136')}`);
    await p.page.waitForFunction(() => location.hash.includes('preset') === false && !!document.querySelector('[data-panel][data-ready]'), { polling: 100 });
    hash = await address(p.page);
    expect(hash).toContain('kd=0.5,0.04136,0.04136');
  });

  it('dragging the view orbits the eye; the distance to the sphere stays', async () => {
    await navigate(p.page, '#/lights');
    const canvas = (await p.page.$('canvas[data-view="scene"]'))!;
    await canvas.scrollIntoView();
    const box = (await canvas.boundingBox())!;
    await p.page.mouse.move(box.x + 180, box.y + 180);
    await p.page.mouse.down();
    await p.page.mouse.move(box.x + 240, box.y + 180, { steps: 6 });
    await p.page.mouse.up();
    await p.page.waitForFunction(() => location.hash.includes('eye=') && !!document.querySelector('[data-panel][data-ready]'), { polling: 100 });
    const hash = await address(p.page);
    const eye = new Map(splitQuery(hash.slice(hash.indexOf('?') + 1))).get('eye')!.split(',').map(Number);
    expect(Math.hypot(eye[0]!, eye[1]!, eye[2]!)).toBeCloseTo(5, 2);
    expect(Math.abs(eye[0]!)).toBeGreaterThan(0.5);
    expect(new Map(splitQuery(hash.slice(hash.indexOf('?') + 1))).get('probe')).toBeUndefined(); // a drag is not a click
  });

  it('the view is keyboard operable: arrows orbit the eye, Shift+arrows move the probe', async () => {
    await navigate(p.page, '#/lights?probe=0.5,0.5');
    await p.page.focus('canvas[data-view="scene"]');
    await p.page.keyboard.down('Shift');
    await p.page.keyboard.press('ArrowRight');
    await p.page.keyboard.up('Shift');
    await p.page.waitForFunction(() => location.hash.includes('probe=0.52,0.5') && !!document.querySelector('[data-panel][data-ready]'), { polling: 100 });
    await p.page.keyboard.press('ArrowLeft');
    await p.page.waitForFunction(() => location.hash.includes('eye=') && !!document.querySelector('[data-panel][data-ready]'), { polling: 100 });
    const hash = await address(p.page);
    const eye = new Map(splitQuery(hash.slice(hash.indexOf('?') + 1))).get('eye')!.split(',').map(Number);
    expect(eye[0]).toBeCloseTo(-5 * Math.sin(Math.PI / 36), 2);
  });

  it('red light on a green surface is black (slide 79)', async () => {
    await navigate(p.page, '#/lights?probe=0.5,0.5');
    await p.page.click('button[data-preset="red-green"]');
    await p.page.waitForFunction(() => location.hash.includes('ka=0,1,0') && !!document.querySelector('[data-panel][data-ready]'), { polling: 100 });
    for (const c of ['r', 'g', 'b']) expect(await readout(p.page, c)).toBe(0);
    expect(await readout(p.page, 'ndotl')).toBeGreaterThan(0.5); // lit, and still black
    const f = await readView(p.page, 'scene');
    expect(px(f, 180, 180)).toEqual([0, 0, 0]);
  });

  it('compiles and draws every light type with every terms view (and the saturation view)', async () => {
    for (const type of ['ambient', 'directional', 'point', 'spot']) {
      for (const terms of ['all', 'ambient', 'diffuse', 'specular']) {
        const route = `#/lights?lights=1&type=${type}&terms=${terms}&ambient=0.3&kq=0.05&cutoff=40&exponent=4&pos=1,1,3&dir=-1,-1,-3&probe=0.45,0.45${terms === 'all' ? '&saturation=1' : ''}`;
        await navigate(p.page, route);
        const f = await readView(p.page, 'scene');
        const g = compareGrid(f, stateFor(route), terms === 'all' ? (c) => clamp01(saturationColour(c)) : clamp01, (c) => terms === 'all' && Math.abs(Math.max(...c) - 1) < 0.01);
        expect(g.count, route).toBeGreaterThanOrEqual(100);
        expect(g.maxErr, `${route}: ${g.worst}`).toBeLessThanOrEqual(1 / 255);
      }
    }
    expect((await notices(p.page)).filter((n) => /shader|compile/i.test(n))).toEqual([]);
  });

  it('shows slide 73’s whole model with the probe’s numbers in, and marks the term whose view is shown', async () => {
    const route = '#/lights?lights=1&type=directional&pos=1,1,2&ambient=0.2&ka=0.5,0.4,0.3&kd=0.8,0.5,0.25&ks=0.6,0.6,0.6&shininess=20&model=phong&probe=0.45,0.45';
    await navigate(p.page, route);
    const s = stateFor(route);
    const f = await readView(p.page, 'scene');
    const [x, y] = probePixel(s, f.width, f.height);
    const hit = shadePixel(s, f.width, f.height, x, y)!;
    expect(hit).not.toBeNull();
    const ls = hit.result.lights[0]!;
    const three = (v: number): string => String(Number(v.toPrecision(3)));
    const text = await p.page.$eval('[data-equation="numbers"] .katex-html', (e) => e.textContent ?? '');
    // red channel: light 0's ambient part 0.2 × k_a 0.5, diffuse 1 · 0.8 · n·l, specular 1 · 0.6 · (v·r)^20, the total
    for (const want of [three(0.2), three(0.5), three(0.8), three(ls.nDotL), three(ls.rDotV), '20', three(hit.result.total[0])]) expect(text, want).toContain(want);
    expect(await p.page.$$eval('.equation-figure .eq-on', (els) => els.length)).toBe(0);
    await navigate(p.page, `${route}&terms=diffuse`);
    const marked = await p.page.$$eval('.equation-figure .eq-on', (els) => els.map((e) => e.className));
    expect(marked.length).toBeGreaterThanOrEqual(2); // in the symbolic line and the numbers
    for (const c of marked) expect(c).toContain('eq-diffuse');
    expect(await p.page.$eval('.equation-figure', (e) => (e as HTMLElement).dataset.highlight)).toBe('diffuse');
    // the GL listing: fixed-function GL has only Blinn-Phong; with model=phong it says so and gives the GLSL
    const code = await p.page.$eval('[data-code="opengl"]', (e) => e.textContent ?? '');
    expect(code).toContain('fixed-function OpenGL cannot do this');
    expect(code).toContain('reflect(-l, n)');
    await navigate(p.page, route.replace('model=phong', 'model=blinn'));
    expect(await p.page.$eval('[data-code="opengl"]', (e) => e.textContent ?? '')).not.toContain('cannot do this');
    // attenuation: slide 77's letters beside the GL names
    await navigate(p.page, '#/lights?lights=1&type=point&kc=0.5&kl=0.2&kq=0.05');
    const att = await p.page.$eval('[data-plot="attenuation"]', (e) => e.closest('figure')?.textContent ?? '');
    expect(att).toContain('a = k_q, b = k_l, c = k_c');
  });
});

describe('#/lights teardown', () => {
  it('leaves no GL objects alive after the panel closes', async () => {
    const p = await openPage('#/lights?lights=4&l2_type=spot&l3_type=directional');
    type Stats = { live: Record<string, number> };
    const live = (): Promise<Record<string, number>> => p.page.evaluate(() => ((window as unknown as { __shadingLab: { stats: Stats } }).__shadingLab.stats.live));
    const open = await live();
    // the sphere is drawn exactly: one program and one vertex array (no buffer) per view
    expect(open.program).toBeGreaterThan(0);
    expect(open.vertexArray).toBeGreaterThan(0);
    await navigate(p.page, '#/');
    const closed = await live();
    expect(closed).toEqual(Object.fromEntries(Object.keys(closed).map((k) => [k, 0])));
    await p.close();
  });
});

describe('#/lights with bad addresses', () => {
  for (const [route, param] of [
    ['#/lights?cutoff=120&type=spot', 'cutoff'],
    ['#/lights?kc=0&kl=0&kq=0', 'kc'],
    ['#/lights?lights=9', 'lights'],
    ['#/lights?l3_type=laser&lights=4', 'l3_type'],
    ['#/lights?eye=0,0,0.2', 'eye'],
    // the eye moved out to 1.5 and rounded to the nearest 4 decimals was inside again: fixed for ever, never ready
    ['#/lights?eye=0.1,0.1,0.1', 'eye'],
    ['#/lights?type=directional&pos=0,0,0', 'pos'],
  ] as const) {
    it(`${route} gives a notice naming ${param} and a working panel`, async () => {
      const p = await openPage(route);
      const ns = await notices(p.page);
      expect(ns.some((n) => n.includes(param)), ns.join(' | ')).toBe(true);
      expect(Number.isFinite(await readout(p.page, 'r'))).toBe(true);
      await p.close();
    });
  }
});

describe('#/lights: a value that cannot be used with the others, from a control', () => {
  it('is fixed before the address is written, with a notice naming it; the preset follows as well', async () => {
    const p = await openPage('#/lights?type=spot');
    await p.page.$eval('input[type="number"][name="cutoff"]', (e) => {
      (e as HTMLInputElement).value = '120';
      e.dispatchEvent(new Event('change'));
    });
    await waitReady(p.page);
    expect(await address(p.page)).toContain('cutoff=90');
    expect(await p.page.$eval('input[type="number"][name="cutoff"]', (e) => (e as HTMLInputElement).value)).toBe('90');
    expect((await notices(p.page)).filter((n) => n.includes('cutoff = “120”'))).toHaveLength(1);
    await p.page.select('select[name="preset"]', 'gold');
    await waitReady(p.page);
    const values = parseQuery((await address(p.page)).split('?')[1] ?? '', SCHEMA).values;
    expect(values.preset).toBe('gold');
    expect(values.kd).toEqual(MATERIAL_PRESETS.gold.kd);
    await p.close();
  });
});

describe('#/lights redraws only what a change moves', () => {
  it('the falloff curve stays untouched while the shininess moves, and is redrawn when k_q does', async () => {
    const p = await openPage('#/lights?lights=1&type=point&kq=0.1');
    // count the writes to the attenuation curve's path from here on
    const curve = '[data-plot="attenuation"] [data-layer="curve"]';
    const before = await p.page.$eval(curve, (e) => {
      const w = window as unknown as { __writes: number };
      w.__writes = 0;
      new MutationObserver((m) => void (w.__writes += m.length)).observe(e, { attributes: true, childList: true, subtree: true });
      return e.getAttribute('d');
    });
    const set = async (name: string, value: number): Promise<void> => {
      await p.page.evaluate((name, value) => {
        const el = document.querySelector<HTMLInputElement>(`form.controls input[type=range][name="${name}"]`)!;
        el.value = String(value);
        el.dispatchEvent(new Event('input', { bubbles: true }));
      }, name, value);
      await waitReady(p.page);
    };
    const writes = (): Promise<number> => p.page.evaluate(() => (window as unknown as { __writes: number }).__writes);
    // the gizmo overlay's labels are the same elements after a change that does not move them
    const gizmo = '[data-overlay="gizmos"] text';
    await p.page.$eval(gizmo, (e) => void ((e as unknown as { __mark: number }).__mark = 1));
    const marked = (): Promise<boolean> => p.page.$eval(gizmo, (e) => (e as unknown as { __mark?: number }).__mark === 1);
    const specular: number[] = [];
    for (const n of [10, 50, 90]) {
      await set('shininess', n);
      specular.push(await readout(p.page, 'specular_r'));
    }
    // the changes were drawn (the probe's specular term followed the exponent)
    expect(new Set(specular).size, String(specular)).toBe(3);
    expect(await writes(), 'writes to the curve while only the shininess changed').toBe(0);
    expect(await marked(), 'the gizmo labels were rebuilt while only the shininess changed').toBe(true);
    await set('kq', 0.5);
    expect(await writes()).toBeGreaterThan(0);
    expect(await p.page.$eval(curve, (e) => e.getAttribute('d'))).not.toBe(before);
    // the spot factor's curve follows its cutoff and its exponent, and only them
    const spotCurve = async (q: string): Promise<string | null> => {
      await navigate(p.page, `#/lights?lights=1&type=spot&${q}`);
      return p.page.$eval('[data-plot="spot"] [data-layer="curve"]', (e) => e.getAttribute('d'));
    };
    const first = await spotCurve('cutoff=40&exponent=2');
    expect(await spotCurve('cutoff=40&exponent=20')).not.toBe(first);
    expect(await spotCurve('cutoff=60&exponent=20')).not.toBe(await spotCurve('cutoff=40&exponent=20'));
    expect(await spotCurve('cutoff=40&exponent=2&shininess=70')).toBe(first);
    // a new eye moves the camera's gizmo: the overlay is drawn again
    await p.page.evaluate(() => {
      const el = document.querySelector<HTMLInputElement>('form.controls input[name="eye"]')!;
      el.value = '1,2,5';
      el.dispatchEvent(new Event('change', { bubbles: true }));
    });
    await waitReady(p.page);
    expect(await marked()).toBe(false);
    await p.close();
  });
});
