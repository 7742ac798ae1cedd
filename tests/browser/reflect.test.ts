import type { KeyInput, Page } from 'puppeteer';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { encodeColour } from '../../src/model/encode.ts';
import { specularLobe } from '../../src/model/phong.ts';
import { cross, dot, length, normalize, scale, sub, type Vec3 } from '../../src/model/vec.ts';
import { CAMERA, cameraPosition, project, viewProjection } from '../../src/panels/reflect/camera.ts';
import { fitFor } from '../../src/panels/reflect/diagram.ts';
import { derive, EYE, KD, KS, type ReflectState } from '../../src/panels/reflect/model.ts';
import { ARROW_MAX, PATCH_HALF } from '../../src/panels/reflect/scene.ts';
import { compareGolden, compareMarkupGolden } from './golden.ts';
import { address, type Frame, loseAndRestoreContext, navigate, notices, openPage, type OpenPage, readout, readView, recordingPage, url, waitReady } from './harness.ts';

const D = Math.PI / 180;

function state(q: Partial<ReflectState>): ReflectState {
  return { theta: 40, ntilt: 0, nlen: 1, step: 4, n: 20, gamma: false, ...q };
}

function route(s: Partial<ReflectState>): string {
  const q = Object.entries(s).map(([k, v]) => `${k}=${typeof v === 'boolean' ? (v ? 1 : 0) : v}`);
  return `#/reflect?${q.join('&')}`;
}

/** The formula as written, in closed form: R = 2|N|² cos θ N̂ − L. */
function closedR(s: ReflectState): Vec3 {
  const t = s.ntilt * D, a = (s.ntilt + s.theta) * D, k = s.nlen * s.nlen, c = Math.cos(s.theta * D);
  return [-2 * k * c * Math.sin(t) + Math.sin(a), 2 * k * c * Math.cos(t) - Math.cos(a), 0];
}

async function stepNow(page: Page): Promise<number> {
  return page.$eval('input[type="range"][name="step"]', (e) => Number((e as HTMLInputElement).value));
}

/** element.focus(): puppeteer's page.focus refuses SVG elements. */
async function focus(page: Page, selector: string): Promise<void> {
  await page.$eval(selector, (e) => (e as HTMLElement | SVGElement).focus());
}

async function press(page: Page, key: KeyInput): Promise<void> {
  await page.keyboard.press(key);
  await waitReady(page);
}

/** The construction diagram's markup, for a markup golden (compareMarkupGolden). */
async function diagramMarkup(page: Page): Promise<string> {
  return page.$eval('svg[data-plot="construction"]', (e) => e.outerHTML);
}

/**
 * The 3D view's pixels against the model: for pixel centres whose view ray meets the surface
 * patch away from its edges and away from every arrow and marker, the colour the model gives
 * (Lambert + Phong with the formula's R, V toward the eye from that point), at ≤ 1/255.
 */
