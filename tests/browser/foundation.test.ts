import { readdirSync, readFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { assembleStage } from '../../src/shaderlib/assemble.ts';
import { surfaceDefines, type SurfaceFeatures } from '../../src/shaderlib/features.ts';
import { address, navigate, notices, openPage, readout, recordingPage, url, waitReady } from './harness.ts';
import { PANEL_INFO } from '../unit/panels.ts';

const SHADERS = resolve(import.meta.dirname, '../../shaders');
function walk(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? walk(join(dir, e.name)) : [join(dir, e.name)]));
}
const chunks = new Map(walk(SHADERS).filter((f) => /\.(glsl|vert|frag)$/.test(f)).map((f) => [relative(SHADERS, f), readFileSync(f, 'utf8')]));

type Stats = { draws: number; live: Record<string, number> };
const stats = (page: import('puppeteer').Page): Promise<Stats> => page.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { __shadingLab: { stats: Stats } }).__shadingLab.stats)) as Stats);

describe('the shader pipeline on SwiftShader', () => {
  it('compiles and links every feature combination of the surface program', async () => {
    const combos: SurfaceFeatures[] = [];
    const lightSets = [
      { directional: 0, point: 0, spot: 0 },
      { directional: 1, point: 0, spot: 0 },
      { directional: 0, point: 1, spot: 0 },
      { directional: 2, point: 3, spot: 0 },
    ];
    for (const specular of ['none', 'phong', 'blinn'] as const)
      for (const shading of ['flat', 'gouraud', 'phong'] as const)
        for (const lights of lightSets)
          for (const diffuse of [false, true])
            for (const flags of [false, true])
              combos.push({ diffuse, specular, shading, lights, ambient: flags, attenuation: flags, clampNdotL: !flags, precision: flags ? 'mediump' : 'highp', gamma: flags, projection: flags ? 'orthographic' : 'perspective' });
    const programs = combos.map((f) => {
      const defines = surfaceDefines(f);
      const lookup = (n: string): string | undefined => chunks.get(n);
      return {
        key: JSON.stringify(f),
        vs: assembleStage({ name: 'surface', entry: 'programs/surface.vert', defines, lookup }).source,
        fs: assembleStage({ name: 'surface', entry: 'programs/surface.frag', defines, lookup }).source,
      };
    });
    const p = await openPage('#/');
    const failures = await p.page.evaluate((progs) => {
      const gl = document.createElement('canvas').getContext('webgl2')!;
      const bad: string[] = [];
      for (const pr of progs) {
        const prog = gl.createProgram()!;
        for (const [type, src] of [[gl.VERTEX_SHADER, pr.vs], [gl.FRAGMENT_SHADER, pr.fs]] as const) {
          const sh = gl.createShader(type)!;
          gl.shaderSource(sh, src);
          gl.compileShader(sh);
          if (!gl.getShaderParameter(sh, gl.COMPILE_STATUS)) bad.push(`${pr.key}: ${gl.getShaderInfoLog(sh)}`);
          gl.attachShader(prog, sh);
        }
        gl.linkProgram(prog);
        if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) bad.push(`${pr.key}: link ${gl.getProgramInfoLog(prog)}`);
      }
      return bad;
    }, programs);
    expect(programs.length).toBe(144);
    expect(failures).toEqual([]);
    await p.close();
  });
});

