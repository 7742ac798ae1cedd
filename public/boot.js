/*
 * Shading Lab's boot check: a classic script (no module), so that it runs even where the lab's
 * module scripts cannot load, and external (no inline script), so that a strict CSP allows it.
 *
 * index.html's #app holds a plain "Loading Shading Lab…" that the lab replaces when it boots.
 * If a module script fails to load, or the lab has not replaced that text a few seconds after
 * the page loaded, this writes one plain sentence saying what happened and what to do.
 *
 * The usual cause: a course platform embeds the page in <iframe sandbox="allow-scripts">. That
 * gives the page an opaque origin ("null"), module scripts are then fetched with CORS, and a
 * static host that sends no Access-Control-Allow-Origin header makes the browser refuse them.
 */
(function () {
  'use strict';
  var WAIT_MS = 8000; // after 'load': a slow laptop boots the lab in well under a second
  var done = false;

  function stillLoading() {
    var app = document.getElementById('app');
    return app && app.querySelector('[data-boot]') ? app : null;
  }

  function explain() {
    var app = stillLoading();
    if (done || !app) return;
    done = true;
    var sandboxed = self.origin === 'null';
    var p = document.createElement('p');
    p.setAttribute('role', 'alert');
    p.setAttribute('data-boot-failed', sandboxed ? 'sandbox' : 'scripts');
    p.textContent = sandboxed
      ? 'Shading Lab cannot start here: this page is inside a sandboxed frame without allow-same-origin, and its web host does not send CORS headers, so the browser refused to load its scripts. Embed the one-file build instead (shading-lab.html, made by npm run build:single), or add allow-same-origin to the iframe\u2019s sandbox attribute.'
      : 'Shading Lab cannot start here: the browser could not load its scripts. Check that the whole folder of the built lab is on the web host, or use the one-file build (shading-lab.html, made by npm run build:single).';
    app.replaceChildren ? app.replaceChildren(p) : (app.textContent = '', app.appendChild(p));
  }

  // a module script that fails to load fires 'error' on its element; it does not bubble, so
  // listen in the capture phase. Wait a moment: the lab may still boot from another script.
  window.addEventListener(
    'error',
    function (e) {
      var t = e.target;
      if (t && t.tagName === 'SCRIPT') setTimeout(explain, 500);
    },
    true,
  );
  window.addEventListener('load', function () {
    setTimeout(explain, WAIT_MS);
  });
})();