function checkSurface(f: Frame, s: ReflectState): { count: number; maxErr: number } {
  const d = derive(s);
  const aspect = f.width / f.height;
  const vp = viewProjection(aspect);
  const C = cameraPosition();
  const fwd = normalize(sub(CAMERA.target, C));
  const right = normalize(cross(fwd, [0, 1, 0]));
  const up = cross(right, fwd);
  const tanHalf = Math.tan((CAMERA.fovy * D) / 2);
  const nHat = normalize(d.N);
  const tHat: Vec3 = [nHat[1], -nHat[0], 0];
  // screen segments and discs to keep clear of (arrows, the eye thread, the markers)
  const cap = (v: Vec3): Vec3 => (length(v) > ARROW_MAX ? scale(v, ARROW_MAX / length(v)) : v);
  const segs: Array<[Vec3, Vec3]> = [[[0, 0, 0], cap(d.L)], [[0, 0, 0], cap(d.N)], [[0, 0, 0], cap(d.R)], [[0, 0, 0], EYE]];
  const discs: Vec3[] = [[0, 0, 0], EYE, scale(d.L, 1.35)];
  const scr = (p: Vec3): [number, number] => project(vp, p, f.width, f.height)!;
  const near = (x: number, y: number): boolean => {
    for (const [a, b] of segs) {
      const [ax, ay] = scr(a), [bx, by] = scr(b);
      const dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
      const t = l2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
      if (Math.hypot(x - ax - t * dx, y - ay - t * dy) < 10) return true;
    }
    return discs.some((c) => {
      const [cx, cy] = scr(c);
      return Math.hypot(x - cx, y - cy) < 24;
    });
  };
  let count = 0, maxErr = 0;
  for (let j = 0; j < 40; j++) {
    for (let i = 0; i < 40; i++) {
      const x = Math.floor(((i + 0.5) * f.width) / 40), y = Math.floor(((j + 0.5) * f.height) / 40);
      const nx = ((x + 0.5) / f.width) * 2 - 1, ny = 1 - ((y + 0.5) / f.height) * 2;
      const dir = normalize([fwd[0] + nx * tanHalf * aspect * right[0] + ny * tanHalf * up[0], fwd[1] + nx * tanHalf * aspect * right[1] + ny * tanHalf * up[1], fwd[2] + nx * tanHalf * aspect * right[2] + ny * tanHalf * up[2]]);
      const denom = dot(dir, nHat);
      if (Math.abs(denom) < 1e-6) continue;
      const t = -dot(C, nHat) / denom;
      if (!(t > 0)) continue;
      const p: Vec3 = [C[0] + t * dir[0], C[1] + t * dir[1], C[2] + t * dir[2]];
      if (Math.abs(dot(p, tHat)) > PATCH_HALF - 0.06 || Math.abs(p[2]) > PATCH_HALF - 0.06) continue;
      if (near(x + 0.5, y + 0.5)) continue;
      const V = normalize(sub(EYE, p));
      const NoL = dot(d.N, d.L);
      const lobe = NoL > 0 ? specularLobe(dot(d.R, V), s.n) : 0;
      const c: Vec3 = [KD[0] * Math.max(NoL, 0) + KS * lobe, KD[1] * Math.max(NoL, 0) + KS * lobe, KD[2] * Math.max(NoL, 0) + KS * lobe];
      const want = encodeColour(c, { gamma: s.gamma });
      count++;
      for (let k = 0; k < 3; k++) maxErr = Math.max(maxErr, Math.abs(f.data[(y * f.width + x) * 4 + k]! / 255 - want[k]!));
    }
  }
  return { count, maxErr };
}

