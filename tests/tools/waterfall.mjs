// Where a first visit's time goes on a slow network: one fresh visit of a route of the built
// site with Chromium's throttling at the campus profile (bench/first-frame-network.mjs), every
// request with when it was asked for and when it arrived (ms from the first request), its
// transferred bytes and priority, then the first frame and data-ready. The site is built as the
// bench builds it, and served gzip-compressed. A measurement, not a test. Usage:
//   node tests/tools/waterfall.mjs [#/route] [--h2]
// --h2: over HTTP/2 (bench/run.mjs serveH2) instead of HTTP/1.1 and its six connections a host.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { CAMPUS, hookFirstDraw } from '../../bench/first-frame-network.mjs';
import { buildPages, launchBench, serve, serveH2 } from '../../bench/run.mjs';

const argv = process.argv.slice(2);
const route = argv.find((a) => a.startsWith('#/')) ?? '#/phong';
const h2 = argv.includes('--h2');
const dir = mkdtempSync(join(tmpdir(), 'shading-lab-waterfall-'));
const browser = await launchBench({ selfSigned: h2 });
try {
  await buildPages(dir);
  const server = h2 ? await serveH2(dir, { gzip: true }) : await serve(dir, { gzip: true });
  try {
    /** One fresh visit (a new browser context: empty cache, no service worker). */
    const visit = async (network) => {
      const ctx = await browser.createBrowserContext();
      try {
        const page = await ctx.newPage();
        await page.setViewport({ width: 1280, height: 720 });
        const cdp = await page.createCDPSession();
        await cdp.send('Network.enable');
        await cdp.send('Network.setCacheDisabled', { cacheDisabled: true });
        if (network) await cdp.send('Network.emulateNetworkConditions', { offline: false, latency: network.latency, downloadThroughput: network.downloadThroughput, uploadThroughput: network.uploadThroughput });
        const requests = new Map();
        cdp.on('Network.requestWillBeSent', (e) => requests.set(e.requestId, { url: e.request.url.replace(server.url, ''), start: e.timestamp, end: null, bytes: null, priority: e.request.initialPriority }));
        cdp.on('Network.loadingFinished', (e) => {
          const r = requests.get(e.requestId);
          if (r) Object.assign(r, { end: e.timestamp, bytes: e.encodedDataLength });
        });
        await page.evaluateOnNewDocument(hookFirstDraw);
        await page.goto(`${server.url}/site/index.html${route}`);
        await page.waitForFunction(() => window.__firstFrameShown !== undefined && window.__ready !== undefined, { timeout: 120_000, polling: 20 });
        const t = await page.evaluate(() => ({ first: window.__firstFrameShown, ready: window.__ready }));
        return { t, requests: [...requests.values()] };
      } finally {
        await ctx.close();
      }
    };
    await visit(null); // untimed: the GPU process's first WebGL context costs 1–1.5 s here, once
    const { t, requests } = await visit(CAMPUS);
    const t0 = Math.min(...requests.map((r) => r.start));
    const ms = (s) => (s === null ? '—' : ((s - t0) * 1000).toFixed(0));
    console.log(`${route}, ${h2 ? 'HTTP/2' : 'HTTP/1.1'}, gzip, ${CAMPUS.name}`);
    console.log(' asked arrived    bytes priority  file');
    for (const r of requests.sort((a, b) => a.start - b.start)) console.log(`${ms(r.start).padStart(6)} ${ms(r.end).padStart(7)} ${String(r.bytes ?? '—').padStart(8)} ${r.priority.padEnd(9)} ${r.url}`);
    console.log(`first frame ${t.first.toFixed(0)} ms, ready ${t.ready.toFixed(0)} ms (from navigation)`);
  } finally {
    await server.close();
  }
} finally {
  await browser.close();
  rmSync(dir, { recursive: true, force: true });
}
