import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import puppeteer from 'puppeteer';
import { describe, expect, inject, it } from 'vitest';
import { chromiumArgs, headlessFor } from './browser-path.ts';
import { navigate, notices, openPage, readView, recordingPage, url, waitReady } from './harness.ts';
import { visitRoutes } from './in-page.ts';
import { afterNextFrame, badReadouts, fuzzSettings, JUNK, liveTotal, panelIds, pick, rng, SMALL, stats } from './robust-util.ts';
import { serveStatic } from './server.ts';

/**
 * What the page's heap still holds after a full garbage collection: the live objects of the
 * kinds a panel makes and must let go (Runtime.queryObjects counts them exactly, attached to
 * the document or not), and the listeners on window and document.
 */
async function retained(page: import('puppeteer').Page, cdp: import('puppeteer').CDPSession): Promise<Record<string, number>> {
  // work the closed panel had in flight (a measurement awaiting its GPU query) ends first
  await page.evaluate(() => new Promise<void>((resolve) => requestIdleCallback(() => resolve(), { timeout: 2000 })));
  // (Blink's DOM objects die over more than one collection: a detached tree's wrappers, then its nodes)
  for (let i = 0; i < 4; i++) await cdp.send('HeapProfiler.collectGarbage');
  const out: Record<string, number> = {};
  for (const name of ['HTMLCanvasElement', 'WebGL2RenderingContext', 'Element', 'ResizeObserver', 'MutationObserver', 'IntersectionObserver', 'AbortController']) {
    const proto = await page.evaluateHandle((n) => (window as unknown as Record<string, { prototype: object }>)[n]!.prototype, name);
    const objects = await page.queryObjects(proto);
    out[name] = await objects.evaluate((xs) => xs.length);
    await objects.dispose();
    await proto.dispose();
  }
  for (const target of ['window', 'document']) {
    const { result } = await cdp.send('Runtime.evaluate', { expression: target });
    const { listeners } = await cdp.send('DOMDebugger.getEventListeners', { objectId: result.objectId! });
    out[`${target} listeners`] = listeners.length;
    await cdp.send('Runtime.releaseObject', { objectId: result.objectId! });
  }
  return out;
}

describe('hostile addresses', () => {
  it('at least 500 malformed routes each give a working panel and never run anything', async () => {
    const p = await openPage('#/', SMALL);
    const ids = await panelIds(p.page);
    const r = rng(20261213);
    const routes: string[] = [];
    const names = ['theta', 'kd', 'n', 'model', 'light', 'clamp', 'gamma', 'embed', 'x', '', '=', 'theta[]', 'ТЕТА', '<b>'];
    for (const id of ids) {
      for (const j of JUNK) {
        routes.push(`#/${id}?${pick(r, names)}=${encodeURIComponent(j)}`);
        routes.push(`#/${id}?${pick(r, names)}=${j}`);
      }
      routes.push(`#/${id}?theta`, `#/${id}?=&=&&`, `#/${id}?theta=1&theta=2&theta=`, `#/${id}?${'a=1&'.repeat(300)}`, `#/${id}/`, `#/${id}?gamma=1&embed=1`);
    }
    while (routes.length < 500) {
      const id = r() < 0.9 ? pick(r, ids) : pick(r, ['nosuch', '<script>', '..', '%2e%2e', 'lambert/../phong', '']);
      const parts: string[] = [];
      for (let k = Math.floor(r() * 4); k >= 0; k--) parts.push(`${pick(r, names)}${r() < 0.1 ? '' : '='}${encodeURIComponent(pick(r, JUNK))}`);
      routes.push(`#/${id}?${parts.join('&')}`);
    }
    expect(routes.length).toBeGreaterThanOrEqual(500);
    // each address checked inside the page (tests/browser/in-page.ts): the same waits as
    // navigate(), without four round trips per address (54 s → see the closing note of issue 19)
    const reports = await visitRoutes(p.page, routes);
    expect(reports.length, 'every address was visited').toBe(routes.length);
    for (const r of reports) {
      expect(r.hung, `${r.route}: data-ready came on #/${r.panel}`).toBe(false);
      expect(r.pwned, `${r.route}: nothing in the address ran`).toBe(false);
      expect(r.injected, `${r.route}: no markup from the address became elements`).toBe(false);
      expect(r.badReadouts, r.route).toEqual([]);
    }
    console.log(`hostile addresses tried: ${reports.length}`);
    await p.close();
  }, 15 * 60_000);
});

