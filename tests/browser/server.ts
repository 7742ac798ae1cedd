import { createReadStream, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { extname, join, normalize } from 'node:path';

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.webmanifest': 'application/manifest+json',
  '.glsl': 'text/plain',
};

export interface StaticServer {
  url: string;
  close(): Promise<void>;
  /** paths requested since the last reset, in order */
  requests: string[];
}

/** A static file server on 127.0.0.1 for the built site; optional extra headers (CSP). */
export async function serveStatic(root: string, headers: Record<string, string> = {}): Promise<StaticServer> {
  const requests: string[] = [];
  const server: Server = createServer((req, res) => {
    const url = new URL(req.url ?? '/', 'http://127.0.0.1');
    requests.push(url.pathname);
    let path = normalize(decodeURIComponent(url.pathname)).replace(/^(\.\.[/\\])+/, '');
    if (path.endsWith('/')) path += 'index.html';
    const file = join(root, path);
    try {
      if (!file.startsWith(root) || !statSync(file).isFile()) throw new Error('not found');
    } catch {
      res.writeHead(404).end('not found');
      return;
    }
    // Vite names everything under assets/ by a hash of its content: a web host serves those to be
    // kept for good, and the HTML, the boot script and the worker to be asked for each time. So
    // does this server: a test sees a warm visit, as a student's second page does (the cold first
    // visit is the bench's, bench/first-frame-network.mjs). Served no-store, every page load
    // fetched and compiled the scripts and fonts again: 598 against 493 ms median from navigation
    // to data-ready (a throwaway script, five panels, alternating, 25 loads each).
    const immutable = /^\/assets\//.test(url.pathname);
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream', 'cache-control': immutable ? 'public, max-age=31536000, immutable' : 'no-store', ...headers });
    createReadStream(file).pipe(res);
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const addr = server.address();
  const port = typeof addr === 'object' && addr ? addr.port : 0;
  return {
    url: `http://127.0.0.1:${port}`,
    requests,
    close: () =>
      new Promise((r) => {
        server.close(() => r());
        server.closeAllConnections(); // a kept-alive connection (a frame's) would hold close() for minutes
      }),
  };
}
