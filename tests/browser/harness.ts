import puppeteer, { type Browser, type Page } from 'puppeteer';
import { inject } from 'vitest';
import { parseRoute } from '../../src/params/url.ts';

let browser: Browser | null = null;

export async function connect(): Promise<Browser> {
  if (!browser || !browser.connected) browser = await puppeteer.connect({ browserWSEndpoint: inject('wsEndpoint'), defaultViewport: null });
  return browser;
}

export function url(route: string): string {
  return `${inject('baseUrl')}/index.html${route}`;
}

export interface OpenPage {
  page: Page;
  /** console errors and uncaught exceptions seen so far */
  errors: string[];
  /** URLs the page requested */
  requests: string[];
  /**
   * This test checks this page's errors itself (it expects some): the shared check after the
   * test (tests/browser/setup.ts) leaves the errors recorded during this test alone.
   */
  expectErrors(): void;
  close(): Promise<void>;
}

interface Tracked {
  open: OpenPage;
  /** the page was closed (or handed back for the next test), last at this address */
  closedAt: string | null;
  /** errors[0..checked) were seen by an earlier check */
  checked: number;
  expected: boolean;
}

/** Every page opened through the harness in this test file, until the check after its close. */
const tracked: Tracked[] = [];

/**
 * A new, blank page at a fixed size (device pixel ratio 1) that records console errors,
 * uncaught exceptions and requests; in the shared browser unless another is given. Set up
 * interception or init scripts on it, then navigate. Any error it records fails the test that
 * was running (see assertNoPageErrors), unless the test called expectErrors(). No service
 * worker unless `serviceWorker` asks for one (below).
 */
export async function recordingPage(o: { width?: number; height?: number; browser?: Browser; serviceWorker?: boolean } = {}): Promise<OpenPage> {
  const b = o.browser ?? (await connect());
  // no service worker unless asked for (noServiceWorker, below)
  const page = await freshPage(b, { serviceWorker: o.serviceWorker });
  await page.setViewport({ width: o.width ?? 1280, height: o.height ?? 900, deviceScaleFactor: 1 });
  const errors: string[] = [];
  const requests: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console.error: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`uncaught: ${e instanceof Error ? e.message : String(e)}`));
  page.on('request', (r) => requests.push(r.url()));
  const t: Tracked = {
    open: { page, errors, requests, expectErrors: () => void (t.expected = true), close: () => page.close() },
    closedAt: null,
    checked: 0,
    expected: false,
  };
  // a closed page may be handed to the next test (freshPage): remember where this one left it
  const handBack = page.close.bind(page);
  page.close = async (options?: { runBeforeUnload?: boolean }) => {
    t.closedAt ??= page.url();
    await handBack(options);
  };
  tracked.push(t);
  return t.open;
}

/**
 * Called after every browser test (tests/browser/setup.ts): throws when a page opened through
 * the harness recorded a console error or an uncaught exception during the test, unless the
 * test said it expects them. Closed pages are checked once more, then forgotten.
 */
export function assertNoPageErrors(): void {
  const found: string[] = [];
  for (const t of [...tracked]) {
    const fresh = t.open.errors.slice(t.checked);
    t.checked = t.open.errors.length;
    const closed = t.closedAt !== null || t.open.page.isClosed();
    if (!t.expected) for (const e of fresh) found.push(`${closed ? '(closed page) ' : ''}${t.closedAt ?? t.open.page.url()}: ${e}`);
    t.expected = false;
    if (closed) tracked.splice(tracked.indexOf(t), 1);
  }
  if (found.length) throw new Error(`the page recorded ${found.length} console error(s) or uncaught exception(s):\n${found.join('\n')}`);
}

/**
 * Called after each browser test file (tests/browser/setup.ts): closes the harness pages the file
 * left open and returns where they were. A page left open in the default context would send
 * every later file's pages to contexts of their own (freshPage), at about twice the cost.
 */
export async function closeLeftoverPages(): Promise<string[]> {
  const left = tracked.filter((t) => t.closedAt === null && !t.open.page.isClosed());
  const where = left.map((t) => t.open.page.url());
  for (const t of left) await t.open.close();
  return where;
}

