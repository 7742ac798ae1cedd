/**
 * What a first visit downloads before the first frame (issue 19, "first frame over a real
 * network"; the figures: `node bench/first-frame-network.mjs`). Each check holds one response
 * back with request interception and looks at what the page does meanwhile: no timing.
 *   - a direct link to a panel asks for the panel's chunks while the lab's entry is still
 *     arriving (dist/route-preload.js, scripts/route-preload.ts);
 *   - the lit views of #/phong and #/lights draw before KaTeX has arrived; data-ready waits for
 *     the equation; KaTeX failing to load leaves a working panel and says so in the figure.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { HTTPRequest } from 'puppeteer';
import { describe, expect, inject, it } from 'vitest';
import { recordingPage, url, waitReady, type OpenPage } from './harness.ts';

/** The routes' lists as the build wrote them into dist/route-preload.js. */
function builtRoutes(): Record<string, string[]> {
  const src = readFileSync(join(inject('distDir'), 'route-preload.js'), 'utf8');
  const m = /var routes = (\{.*\});/.exec(src);
  if (!m) throw new Error('dist/route-preload.js has no routes table');
  return JSON.parse(m[1]!) as Record<string, string[]>;
}

/**
 * A page whose responses for URLs matching `hold` wait until release() (or are failed, with
 * fail: true); `seen` lists every URL requested, in order.
 */
async function holdingPage(hold: RegExp, o: { fail?: boolean } = {}): Promise<OpenPage & { seen: string[]; held: () => Promise<void>; release: () => void }> {
  const p = await recordingPage();
  const seen: string[] = [];
  const waiting: HTTPRequest[] = [];
  let released = false;
  let onHeld = (): void => {};
  const held = new Promise<void>((resolve) => (onHeld = resolve));
  await p.page.setRequestInterception(true);
  p.page.on('request', (r) => {
    seen.push(r.url());
    if (!hold.test(r.url())) return void r.continue();
    if (o.fail) return void r.abort('failed');
    if (released) return void r.continue();
    waiting.push(r);
    onHeld();
  });
  return {
    ...p,
    seen,
    held: () => held,
    release: () => {
      released = true;
      for (const r of waiting.splice(0)) void r.continue();
    },
  };
}

/** In the page, before its scripts: window.__drawn once any WebGL draw call has run. */
function noteDraws(): void {
  const proto = WebGL2RenderingContext.prototype;
  for (const name of ['drawArrays', 'drawElements'] as const) {
    const orig = proto[name] as (...a: unknown[]) => void;
    (proto as unknown as Record<string, unknown>)[name] = function (this: WebGL2RenderingContext, ...a: unknown[]) {
      (window as unknown as { __drawn?: boolean }).__drawn = true;
      return orig.apply(this, a);
    };
  }
}

describe('a direct link to a panel', () => {
  it('asks for the panel’s chunks while the lab’s entry script is held back', async () => {
    const routes = builtRoutes();
    expect(Object.keys(routes)).toContain('phong');
    const phong = routes.phong!;
    expect(phong[0], 'the panel’s own chunk comes first').toMatch(/^assets\/panel-phong-.+\.js$/);
    // the entry script (index.html's module script): the lab's own code cannot run while it is held
    const html = readFileSync(join(inject('distDir'), 'index.html'), 'utf8');
    const entry = /<script type="module"[^>]*src="\.\/(assets\/[^"]+\.js)"/.exec(html)?.[1];
    expect(entry).toBeDefined();
    const p = await holdingPage(new RegExp(`/${entry!.replace(/[.]/g, '\\.')}$`));
    // (the document cannot finish loading while its module script is held: do not wait for it)
    const loaded = p.page.goto(url('#/phong?n=40'), { waitUntil: 'load' });
    await p.held();
    // every chunk of the route is asked for, with the entry still on hold
    await p.page.waitForFunction((files: string[]) => files.every((f) => performance.getEntriesByType('resource').some((e) => e.name.endsWith('/' + f))), { polling: 50, timeout: 20_000 }, phong);
    expect(await p.page.$('[data-panel]'), 'nothing of the lab has run yet').toBeNull();
    p.release();
    await loaded;
    await waitReady(p.page);
    // the lab's own imports found those responses: each file was fetched once
    for (const f of phong) expect(p.seen.filter((u) => u.endsWith('/' + f)).length, f).toBe(1);
    await p.close();
  });

  it('to the home page, an unknown panel or an odd address announces nothing', async () => {
    const p = await recordingPage();
    for (const route of ['#/', '#/nosuch', '#/__proto__', '#/phong%22%3E', '#/phongx']) {
      await p.page.goto('about:blank');
      await p.page.goto(url(route), { waitUntil: 'domcontentloaded' });
      const added = await p.page.$$eval('link[rel=modulepreload]', (ls) => ls.map((l) => l.getAttribute('href') ?? '').filter((h) => /panel-/.test(h)));
      expect(added, route).toEqual([]);
    }
    await p.close();
  });
});

describe('KaTeX arrives after the first frame', () => {
  it.each(['phong', 'lights'])('#/%s draws its views while KaTeX is held back; data-ready waits for the equation', async (id) => {
    const p = await holdingPage(/\/assets\/katex-render-[^/]+\.js$/);
    await p.page.evaluateOnNewDocument(noteDraws);
    await p.page.goto(url(`#/${id}`), { waitUntil: 'load' });
    await p.held();
    await p.page.waitForFunction(() => (window as unknown as { __drawn?: boolean }).__drawn === true, { polling: 50, timeout: 30_000 });
    expect(await p.page.$eval('[data-equation-figure]', (e) => e.getAttribute('aria-busy'))).toBe('true');
    expect(await p.page.$('[data-panel][data-ready]'), 'not ready before the equation is typeset').toBeNull();
    p.release();
    await waitReady(p.page);
    expect(await p.page.$eval('[data-equation-figure]', (e) => e.hasAttribute('aria-busy'))).toBe(false);
    expect(await p.page.$eval('[data-equation="numbers"] .katex-html', (e) => e.textContent ?? '')).toContain('=');
    await p.close();
  });

  it('KaTeX failing to load: the panel works and the figure says why it has no equation', async () => {
    const p = await holdingPage(/\/assets\/katex-render-[^/]+\.js$/, { fail: true });
    p.expectErrors(); // the browser logs the failed request itself
    await p.page.goto(url('#/phong?n=40'), { waitUntil: 'load' });
    await waitReady(p.page);
    const text = await p.page.$eval('[data-equation="symbolic"]', (e) => e.textContent ?? '');
    expect(text).toMatch(/could not be typeset: KaTeX did not load/);
    expect(await p.page.$eval('[data-readout="phong"]', (e) => e.getAttribute('data-value'))).not.toBeNull();
    expect(p.errors.every((e) => /Failed to load resource|katex-render/.test(e)), p.errors.join('\n')).toBe(true);
    await p.close();
  });
});
