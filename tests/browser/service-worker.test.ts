import { cpSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize } from 'node:path';
import type { Socket } from 'node:net';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { navigate, notices, readout, recordingPage, waitReady, type OpenPage } from './harness.ts';

const TYPES: Record<string, string> = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8', '.json': 'application/json', '.bin': 'application/octet-stream', '.woff2': 'font/woff2', '.svg': 'image/svg+xml', '.png': 'image/png', '.webmanifest': 'application/manifest+json' };

/** A static host of a copy of the build whose network can be cut (every request refused). */
async function host(dir: string): Promise<{ url: string; online: boolean; close(): Promise<void> }> {
  const sockets = new Set<Socket>();
  const state = { online: true };
  const server: Server = createServer((req, res) => {
    if (!state.online) {
      req.socket.destroy(); // no network: the connection just drops
      return;
    }
    const path = normalize(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
    const file = join(dir, path.endsWith('/') ? `${path}index.html` : path);
    try {
      if (!file.startsWith(dir) || !statSync(file).isFile()) throw new Error('missing');
    } catch {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream', 'cache-control': 'no-store' });
    res.end(readFileSync(file));
  });
  server.on('connection', (s) => {
    sockets.add(s);
    s.on('close', () => sockets.delete(s));
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const addr = server.address();
  return {
    url: `http://127.0.0.1:${typeof addr === 'object' && addr ? addr.port : 0}`,
    get online() {
      return state.online;
    },
    set online(v: boolean) {
      state.online = v;
      if (!v) for (const s of sockets) s.destroy();
    },
    close: () => new Promise((r) => server.close(() => r())),
  };
}

/** Issue 16, "the hall's network": once opened, the lab opens again without a network. */
describe('offline after the first visit (service worker)', () => {
  let dir: string;
  let site: Awaited<ReturnType<typeof host>>;
  let p: OpenPage;
  beforeAll(async () => {
    dir = mkdtempSync(join(tmpdir(), 'shading-lab-sw-'));
    cpSync(inject('distDir'), dir, { recursive: true });
    site = await host(dir);
    p = await recordingPage({ serviceWorker: true });
  });
  afterAll(async () => {
    await p.close();
    await site.close();
    rmSync(dir, { recursive: true, force: true });
  });

  it('caches the site and every panel on the first visit', async () => {
    await p.page.goto(`${site.url}/index.html#/lambert`, { waitUntil: 'load' });
    await waitReady(p.page);
    await p.page.waitForFunction(() => !!navigator.serviceWorker.controller, { polling: 200, timeout: 60_000 });
    const files = JSON.parse(/const FILES = (\[.*\]);/.exec(readFileSync(join(dir, 'sw.js'), 'utf8'))![1]!) as string[];
    expect(files).toContain('index.html');
    expect(files.some((f) => /^assets\/panel-mach-.*\.js$/.test(f))).toBe(true);
    expect(files).toContain('models/teapot.bin');
    const cached = await p.page.evaluate(async () => {
      const keys = await caches.keys();
      const c = await caches.open(keys.find((k) => k.startsWith('shading-lab-'))!);
      return (await c.keys()).map((r) => new URL(r.url).pathname.replace(/^\//, ''));
    });
    for (const f of files.filter((f) => f !== './')) expect(cached, f).toContain(f);
  });

  it('reloads with the network gone, and opens a panel never opened before', async () => {
    site.online = false;
    await p.page.reload({ waitUntil: 'load' });
    await waitReady(p.page);
    expect(await readout(p.page, 'ratio')).toBeCloseTo(Math.cos((30 * Math.PI) / 180), 12);
    await navigate(p.page, '#/mach'); // its chunk and shaders were never downloaded by this page
    expect(await readout(p.page, 'triangles')).toBe(120);
    await navigate(p.page, '#/npr?model=teapot'); // a model file, from the cache too
    expect(await readout(p.page, 'triangles')).toBeGreaterThan(6000);
  });

  it('a new deployment replaces the old cache on the next visit, and says so', async () => {
    site.online = true;
    const sw = join(dir, 'sw.js');
    const text = readFileSync(sw, 'utf8');
    const old = /const VERSION = "([0-9a-f]+)"/.exec(text)![1]!;
    writeFileSync(sw, text.replace(`"${old}"`, '"0123456789abcdef"'));
    await p.page.reload({ waitUntil: 'load' }); // the next visit: the browser checks sw.js
    await waitReady(p.page);
    await p.page.waitForFunction(() => [...document.querySelectorAll('[role="alert"] .notice')].some((n) => /updated/i.test(n.textContent ?? '')), { polling: 200, timeout: 60_000 });
    expect((await notices(p.page)).some((n) => /Shading Lab was updated/.test(n))).toBe(true);
    // the new worker takes over first, then deletes the old cache (its activate step)
    await p.page.waitForFunction(async () => (await caches.keys()).join() === 'shading-lab-0123456789abcdef', { polling: 200, timeout: 30_000 });
    expect(await p.page.evaluate(() => caches.keys())).toEqual(['shading-lab-0123456789abcdef']);
  });
});
