/**
 * First frame over a real network (issue 19's "speed where users feel it"): navigation to the
 * first presented frame with Chromium's own network throttling, the lab's site at a route against
 * three.js's minimal scene (bench/three-min.html), alternately, each in a fresh browser context
 * (empty cache, no service worker: a student's first visit). Used by `npm run bench`
 * (bench/results.json, `first_frame_network`); `node bench/first-frame-network.mjs` runs it alone.
 * Nothing here asserts a time.
 *
 * "First frame" is the same event on both pages: the first WebGL draw call on the page, then the
 * next animation frame (the frame that shows it). The lab's `ready` (its panel's data-ready, then
 * a frame: the equations typeset, every readout filled) is reported beside it.
 */
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { quantile } from './input-latency.mjs';

/**
 * The campus Wi-Fi / phone profile the issue names: 1.6 Mbit/s down, 750 kbit/s up, 150 ms round
 * trip. These are Lighthouse's mobile "Slow 4G" figures (rttMs 150, throughputKbps 1.6 Mbit/s,
 * upload 750 kbit/s; Lighthouse's throttling documentation). Lighthouse's own DevTools-applied
 * throttling multiplies the latency by 3.75 (puppeteer's PredefinedNetworkConditions['Slow 4G']:
 * 562.5 ms) to stand for the round trips of connection set-up; this profile does not, as the
 * issue measured it.
 */
export const CAMPUS = { name: 'campus Wi-Fi / phone: 1.6 Mbit/s down, 750 kbit/s up, 150 ms round trip', latency: 150, downloadThroughput: 1.6e6 / 8, uploadThroughput: 0.75e6 / 8 };

/**
 * In every document, before its scripts: note the first draw call (window.__firstDraw), then the
 * frame after it (__firstFrameShown), and the frame after the panel's data-ready (__ready).
 * tests/browser/first-frame.test.ts uses it too.
 */
export function hookFirstDraw() {
  const proto = WebGL2RenderingContext.prototype;
  for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements']) {
    const orig = proto[name];
    proto[name] = function (...args) {
      if (window.__firstDraw === undefined) {
        window.__firstDraw = performance.now();
        requestAnimationFrame(() => (window.__firstFrameShown = performance.now()));
      }
      return orig.apply(this, args);
    };
  }
  const ready = () => {
    if (window.__ready === undefined && document.querySelector('[data-panel][data-ready]')) requestAnimationFrame(() => (window.__ready ??= performance.now()));
  };
  document.addEventListener('DOMContentLoaded', () => new MutationObserver(ready).observe(document.body, { attributes: true, subtree: true, childList: true }));
}

/** One fresh first visit of `url` under `network` (null: loopback, no throttling). */
async function visit(browser, url, network, { ready = false, width = 1280, height = 720 } = {}) {
  const ctx = await browser.createBrowserContext();
  try {
    const page = await ctx.newPage();
    await page.setViewport({ width, height, deviceScaleFactor: 1 });
    const cdp = await page.createCDPSession();
    await cdp.send('Network.enable');
    await cdp.send('Network.setCacheDisabled', { cacheDisabled: true });
    if (network) await cdp.send('Network.emulateNetworkConditions', { offline: false, latency: network.latency, downloadThroughput: network.downloadThroughput, uploadThroughput: network.uploadThroughput });
    let bytes = 0, requests = 0;
    cdp.on('Network.loadingFinished', (e) => {
      bytes += e.encodedDataLength;
      requests++;
    });
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.evaluateOnNewDocument(hookFirstDraw);
    await page.goto(url);
    await page.waitForFunction((r) => window.__firstFrameShown !== undefined && (!r || window.__ready !== undefined), { timeout: 120_000, polling: 20 }, ready);
    const t = await page.evaluate(() => ({ first: window.__firstFrameShown, ready: window.__ready ?? null }));
    if (errors.length) throw new Error(`${url}: ${errors.join('; ')}`);
    return { ...t, bytes, requests };
  } finally {
    await ctx.close();
  }
}

