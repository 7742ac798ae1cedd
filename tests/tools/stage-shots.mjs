// Screenshots and layout measurements of every panel as a projected screen:
//   npm run build && node tests/tools/stage-shots.mjs [outDir] [route ...]
// Serves dist/ on 127.0.0.1, opens each route at 1920×1080 and 1280×720 (default: every panel
// in layout=stage), saves a PNG per route and size, and prints the primary figure's share of the
// viewport, whether the page scrolls, and whether the key controls are on screen.
import { createServer } from 'node:http';
import { readFile, mkdir } from 'node:fs/promises';
import { extname, join, resolve } from 'node:path';
import puppeteer from 'puppeteer';

const root = resolve(import.meta.dirname, '../..');
const dist = join(root, 'dist');
const out = resolve(process.argv[2] ?? '/tmp/stage-shots');
const routes = process.argv.slice(3).length ? process.argv.slice(3) : ['lambert', 'phong', 'reflect', 'lights', 'mach', 'accuracy'].map((p) => `#/${p}?layout=stage`);
const sizes = (process.env.SIZES ?? '1920x1080,1280x720').split(',').map((s) => s.split('x').map(Number));
const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.json': 'application/json', '.png': 'image/png', '.svg': 'image/svg+xml', '.webmanifest': 'application/manifest+json' };
const server = createServer(async (req, res) => {
  const path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
  try {
    const body = await readFile(join(dist, path === '/' ? 'index.html' : path));
    res.writeHead(200, { 'content-type': types[extname(path)] ?? 'application/octet-stream' });
    res.end(body);
  } catch {
    res.writeHead(404).end();
  }
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const base = `http://127.0.0.1:${server.address().port}/index.html`;
await mkdir(out, { recursive: true });
const exe = ['/usr/lib/chromium/chromium', '/usr/bin/chromium'].find(() => true);
const browser = await puppeteer.launch({ executablePath: process.env.PUPPETEER_EXECUTABLE_PATH ?? exe, headless: true, args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'] });
for (const route of routes) {
  for (const [w, h] of sizes) {
    const ctx = await browser.createBrowserContext();
    const page = await ctx.newPage();
    const errors = [];
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.setViewport({ width: w, height: h, deviceScaleFactor: 1 });
    await page.goto(base + route, { waitUntil: 'load' });
    await page.waitForFunction(() => !!document.querySelector('[data-panel][data-ready]'), { timeout: 90_000, polling: 'mutation' });
    await new Promise((r) => setTimeout(r, 300));
    const m = await page.evaluate(() => {
      const vw = innerWidth, vh = innerHeight;
      const p = document.querySelector('[data-primary]');
      const r = p?.getBoundingClientRect();
      const inside = (b) => b.left >= -0.5 && b.top >= -0.5 && b.right <= vw + 0.5 && b.bottom <= vh + 0.5;
      const key = [...document.querySelectorAll('.key-controls .control:not([hidden])')].map((c) => ({ name: c.dataset.param, ok: inside(c.getBoundingClientRect()) }));
      return {
        primary: p ? `${p.tagName.toLowerCase()}${p.getAttribute('data-view') ? '[' + p.getAttribute('data-view') + ']' : p.getAttribute('data-plot') ? '[' + p.getAttribute('data-plot') + ']' : ''}` : 'none',
        share: r ? (Math.max(0, Math.min(r.right, vw) - Math.max(r.left, 0)) * Math.max(0, Math.min(r.bottom, vh) - Math.max(r.top, 0))) / (vw * vh) : 0,
        whole: r ? inside(r) : false,
        scrolls: document.documentElement.scrollHeight > vh || document.documentElement.scrollWidth > vw,
        keyOff: key.filter((k) => !k.ok).map((k) => k.name),
      };
    });
    const name = `${route.replace(/[^a-z0-9]+/gi, '_').replace(/^_|_$/g, '')}-${w}x${h}.png`;
    await page.screenshot({ path: join(out, name) });
    console.log(`${route} ${w}×${h}: primary ${m.primary} ${(m.share * 100).toFixed(1)} % whole=${m.whole} scrolls=${m.scrolls} keyOff=[${m.keyOff}] errors=${errors.length}${errors.length ? ' ' + errors[0].slice(0, 200) : ''}`);
    await ctx.close();
  }
}
await browser.close();
server.close();
