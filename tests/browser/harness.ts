import puppeteer, { type Browser, type Page } from 'puppeteer';
import { inject } from 'vitest';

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
  close(): Promise<void>;
}

/**
 * A new page at a fixed size (1280×900, device pixel ratio 1) that records every console
 * error, uncaught exception and request. Tests fail on any error (see expectClean).
 */
/**
 * A new, blank page at a fixed size that records console errors, uncaught exceptions and
 * requests; in the shared browser unless another is given. Set up interception or init
 * scripts on it, then navigate.
 */
export async function recordingPage(o: { width?: number; height?: number; browser?: Browser } = {}): Promise<OpenPage> {
  const b = o.browser ?? (await connect());
  const page = await freshPage(b);
  await page.setViewport({ width: o.width ?? 1280, height: o.height ?? 900, deviceScaleFactor: 1 });
  const errors: string[] = [];
  const requests: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console.error: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`uncaught: ${e instanceof Error ? e.message : String(e)}`));
  page.on('request', (r) => requests.push(r.url()));
  return { page, errors, requests, close: () => page.close() };
}

/**
 * A page in a browser context of its own: its storage starts empty (the lab remembers the theme
 * and layout on this browser, and one test's choice must not leak into the next). Closing the
 * page closes its context.
 */
export async function freshPage(b: Browser): Promise<Page> {
  const context = await b.createBrowserContext();
  const page = await context.newPage();
  const close = page.close.bind(page);
  page.close = async (options?: { runBeforeUnload?: boolean }) => {
    await close(options);
    await context.close();
  };
  return page;
}

export async function openPage(route: string, o: { width?: number; height?: number; waitReady?: boolean } = {}): Promise<OpenPage> {
  const p = await recordingPage(o);
  await p.page.goto(url(route), { waitUntil: 'load' });
  if (o.waitReady !== false) await waitReady(p.page);
  return p;
}

/** Wait until the panel (or the home page) says every view shows the current state. */
export async function waitReady(page: Page, timeout = 60_000): Promise<void> {
  await page.waitForFunction(() => !!document.querySelector('[data-panel][data-ready]'), { timeout, polling: 'mutation' });
}

export async function readout(page: Page, name: string): Promise<number> {
  const v = await page.$eval(`[data-readout="${name}"]`, (e) => (e as HTMLElement).dataset.value ?? '');
  return Number(v);
}

export interface Frame {
  width: number;
  height: number;
  data: Uint8Array;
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

/** Set the hash and wait for the panel to be ready again. */
export async function navigate(page: Page, route: string): Promise<void> {
  await page.evaluate((r) => {
    location.hash = r;
  }, route);
  await new Promise((r) => setTimeout(r, 50));
  await waitReady(page);
}