/** Pages freshPage() opened in a browser's default context and that are not closed yet. */
const inDefault = new WeakMap<Browser, Set<Page>>();

/**
 * Pages a test closed in a browser's default context, kept for the next test: on about:blank,
 * their storage cleared, the test's listeners removed. A new tab cost about 150 ms here
 * (`newPage`, median of 8) and its close 55 ms, on every test that opens a page.
 */
const spare = new WeakMap<Browser, Page[]>();

/**
 * Page methods after which a page is not handed to another test (it is really closed): they
 * leave state that survives a navigation (init scripts, interception, emulation, a CDP session
 * that could have changed anything).
 */
const LASTING = ['evaluateOnNewDocument', 'setRequestInterception', 'emulate', 'emulateMediaFeatures', 'emulateMediaType', 'emulateCPUThrottling', 'emulateNetworkConditions', 'emulateTimezone', 'emulateVisionDeficiency', 'emulateIdleState', 'setOfflineMode', 'setJavaScriptEnabled', 'setCacheEnabled', 'setBypassCSP', 'setUserAgent', 'setExtraHTTPHeaders', 'createCDPSession', 'exposeFunction', 'setGeolocation', 'authenticate', 'setCookie', 'setDefaultTimeout', 'setDefaultNavigationTimeout'] as const;

interface Reuse {
  /** a method in LASTING was called since the page was handed out */
  lasting: boolean;
  /** listeners a test added since the page was handed out */
  listeners: Array<[string, (...a: never[]) => unknown]>;
  /** the page's own createCDPSession (for the harness's storage clearing) and close */
  cdp: () => Promise<import('puppeteer').CDPSession>;
  close: (options?: { runBeforeUnload?: boolean }) => Promise<void>;
}
const reuse = new WeakMap<Page, Reuse>();

/** Watch a new default-context page: which lasting calls and listeners a test makes on it. */
function watch(page: Page): Reuse {
  const r: Reuse = { lasting: false, listeners: [], cdp: page.createCDPSession.bind(page), close: page.close.bind(page) };
  const p = page as unknown as Record<string, (...a: unknown[]) => unknown>;
  for (const m of LASTING) {
    const f = p[m]!.bind(page);
    p[m] = (...a: unknown[]) => ((r.lasting = true), f(...a));
  }
  for (const m of ['on', 'once'] as const) {
    const f = p[m]!.bind(page);
    p[m] = (type: unknown, handler: unknown) => (r.listeners.push([type as string, handler as never]), f(type, handler));
  }
  reuse.set(page, r);
  return r;
}

/**
 * A page whose storage starts empty (the lab remembers the theme and layout on this browser,
 * and one test's choice must not leak into the next).
 *
 * When no other page is open in the browser's default context, the page opens there, and its
 * origins' storage (localStorage, service workers, caches, IndexedDB) is cleared when it opens
 * and again when it closes. A context of its own would also start empty, but each one starts
 * with empty GPU program and font caches and a new renderer: on this machine a page cost about
 * 1.29 s from creation to close that way against 0.68 s in the default context (`#/lambert`,
 * median of 8, newPage 480 → 183 ms, first frame 370 → 228 ms; a throwaway script). Alternating
 * runs of `npx vitest run --project browser` on six page-heavy files (a11y, figure-text,
 * questions, lecture, foundation, reflect): 159 and 146 s with a context per page, 117 and 101 s
 * this way; a11y + robust: 260 s against 201 s (the robust file's long-lived pages no slower). While
 * another page is open there (a test that keeps two pages), the new page gets a context of its
 * own, as before, so that two open pages never share storage; so does every Firefox page.
 *
 * A default-context page a test closes is kept for the next one (see `spare`) unless the test
 * changed something a navigation keeps (LASTING) or asked for a service worker: the next test
 * gets it on about:blank, storage cleared, with no listener but its own. Chromium runs with no
 * back/forward cache (browser-path.ts), so the page left behind is gone, not frozen.
 */
