import { createHash } from 'node:crypto';
import { readdir, readFile } from 'node:fs/promises';
import { join, resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { glslClosure } from './scripts/glsl-closure.ts';

const root = import.meta.dirname;

/**
 * `vite build --mode single`: inline the one script and the one stylesheet into the HTML and
 * drop the files, so that dist-single/shading-lab.html works opened straight from disk (file://
 * cannot load module scripts from other files). Needs a single-chunk build (codeSplitting: false),
 * so that every lazy import() — panels, GLSL chunks — is inside that one script.
 */
function inlineIntoHtml(fileName: string): Plugin {
  let bootScript = '';
  return {
    name: 'shading-lab:inline-into-html',
    apply: 'build',
    enforce: 'post',
    async buildStart() {
      bootScript = await readFile(resolve(root, 'public/boot.js'), 'utf8');
    },
    generateBundle: {
      order: 'post',
      handler(_options, bundle) {
        const html = Object.values(bundle).find((f) => f.type === 'asset' && f.fileName.endsWith('.html'));
        if (!html || html.type !== 'asset') throw new Error('inline-into-html: no HTML in the bundle');
        let text = String(html.source);
        const take = (ref: string): string => {
          const name = ref.replace(/^\.?\//, '');
          const f = bundle[name];
          if (!f) throw new Error(`inline-into-html: ${name} is not in the bundle`);
          delete bundle[name];
          return f.type === 'chunk' ? f.code : String(f.source);
        };
        text = text.replace(/<script type="module"[^>]*\ssrc="([^"]+)"[^>]*><\/script>/g, (_m, src: string) => {
          // "</script" or "<!--" inside the code would end or confuse the inline script element
          const code = take(src).replace(/<\/(script)/gi, '<\\/$1').replace(/<!--/g, '<\\!--');
          return `<script type="module">${code}</script>`;
        });
        text = text.replace(/<link rel="stylesheet"[^>]*\shref="([^"]+)"[^>]*>/g, (_m, href: string) => `<style>${take(href).replace(/<\/(style)/gi, '<\\/$1')}</style>`);
        text = text.replace(/<link rel="modulepreload"[^>]*>/g, '');
        // one file, no neighbours: no manifest, and the icon inline
        text = text.replace(/<link rel="manifest"[^>]*>/g, '').replace(/<link rel="icon"[^>]*>/g, '<link rel="icon" href="data:," />');
        // the classic boot check (public/boot.js) goes in as well: the one file needs no other
        text = text.replace(/<script\s+src="\.\/boot\.js"\s*><\/script>/, () => `<script>${bootScript.replace(/<\/(script)/gi, '<\\/$1')}</script>`);
        const left = Object.keys(bundle).filter((k) => k !== html.fileName);
        if (left.length) throw new Error(`inline-into-html: files left outside the HTML: ${left.join(', ')}`);
        html.source = text;
        html.fileName = fileName;
      },
    },
  };
}

/**
 * `npm run build` writes dist/sw.js, the service worker that keeps the site usable offline
 * (scripts/sw-template.js): it lists every file of the build and of public/, and a version that
 * changes with their content, so a new deployment replaces the old cache on the next visit.
 */
function serviceWorker(): Plugin {
  return {
    name: 'shading-lab:service-worker',
    apply: 'build',
    enforce: 'post',
    generateBundle: {
      order: 'post', // after the HTML is written: index.html is in the list and the version
      async handler(_options, bundle) {
      const files = new Map<string, string | Uint8Array>();
      for (const [name, f] of Object.entries(bundle)) files.set(name, f.type === 'chunk' ? f.code : f.source);
      const publicDir = resolve(root, 'public');
      const walk = async (dir: string, prefix: string): Promise<void> => {
        for (const e of await readdir(dir, { withFileTypes: true })) {
          if (e.isDirectory()) await walk(join(dir, e.name), `${prefix}${e.name}/`);
          else files.set(`${prefix}${e.name}`, await readFile(join(dir, e.name)));
        }
      };
      await walk(publicDir, '');
      const names = [...files.keys()].filter((n) => !n.endsWith('.map')).sort();
      const hash = createHash('sha256');
      for (const n of names) hash.update(n).update(files.get(n)!);
      const template = await readFile(resolve(root, 'scripts/sw-template.js'), 'utf8');
      const source = template.replace('__VERSION__', JSON.stringify(hash.digest('hex').slice(0, 16))).replace('__FILES__', JSON.stringify(['./', ...names]));
      this.emitFile({ type: 'asset', fileName: 'sw.js', source });
      },
    },
  };
}

// base './': the built site works from any sub-folder of any static host.
export default defineConfig(({ mode, command }) => {
  if (mode === 'single') {
    return {
      base: './',
      publicDir: false, // public/boot.js is inlined: dist-single holds the one file only
      plugins: [glslClosure(), inlineIntoHtml('shading-lab.html')],
      define: { __SERVICE_WORKER__: 'false' },
      build: {
        outDir: 'dist-single',
        target: 'es2022',
        assetsInlineLimit: Number.MAX_SAFE_INTEGER,
        cssCodeSplit: false,
        modulePreload: false,
        rolldownOptions: { input: resolve(root, 'index.html'), output: { codeSplitting: false } },
      },
    };
  }
  return {
    base: './',
    plugins: [glslClosure(), serviceWorker()],
    // a built site has dist/sw.js; the dev server and the one-file build have none
    define: { __SERVICE_WORKER__: JSON.stringify(command === 'build') },
    build: {
      outDir: 'dist',
      target: 'es2022',
      assetsInlineLimit: 0,
      modulePreload: { polyfill: false },
      rolldownOptions: {
        // the lab (index.html) and the custom element's script, dist/shading-lab.js
        input: { index: resolve(root, 'index.html'), 'shading-lab': resolve(root, 'src/embed.ts') },
        output: {
          // Content hashes of 6 characters, not 8: 36 bits, no collision to fear among the site's
          // ~150 files, and random text gzip cannot shrink, in every import of every chunk (the
          // shell names each panel's): 154 B gzip less on #/accuracy's first download
          // (`npm run build && node tests/tools/load-metrics.mjs '#/accuracy'`: 46,104 → 45,950).
          entryFileNames: (c) => (c.name === 'shading-lab' ? 'shading-lab.js' : 'assets/[name]-[hash:6].js'),
          // panel chunks named after their panel: a test checks an element loads only its own
          chunkFileNames: (c) => {
            const m = /[/\\]src[/\\]panels[/\\]([^/\\]+)[/\\]index\.ts$/.exec(c.facadeModuleId ?? '');
            return m ? `assets/panel-${m[1]}-[hash:6].js` : 'assets/[name]-[hash:6].js';
          },
        },
      },
    },
    server: { host: '127.0.0.1', port: 5173 },
    preview: { host: '127.0.0.1', port: 4173 },
  };
});
