#!/usr/bin/env node
/**
 * `npm run bench`: the lab's renderer, three.js and a trivial fill on the same scene, side by
 * side in one headless Chromium (SwiftShader). Writes bench/results.json and prints a table.
 *   --quick   one repeat of each (and one navigation for the first frame)
 *   --smoke   --quick at one small size, for the test suite; writes only where --out says
 *   --out P   where to write the results (default bench/results.json)
 *   --readme  also rewrite the table in README.md (between <!-- bench:start --> and <!-- bench:end -->)
 * A benchmark, not a test: nothing here asserts a time.
 */
import { accessSync, constants, createReadStream, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const ROOT = resolve(fileURLToPath(new URL('..', import.meta.url)));

export function parseArgs(argv) {
  const o = { quick: false, smoke: false, readme: false, out: resolve(ROOT, 'bench/results.json') };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--quick') o.quick = true;
    else if (argv[i] === '--readme') o.readme = true;
    else if (argv[i] === '--smoke') o.smoke = o.quick = true;
    else if (argv[i] === '--out') o.out = resolve(argv[++i]);
  }
  return o;
}

/** A headless Chromium with the bench's flags (Chromium's default compositing, as users have it). */
/**
 * Chromium for the bench. `softwareCompositing`: the page is composited on the CPU, as Chromium
 * does on a machine whose GPU it cannot use (WebGL still from SwiftShader); without it the page
 * is composited through SwiftShader too, a set-up Chromium keeps for testing its rasteriser
 * (`--use-angle=swiftshader`), which no student's browser uses.
 */
export async function launchBench({ softwareCompositing = false, selfSigned = false } = {}) {
  const executablePath = findBrowser();
  if (!executablePath) throw new Error('No Chromium found: set PUPPETEER_EXECUTABLE_PATH or install chromium.');
  const puppeteer = (await import('puppeteer')).default;
  const args = [...ARGS, ...(softwareCompositing ? ['--disable-gpu-compositing'] : []), ...(selfSigned ? ['--ignore-certificate-errors'] : []), ...(process.getuid?.() === 0 ? ['--no-sandbox'] : [])];
  return puppeteer.launch({ executablePath, headless: true, args, acceptInsecureCerts: selfSigned });
}

function findBrowser() {
  for (const p of [process.env.PUPPETEER_EXECUTABLE_PATH, '/usr/lib/chromium/chromium', '/usr/bin/chromium', '/usr/bin/chromium-browser', '/usr/bin/google-chrome']) {
    if (!p) continue;
    try {
      accessSync(p, constants.X_OK);
      return p;
    } catch {
      // next
    }
  }
  return undefined;
}

const ARGS = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--hide-scrollbars', '--force-color-profile=srgb'];

/**
 * Build each page on its own, as it would ship, into sub-folders of `outDir`: the lab's site
 * exactly as `npm run build` makes it (vite.config.ts), and each bench page (lab, three, three-min)
 * as a single-entry build, so that no page's chunks are split or shared for another's sake.
 */
export async function buildPages(outDir) {
  await asShipped(() => buildEach(outDir));
}

/**
 * Run `build` (Vite builds) as `npm run build` makes them, even inside vitest, which sets
 * NODE_ENV=test: Vite then keeps import.meta.env.DEV code (src/gl/program.ts's uniform-name
 * check, 238 B gzip on #/accuracy). NODE_ENV is restored afterwards.
 */
export async function asShipped(build) {
  const nodeEnv = process.env.NODE_ENV;
  process.env.NODE_ENV = 'production';
  try {
    return await build();
  } finally {
    if (nodeEnv === undefined) delete process.env.NODE_ENV;
    else process.env.NODE_ENV = nodeEnv;
  }
}

