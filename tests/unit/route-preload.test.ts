/**
 * scripts/route-preload.ts: which files a direct link to a panel asks for at once. The browser
 * side (the links are made, the lab's imports reuse them) is tests/browser/first-frame.test.ts.
 */
import { runInNewContext } from 'node:vm';
import type { OutputBundle, OutputChunk } from 'rolldown';
import { describe, expect, it } from 'vitest';
import { routeFiles, routePreloadScript } from '../../scripts/route-preload.ts';

/** The parts of a chunk routeFiles reads. */
function chunk(fileName: string, o: { facade?: string; entry?: boolean; imports?: string[]; dynamicImports?: string[] } = {}): OutputChunk {
  return { type: 'chunk', fileName, facadeModuleId: o.facade ?? null, isEntry: o.entry ?? false, imports: o.imports ?? [], dynamicImports: o.dynamicImports ?? [] } as unknown as OutputChunk;
}

const bundle = (...cs: OutputChunk[]): OutputBundle => Object.fromEntries(cs.map((c) => [c.fileName, c])) as OutputBundle;

describe('routeFiles', () => {
  const b = bundle(
    chunk('assets/index.js', { facade: '/r/index.html', entry: true, imports: ['assets/shell.js'] }),
    chunk('assets/shell.js'),
    chunk('assets/panel-phong.js', { facade: '/r/src/panels/phong/index.ts', imports: ['assets/plot.js', 'assets/vec.js'], dynamicImports: ['assets/katex.js'] }),
    chunk('assets/plot.js', { imports: ['assets/vec.js', 'assets/shell.js'] }),
    chunk('assets/vec.js', { imports: ['assets/deep.js'] }),
    chunk('assets/deep.js'),
    chunk('assets/katex.js'),
    chunk('assets/panel-raster.js', { facade: 'C:\\r\\src\\panels\\raster\\index.ts', imports: ['assets/shell.js'] }),
    chunk('assets/not-a-panel.js', { facade: '/r/src/panels/phong/model.ts' }),
  );

  it('a panel: its chunk first, then what it imports statically, at any depth, each once', () => {
    expect(routeFiles(b).phong).toEqual(['assets/panel-phong.js', 'assets/plot.js', 'assets/vec.js', 'assets/deep.js']);
  });

  it('leaves out what the entry brings and what the panel imports lazily (import())', () => {
    const files = routeFiles(b);
    expect(files.phong).not.toContain('assets/shell.js');
    expect(files.phong).not.toContain('assets/katex.js');
    expect(files.raster).toEqual(['assets/panel-raster.js']);
  });

  it('only panels’ index chunks are routes', () => {
    expect(Object.keys(routeFiles(b)).sort()).toEqual(['phong', 'raster']);
  });

  it('an import the bundle does not have is an error that names both files', () => {
    const broken = bundle(chunk('assets/panel-x.js', { facade: '/r/src/panels/x/index.ts', imports: ['assets/gone.js'] }));
    expect(() => routeFiles(broken)).toThrow(/panel-x\.js imports assets\/gone\.js/);
  });
});

describe('the preload script', () => {
  /** Run the script against a stand-in document at this hash; the hrefs it added. */
  function added(hash: string): { rel: string; href: string; crossOrigin: string | null }[] {
    const links: { rel: string; href: string; crossOrigin: string | null }[] = [];
    const document = { createElement: () => ({ rel: '', href: '', crossOrigin: null as string | null }), head: { appendChild: (l: (typeof links)[number]) => links.push(l) } };
    runInNewContext(routePreloadScript({ phong: ['assets/panel-phong.js', 'assets/vec.js'] }), { document, location: { hash } });
    return links;
  }

  it('adds a module preload per file for the panel in the address', () => {
    expect(added('#/phong?n=40')).toEqual([
      { rel: 'modulepreload', href: './assets/panel-phong.js', crossOrigin: '' },
      { rel: 'modulepreload', href: './assets/vec.js', crossOrigin: '' },
    ]);
    expect(added('#/phong').length).toBe(2);
    expect(added('#/phong/').length).toBe(2);
  });

  it('adds nothing for the home page, another or an unknown panel, or an odd address', () => {
    for (const h of ['', '#/', '#/lambert', '#/phongx', '#/phong%22', '#/hasOwnProperty', '#/__proto__', '#/constructor', '#phong']) expect(added(h), h).toEqual([]);
  });
});