describe('#/reflect', () => {
  let p: OpenPage;
  beforeAll(async () => {
    p = await openPage('#/reflect');
  });
  afterAll(async () => {
    await p.close();
  });

  it('shows the readouts of the default state (θ = 40°, τ = 0, |N| = 1)', async () => {
    const c = Math.cos(40 * D), s = Math.sin(40 * D);
    expect(await readout(p.page, 'ndotl')).toBeCloseTo(c, 15);
    expect(await readout(p.page, 'px')).toBeCloseTo(0, 15);
    expect(await readout(p.page, 'py')).toBeCloseTo(c, 15); // P = N(N·L) = (0, 1)·cos θ
    expect(await readout(p.page, 'rx')).toBeCloseTo(s, 15);
    expect(await readout(p.page, 'ry')).toBeCloseTo(c, 15);
    expect(await readout(p.page, 'rlen')).toBeCloseTo(1, 15);
    expect(await readout(p.page, 'angle_in')).toBeCloseTo(40, 12);
    expect(await readout(p.page, 'angle_out')).toBeCloseTo(40, 12);
    expect(await readout(p.page, 'r_error')).toBe(0);
    expect(await readout(p.page, 'glsl_rx')).toBeCloseTo(s, 15);
    expect(await p.page.$$eval('[data-check]', (els) => els.map((e) => (e as HTMLElement).dataset.ok))).toEqual(['true', 'true', 'true']);
    expect(await p.page.$eval('.glsl-line code', (e) => e.textContent)).toBe('vec3 R = reflect(-L, N);');
    expect(await p.page.$eval('.law-note', (e) => e.textContent)).toMatch(/law of reflection.*Snell.*refraction/);
  });

  it('draws each step of the derivation as its golden (≤ 1 per channel, 0 pixels beyond)', async () => {
    for (const step of [1, 2, 3, 4] as const) {
      await navigate(p.page, route({ theta: 40, ntilt: 15, nlen: 1, step }));
      const eq = await p.page.$eval(`li[data-step="${step}"] .eq-live`, (e) => e.textContent ?? '');
      expect(eq).toContain(step === 1 ? 'P = N cos θ' : step === 2 ? 'P = N (N·L)' : step === 3 ? '2P = R + L' : 'R = 2P − L');
      const hidden = await p.page.$$eval('.reflect-steps li', (els) => els.map((e) => (e as HTMLElement).hidden));
      expect(hidden).toEqual([1, 2, 3, 4].map((k) => k > step));
      const r = compareMarkupGolden(`reflect-step${step}`, await diagramMarkup(p.page));
      expect(r.equal, r.message).toBe(true);
    }
    // the live numbers of step 4 at τ = 15°: R at τ − θ = −25°
    const eq4 = await p.page.$eval('li[data-step="4"] .eq-live', (e) => e.textContent ?? '');
    expect(eq4).toContain(`(${Number(Math.sin(25 * D).toPrecision(3))}, ${Number(Math.cos(25 * D).toPrecision(3))})`);
  });

  it('draws the formula’s R beside the true mirror direction when |N| ≠ 1 (golden)', async () => {
    const s = state({ theta: 40, ntilt: 15, nlen: 1.6, step: 4 });
    await navigate(p.page, route(s));
    const R = closedR(s);
    expect(await readout(p.page, 'rx')).toBeCloseTo(R[0], 13);
    expect(await readout(p.page, 'ry')).toBeCloseTo(R[1], 13);
    expect(await readout(p.page, 'rlen')).toBeGreaterThan(3);
    expect(await readout(p.page, 'mirror_x')).toBeCloseTo(Math.sin(25 * D), 14);
    expect(await readout(p.page, 'r_error')).toBeGreaterThan(20);
    expect(await p.page.$$eval('[data-check]', (els) => els.map((e) => (e as HTMLElement).dataset.ok))).toEqual(['false', 'true', 'false']);
    const r = compareMarkupGolden('reflect-pitfall', await diagramMarkup(p.page));
    expect(r.equal, r.message).toBe(true);
  });

  it('steps with the arrow keys on the diagram and on the step buttons, and leaves sliders alone', async () => {
    await navigate(p.page, route({ theta: 40, ntilt: 0, nlen: 1, step: 4 }));
    await focus(p.page, 'svg[data-plot="construction"]');
    await press(p.page, 'ArrowLeft');
    expect(await stepNow(p.page)).toBe(3);
    await press(p.page, 'ArrowUp');
    expect(await stepNow(p.page)).toBe(2);
    await press(p.page, 'ArrowLeft');
    await press(p.page, 'ArrowLeft'); // already at 1: stays
    expect(await stepNow(p.page)).toBe(1);
    expect(await address(p.page)).toContain('step=1');
    expect(await p.page.$eval('.reflect-steps li.current', (e) => (e as HTMLElement).dataset.step)).toBe('1');
    await press(p.page, 'ArrowRight');
    expect(await stepNow(p.page)).toBe(2);
    await press(p.page, 'End');
    expect(await stepNow(p.page)).toBe(4);
    await press(p.page, 'Home');
    expect(await stepNow(p.page)).toBe(1);

    // a step button keeps the focus and the arrow keys, through the last step
    await p.page.click('[data-step-button="next"]');
    await waitReady(p.page);
    expect(await stepNow(p.page)).toBe(2);
    await press(p.page, 'ArrowRight');
    await press(p.page, 'ArrowRight');
    await press(p.page, 'ArrowRight');
    expect(await stepNow(p.page)).toBe(4);
    expect(await p.page.evaluate(() => (document.activeElement as HTMLElement).dataset.stepButton)).toBe('next');
    await press(p.page, 'ArrowDown');
    expect(await stepNow(p.page)).toBe(4);
    await press(p.page, 'ArrowLeft');
    expect(await stepNow(p.page)).toBe(3);
    await p.page.click('[data-step-button="2"]');
    await waitReady(p.page);
    expect(await stepNow(p.page)).toBe(2);
    expect(await p.page.$eval('[data-step-button="2"]', (e) => e.getAttribute('aria-pressed'))).toBe('true');

    // the L handle's arrows move L (counter-clockwise with ← and ↑), not the step
    await focus(p.page, '.handle[aria-label^="Light"]');
    await press(p.page, 'ArrowLeft');
    expect(await readout(p.page, 'angle_in')).toBeCloseTo(45, 12);
    expect(await stepNow(p.page)).toBe(2);
    // N's handle: ← tilts, ↑ lengthens
    await focus(p.page, '.handle[aria-label^="Normal"]');
    await press(p.page, 'ArrowUp');
    expect(await address(p.page)).toContain('nlen=1.1');
    await press(p.page, 'Home');
    expect(await stepNow(p.page)).toBe(2);

    // a slider keeps its own arrow keys
    await p.page.focus('input[type="range"][name="theta"]');
    await press(p.page, 'ArrowRight');
    expect(await stepNow(p.page)).toBe(2);
    expect(await readout(p.page, 'angle_in')).toBeCloseTo(45.5, 12);
    await p.page.focus('input[type="range"][name="step"]');
    await press(p.page, 'ArrowRight');
    expect(await stepNow(p.page)).toBe(3); // the native slider, once (not twice)
  });

  it('drags L and N in the diagram', async () => {
    await navigate(p.page, route({ theta: 40, ntilt: 0, nlen: 1, step: 4 }));
    const box = (await p.page.$eval('svg[data-plot="construction"]', (e) => {
      e.scrollIntoView({ block: 'center' }); // the mouse only reaches what is in the viewport
      const r = e.getBoundingClientRect();
      return { x: r.left, y: r.top };
    }))!;
    const fit = fitFor(0, 1);
    const at = (angle: number, len: number): [number, number] => [box.x + fit.ox - fit.u * len * Math.sin(angle * D), box.y + fit.oy - fit.u * len * Math.cos(angle * D)];
    const [lx, ly] = at(40, 1);
    await p.page.mouse.move(lx, ly);
    await p.page.mouse.down();
    const [tx, ty] = at(-20, 1.2);
    await p.page.mouse.move(tx, ty, { steps: 4 });
    await p.page.mouse.up();
    await waitReady(p.page);
    expect(await address(p.page)).toContain('theta=-20');
    expect(await readout(p.page, 'angle_out')).toBeCloseTo(20, 12);
    // N: direction and length follow the pointer
    const [nx, ny] = at(0, 1);
    await p.page.mouse.move(nx, ny);
    await p.page.mouse.down();
    const [mx, my] = at(10, 1.5);
    await p.page.mouse.move(mx, my, { steps: 4 });
    await p.page.mouse.up();
    await waitReady(p.page);
    const hash = await address(p.page);
    expect(hash).toContain('ntilt=10');
    expect(hash).toContain('nlen=1.5');
  });

  it('the shader’s R = reflect(−L, N), read back from a float target, matches the model', async () => {
    const states: ReflectState[] = [];
    for (const theta of [-89, -60, -25, 0, 13.5, 40, 89]) for (const [ntilt, nlen] of [[-45, 1], [0, 1], [30, 0.1], [-10, 0.7], [45, 3], [15, 1.6]] as const) states.push(state({ theta, ntilt, nlen, n: theta > 0 ? 1000 : 20 }));
    let worstR = 0, worstSpec = 0;
    for (const s of states.filter((_, i) => i % 2 === 0)) {
      await navigate(p.page, route(s));
      expect(await p.page.$eval('.gpu-format', (e) => e.textContent)).toContain('32-bit float');
      const d = derive(s);
      const R = closedR(s);
      const gpu: Vec3 = [await readout(p.page, 'gpu_rx'), await readout(p.page, 'gpu_ry'), await readout(p.page, 'gpu_rz')];
      // float32 arithmetic on inputs rounded to float32: a few ulps of |R|
      const tolR = 4e-7 * Math.max(1, length(R)) * 4;
      for (let k = 0; k < 3; k++) expect(Math.abs(gpu[k]! - R[k]!), `${route(s)} R[${k}]`).toBeLessThanOrEqual(tolR);
      worstR = Math.max(worstR, ...gpu.map((g, k) => Math.abs(g - R[k]!) / Math.max(1, length(R))));
      // (v·r)^n: float error δ in v·r becomes n·δ/(v·r) relative error of the lobe
      const spec = await readout(p.page, 'gpu_spec');
      const tolS = 1e-6 + (d.spec * s.n * 1e-6 * Math.max(1, length(R))) / Math.max(d.vdotr, 1e-3);
      expect(Math.abs(spec - d.spec), `${route(s)} (v·r)^n gpu ${spec} model ${d.spec}`).toBeLessThanOrEqual(tolS);
      worstSpec = Math.max(worstSpec, Math.abs(spec - d.spec));
    }
    expect(worstR).toBeLessThan(2e-6);
    expect(worstSpec).toBeLessThan(1e-3);
  });

  it('draws the 3D view’s surface with the formula (≥ 100 pixels within 1/255) and matches its golden', async () => {
    await navigate(p.page, '#/reflect');
    const g = await compareGolden(p.page, 'reflect-3d-default', await readView(p.page, 'scene3d'));
    expect(g.badPixels, g.message).toBe(0);
    for (const s of [state({}), state({ theta: 10, ntilt: 20, n: 5 }), state({ theta: -30, ntilt: -30, nlen: 1.3, n: 50 }), state({ theta: 60, nlen: 0.6, gamma: true })]) {
      await navigate(p.page, route(s));
      const f = await readView(p.page, 'scene3d');
      const r = checkSurface(f, s);
      expect(r.count, route(s)).toBeGreaterThanOrEqual(100);
      expect(r.maxErr, route(s)).toBeLessThanOrEqual(1 / 255);
    }
  });

  it('frees every GL object it made when the panel closes', async () => {
    await navigate(p.page, route(state({ nlen: 1.6 })));
    await navigate(p.page, '#/');
    const live = await p.page.evaluate(() => (window as unknown as { __shadingLab: { stats: { live: Record<string, number> } } }).__shadingLab.stats.live);
    expect(live).toEqual({ buffer: 0, vertexArray: 0, program: 0, shader: 0, texture: 0, framebuffer: 0, renderbuffer: 0, query: 0 });
    await navigate(p.page, '#/reflect');
  });

  it('draws again, probe included, after a lost context is restored', async () => {
    const s = state({ theta: -30, ntilt: 20, nlen: 1 });
    await navigate(p.page, route(s));
    await loseAndRestoreContext(p.page, 'scene3d');
    await waitReady(p.page);
    const R = closedR(s);
    expect(Math.abs((await readout(p.page, 'gpu_rx')) - R[0])).toBeLessThanOrEqual(2e-6);
    const r = checkSurface(await readView(p.page, 'scene3d'), s);
    expect(r.count).toBeGreaterThanOrEqual(100);
    expect(r.maxErr).toBeLessThanOrEqual(1 / 255);
  });

});