async function buildEach(outDir) {
  const { build, loadConfigFromFile } = await import('vite');
  const loaded = await loadConfigFromFile({ command: 'build', mode: 'production' }, resolve(ROOT, 'vite.config.ts'), ROOT, 'silent');
  // the plugin that serves the GLSL records (virtual:glsl/…), comments stripped as they ship
  const shipped = (loaded?.config.plugins ?? []).flat().filter((p) => p && p.name === 'shading-lab:glsl-closure');
  if (shipped.length !== 1) throw new Error('bench: the GLSL plugin (scripts/glsl-closure.ts) was not found in vite.config.ts');
  await build({ root: ROOT, logLevel: 'warn', build: { outDir: join(outDir, 'site'), emptyOutDir: true } });
  for (const page of ['lab', 'three', 'three-min']) {
    await build({
      root: ROOT,
      configFile: false,
      base: './',
      logLevel: 'warn',
      plugins: shipped,
      build: {
        outDir: join(outDir, page),
        emptyOutDir: true,
        target: 'es2022',
        chunkSizeWarningLimit: 4000,
        assetsInlineLimit: 0,
        modulePreload: { polyfill: false },
        rollupOptions: { input: resolve(ROOT, `bench/${page}.html`) },
      },
    });
  }
}

/**
 * gzip bytes (level 9) of the JavaScript a page downloads until `ready` holds: what the browser
 * really asked for, files read from `root` (the folder the server serves).
 */
export async function jsLoaded(browser, root, url, ready) {
  const page = await browser.newPage();
  const seen = new Set();
  page.on('request', (r) => {
    const path = new URL(r.url()).pathname;
    if (path.endsWith('.js')) seen.add(path);
  });
  try {
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction(ready, { timeout: 120_000, polling: 20 });
    let gzip = 0, raw = 0;
    for (const p of seen) {
      const b = readFileSync(join(root, decodeURIComponent(p)));
      raw += b.length;
      gzip += gzipSync(b, { level: 9 }).length;
    }
    return { gzip, raw, files: seen.size };
  } finally {
    await page.close();
  }
}

/**
 * A static server for `root` on 127.0.0.1, no caching. `gzip`: text files (HTML, JS, CSS, SVG,
 * JSON) are sent gzip-compressed to a browser that accepts it, as a web host serves them.
 */
export function serve(root, { gzip = false } = {}) {
  const server = createServer(handler(root, gzip));
  // close() ends the keep-alive connections too: a browser that stays open (the test suite's)
  // would otherwise hold the server open for its idle timeout, about 90 s
  const close = () => new Promise((c) => {
    server.closeAllConnections();
    server.close(() => c());
  });
  return new Promise((r) => server.listen(0, '127.0.0.1', () => r({ url: `http://127.0.0.1:${server.address().port}`, close })));
}

/** serve()'s and serveH2()'s requests: files from `root`, no caching, text gzip-compressed if asked. */
function handler(root, gzip) {
  const types = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8', '.svg': 'image/svg+xml', '.json': 'application/json', '.webmanifest': 'application/manifest+json' };
  const compressed = new Map();
  return (req, res) => {
    const url = new URL(req.url ?? '/', 'http://127.0.0.1');
    const file = join(root, normalize(decodeURIComponent(url.pathname)).replace(/^(\.\.[/\\])+/, ''));
    try {
      if (!file.startsWith(root) || !statSync(file).isFile()) throw new Error('404');
    } catch {
      res.writeHead(404).end();
      return;
    }
    const type = types[extname(file)] ?? 'application/octet-stream';
    if (gzip && type !== 'application/octet-stream' && /\bgzip\b/.test(String(req.headers['accept-encoding'] ?? ''))) {
      if (!compressed.has(file)) compressed.set(file, gzipSync(readFileSync(file), { level: 6 }));
      res.writeHead(200, { 'content-type': type, 'content-encoding': 'gzip', vary: 'accept-encoding', 'cache-control': 'no-store' }).end(compressed.get(file));
      return;
    }
    res.writeHead(200, { 'content-type': type, 'cache-control': 'no-store' });
    createReadStream(file).pipe(res);
  };
}

/**
 * The same static server over HTTP/2 (TLS with a throwaway self-signed certificate, which
 * `openssl` makes; a browser from launchBench({ selfSigned: true }) accepts it), as most static
 * hosts serve a site today: every request on one connection, where HTTP/1.1 gives a browser six
 * per host. `gzip` as serve(). Used by `node bench/first-frame-network.mjs --h2`.
 */
