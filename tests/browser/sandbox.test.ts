/**
 * Course platforms sandbox the iframes authors paste: `<iframe sandbox="allow-scripts">` gives
 * the page an opaque origin, module scripts are then fetched with CORS, and a static host that
 * sends no Access-Control-Allow-Origin makes the browser refuse them. The normal build must say
 * so in plain words (public/boot.js); the one-file build must simply work there.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Frame, Page } from 'puppeteer';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { lambertRatio } from '../../src/model/lambert.ts';
import { recordingPage, type OpenPage } from './harness.ts';
import { serveStatic, type StaticServer } from './server.ts';

const ROOT = resolve(import.meta.dirname, '../..');
const SINGLE = resolve(import.meta.dirname, '../.out/sandbox-single');

/** A host page (a course platform's) with the lab in a sandboxed frame. */
function writeHost(dir: string, name: string, src: string): void {
  mkdirSync(dir, { recursive: true });
  writeFileSync(
    resolve(dir, name),
    `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>A course platform</title><link rel="icon" href="data:,"></head>
<body><h1>Week 3: Lambert</h1><iframe id="lab" title="Shading Lab" width="1000" height="800" sandbox="allow-scripts" src="${src}"></iframe></body></html>`,
  );
}

/** The frame of the lab, once it has a document. */
async function labFrame(page: Page): Promise<Frame> {
  const handle = await page.waitForSelector('#lab');
  const frame = await handle!.contentFrame();
  if (!frame) throw new Error('the iframe has no frame');
  return frame;
}

describe('the normal build in <iframe sandbox="allow-scripts">, host without CORS headers', () => {
  let o: OpenPage;
  beforeAll(async () => {
    // the suite's server sends no Access-Control-Allow-Origin (server.ts)
    writeHost(resolve(inject('distDir'), 'course'), 'sandboxed.html', '../index.html#/lambert');
    o = await recordingPage();
    await o.page.goto(`${inject('baseUrl')}/course/sandboxed.html`, { waitUntil: 'load' });
  });
  afterAll(async () => {
    await o.page.close();
  });

  it('shows "Loading…" as plain HTML, then one sentence saying why and what to do', async () => {
    // the browser itself logs each blocked module request (the CORS errors are the point here)
    o.expectErrors();
    const frame = await labFrame(o.page);
    expect(await frame.evaluate(() => self.origin)).toBe('null'); // the sandbox took effect
    await frame.waitForSelector('[data-boot-failed]', { timeout: 20_000 });
    const text = await frame.evaluate(() => document.getElementById('app')!.textContent ?? '');
    expect(text).toMatch(/sandboxed frame without allow-same-origin/);
    expect(text).toMatch(/CORS/);
    expect(text).toMatch(/shading-lab\.html/);
    expect(text).toMatch(/npm run build:single/);
    expect(await frame.$eval('[data-boot-failed]', (e) => e.getAttribute('data-boot-failed'))).toBe('sandbox');
    expect(await frame.$('[data-panel]')).toBeNull();
  });
});

describe('the normal build, not sandboxed', () => {
  it('replaces the boot text and writes no failure sentence, even when its check after load runs', async () => {
    const o = await recordingPage();
    // boot.js checks 8 s after load. Rather than sleep through them, keep the callback it hands
    // to setTimeout for 8,000 ms (it still runs then as well) and run that very check now
    await o.page.evaluateOnNewDocument(() => {
      const w = window as unknown as { __bootChecks: Array<() => void> };
      w.__bootChecks = [];
      const real = window.setTimeout.bind(window);
      window.setTimeout = ((fn: TimerHandler, ms?: number, ...rest: unknown[]) => {
        if (ms === 8000 && typeof fn === 'function') w.__bootChecks.push(fn as () => void);
        return real(fn, ms, ...rest);
      }) as typeof window.setTimeout;
    });
    await o.page.goto(`${inject('baseUrl')}/index.html#/lambert`, { waitUntil: 'load' });
    await o.page.waitForSelector('[data-panel][data-ready]');
    expect(await o.page.$('[data-boot]')).toBeNull();
    const checks = await o.page.evaluate(() => {
      const w = window as unknown as { __bootChecks: Array<() => void> };
      w.__bootChecks.forEach((f) => f());
      return w.__bootChecks.length;
    });
    expect(checks, "boot.js's check after load (its WAIT_MS = 8000)").toBe(1);
    expect(await o.page.$('[data-boot-failed]')).toBeNull();
    expect(o.errors).toEqual([]);
    await o.page.close();
  });
});

describe('the one-file build in <iframe sandbox="allow-scripts">', () => {
  let server: StaticServer;
  let o: OpenPage;
  let frame: Frame;
  beforeAll(async () => {
    await build({ root: ROOT, mode: 'single', logLevel: 'warn', build: { outDir: SINGLE, emptyOutDir: true } });
    writeHost(SINGLE, 'host.html', 'shading-lab.html#/lambert?theta=60');
    server = await serveStatic(SINGLE); // no CORS headers either
    o = await recordingPage();
    await o.page.goto(`${server.url}/host.html`, { waitUntil: 'load' });
    frame = await labFrame(o.page);
    await frame.waitForSelector('[data-panel][data-ready]', { timeout: 60_000 });
  });
  afterAll(async () => {
    await o.page.close();
    await server.close();
  });

  it('shows a working panel and requests nothing but the file', async () => {
    expect(await frame.evaluate(() => self.origin)).toBe('null');
    const ratio = await frame.$eval('[data-readout="ratio"]', (e) => Number((e as HTMLElement).dataset.value));
    expect(ratio).toBe(lambertRatio(60));
    const asked = server.requests.filter((p) => p !== '/host.html' && p !== '/shading-lab.html');
    expect(asked).toEqual([]);
  });

  it('storage is refused there, and "Add to my lecture" still works without throwing', async () => {
    const refused = await frame.evaluate(() => {
      try {
        void window.localStorage.length;
        return false;
      } catch {
        return true;
      }
    });
    expect(refused).toBe(true); // otherwise this test would prove nothing
    await frame.click('[data-action="add-to-lecture"]');
    await frame.click('form.snippet button[type="submit"]');
    await frame.waitForFunction(() => /your lecture has 1 state/.test(document.querySelector('.toolbar-wrap [role="status"]')?.textContent ?? ''), { polling: 50 });
    // a second add: the memory copy carried the first
    await frame.click('[data-action="add-to-lecture"]');
    await frame.click('form.snippet button[type="submit"]');
    await frame.waitForFunction(() => /your lecture has 2 states/.test(document.querySelector('.toolbar-wrap [role="status"]')?.textContent ?? ''), { polling: 50 });
  });

  it('full screen is refused with a message, not an exception', async () => {
    await frame.click('[data-action="fullscreen"]');
    await frame.waitForFunction(() => /Full screen is not allowed here/.test(document.querySelector('.toolbar-wrap [role="status"]')?.textContent ?? ''), { polling: 50 });
  });

  it('has no console errors', () => {
    expect(o.errors).toEqual([]);
  });
});