/**
 * A batch of in-page actions: controls set to random values (ends included), number boxes
 * given junk, route changes. Each waits for data-ready and checks the readouts. Runs inside
 * the page so that thousands of actions stay fast; returns what it did, or the failure.
 */
/**
 * How long one action may take to reach data-ready before the fuzzer calls it a hang. The
 * slowest real action is the accuracy panel's sweep at size=512: 34-45 s on this 2-core machine
 * while other test runs shared it (20 s, the old limit, failed there without any fault).
 */
const HANG_MS = 120_000;

async function inPageBatch(page: import('puppeteer').Page, seed: number, n: number, ids: string[], junk: string[], hangMs: number): Promise<{ done: string[]; costs: Array<[string, number]>; error?: string }> {
  return page.evaluate(
    async (seed, n, ids, junk, hangMs) => {
      let a = seed >>> 0;
      const r = (): number => {
        a = (a + 0x6d2b79f5) >>> 0;
        let t = a;
        t = Math.imul(t ^ (t >>> 15), t | 1);
        t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
        return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
      };
      const pick = <T,>(xs: readonly T[]): T => xs[Math.floor(r() * xs.length)]!;
      const ready = (): Promise<boolean> =>
        new Promise((resolve) => {
          const ok = (): boolean => !!document.querySelector('[data-panel][data-ready]');
          if (ok()) return resolve(true);
          const t = setTimeout(() => (mo.disconnect(), resolve(false)), hangMs);
          const mo = new MutationObserver(() => {
            if (ok()) {
              clearTimeout(t);
              mo.disconnect();
              resolve(true);
            }
          });
          mo.observe(document.body, { attributes: true, subtree: true, childList: true });
        });
      const done: string[] = [];
      // [panel shown after the action, ms until it was ready and checked]
      const costs: Array<[string, number]> = [];
      const shown = (): string => document.querySelector('[data-panel]')?.getAttribute('data-panel') ?? '?';
      for (let i = 0; i < n; i++) {
        const t0 = performance.now();
        let desc: string;
        // 94 % control changes, 6 % route changes: a route change opens a panel, about 4× a
        // change's cost (SwiftShader compiles each program on its first draw), and at 15 % the
        // opens took 43 % of the run while each panel visit got fewer changes (1,000 actions,
        // seed 20261220; three seeds: 73.6, 69.7, 73.6 s at 15 %, 63.7, 68.1, 49.8 s at 6 %)
        if (r() < 0.94) {
          const controls = [...document.querySelectorAll<HTMLInputElement | HTMLSelectElement>('form.controls input[name], form.controls select[name]')];
          if (!controls.length) continue;
          const el = pick(controls);
          if (el instanceof HTMLSelectElement) {
            el.value = pick([...el.options].map((o) => o.value));
            el.dispatchEvent(new Event('change', { bubbles: true }));
          } else if (el.type === 'checkbox') {
            el.checked = !el.checked;
            el.dispatchEvent(new Event('change', { bubbles: true }));
          } else {
            let v: string;
            if (el.type === 'range') {
              const lo = Number(el.min), hi = Number(el.max);
              v = String(r() < 0.3 ? pick([lo, hi]) : lo + r() * (hi - lo));
            } else if (el.type === 'color') v = '#' + Math.floor(r() * 0xffffff).toString(16).padStart(6, '0');
            else v = r() < 0.5 ? pick(junk) : String((r() - 0.5) * 10 ** Math.floor(r() * 8));
            el.value = v;
            el.dispatchEvent(new Event('input', { bubbles: true }));
            el.dispatchEvent(new Event('change', { bubbles: true }));
          }
          desc = `set ${el.name} = ${JSON.stringify(el.value).slice(0, 50)}`;
        } else {
          const route = `#/${pick(ids)}${r() < 0.5 ? '' : `?${pick(['theta', 'n', 'kd', 'gamma', 'model'])}=${encodeURIComponent(pick(junk))}`}`;
          // wait until the router has handled the change (its listener runs first), so that
          // ready() below cannot see the previous state's data-ready; an unchanged hash changes nothing
          const before = location.hash;
          let onChange = (): void => {};
          const handled = new Promise<void>((res) => (onChange = res));
          window.addEventListener('hashchange', onChange, { once: true });
          location.hash = route;
          if (location.hash !== before) await handled;
          else window.removeEventListener('hashchange', onChange);
          desc = `route ${route.slice(0, 60)}`;
        }
        done.push(desc);
        if (!(await ready())) return { done, costs, error: 'data-ready never came back' };
        const bad = [...document.querySelectorAll('[data-readout]')].filter((e) => !e.closest('[hidden]') && !Number.isFinite(Number((e.getAttribute('data-value') ?? '').trim() || 'none')));
        costs.push([`${shown()}${desc.startsWith('route') ? ' (opened)' : ''}`, performance.now() - t0]);
        if (bad.length) return { done, costs, error: `non-finite readouts: ${bad.map((e) => `${e.getAttribute('data-readout')}=${e.getAttribute('data-value')}`).join(', ')}` };
      }
      return { done, costs };
    },
    seed,
    n,
    ids,
    junk,
    hangMs,
  );
}

