// Shading Lab's service worker, written by `npm run build` (vite.config.ts, serviceWorker()):
// the site opens again without a network once it has been opened. On the first visit it caches
// the page and every panel's files (FILES, relative to this script); a new deployment has a new
// VERSION, so the next visit installs it, deletes the old cache, and the page says "updated".
const VERSION = __VERSION__;
const FILES = __FILES__;
const CACHE = `shading-lab-${VERSION}`;

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches.open(CACHE).then((cache) => cache.addAll(FILES.map((f) => new URL(f, self.registration.scope).href))).then(() => self.skipWaiting()),
  );
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((keys) => Promise.all(keys.filter((k) => k.startsWith('shading-lab-') && k !== CACHE).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
});

self.addEventListener('fetch', (event) => {
  const req = event.request;
  if (req.method !== 'GET' || new URL(req.url).origin !== self.location.origin) return;
  event.respondWith(
    (async () => {
      const cache = await caches.open(CACHE);
      // a page (the lab is one page: the route is in the hash) is index.html
      const key = req.mode === 'navigate' ? new URL('index.html', self.registration.scope).href : req.url;
      const hit = await cache.match(key, { ignoreSearch: req.mode === 'navigate' });
      if (hit) return hit;
      try {
        return await fetch(req);
      } catch (e) {
        return new Response('Shading Lab is offline and this file was not cached.', { status: 503, headers: { 'content-type': 'text/plain' } });
      }
    })(),
  );
});