export async function freshPage(b: Browser, o: { serviceWorker?: boolean } = {}): Promise<Page> {
  const mine = inDefault.get(b) ?? new Set<Page>();
  inDefault.set(b, mine);
  for (const p of mine) if (p.isClosed()) mine.delete(p);
  const kept = spare.get(b) ?? [];
  spare.set(b, kept);
  // puppeteer's first tab stays on about:blank, and so do kept pages; any other page there is a test's
  const others = (await b.defaultBrowserContext().pages()).filter((p) => !p.isClosed() && (mine.has(p) || p.url() !== 'about:blank'));
  // clearing storage takes Chromium's protocol (Firefox speaks WebDriver BiDi here)
  if (others.length > 0 || /firefox/i.test(await b.version())) {
    const context = await b.createBrowserContext();
    const page = await context.newPage();
    if (!o.serviceWorker) await noServiceWorker(page);
    const close = page.close.bind(page);
    page.close = async (options?: { runBeforeUnload?: boolean }) => {
      await close(options);
      await context.close();
    };
    return page;
  }
  let page = o.serviceWorker ? undefined : kept.pop();
  while (page?.isClosed()) page = kept.pop();
  let r: Reuse;
  if (page) r = reuse.get(page)!;
  else {
    page = await b.newPage();
    if (!o.serviceWorker) await noServiceWorker(page);
    r = watch(page);
    if (o.serviceWorker) r.lasting = true; // its worker outlives the navigation: never kept
  }
  const it = page;
  mine.add(it);
  const origins = new Set<string>([new URL(inject('baseUrl')).origin]);
  // (the lab writes nothing while a page closes: no unload or pagehide handler)
  const clear = async (): Promise<void> => {
    const cdp = await r.cdp();
    for (const origin of origins) await cdp.send('Storage.clearDataForOrigin', { origin, storageTypes: 'all' });
    await cdp.detach();
  };
  await clear();
  const onNavigated = (f: import('puppeteer').Frame): void => {
    const u = f.url();
    if (/^https?:/.test(u)) origins.add(new URL(u).origin);
  };
  it.on('framenavigated', onNavigated); // recorded by watch(): removed on close, as the test's are
  const close = r.close;
  let done = false;
  it.close = async (options?: { runBeforeUnload?: boolean }) => {
    if (done || it.isClosed()) return;
    done = true;
    await clear();
    mine.delete(it);
    if (r.lasting || options?.runBeforeUnload) {
      await close(options);
      return;
    }
    for (const [type, handler] of r.listeners.splice(0)) it.off(type as never, handler as never);
    await it.goto('about:blank');
    kept.push(it);
  };
  return it;
}

/**
 * The lab registers its service worker 3 s after the first frame, which then fetches and caches
 * the whole site (src/shell/offline.ts): on every page that stays open that long, and again
 * after each storage clear. Only tests of the offline cache want that (serviceWorker: true);
 * elsewhere the page has no navigator.serviceWorker, as in a browser without one.
 */
async function noServiceWorker(page: Page): Promise<void> {
  await page.evaluateOnNewDocument(() => void delete (Navigator.prototype as unknown as { serviceWorker?: unknown }).serviceWorker);
}

export async function openPage(route: string, o: { width?: number; height?: number; waitReady?: boolean } = {}): Promise<OpenPage> {
  const p = await recordingPage(o);
  await p.page.goto(url(route), { waitUntil: 'load' });
  if (o.waitReady !== false) await waitReady(p.page);
  return p;
}

/**
 * The address once it shows the open panel's state. A change reaches the address once the
 * changes have rested 200 ms (in a burst, at most a second later; src/main.ts, setAddress), so
 * read at once after a change it can still show the one before. Waits until it is the panel's own query (MountedPanel.query), then returns it.
 */
export async function address(page: Page, timeout = 5_000): Promise<string> {
  await page.waitForFunction(
    () => {
      const m = (window as unknown as { __shadingLab: { panel(): { root: HTMLElement; query(): string } | null } }).__shadingLab.panel();
      if (!m) return true;
      const q = m.query();
      return location.hash === `#/${m.root.dataset.panel}${q ? `?${q}` : ''}`;
    },
    { polling: 'raf', timeout },
  );
  return page.evaluate(() => location.hash);
}

/** Wait until the panel (or the home page) says every view shows the current state. */
export async function waitReady(page: Page, timeout = 60_000): Promise<void> {
  await page.waitForFunction(() => !!document.querySelector('[data-panel][data-ready]'), { timeout, polling: 'mutation' });
}