describe('UI fuzzer', () => {
  const { actions, seed } = fuzzSettings(process.env);
  it(`survives ${actions} seeded random actions on every panel (seed printed for replay)`, async () => {
    const replay = `npm run fuzz -- --actions ${actions} --seed ${seed}`;
    console.log(`fuzz seed ${seed}, ${actions} actions (replay: ${replay})`);
    const r = rng(seed);
    const p = await openPage('#/');
    const ids = await panelIds(p.page);
    const log: string[] = [];
    let count = 0;
    await navigate(p.page, `#/${ids[0]}`);
    const started = Date.now();
    const costs = new Map<string, { n: number; ms: number }>();
    const perPanel = (): string => `fuzz cost per action (panel shown after it: actions × mean): ${[...costs].map(([panel, c]) => `${panel || 'home'} ${c.n} × ${(c.ms / c.n).toFixed(0)} ms`).join(', ')}`;
    const cost = (panel: string, ms: number): void => {
      const c = costs.get(panel) ?? { n: 0, ms: 0 };
      costs.set(panel, { n: c.n + 1, ms: c.ms + ms });
    };
    const fail = (what: string): string => `${perPanel()}\nseed ${seed}, action ${count}: ${what}\nreplay: ${replay}\nlast actions:\n${log.slice(-8).join('\n')}`;
    let reported = 0;
    while (count < actions) {
      if (count - reported >= 500) {
        reported = count;
        console.log(`fuzz: ${count} actions, ${((Date.now() - started) / 1000).toFixed(0)} s`);
      }
      const kind = r();
      const t0 = Date.now();
      let desc = '';
      if (kind < 0.7) {
        const n = Math.min(20, actions - count);
        const b = await inPageBatch(p.page, Math.floor(r() * 2 ** 31), n, ids, JUNK, HANG_MS);
        count += b.done.length;
        log.push(...b.done);
        for (const [panel, ms] of b.costs) cost(panel, ms);
        if (b.error) throw new Error(fail(b.error));
        if (p.errors.length) throw new Error(fail(p.errors.join('\n')));
        if (!b.done.length) count++;
        continue;
      }
      count++;
      if (kind < 0.8) {
        // real key presses on whatever can take focus
        const focusables = await p.page.$$('[data-panel] input, [data-panel] select, [data-panel] button, [data-panel] [tabindex="0"]');
        if (focusables.length) await pick(r, focusables).evaluate((e) => (e as HTMLElement).focus());
        const key = pick(r, ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'Home', 'End', 'PageUp', 'PageDown', 'Space', 'Enter', 'Tab', 'Escape']);
        desc = `key ${key}`;
        await p.page.keyboard.press(key as never);
      } else if (kind < 0.95) {
        // a real drag across a diagram, a plot, a view or a handle
        const targets = await p.page.$$('[data-plot], canvas[data-view], [data-panel] .handle');
        const box = targets.length ? await pick(r, targets).boundingBox() : null;
        if (!box) continue;
        const pt = (): [number, number] => [box.x + r() * box.width, box.y + r() * box.height];
        const [x0, y0] = pt(), [x1, y1] = pt();
        desc = `drag ${x0.toFixed(0)},${y0.toFixed(0)} → ${x1.toFixed(0)},${y1.toFixed(0)}`;
        await p.page.mouse.move(x0, y0);
        await p.page.mouse.down();
        await p.page.mouse.move(x1, y1, { steps: 3 });
        await p.page.mouse.up();
      } else {
        // the panel sees a new size in its ResizeObserver, which runs in the next frame: wait two
        // frames so that waitReady below cannot see data-ready from before the resize
        const width = 320 + Math.floor(r() * 1400), height = 320 + Math.floor(r() * 900), dpr = pick(r, [1, 1, 1.5, 2]);
        desc = `viewport ${width}×${height} @${dpr}`;
        await p.page.setViewport({ width, height, deviceScaleFactor: dpr });
        await afterNextFrame(p.page);
      }
      log.push(desc);
      try {
        await waitReady(p.page, HANG_MS);
      } catch {
        throw new Error(fail('data-ready never came back'));
      }
      const bad = await badReadouts(p.page);
      if (bad.length) throw new Error(fail(`non-finite readouts ${bad.join(', ')}`));
      if (p.errors.length) throw new Error(fail(p.errors.join('\n')));
      cost(await p.page.evaluate(() => document.querySelector('[data-panel]')?.getAttribute('data-panel') ?? '?'), Date.now() - t0);
    }
    console.log(perPanel());
    expect(await badReadouts(p.page)).toEqual([]);
    console.log(`fuzzed ${count} actions over ${ids.length} panels, seed ${seed}`);
    await p.close();
  }, Math.max(10 * 60_000, actions * 2_000)); // a slow action takes 1-4 s; most take far less
});