/**
 * `runs` first visits of the lab's `route` at `siteUrl` (…/index.html) and of three.js's minimal
 * scene at `threeUrl`, alternately, under `network`. Medians; the requests and bytes of the last run.
 */
export async function firstFrameOverNetwork(browser, { siteUrl, threeUrl, route = '#/phong', runs = 5, network = CAMPUS, warmup = true } = {}) {
  const lab = [], three = [];
  if (warmup) {
    // an untimed first visit of each: the browser's GPU process starts its first WebGL context
    // (SwiftShader here: 1–1.5 s), which no later page pays
    await visit(browser, `${siteUrl}${route}`, null, { ready: true });
    await visit(browser, threeUrl, null);
  }
  for (let i = 0; i < runs; i++) {
    lab.push(await visit(browser, `${siteUrl}${route}`, network, { ready: true }));
    three.push(await visit(browser, threeUrl, network));
  }
  const med = (xs, k) => quantile(xs.map((x) => x[k]), 0.5);
  const last = (xs) => xs[xs.length - 1];
  return {
    route,
    network: network ? network.name : 'loopback, no throttling',
    runs,
    lab: { first_frame_ms: med(lab, 'first'), ready_ms: med(lab, 'ready'), requests: last(lab).requests, bytes: last(lab).bytes },
    'three.js': { first_frame_ms: med(three, 'first'), requests: last(three).requests, bytes: last(three).bytes },
    first_frame_vs_three: med(lab, 'first') / med(three, 'first'),
    ready_vs_three: med(lab, 'ready') / med(three, 'first'),
  };
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  // node bench/first-frame-network.mjs [#/route] [--runs N] [--h2]: the site and three-min
  // built as the bench builds them. --h2: over HTTP/2 as well (TLS, gzip), beside HTTP/1.1 with
  // gzip: HTTP/1.1 gives the browser six connections a host, and a route of 27 files waits
  // for them in turns; HTTP/2 sends every file on one.
  const { mkdtempSync, rmSync } = await import('node:fs');
  const { tmpdir } = await import('node:os');
  const { buildPages, launchBench, serve, serveH2 } = await import('./run.mjs');
  const argv = process.argv.slice(2);
  const route = argv.find((a) => a.startsWith('#/')) ?? '#/phong';
  const runs = Number(argv[argv.indexOf('--runs') + 1]) || 3;
  const h2 = argv.includes('--h2');
  const dir = mkdtempSync(join(tmpdir(), 'shading-lab-ffn-'));
  const browser = await launchBench({ selfSigned: h2 });
  try {
    await buildPages(dir);
    for (const [gzip, proto] of h2 ? [[true, 'http/1.1'], [true, 'http/2']] : [[false, 'http/1.1'], [true, 'http/1.1']]) {
      const server = proto === 'http/2' ? await serveH2(dir, { gzip }) : await serve(dir, { gzip });
      try {
        for (const network of [null, CAMPUS]) {
          const r = await firstFrameOverNetwork(browser, { siteUrl: `${server.url}/site/index.html`, threeUrl: `${server.url}/three-min/bench/three-min.html`, route, runs, network });
          console.log(`${proto}, ${gzip ? 'gzip' : 'uncompressed'}, ${r.network}: lab ${route} first frame ${r.lab.first_frame_ms.toFixed(0)} ms (ready ${r.lab.ready_ms.toFixed(0)}; ${r.lab.requests} requests, ${r.lab.bytes} B), three.js ${r['three.js'].first_frame_ms.toFixed(0)} ms (${r['three.js'].requests} requests, ${r['three.js'].bytes} B): ${r.first_frame_vs_three.toFixed(3)}×`);
        }
      } finally {
        await server.close();
      }
    }
  } finally {
    await browser.close();
    rmSync(dir, { recursive: true, force: true });
  }
}
