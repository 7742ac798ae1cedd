/**
 * Each panel names the programs it draws in a `virtual:glsl/…` import and gets them with every
 * chunk they include (scripts/glsl-closure.ts, tested on fixtures in glsl-closure.test.ts), with
 * its own code: nothing is fetched later, so a missing file would only show as a compile error in
 * the browser. Checked here: the records the lab imports against shaders/ on disk, and each
 * panel's code against what it provides.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { programsOf } from '../../scripts/glsl-closure.ts';
import { includesOf } from '../../src/shaderlib/preprocess.ts';

const ROOT = resolve(import.meta.dirname, '../..');
const PANELS = join(ROOT, 'src/panels');
const SHADERS_DIR = join(ROOT, 'shaders');

function walk(d: string): string[] {
  return readdirSync(d, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? walk(join(d, e.name)) : [join(d, e.name)]));
}

/** Every `virtual:glsl/…` import of the lab and the benchmark. */
const specs = [...new Set([...walk(join(ROOT, 'src')), ...walk(join(ROOT, 'bench'))].filter((f) => f.endsWith('.ts')).flatMap((f) => [...readFileSync(f, 'utf8').matchAll(/^import \w+ from '(virtual:glsl\/[^']+)';$/gm)].map((m) => m[1]!)))];
const records = new Map<string, Readonly<Record<string, string>>>();
for (const s of specs) records.set(s, ((await import(/* @vite-ignore */ s)) as { default: Readonly<Record<string, string>> }).default);

describe('the records the lab imports', () => {
  it('are found', () => expect(specs.length).toBeGreaterThanOrEqual(7));

  it.each(specs)('%s: the files as they are on disk, closed under #include', (spec) => {
    const rec = records.get(spec)!;
    for (const p of programsOf(spec)) expect(rec[p], p).toBeDefined();
    for (const [name, src] of Object.entries(rec)) {
      expect(src, name).toBe(readFileSync(join(SHADERS_DIR, name), 'utf8'));
      for (const inc of includesOf(src)) expect(rec[inc], `${name} includes ${inc}, which is not in the record`).toBeDefined();
    }
  });
});

const tsFiles = (id: string): string[] => readdirSync(join(PANELS, id)).filter((f) => f.endsWith('.ts')).map((f) => join(PANELS, id, f));
const codeOf = (id: string): string => tsFiles(id).map((f) => readFileSync(f, 'utf8')).join('\n');

/**
 * What a panel provides, read from its code: each provideChunks(NAME) in one of its files, NAME
 * a default import of a `virtual:glsl/…` record there or a named import from a shared module.
 */
async function provided(id: string): Promise<Map<string, string>> {
  const out = new Map<string, string>();
  for (const file of tsFiles(id)) {
    const code = readFileSync(file, 'utf8');
    for (const [, name] of code.matchAll(/provideChunks\((\w+)\)/g)) {
      const own = new RegExp(`import ${name} from '(virtual:glsl/[^']+)'`).exec(code);
      const shared = new RegExp(`import \\{[^}]*\\b${name}\\b[^}]*\\} from '(\\.[^']+)'`).exec(code);
      const rec = own ? records.get(own[1]!) : shared ? ((await import(/* @vite-ignore */ resolve(dirname(file), shared[1]!))) as Record<string, unknown>)[name!] : undefined;
      expect(rec, `${id} provides ${name}, which this test cannot find`).toBeDefined();
      for (const [n, src] of Object.entries(rec as Record<string, string>)) out.set(n, src);
    }
  }
  return out;
}

/** panels with WebGL views; an SVG-only panel (raster) provides and names no shaders */
const ids = readdirSync(PANELS, { withFileTypes: true }).filter((e) => e.isDirectory()).map((e) => e.name).filter((id) => /provideChunks\(|host\.view\(|'programs\//.test(codeOf(id)));

describe('panel shaders', () => {
  it('the panels with GL views are found', () => expect(ids.length).toBeGreaterThanOrEqual(10));

  it.each(ids)('%s: every program its code names is provided', async (id) => {
    const have = await provided(id);
    const named = new Set([...codeOf(id).matchAll(/'(programs\/[\w-]+\.(?:vert|frag))'/g)].map((m) => m[1]!));
    expect(named.size, `${id} names no programs`).toBeGreaterThan(0);
    for (const n of named) expect(have.has(n), `${id} uses ${n} but does not provide it`).toBe(true);
  });
});