/**
 * The number a readout shows (its data-value). Throws when the readout is not on the page or
 * has no number: a missing or empty data-value must fail the read, never read as 0.
 */
export async function readout(page: Page, name: string): Promise<number> {
  const el = await page.$(`[data-readout="${name}"]`);
  if (!el) throw new Error(`readout "${name}": no [data-readout="${name}"] on the page`);
  const v = await el.evaluate((e) => e.getAttribute('data-value'));
  await el.dispose();
  if (v === null) throw new Error(`readout "${name}": it has no data-value`);
  // Number() reads '' and ' ' as 0; a readout with no text is not a zero
  if (v.trim() === '' || Number.isNaN(Number(v))) throw new Error(`readout "${name}": data-value ${JSON.stringify(v)} is not a number`);
  return Number(v);
}

export interface Frame {
  width: number;
  height: number;
  data: Uint8Array;
}

/**
 * Note which views draw from now on (any draw call on their canvas, by data-view name). The
 * function returned gives the views drawn since its last call, sorted, and starts again.
 */
export async function watchDraws(page: Page): Promise<() => Promise<string[]>> {
  await page.evaluate(() => {
    const w = window as unknown as { __drawn: Set<string> };
    w.__drawn = new Set();
    const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
    for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements']) {
      const f = proto[name]!;
      proto[name] = function (this: WebGL2RenderingContext, ...a: unknown[]) {
        w.__drawn.add((this.canvas as HTMLCanvasElement).dataset.view ?? '?');
        return f.apply(this, a);
      };
    }
  });
  return () => page.evaluate(() => {
    const w = window as unknown as { __drawn: Set<string> };
    const d = [...w.__drawn].sort();
    w.__drawn = new Set();
    return d;
  });
}

/**
 * A view's picture as the page shows it (a screenshot: not a fresh draw, as readView makes), base64 PNG.
 * Taken inside the viewport (the view is scrolled into it first). Puppeteer's default for an
 * element, captureBeyondViewport, has Chromium emulate another view size during the capture; on
 * a loaded machine the page got a frame at that size (the body 1 px wide, then 1280 px again) and
 * redrew every view twice, which a test that counts draws (lights.test.ts, a probe moved) saw as
 * the panel's own redraw: CI failed on it once, and 2 runs of 3 failed here with both cores busy.
 */
export async function shownPicture(page: Page, name: string): Promise<string> {
  const el = await page.$(`canvas[data-view="${name}"]`);
  if (!el) throw new Error(`no view named ${name}`);
  const box = await el.evaluate((e) => {
    e.scrollIntoView({ block: 'nearest', inline: 'nearest' });
    const r = e.getBoundingClientRect();
    return { top: r.top, bottom: r.bottom, left: r.left, right: r.right, vw: innerWidth, vh: innerHeight };
  });
  if (box.top < 0 || box.left < 0 || box.bottom > box.vh || box.right > box.vw) throw new Error(`view ${name} does not fit in the viewport (${box.vw}×${box.vh}): its picture would be cut`);
  return Buffer.from(await el.screenshot({ encoding: 'binary', captureBeyondViewport: false })).toString('base64');
}

/** Draw a view and read its pixels back (rows top to bottom). */
export async function readView(page: Page, name: string): Promise<Frame> {
  const r = await page.evaluate((n) => (window as unknown as { __shadingLab: { readView(n: string): { width: number; height: number; base64: string } | null } }).__shadingLab.readView(n), name);
  if (!r) throw new Error(`view ${name} could not be read`);
  return { width: r.width, height: r.height, data: new Uint8Array(Buffer.from(r.base64, 'base64')) };
}

export async function notices(page: Page): Promise<string[]> {
  return page.$$eval('[role="alert"] .notice', (els) => els.map((e) => e.textContent ?? ''));
}

/**
 * Set the hash and wait until the new state is on screen. A fixed sleep could read the previous
 * state's data-ready; instead this waits for the page's hashchange to have been handled (the
 * app's listener was added first, so it has run; it removes or replaces the panel whose
 * data-ready was set) and then for data-ready on the panel the address names now ('' is the
 * home page, which is also where an unknown panel goes). Setting the hash it already has
 * changes nothing, so then the panel on screen is the one to wait for.
 * Not for lecture mode, which opens its state after a module load: navigateLecture() waits for it.
 */