describe('#/reflect without EXT_color_buffer_float', () => {
  it('reads R back through the 8-bit encoding, within its stated tolerance', async () => {
    const { page } = await recordingPage();
    // a GPU that cannot render to float targets
    await page.evaluateOnNewDocument(() => {
      const proto = WebGL2RenderingContext.prototype as unknown as { getExtension(name: string): unknown };
      const get = proto.getExtension;
      proto.getExtension = function (this: unknown, name: string) {
        return name === 'EXT_color_buffer_float' ? null : get.call(this, name);
      };
    });
    for (const s of [state({ theta: 40, ntilt: 15 }), state({ theta: -70, ntilt: 30, nlen: 2.5 }), state({ theta: 10, ntilt: -45, nlen: 0.3 })]) {
      await page.goto(url(route(s)), { waitUntil: 'load' });
      await waitReady(page);
      expect(await page.$eval('.gpu-format', (e) => e.textContent)).toContain('8-bit');
      const scaleR = Math.max(2, 2 * s.nlen * s.nlen + 1);
      const tol = scaleR / 255; // one level of 0.5 + 0.5·x/scale is 2·scale/255; rounding to nearest halves it
      const R = closedR(s);
      const gpu: Vec3 = [await readout(page, 'gpu_rx'), await readout(page, 'gpu_ry'), await readout(page, 'gpu_rz')];
      for (let k = 0; k < 3; k++) expect(Math.abs(gpu[k]! - R[k]!), `${route(s)} R[${k}]`).toBeLessThanOrEqual(tol);
      expect(Math.abs((await readout(page, 'gpu_spec')) - derive(s).spec)).toBeLessThanOrEqual(tol);
    }
    await page.close();
  });
});

