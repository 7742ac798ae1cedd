/**
 * `import SOURCES from 'virtual:glsl/programs/lines.vert,programs/lines.frag'`: the programs a
 * module names and every chunk they #include, transitively, as one record keyed by chunk name
 * ("programs/lines.vert", "chunks/common.glsl") for provideChunks() (src/gl/sources.ts). The
 * list is closed under #include by construction: a panel names its programs, never their chunks.
 *
 * Each file is a module of its own (`<file>?glsl`) that the record imports, so a chunk used by
 * several panels is one module, and the bundler puts it in one shared file, downloaded once.
 * Builds ship the text without comments (stripGlslComments, every line kept, so a driver's line
 * number still names the file's line): about half the shader text, gzip, of every panel. The dev
 * server and vitest serve it as it is on disk.
 * A missing program or include, or an #include cycle, fails the build naming the file and who
 * includes it. Used by vite.config.ts, vitest.config.ts and bench/run.mjs.
 */
import { readFileSync } from 'node:fs';
import { relative, resolve, sep } from 'node:path';
import type { Plugin } from 'vite';
import { includesOf } from '../src/shaderlib/preprocess.ts';
import { stripGlslComments } from '../src/shaderlib/strip.ts';

const PREFIX = 'virtual:glsl/';
const QUERY = '?glsl';
/** What a record may name: an entry point under programs/ (its chunks come with it). */
const PROGRAM = /^programs\/[\w.-]+\.(?:vert|frag)$/;

/**
 * The programs and every chunk they include, transitively, in the order first reached (depth
 * first). `read` gives a chunk's text by name, undefined where there is none. Throws, naming
 * the file and who includes it, for a missing file; and for an #include cycle, which the
 * assembler rejects too (src/shaderlib/preprocess.ts).
 */
export function includeClosure(programs: readonly string[], read: (name: string) => string | undefined): string[] {
  const seen = new Set<string>();
  const visit = (name: string, stack: readonly string[]): void => {
    if (stack.includes(name)) throw new Error(`#include cycle: ${[...stack, name].join(' → ')}`);
    if (seen.has(name)) return;
    const src = read(name);
    if (src === undefined) throw new Error(stack.length ? `${name}, included by ${stack[stack.length - 1]}, does not exist` : `${name} does not exist`);
    seen.add(name);
    for (const inc of includesOf(src)) visit(inc, [...stack, name]);
  };
  for (const p of programs) visit(p, []);
  return [...seen];
}

/** The programs a `virtual:glsl/…` specifier names. */
export function programsOf(specifier: string): string[] {
  return specifier.slice(PREFIX.length).split(',').map((s) => s.trim()).filter(Boolean);
}

export function glslClosure(o: { dir?: string } = {}): Plugin {
  let root = '';
  let dir = '';
  let strip = false;
  /** who imports each record, for the error messages */
  const importers = new Map<string, Set<string>>();
  const fileOf = (name: string): string => {
    const file = resolve(dir, name);
    if (!file.startsWith(dir + sep)) throw new Error(`${name} is outside shaders/`);
    return file;
  };
  return {
    name: 'shading-lab:glsl-closure',
    enforce: 'pre',
    configResolved(config) {
      root = config.root;
      dir = o.dir ?? resolve(root, 'shaders');
      strip = config.command === 'build';
    },
    resolveId(source, importer) {
      if (!source.startsWith(PREFIX)) return null;
      const id = `\0${source}`;
      if (importer) (importers.get(id) ?? importers.set(id, new Set()).get(id)!).add(relative(root, importer));
      return id;
    },
    load(id) {
      if (id.startsWith(`\0${PREFIX}`)) {
        const spec = id.slice(1);
        const by = [...(importers.get(id) ?? [])].join(', ') || 'an unknown module';
        const fail = (why: string): never => this.error(`${why} (in '${spec}', imported by ${by})`);
        const programs = programsOf(spec);
        if (!programs.length) fail('names no programs');
        for (const p of programs) if (!PROGRAM.test(p)) fail(`${p} is not a program: name programs/<name>.vert|frag, their chunks come with them`);
        let names: string[] = [];
        try {
          names = includeClosure(programs, (name) => {
            let src: string;
            try {
              src = readFileSync(fileOf(name), 'utf8');
            } catch {
              return undefined;
            }
            // a changed #include list changes the record: the dev server reloads it
            this.addWatchFile(fileOf(name));
            return src;
          });
        } catch (e) {
          fail((e as Error).message);
        }
        const imports = names.map((n, i) => `import s${i} from ${JSON.stringify(fileOf(n) + QUERY)};`);
        return `${imports.join('\n')}\nexport default {${names.map((n, i) => `${JSON.stringify(n)}: s${i}`).join(', ')}};\n`;
      }
      if (id.endsWith(QUERY) && id.startsWith(dir + sep)) {
        const text = readFileSync(id.slice(0, -QUERY.length), 'utf8');
        return `export default ${JSON.stringify(strip ? stripGlslComments(text) : text)};`;
      }
      return null;
    },
  };
}