export async function navigate(page: Page, route: string, timeout = 60_000): Promise<void> {
  if (/^#?\/lecture\b/.test(route)) throw new Error('navigate() cannot tell when a lecture step is shown; use navigateLecture()');
  const hash = await page.evaluate(async (r) => {
    const before = location.hash;
    let onChange = (): void => {};
    const handled = new Promise<void>((resolve) => (onChange = resolve));
    window.addEventListener('hashchange', onChange, { once: true });
    location.hash = r;
    if (location.hash !== before) await handled;
    else window.removeEventListener('hashchange', onChange);
    return location.hash;
  }, route);
  await waitPanelReady(page, parseRoute(hash).panel, timeout);
}

/**
 * Set a lecture address (`#/lecture?…`) and wait until the lecture has opened it and its panel
 * is drawn. The step counter and data-ready may already read as wanted from the state before
 * (the same step, answered or changed), so this first waits until the lecture has shown a step
 * for the new address: it sets the counter's text again (a new text node), and in the same task
 * hands the panel its state, which takes data-ready away when the state changes. Waiting on the
 * counter's text alone let a key pressed next reach the step before, under load (CPU busy): a
 * revealed question stepped on, then the new step came up unanswered. `step` (1-based) is the
 * step the counter must then show.
 */
export async function navigateLecture(page: Page, route: string, step: number, timeout = 60_000): Promise<void> {
  if (!/^#?\/lecture\b/.test(route)) throw new Error(`navigateLecture() opens lecture addresses only, not ${route}`);
  await page.evaluate(
    async (r, ms) => {
      const count = document.querySelector('[data-lecture-count]');
      const before = count?.firstChild ?? null;
      const shown = new Promise<void>((resolve, reject) => {
        if (!count) return resolve(); // no lecture open yet: the wait below is enough
        const watch = new MutationObserver(() => {
          if (count.firstChild === before) return;
          watch.disconnect();
          clearTimeout(late);
          resolve();
        });
        watch.observe(count, { childList: true });
        const late = setTimeout(() => {
          watch.disconnect();
          reject(new Error(`the lecture did not show a step for ${r} within ${ms} ms`));
        }, ms);
      });
      location.hash = r;
      await shown;
    },
    route,
    timeout,
  );
  await page.waitForFunction((k) => !!document.querySelector('[data-lecture-count]')?.textContent?.startsWith(`${k} /`) && !!document.querySelector('[data-panel][data-ready]'), { polling: 'mutation', timeout }, step);
}

/** Wait for data-ready on the panel with this id ('' = the home page). */
export async function waitPanelReady(page: Page, id: string, timeout = 60_000): Promise<void> {
  await page.waitForFunction((id) => [...document.querySelectorAll('[data-panel][data-ready]')].some((e) => e.getAttribute('data-panel') === id), { timeout, polling: 'mutation' }, id);
}

/**
 * Lose a view's WebGL context and get it back, waiting on the browser's events rather than on
 * time: restore only after webglcontextlost has arrived, and return once webglcontextrestored
 * has been handled (the view's own listener, added first, has invalidated the panel), so that
 * a waitReady() after this sees the redrawn frame, not the one from before the loss.
 */
export async function loseAndRestoreContext(page: Page, view: string): Promise<void> {
  await page.evaluate(async (name) => {
    const canvas = document.querySelector<HTMLCanvasElement>(`canvas[data-view="${name}"]`);
    if (!canvas) throw new Error(`no view ${name}`);
    const ext = canvas.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
    const event = (type: string): Promise<void> => new Promise((resolve) => canvas.addEventListener(type, () => resolve(), { once: true }));
    const lost = event('webglcontextlost');
    ext.loseContext();
    await lost;
    // Our listener runs inside the browser's dispatch of the event, and Chromium allows
    // restoreContext() only once that dispatch has returned (it reads preventDefault() then):
    // restore in the next task, not after any amount of time
    await new Promise((resolve) => setTimeout(resolve, 0));
    const restored = event('webglcontextrestored');
    ext.restoreContext();
    await restored;
  }, view);
}