export async function serveH2(root, { gzip = false } = {}) {
  const { execFileSync } = await import('node:child_process');
  const { mkdtempSync, rmSync } = await import('node:fs');
  const { tmpdir } = await import('node:os');
  const http2 = await import('node:http2');
  const dir = mkdtempSync(join(tmpdir(), 'shading-lab-h2-'));
  let key, cert;
  try {
    execFileSync('openssl', ['req', '-x509', '-newkey', 'rsa:2048', '-nodes', '-keyout', join(dir, 'key.pem'), '-out', join(dir, 'cert.pem'), '-days', '1', '-subj', '/CN=127.0.0.1', '-addext', 'subjectAltName=IP:127.0.0.1'], { stdio: 'ignore' });
    key = readFileSync(join(dir, 'key.pem'));
    cert = readFileSync(join(dir, 'cert.pem'));
  } catch (e) {
    throw new Error(`bench --h2 needs openssl to make a certificate: ${e instanceof Error ? e.message : String(e)}`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  const server = http2.createSecureServer({ key, cert }, handler(root, gzip));
  // a browser keeps its session open: close() ends the sessions, or the server waits for them
  const sessions = new Set();
  server.on('session', (s) => {
    sessions.add(s);
    s.on('close', () => sessions.delete(s));
  });
  const close = () => new Promise((c) => {
    for (const s of sessions) s.destroy();
    server.close(() => c());
  });
  return new Promise((r) => server.listen(0, '127.0.0.1', () => r({ url: `https://127.0.0.1:${server.address().port}`, close })));
}

/** Median and interquartile range (linear interpolation), as summarize() in src/gl/timer.ts. */
export function summarize(xs) {
  const s = [...xs].sort((a, b) => a - b);
  if (!s.length) return { median: 0, iqr: 0 };
  const q = (p) => {
    const i = p * (s.length - 1), lo = Math.floor(i), hi = Math.ceil(i);
    return s[lo] + (s[hi] - s[lo]) * (i - lo);
  };
  return { median: q(0.5), iqr: q(0.75) - q(0.25) };
}
const median = (xs) => summarize(xs).median;

/**
 * Run the benchmark. `browserWSEndpoint` reuses a running Chromium (the test suite's);
 * otherwise one is launched and closed. Returns the results object.
 */
export async function runBench(opts = {}) {
  const o = { ...parseArgs([]), ...opts };
  const sizes = o.smoke ? [[160, 120]] : [[800, 600], [1920, 1080]];
  const repeats = o.quick ? 1 : 30;
  const warmup = o.quick ? 1 : 5;
  const firstRuns = o.quick ? 1 : 5;
  const seg = o.smoke ? 16 : 64;
  const log = o.log ?? ((s) => console.log(s));

  const dir = mkdtempSync(join(tmpdir(), 'shading-lab-bench-'));
  const puppeteer = (await import('puppeteer')).default;
  let browser = null, ownBrowser = false, server = null;
  try {
    await buildPages(dir);
    server = await serve(dir);
    if (o.browserWSEndpoint) browser = await puppeteer.connect({ browserWSEndpoint: o.browserWSEndpoint });
    else {
      browser = await launchBench();
      ownBrowser = true;
    }

    // the JavaScript each needs, as loaded: the lab's site showing #/accuracy (until the panel
    // is ready), the lab's bench page and three.js's minimal scene (until their first frame)
    const panel = await jsLoaded(browser, dir, `${server.url}/site/index.html#/accuracy`, () => !!document.querySelector('[data-panel="accuracy"][data-ready]'));
    const labPage = await jsLoaded(browser, dir, `${server.url}/lab/bench/lab.html?scene=specular&method=phong&seg=16&w=160&h=120`, () => window.__firstFrame !== undefined);
    const threeMin = await jsLoaded(browser, dir, `${server.url}/three-min/bench/three-min.html`, () => window.__firstFrame !== undefined);

    const configs = [];
    for (const [w, h] of sizes) {
      for (const scene of ['diffuse', 'specular']) {
        for (const method of ['flat', 'gouraud', 'phong']) configs.push({ page: 'lab', renderer: 'lab', scene, method, w, h });
        configs.push({ page: 'three', renderer: 'three.js', scene, method: 'phong', w, h });
      }
      // where the lab's per-pixel time goes: the same picture with no guards, and with the guards
      for (const method of ['bare', 'guarded']) configs.push({ page: 'lab', renderer: `${method}-shader`, scene: 'specular', method, w, h });
      configs.push({ page: 'lab', renderer: 'fill', scene: 'diffuse', method: 'fill', w, h });
    }

    let device = '';
    const rows = [];
    const edge = [];
    const urlOf = (c) => `${server.url}/${c.page}/bench/${c.page}.html?scene=${c.scene}&method=${c.method}&seg=${seg}&w=${c.w}&h=${c.h}`;
    const open = async (c) => {
      const page = await browser.newPage();
      const errors = [];
      page.on('pageerror', (e) => errors.push(String(e)));
      page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
      await page.setViewport({ width: c.w, height: c.h, deviceScaleFactor: 1 });
      await page.goto(urlOf(c), { waitUntil: 'load' });
      await page.waitForFunction(() => window.__firstFrame !== undefined, { timeout: 120_000, polling: 20 });
      const first = await page.evaluate(() => window.__firstFrame);
      const check = () => {
        if (errors.length) throw new Error(`${urlOf(c)}: ${errors.join('; ')}`);
      };
      return { page, first, check };
    };

    // time from navigation to the first frame: lab and three.js alternately, one page at a time
    const [W, H] = sizes[sizes.length - 1];
    const firstFrames = { lab: [], 'three.js': [] };
    // (the smoke run, which only checks that the figures are there, has no warm-up visits)
    for (let k = o.smoke ? 0 : -1; k < firstRuns; k++) {
      for (const c of [{ page: 'lab', renderer: 'lab' }, { page: 'three', renderer: 'three.js' }]) {
        const p = await open({ ...c, scene: 'specular', method: 'phong', w: W, h: H });
        if (k >= 0) firstFrames[c.renderer].push(p.first); // k = −1: an untimed warm-up of each
        p.check();
        await p.page.close();
      }
    }

    // frame times: every page of one size open at once, timed in turns, so that a load spike
    // on this shared machine falls on all of them alike
    for (const [w, h] of sizes) {
      const group = configs.filter((c) => c.w === w && c.h === h);
      const pages = [];
      for (const c of group) pages.push({ c, ...(await open(c)), samples: [] });
      for (const p of pages) await p.page.evaluate((wu) => window.__bench.time(0, wu), warmup);
      for (let r = 0; r < repeats; r++) for (const p of pages) p.samples.push(...(await p.page.evaluate(() => window.__bench.time(1, 0))));
      for (const p of pages) {
        const e = await p.page.evaluate(() => window.__bench.error());
        const triangles = await p.page.evaluate(() => window.__bench.triangles);
        if (!device) device = `${await p.page.evaluate(() => window.__bench.renderer())}; ${await browser.version()}`;
        p.check();
        const s = summarize(p.samples);
        const method = p.c.method === 'fill' ? 'fill' : p.c.method === 'bare' || p.c.method === 'guarded' ? 'phong-specular' : `${p.c.method}-${p.c.scene}`;
        rows.push({ renderer: p.c.renderer, method, triangles, width: w, height: h, ms_median: s.median, ms_iqr: s.iqr, rmse: e ? e.rmse : null, maxerr: e ? e.maxerr : null });
        if (e) edge.push({ renderer: p.c.renderer, method, width: w, height: h, maxerr_by_edge_px: e.maxerr_by_edge_px });
        log(`  ${p.c.renderer} ${p.c.method}-${p.c.scene} ${w}x${h}: ${s.median.toFixed(2)} ms`);
        await p.page.close();
      }
    }

    // input to frame on the lab's own site, every panel (bench/input-latency.mjs). Composited
    // as Chromium composites where it has no GPU to use: on the CPU, WebGL still from SwiftShader.
    // The test suite's browser (browserWSEndpoint) composites so already; on its own the bench
    // starts one that does, and measures again in its main browser, where SwiftShader composites
    // the page too: there every presented frame waited 35-50 ms for SwiftShader's swap
    // (SkiaOutputSurfaceImplOnGpu::SwapBuffers in a trace of 15 #/raster changes), whatever
    // the panel drew.
    const { inputToFrame } = await import('./input-latency.mjs');
    // 60: the 95th percentile is then the fourth-slowest change, not the second (of 30), steadier from run to run
    const changes = o.smoke ? 3 : o.quick ? 10 : 60;
    const itfAt = { changes, width: o.smoke ? 640 : 1280, height: o.smoke ? 360 : 720 };
    const logItf = (how, itf) => {
      for (const r of itf.rows) log(`  input to frame #/${r.panel} (${r.control ?? 'no slider'}, ${how}): median ${r.median_ms?.toFixed(1) ?? '—'} ms, p95 ${r.p95_ms?.toFixed(1) ?? '—'} ms; dragged: ${r.drag_median_ms?.toFixed(1) ?? '—'} / ${r.drag_p95_ms?.toFixed(1) ?? '—'} ms; open ${r.open_ms.toFixed(0)} ms`);
      if (itf.warmup) log(`  input to frame, the warm-up (#/${itf.warmup.panel} in a fresh browser, before the rows above, ${how}): median ${itf.warmup.median_ms.toFixed(1)} ms, p95 ${itf.warmup.p95_ms.toFixed(1)} ms`);
      log(`  input to frame, the floor (a page that draws nothing, ${how}): ${itf.floor.median_ms.toFixed(1)} / ${itf.floor.p95_ms.toFixed(1)} ms; dragged: ${itf.floor.drag_median_ms?.toFixed(1) ?? '—'} / ${itf.floor.drag_p95_ms?.toFixed(1) ?? '—'} ms`);
    };
    let itf, itfSwift = null;
    if (ownBrowser) {
      const soft = await launchBench({ softwareCompositing: true });
      try {
        itf = await inputToFrame(soft, `${server.url}/site/index.html`, itfAt);
      } finally {
        await soft.close();
      }
      itfSwift = await inputToFrame(browser, `${server.url}/site/index.html`, itfAt);
    } else itf = await inputToFrame(browser, `${server.url}/site/index.html`, itfAt);
    logItf('composited on the CPU', itf);
    if (itfSwift) logItf('composited by SwiftShader', itfSwift);

    // first frame over a throttled network (bench/first-frame-network.mjs): #/phong on the lab's
    // site against three.js's minimal scene, each a fresh first visit, the files served as they
    // are and gzip-compressed (as a web host serves them). The smoke run: one throttled visit of
    // each, gzip only, no warm-up
    const { CAMPUS, firstFrameOverNetwork } = await import('./first-frame-network.mjs');
    const network = { route: '#/phong', profile: CAMPUS.name, goal: 'lab ≤ 0.25× three.js (issue 19)', served: {} };
    for (const gzip of o.smoke ? [true] : [false, true]) {
      const host = gzip ? await serve(dir, { gzip: true }) : server;
      try {
        const where = { siteUrl: `${host.url}/site/index.html`, threeUrl: `${host.url}/three-min/bench/three-min.html`, route: network.route, runs: o.smoke ? 1 : o.quick ? 1 : 5, warmup: !o.smoke };
        const served = (network.served[gzip ? 'gzip' : 'uncompressed'] = {});
        for (const [name, net] of o.smoke ? [['throttled', CAMPUS]] : [['throttled', CAMPUS], ['loopback', null]]) {
          const r = (served[name] = await firstFrameOverNetwork(browser, { ...where, network: net }));
          log(`  first frame ${network.route}, ${gzip ? 'gzip' : 'uncompressed'}, ${name}: lab ${r.lab.first_frame_ms.toFixed(0)} ms (ready ${r.lab.ready_ms.toFixed(0)}), three.js ${r['three.js'].first_frame_ms.toFixed(0)} ms: ${r.first_frame_vs_three.toFixed(3)}×`);
        }
      } finally {
        if (host !== server) await host.close();
      }
    }

    const at = (renderer, method) => rows.find((r) => r.renderer === renderer && r.method === method && r.width === W && r.height === H);
    const labPhong = at('lab', 'phong-specular'), threePhong = at('three.js', 'phong-specular'), fill = at('fill', 'fill');
    const results = {
      device,
      mode: o.smoke ? 'smoke' : o.quick ? 'quick' : 'full',
      scene: { mesh: `UV sphere, ${seg} segments × ${seg / 2} stacks`, light: 'one directional, 30° from the view axis, 30° up', kd: 0.7, ks: 0.3, shininess: 32, repeats, warmup, timing: 'CPU time of one frame (clear + draw) ended by a 1-pixel readPixels, median and IQR', first_frame_runs: firstRuns },
      rows,
      ratios: {
        frame_vs_three: labPhong.ms_median / threePhong.ms_median,
        first_frame_vs_three: median(firstFrames['lab']) / median(firstFrames['three.js']),
        js_vs_three: panel.gzip / threeMin.gzip,
        frame_vs_floor: labPhong.ms_median / fill.ms_median,
        // the lab's #/phong against three.js's minimal scene at 1.6 Mbit/s and 150 ms, as the issue measured it (files uncompressed; the smoke run has gzip only)
        first_frame_network_vs_three: (network.served.uncompressed ?? network.served.gzip).throttled.first_frame_vs_three,
        first_frame_network_gzip_vs_three: network.served.gzip.throttled.first_frame_vs_three,
      },
      first_frame_ms: { lab: median(firstFrames['lab']), 'three.js': median(firstFrames['three.js']), width: W, height: H, runs: firstRuns },
      js_gzip_bytes: { lab_panel: panel.gzip, lab_bench_page: labPage.gzip, three_minimal_scene: threeMin.gzip },
      // the comparison shaders' frames against three.js's (shader-floor.ts): what is left of the
      // lab's per-pixel time once its guards and its RGB arithmetic are taken away
      shader_floors: { bare_vs_three: at('bare-shader', 'phong-specular').ms_median / threePhong.ms_median, guarded_vs_three: at('guarded-shader', 'phong-specular').ms_median / threePhong.ms_median },
      // a real input event on each panel's first slider to the next frame with data-ready
      input_to_frame: { ...itf, changes, compositing: 'software (--disable-gpu-compositing), as Chromium composites without a usable GPU; WebGL from SwiftShader', goal: 'p95 ≤ 50 ms per panel (issue 19)' },
      // the same, with the page composited by SwiftShader as well (Chromium's testing set-up); null
      // when the bench ran in the test suite's browser
      input_to_frame_swiftshader_compositing: itfSwift && { ...itfSwift, changes, compositing: 'SwiftShader (--use-angle=swiftshader, GPU compositing)' },
      first_frame_network: network,
      // where the interior's error sits: the largest error among pixels at least d px (d = 1..20)
      // from the interior's edge; d = 1 is maxerr itself
      interior_maxerr_by_edge_px: edge,
    };
    writeFileSync(o.out, JSON.stringify(results, null, 2) + '\n');
    return results;
  } finally {
    if (browser) {
      if (ownBrowser) await browser.close();
      else browser.disconnect();
    }
    await server?.close();
    rmSync(dir, { recursive: true, force: true });
  }
}

const fmt = (x, d = 3) => (x === null || x === undefined ? '—' : Math.abs(x) >= 1000 ? x.toFixed(0) : Number(x.toPrecision(d)).toString());

/** The results as a Markdown table with the ratios (lab / three.js, lab / floor) of each row. */
export function table(r) {
  const lines = ['| renderer | method | triangles | size | ms (median) | ms (IQR) | RMSE | max error | / three.js | / floor |', '|---|---|---|---|---|---|---|---|---|---|'];
  for (const row of r.rows) {
    const same = (ren, m) => r.rows.find((x) => x.renderer === ren && x.method === m && x.width === row.width && x.height === row.height);
    const scene = row.method.split('-')[1];
    const three = scene ? same('three.js', `phong-${scene}`) : undefined;
    const floor = same('fill', 'fill');
    const vsThree = row.renderer !== 'three.js' && row.renderer !== 'fill' && three;
    lines.push(`| ${row.renderer} | ${row.method} | ${row.triangles} | ${row.width}×${row.height} | ${fmt(row.ms_median)} | ${fmt(row.ms_iqr)} | ${fmt(row.rmse)} | ${fmt(row.maxerr)} | ${vsThree ? fmt(row.ms_median / three.ms_median, 2) : ''} | ${floor ? fmt(row.ms_median / floor.ms_median, 2) : ''} |`);
  }
  const q = r.ratios, ff = r.first_frame_ms, js = r.js_gzip_bytes;
  const goal = (x, lim) => (x <= lim ? `≤ ${lim}: met` : `> ${lim}: not met`);
  lines.push(
    '',
    `Device: ${r.device} (${r.mode} run).`,
    '',
    `| ratio | value | goal |`,
    `|---|---|---|`,
    `| frame_vs_three (lab per-pixel Phong / three.js MeshPhongMaterial, ${ff.width}×${ff.height}) | ${fmt(q.frame_vs_three)} | ${goal(q.frame_vs_three, 0.5)} |`,
    `| first_frame_vs_three (${fmt(ff.lab)} ms / ${fmt(ff['three.js'])} ms from navigation) | ${fmt(q.first_frame_vs_three)} | ${goal(q.first_frame_vs_three, 0.5)} |`,
    `| js_vs_three (lab site + #/accuracy ${js.lab_panel} B / three.js minimal scene ${js.three_minimal_scene} B, gzip) | ${fmt(q.js_vs_three)} | ${goal(q.js_vs_three, 0.25)} |`,
    `| frame_vs_floor (lab per-pixel Phong / fill) | ${fmt(q.frame_vs_floor)} | |`,
  );
  const net = r.first_frame_network;
  if (net) {
    for (const [served, by] of Object.entries(net.served)) {
      const t = by.throttled;
      lines.push(`| first frame ${net.route} over the network, ${served} (${fmt(t.lab.first_frame_ms)} ms / ${fmt(t['three.js'].first_frame_ms)} ms; the whole panel ready at ${fmt(t.lab.ready_ms)} ms) | ${fmt(t.first_frame_vs_three)} | ${goal(t.first_frame_vs_three, 0.25)} |`);
    }
    lines.push('', `Network: ${net.profile}, each a fresh first visit (empty cache, no service worker), median of ${Object.values(net.served)[0].throttled.runs}.` + (Object.values(net.served)[0].loopback ? ` On loopback: ${Object.entries(net.served).map(([k, v]) => `${k} ${fmt(v.loopback.lab.first_frame_ms)} ms / ${fmt(v.loopback['three.js'].first_frame_ms)} ms = ${fmt(v.loopback.first_frame_vs_three)}`).join(', ')}.` : ''));
  }
  if (r.shader_floors) {
    lines.push(
      '',
      `Where the lab's per-pixel time goes (${ff.width}×${ff.height}, / three.js): the same picture with no guards at all (bench-bare.frag) ${fmt(r.shader_floors.bare_vs_three)}, ` +
        `with the lab's guards but grey scalars (bench-guarded.frag) ${fmt(r.shader_floors.guarded_vs_three)}, the lab's own RGB program ${fmt(q.frame_vs_three)}.`,
    );
  }
  // per-pixel Phong at 64 segments within 1/255 on the interior, and where the pixels beyond it are
  for (const e of (r.interior_maxerr_by_edge_px ?? []).filter((x) => (x.renderer === 'lab' && x.method === 'phong-specular') || (x.renderer === 'three.js' && x.method === 'phong-diffuse'))) {
    const d = e.maxerr_by_edge_px.findIndex((x) => x <= 1 / 255);
    lines.push(
      '',
      `${e.renderer} ${e.method} ${e.width}×${e.height}: max error on the interior ${fmt(e.maxerr_by_edge_px[0] * 255)}/255 (goal ≤ 1/255: ${e.maxerr_by_edge_px[0] <= 1 / 255 ? 'met' : 'not met'}); ` +
        (d >= 0 ? `every interior pixel ${d + 1} px or more from the silhouette is within 1/255 (${fmt(e.maxerr_by_edge_px[d] * 255)}/255).` : `still above 1/255 at ${e.maxerr_by_edge_px.length} px from the silhouette.`),
    );
  }
  return lines.join('\n');
}

/** README.md with its benchmark block replaced by this run's table. */
export function withBenchBlock(readme, r) {
  const start = '<!-- bench:start -->', end = '<!-- bench:end -->';
  const i = readme.indexOf(start), j = readme.indexOf(end);
  if (i < 0 || j < i) throw new Error('README.md has no <!-- bench:start --> … <!-- bench:end --> block');
  const block = `Latest run (\`npm run bench\`, ${r.mode}):\n\n${table(r)}\n`;
  return readme.slice(0, i + start.length) + '\n' + block + readme.slice(j);
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const o = parseArgs(process.argv.slice(2));
  const r = await runBench(o);
  console.log('\n' + table(r) + `\n\nwritten: ${o.out}`);
  if (o.readme) {
    const path = resolve(ROOT, 'README.md');
    writeFileSync(path, withBenchBlock(readFileSync(path, 'utf8'), r));
    console.log(`written: ${path}`);
  }
}
