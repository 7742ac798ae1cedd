import type { OutputBundle, OutputChunk } from 'rolldown';
import type { Plugin } from 'vite';

/** The built file that announces a route's chunks (dist/route-preload.js). */
export const ROUTE_PRELOAD_FILE = 'route-preload.js';

/**
 * For each panel (its chunk's facade src/panels/<id>/index.ts): the scripts its first frame needs,
 * the panel's chunk and every chunk it imports statically (transitively), less those the entry
 * has. What the panel imports with import() (KaTeX) is not listed: the first frame does not need
 * it. Nor are the panels' stylesheets (a few hundred bytes each): a preloaded stylesheet is
 * fetched again when the browser's cache is off (DevTools, the benchmark), the lab's own
 * <link rel="stylesheet"> not sharing the preload's response.
 */
export function routeFiles(bundle: OutputBundle): Record<string, string[]> {
  const chunks = new Map<string, OutputChunk>();
  for (const f of Object.values(bundle)) if (f.type === 'chunk') chunks.set(f.fileName, f);
  const out: Record<string, string[]> = {};
  for (const c of chunks.values()) {
    const m = /[/\\]src[/\\]panels[/\\]([^/\\]+)[/\\]index\.ts$/.exec(c.facadeModuleId ?? '');
    if (!m || c.isEntry) continue;
    const js: string[] = [];
    const visit = (name: string): void => {
      if (js.includes(name)) return;
      const chunk = chunks.get(name);
      if (!chunk) throw new Error(`route-preload: ${c.fileName} imports ${name}, which is not in the bundle`);
      js.push(name);
      for (const i of chunk.imports) visit(i);
    };
    visit(c.fileName);
    // the entry's own chunks are announced by index.html already
    const entryFiles = new Set([...chunks.values()].filter((x) => x.isEntry).flatMap((x) => [x.fileName, ...x.imports]));
    out[m[1]!] = js.filter((f) => !entryFiles.has(f));
  }
  return out;
}

/**
 * The classic script that asks for the route's files at once. It reads the panel from the
 * address (#/phong?…) and adds a preload link for each file; the lab's own code asks for the
 * same files later and gets the responses already on their way. Without it the route's chunks
 * are requested only once the entry's scripts have arrived and run: one round trip later, and
 * more on a slow link (`node bench/first-frame-network.mjs`).
 */
export function routePreloadScript(files: Record<string, string[]>): string {
  return `/* Shading Lab: ask at once for the chunks of the panel in the address (scripts/route-preload.ts) */
(function () {
  var routes = ${JSON.stringify(files)};
  var m = /^#\\/([a-z0-9-]+)\\/*(?:\\?|$)/.exec(location.hash); // the panel, as the lab's parseRoute() reads it
  var list = m && Object.prototype.hasOwnProperty.call(routes, m[1]) ? routes[m[1]] : [];
  for (var i = 0; i < list.length; i++) {
    var link = document.createElement('link');
    link.rel = 'modulepreload';
    link.crossOrigin = ''; // as the entry's module script: one request, shared with the lab's import
    link.href = './' + list[i];
    document.head.appendChild(link);
  }
})();
`;
}

/**
 * `npm run build`: dist/route-preload.js (routePreloadScript) and its script element in
 * index.html's head, so that a direct link to a panel (a course page's, a
 * lecturer's bookmark) asks for the panel's chunks together with the lab's entry. An external
 * classic script, not an inline one: a strict Content-Security-Policy allows it.
 */
export function routePreload(): Plugin {
  return {
    name: 'shading-lab:route-preload',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      // beside public/boot.js, before the stylesheet: a classic script after a stylesheet waits for it
      handler(html) {
        const boot = /<script\s[^>]*src="\.\/boot\.js"[^>]*><\/script>/;
        if (!boot.test(html)) throw new Error('route-preload: index.html has no <script src="./boot.js"> to put the preload script beside');
        return html.replace(boot, (tag) => `${tag}\n    <script src="./${ROUTE_PRELOAD_FILE}"></script>`);
      },
    },
    generateBundle(_options, bundle) {
      this.emitFile({ type: 'asset', fileName: ROUTE_PRELOAD_FILE, source: routePreloadScript(routeFiles(bundle)) });
    },
  };
}