describe('the shell', () => {
  it('lists every panel on the home page, with a line each', async () => {
    const p = await openPage('#/');
    const items = await p.page.$$eval('.panel-list li', (els) => els.map((e) => e.textContent ?? ''));
    // each panel's title and its own sentence (summary.ts, bundled with the home page)
    expect(items).toEqual(PANEL_INFO.map((i) => `${i.meta.title} — ${i.summary}`));
    // and the same sentence in the panel's menu, from the panel's own chunk
    await navigate(p.page, '#/lambert');
    expect(await p.page.$eval('.panel-summary', (e) => e.textContent)).toBe(PANEL_INFO.find((i) => i.meta.id === 'lambert')!.summary);
    await p.close();
  });

  it('#/lambert downloads its own chunk and no other panel’s; the home page downloads none', async () => {
    const home = await openPage('#/');
    expect(home.requests.filter((r) => /\/assets\/panel-/.test(r))).toEqual([]);
    await home.close();
    const p = await openPage('#/lambert');
    const panelChunks = p.requests.map((r) => /\/assets\/panel-([a-z0-9]+)-[\w-]+\.js$/.exec(r)?.[1]).filter(Boolean);
    expect(panelChunks).toEqual(['lambert']);
    expect(p.requests.every((r) => r.startsWith(url('').replace(/\/index\.html$/, '')) || r.startsWith('data:'))).toBe(true);
    await p.close();
  });

  it('draws nothing while nothing changes: no draw call in the second after data-ready', async () => {
    const p = await openPage('#/lambert');
    const before = await stats(p.page);
    expect(before.draws).toBeGreaterThan(0);
    await new Promise((r) => setTimeout(r, 1000));
    expect((await stats(p.page)).draws).toBe(before.draws);
    // and one change draws again
    await navigate(p.page, '#/lambert?theta=45');
    expect((await stats(p.page)).draws).toBeGreaterThan(before.draws);
    await p.close();
  });

  it('draws an input’s change in the task that made it, and a second change in that frame in the next frame', async () => {
    const p = await openPage('#/lambert?theta=30');
    const seen = await p.page.evaluate(
      () =>
        new Promise<{ first: { ready: boolean; ratio: number }; second: { ready: boolean; ratio: number } }>((resolve) => {
          // from inside an animation frame's callbacks, as a script (or the lecture's glide) changes a control
          requestAnimationFrame(async () => {
            const root = document.querySelector('[data-panel="lambert"]')!;
            const slider = root.querySelector<HTMLInputElement>('input[type="range"][name="theta"]')!;
            const state = (): { ready: boolean; ratio: number } => ({ ready: root.hasAttribute('data-ready'), ratio: Number(root.querySelector('[data-readout="ratio"]')!.getAttribute('data-value')) });
            const set = (v: number): void => {
              slider.value = String(v);
              slider.dispatchEvent(new Event('input', { bubbles: true }));
            };
            // the rest of this task (its microtasks), never a frame: no frame can come in between
            const restOfTask = async (): Promise<void> => {
              for (let i = 0; i < 50; i++) await Promise.resolve();
            };
            set(40);
            await restOfTask();
            const first = state();
            set(50);
            await restOfTask();
            resolve({ first, second: state() });
          });
        }),
    );
    // the first change was drawn in its own task: no wait for the next frame
    expect(seen.first.ready).toBe(true);
    expect(seen.first.ratio).toBeCloseTo(Math.cos((40 * Math.PI) / 180), 12);
    // the second, in the same frame, waits for the next one: at most one update a frame
    expect(seen.second).toEqual({ ready: false, ratio: seen.first.ratio });
    await waitReady(p.page);
    expect(await readout(p.page, 'ratio')).toBeCloseTo(Math.cos((50 * Math.PI) / 180), 12);
    await p.close();
  });

  it('writes the address once the changes rest 200 ms, in a burst at most a second behind; a change event writes at once, a new route drops what waits', async () => {
    const p = await openPage('#/lambert?theta=30');
    const seen = await p.page.evaluate(async () => {
      const writes: string[] = [];
      const replace = history.replaceState.bind(history);
      history.replaceState = (data: unknown, unused: string, url?: string | URL | null) => {
        writes.push(String(url));
        replace(data, unused, url);
      };
      const slider = document.querySelector<HTMLInputElement>('[data-panel="lambert"] input[type="range"][name="theta"]')!;
      const frame = (): Promise<void> => new Promise((r) => requestAnimationFrame(() => r()));
      // a drag's worth of changes, one a frame for 1.5 s: a same-document navigation each would cost the browser 13–15 ms
      const t0 = performance.now();
      let rests = 0, at = t0, i = 0;
      while (performance.now() - t0 < 1500) {
        slider.value = String(31 + (i++ % 40));
        slider.dispatchEvent(new Event('input', { bubbles: true }));
        await frame();
        const now = performance.now();
        if (now - at >= 200) rests++; // a frame that long is a rest: its change may be written
        at = now;
      }
      const burst = { writes: writes.length, rests, ms: performance.now() - t0, value: slider.value };
      // rested 200 ms: the burst's last state is written
      await new Promise((r) => setTimeout(r, 250));
      const last = location.hash;
      // a change waits for the rest, or for a control's change event (the drag let go)
      slider.value = '12';
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      const waiting = location.hash;
      slider.dispatchEvent(new Event('change', { bubbles: true }));
      const afterChange = location.hash;
      // a change still waiting when the route changes is dropped, not written over the new route
      slider.value = '14';
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      location.hash = '#/phong';
      await new Promise((r) => setTimeout(r, 300));
      return { burst, last, waiting, afterChange, route: location.hash };
    });
    // in the burst: written at least once (at most a second behind), and at most once a second
    expect(seen.burst.writes).toBeGreaterThanOrEqual(1);
    expect(seen.burst.writes).toBeLessThanOrEqual(seen.burst.rests + Math.ceil(seen.burst.ms / 1000));
    expect(seen.last).toBe(`#/lambert?theta=${seen.burst.value}`);
    expect(seen.waiting).toBe(seen.last);
    expect(seen.afterChange).toBe('#/lambert?theta=12');
    expect(seen.route.startsWith('#/phong')).toBe(true);
    await p.close();
  });

  it('a control rewrites the address in place and the readouts follow', async () => {
    const p = await openPage('#/lambert');
    const historyLength = await p.page.evaluate(() => history.length);
    await p.page.focus('input[type="range"][name="theta"]');
    for (let i = 0; i < 3; i++) await p.page.keyboard.press('ArrowRight');
    await waitReady(p.page);
    const hash = await address(p.page);
    const theta = Number(/theta=([^&]+)/.exec(hash)?.[1]);
    expect(theta).toBeGreaterThan(30);
    expect(await readout(p.page, 'ratio')).toBeCloseTo(Math.cos((theta * Math.PI) / 180), 12);
    expect(await p.page.evaluate(() => history.length)).toBe(historyLength);
    // the exact number box
    await p.page.$eval('input[type="number"][name="kd"]', (e) => {
      (e as HTMLInputElement).value = '0.25';
      e.dispatchEvent(new Event('change'));
    });
    await waitReady(p.page);
    expect(await readout(p.page, 'diffuse')).toBeCloseTo(0.25 * Math.cos((theta * Math.PI) / 180), 12);
    expect(await address(p.page)).toContain('kd=0.25');
    await p.close();
  });

  it('closing a panel leaves no live buffers, vertex arrays, textures or programs', async () => {
    const p = await openPage('#/lambert');
    const open = await stats(p.page);
    // the exact sphere: one program and a vertex array with no buffers (gl_VertexID makes the triangle)
    expect(open.live.program).toBeGreaterThan(0);
    expect(open.live.vertexArray).toBeGreaterThan(0);
    await navigate(p.page, '#/');
    const closed = await stats(p.page);
    expect(closed.live).toEqual({ buffer: 0, vertexArray: 0, program: 0, shader: 0, texture: 0, framebuffer: 0, renderbuffer: 0, query: 0 });
    await p.close();
  });
});

describe('without WebGL2', () => {
  it('the diagram, plot and readouts still work and the view says in one sentence that it cannot draw', async () => {
    const { page } = await recordingPage();
    await page.evaluateOnNewDocument(() => {
      const orig = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
        if (type === 'webgl2' || type === 'webgl') return null;
        return (orig as (...a: unknown[]) => unknown).call(this, type, ...rest);
      } as typeof orig;
    });
    await page.goto(url('#/lambert?theta=60'));
    await waitReady(page);
    expect(await readout(page, 'ratio')).toBeCloseTo(0.5, 15);
    expect(await page.$('[data-plot="beam"]')).not.toBeNull();
    expect(await page.$('[data-plot="cosine"] path[data-layer="curve"]')).not.toBeNull();
    const msg = await page.$eval('.view-message', (e) => e.textContent ?? '');
    expect(msg).toMatch(/cannot draw/);
    expect((await notices(page)).some((n) => n.includes('WebGL2'))).toBe(true);
    await page.close();
  });
});
