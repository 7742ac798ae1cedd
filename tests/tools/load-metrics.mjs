// Load metrics of one route of the built site: the gzip bytes of the JavaScript it downloads and
// the time from navigation to data-ready (median of 5 fresh page loads).
// Usage: npm run build && node tests/tools/load-metrics.mjs '#/lambert'
import { createReadStream, readFileSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import puppeteer from 'puppeteer';

const route = process.argv[2] ?? '#/lambert';
const root = resolve(import.meta.dirname, '../../dist');
const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css' };
const server = createServer((req, res) => {
  const path = new URL(req.url, 'http://x').pathname;
  const file = join(root, path.endsWith('/') ? path + 'index.html' : path);
  try {
    statSync(file);
  } catch {
    res.writeHead(404).end();
    return;
  }
  res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream' });
  createReadStream(file).pipe(res);
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const base = `http://127.0.0.1:${server.address().port}`;
const exe = ['/usr/lib/chromium/chromium', '/usr/bin/chromium'].find((p) => { try { statSync(p); return true; } catch { return false; } });
const browser = await puppeteer.launch({ headless: true, executablePath: process.env.PUPPETEER_EXECUTABLE_PATH ?? exe, args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'] });
const times = [];
let js = new Set();
for (let i = 0; i < 5; i++) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900 });
  const seen = new Set();
  page.on('request', (r) => seen.add(new URL(r.url()).pathname));
  await page.goto(`${base}/index.html${route}`);
  await page.waitForFunction(() => !!document.querySelector('[data-panel][data-ready]'), { polling: 'mutation' });
  times.push(await page.evaluate(() => performance.now()));
  js = new Set([...seen].filter((p) => p.endsWith('.js')));
  await page.close();
}
await browser.close();
server.close();
const gz = [...js].reduce((s, p) => s + gzipSync(readFileSync(join(root, p)), { level: 9 }).length, 0);
times.sort((a, b) => a - b);
console.log(JSON.stringify({ route, jsFiles: js.size, jsGzipBytes: gz, readyMsMedian: Math.round(times[2]), readyMsAll: times.map(Math.round) }, null, 1));