describe('lost context', () => {
  it('says so, then rebuilds and draws a frame identical to the one before the loss', async () => {
    const p = await openPage('#/', SMALL);
    for (const id of await panelIds(p.page)) {
      await navigate(p.page, `#/${id}`);
      const views = await p.page.$$eval('canvas[data-view]', (cs) => cs.map((c) => (c as HTMLCanvasElement).dataset.view!));
      for (const name of views) {
        const before = await readView(p.page, name);
        await p.page.evaluate((n) => {
          const c = document.querySelector(`canvas[data-view="${n}"]`) as HTMLCanvasElement;
          (window as unknown as { __lose: WEBGL_lose_context }).__lose = c.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
          (window as unknown as { __lose: WEBGL_lose_context }).__lose.loseContext();
        }, name);
        await p.page.waitForFunction(() => [...document.querySelectorAll('[role="alert"] .notice')].some((e) => /lost/.test(e.textContent ?? '')), { polling: 'mutation' });
        await p.page.evaluate(() => (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext());
        await p.page.waitForFunction(() => ![...document.querySelectorAll('[role="alert"] .notice')].some((e) => /lost/.test(e.textContent ?? '')), { polling: 'mutation' });
        await waitReady(p.page);
        const after = await readView(p.page, name);
        expect(after.width).toBe(before.width);
        let diff = 0;
        for (let i = 0; i < after.data.length; i++) if (after.data[i] !== before.data[i]) diff++;
        expect(diff, `${id}/${name}: pixels that changed across the loss`).toBe(0);
      }
    }
    await p.close();
  });
});

describe('no leaks', () => {
  it('opening and closing every panel leaves no GL object, canvas, context, observer or listener behind, nor its elements', async () => {
    const p = await openPage('#/', SMALL);
    const ids = await panelIds(p.page);
    const cdp = await p.page.createCDPSession();
    const round = async (): Promise<void> => {
      for (const id of ids) await navigate(p.page, `#/${id}`);
      await navigate(p.page, '#/');
    };
    // one round first: what a panel allocates once for the page (its chunk's module state,
    // shared caches) stays, and is in the baseline
    await round();
    const before = await retained(p.page, cdp);
    const live0 = await stats(p.page);
    await round();
    await round();
    const after = await retained(p.page, cdp);
    const live1 = await stats(p.page);
    console.log(`before: ${JSON.stringify(before)}; after ${2 * (ids.length + 1)} more switches: ${JSON.stringify(after)}; live GL objects ${liveTotal(live0)} → ${liveTotal(live1)}`);
    expect(live1.live).toEqual(live0.live);
    expect(liveTotal(live1)).toBe(0);
    // exact: a panel that keeps one canvas, context, observer or listener per visit shows here
    const { Element: elements0, ...exact0 } = before;
    const { Element: elements1, ...exact1 } = after;
    expect(exact1).toEqual(exact0);
    // no closed panel's canvas stays: CodeMirror's module-level scratch Range keeps the last
    // editor's own two elements (src/panels/shader/editor.ts), no longer the panel around it
    expect(after.HTMLCanvasElement, 'the home page has no canvas, and no closed panel keeps one').toBe(0);
    expect(after.WebGL2RenderingContext, 'no context outlives its panel').toBe(0);
    // detached elements: within one home page's worth (≈ 45), which a collection sometimes still
    // finds, from one measurement to the next; a section kept per switch would add over a thousand
    expect(elements1! - elements0!, `elements ${elements0} → ${elements1}`).toBeLessThanOrEqual(60);
    await p.close();
  }, 5 * 60_000);
});

describe('a shader that fails to compile', () => {
  it('shows a readable error in the view, naming the chunk and line, and the rest of the panel works', async () => {
    const dist = inject('distDir');
    const assets = join(dist, 'assets');
    const file = readdirSync(assets).find((f) => f.endsWith('.js') && readFileSync(join(assets, f), 'utf8').includes('float lambertTerm'));
    expect(file, 'the lambert chunk module').toBeDefined();
    const broken = readFileSync(join(assets, file!), 'utf8').replace('return NoL > 0.0 ? NoL : 0.0;', 'return NoL > 0.0 ? NoL : notDeclared;');
    expect(broken, 'the test must actually break the chunk').toContain('notDeclared');
    const { page } = await recordingPage();
    // no cache: the suite's server lets hashed assets be cached, and the chunk must be the broken one
    await page.setCacheEnabled(false);
    await page.setRequestInterception(true);
    page.on('request', (req) => {
      if (req.url().endsWith(`/assets/${file}`)) void req.respond({ status: 200, contentType: 'text/javascript', body: broken });
      else void req.continue();
    });
    await page.goto(url('#/lambert?theta=60'));
    await waitReady(page);
    const msg = (await page.$$eval('.view-message', (els) => els.map((e) => e.textContent ?? ''))).join(' ');
    expect(msg).toMatch(/did not compile/);
    expect(msg).toMatch(/chunks\/lambert\.glsl:\d+/);
    expect(msg).toContain('notDeclared');
    expect((await notices(page)).some((n) => /did not compile/.test(n))).toBe(true);
    // the rest works
    expect(Number(await page.$eval('[data-readout="ratio"]', (e) => (e as HTMLElement).dataset.value))).toBeCloseTo(0.5, 15);
    await page.$eval('input[type="number"][name="theta"]', (e) => {
      (e as HTMLInputElement).value = '0';
      e.dispatchEvent(new Event('change'));
    });
    await waitReady(page);
    expect(Number(await page.$eval('[data-readout="ratio"]', (e) => (e as HTMLElement).dataset.value))).toBe(1);
    await page.close();
  });
});

describe('strict Content-Security-Policy', () => {
  it('every panel works with no violation', async () => {
    const csp = "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:";
    const server = await serveStatic(inject('distDir'), { 'content-security-policy': csp });
    const { page } = await recordingPage();
    await page.evaluateOnNewDocument(() => {
      (window as unknown as { __violations: string[] }).__violations = [];
      document.addEventListener('securitypolicyviolation', (e) => (window as unknown as { __violations: string[] }).__violations.push(`${e.violatedDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}`));
    });
    await page.goto(`${server.url}/index.html#/`);
    await waitReady(page);
    const ids = await panelIds(page);
    for (const id of ids) {
      await navigate(page, `#/${id}`);
      expect(await page.$$eval('[data-readout]', (e) => e.length), id).toBeGreaterThan(0);
      expect(await badReadouts(page), id).toEqual([]);
    }
    expect(await page.evaluate(() => (window as unknown as { __violations: string[] }).__violations)).toEqual([]);
    await page.close();
    await server.close();
  });
});

describe('no WebGL2 at all (Chromium with --disable-webgl)', () => {
  it('every panel opens, its plots and diagrams work, each view says it cannot draw here', async () => {
    const browser = await puppeteer.launch({ executablePath: inject('browserPath'), headless: headlessFor(inject('browserPath')), args: chromiumArgs(['--disable-webgl', '--disable-webgl2']) });
    try {
      const { page } = await recordingPage({ browser });
      await page.goto(url('#/'));
      await waitReady(page);
      expect(await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2'))).toBe(false);
      for (const id of await panelIds(page)) {
        await navigate(page, `#/${id}`);
        const plots = await page.$$eval('[data-plot]', (e) => e.length);
        const messages = await page.$$eval('.view-message', (els) => els.map((e) => e.textContent ?? ''));
        // one sentence per WebGL view (#/raster has none: its pixel grid is SVG), and something
        // on screen: its plots and diagrams, or (#/npr, views only) the sentences themselves
        expect(messages.length, id).toBe(await page.$$eval('[data-panel] figure.view', (e) => e.length));
        expect(plots + messages.length, id).toBeGreaterThan(0);
        for (const m of messages) expect(m, id).toMatch(/cannot draw/);
        expect(await badReadouts(page), id).toEqual([]);
      }
    } finally {
      await browser.close();
    }
  });
});
