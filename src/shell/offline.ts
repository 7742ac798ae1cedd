/**
 * The hall's network drops: once the lab has been opened, it opens again without one. The
 * service worker (dist/sw.js, made by the build) caches the page and every panel's files; it is
 * registered a few seconds after the first frame, so it never delays what a student sees first.
 * A new deployment installs on the next visit; the page then says that the lab was updated.
 * Not on the dev server, the one-file build or file:// (none of them has a sw.js), and a
 * sandboxed frame that refuses it carries on without.
 */
declare const __SERVICE_WORKER__: boolean | undefined;

export function keepOffline(say: (message: string) => void): void {
  if (typeof __SERVICE_WORKER__ === 'undefined' || !__SERVICE_WORKER__) return;
  if (!('serviceWorker' in navigator) || !/^https?:$/.test(location.protocol)) return;
  const hadController = !!navigator.serviceWorker.controller;
  navigator.serviceWorker.addEventListener('controllerchange', () => {
    // the first install takes control quietly; a later one is a new version of the lab
    if (hadController) say('Shading Lab was updated on this computer: reload the page to use the new version (it works offline too).');
  });
  // a few seconds after the first frame: caching the whole site never delays what a student sees
  setTimeout(() => {
    navigator.serviceWorker.register('./sw.js').catch(() => {
      /* refused (a sandboxed frame, private mode): the lab works, only not offline */
    });
  }, 3000);
}