describe('#/reflect at the parameter extremes and with bad input', () => {
  it('every extreme gives finite readouts, a drawn view and no console errors', async () => {
    const p = await openPage('#/reflect?theta=-89&ntilt=-45&nlen=0.1&step=1&n=0');
    for (const r of [
      '#/reflect?theta=89&ntilt=45&nlen=3&step=4&n=1000',
      '#/reflect?theta=-89&ntilt=45&nlen=0.1&step=2&n=1000',
      '#/reflect?theta=89&ntilt=-45&nlen=3&step=3&n=0',
      '#/reflect?theta=0&ntilt=0&nlen=0.70710678&step=4',
      '#/reflect?theta=0&ntilt=-45&nlen=3&step=1&gamma=1',
    ]) {
      await navigate(p.page, r);
      const values = await p.page.$$eval('[data-readout]', (els) => els.map((e) => (e as HTMLElement).dataset.value ?? 'missing'));
      expect(values.length).toBeGreaterThanOrEqual(20);
      for (const v of values) expect(Number.isFinite(Number(v)), `${r}: ${v}`).toBe(true);
      const f = await readView(p.page, 'scene3d');
      expect(f.width).toBeGreaterThan(0);
    }
    await p.close();
  });

  for (const [r, param, used] of [
    ['#/reflect?theta=abc', 'theta', 40],
    ['#/reflect?theta=120', 'theta', 89],
    ['#/reflect?nlen=0', 'nlen', 0.1],
    ['#/reflect?step=7', 'step', 4],
    ['#/reflect?step=2.5', 'step', 3],
  ] as const) {
    it(`${r} gives a notice naming ${param} and uses ${used}`, async () => {
      const p = await openPage(r);
      const ns = await notices(p.page);
      expect(ns.some((n) => n.includes(param) && n.includes(String(used)))).toBe(true);
      if (param === 'theta') expect(await readout(p.page, 'angle_in')).toBeCloseTo(used, 12);
      if (param === 'nlen') expect(await readout(p.page, 'ndotl')).toBeCloseTo(0.1 * Math.cos(40 * D), 14);
      if (param === 'step') expect(await stepNow(p.page)).toBe(used);
      await p.close();
    });
  }
});
