/**
 * The closure of scripts/glsl-closure.ts on small fixtures: chains, diamonds, includes in #if
 * branches, a cycle, missing files; and the plugin in a real build (the record by chunk name,
 * comments stripped, the build failing with the file and who includes it).
 */
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { build } from 'vite';
import { afterAll, describe, expect, it } from 'vitest';
import { glslClosure, includeClosure } from '../../scripts/glsl-closure.ts';
import { preprocess } from '../../src/shaderlib/preprocess.ts';
import { stripGlslComments } from '../../src/shaderlib/strip.ts';

const lookup = (files: Record<string, string>) => (name: string) => files[name];

describe('includeClosure', () => {
  it('follows includes transitively, each file once, in the order first reached', () => {
    const files = {
      'programs/a.frag': '#include <b>\nvoid main() {}\n',
      'chunks/b.glsl': '#include <c>\n',
      'chunks/c.glsl': '#include "chunks/d.glsl"\n',
      'chunks/d.glsl': 'float d;\n',
      'chunks/unused.glsl': 'float u;\n',
    };
    expect(includeClosure(['programs/a.frag'], lookup(files))).toEqual(['programs/a.frag', 'chunks/b.glsl', 'chunks/c.glsl', 'chunks/d.glsl']);
  });

  it('takes a diamond once, and the includes of every #if branch', () => {
    const files = {
      'programs/a.vert': '#include <left>\n#ifdef USE_RIGHT\n#include <right>\n#endif\n',
      'programs/b.frag': '#include <right>\n',
      'chunks/left.glsl': '#include <base>\n',
      'chunks/right.glsl': '#include <base>\n',
      'chunks/base.glsl': 'float base;\n',
    };
    expect(includeClosure(['programs/a.vert', 'programs/b.frag'], lookup(files))).toEqual(['programs/a.vert', 'chunks/left.glsl', 'chunks/base.glsl', 'chunks/right.glsl', 'programs/b.frag']);
  });

  it('rejects an #include cycle, as the assembler does', () => {
    const files = { 'programs/a.frag': '#include <b>\n', 'chunks/b.glsl': '#include <c>\n', 'chunks/c.glsl': '#include <b>\n' };
    expect(() => includeClosure(['programs/a.frag'], lookup(files))).toThrow('#include cycle: programs/a.frag → chunks/b.glsl → chunks/c.glsl → chunks/b.glsl');
    expect(() => preprocess({ entry: 'programs/a.frag', lookup: lookup(files), macros: new Map() })).toThrow(/#include cycle/);
  });

  it('names a missing include and the file that includes it, and a missing program', () => {
    const files = { 'programs/a.frag': '#include <b>\n', 'chunks/b.glsl': '\n#include <gone>\n' };
    expect(() => includeClosure(['programs/a.frag'], lookup(files))).toThrow('chunks/gone.glsl, included by chunks/b.glsl, does not exist');
    expect(() => includeClosure(['programs/nope.frag'], lookup(files))).toThrow('programs/nope.frag does not exist');
  });
});

describe('the glsl-closure plugin in a build', () => {
  const dir = mkdtempSync(join(tmpdir(), 'glsl-closure-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));
  const write = (files: Record<string, string>): void => {
    for (const [name, text] of Object.entries(files)) {
      mkdirSync(dirname(join(dir, name)), { recursive: true });
      writeFileSync(join(dir, name), text);
    }
  };
  /** Build `entry.js` importing `spec`; the bundle's code. */
  const bundle = async (spec: string): Promise<string> => {
    write({ 'entry.js': `import S from '${spec}';\nglobalThis.S = S;\n` });
    const out = await build({
      root: dir,
      configFile: false,
      logLevel: 'silent',
      plugins: [glslClosure()],
      build: { write: false, minify: false, rolldownOptions: { input: join(dir, 'entry.js') } },
    });
    const first = (Array.isArray(out) ? out[0]! : out) as { output: Array<{ type: string; code?: string }> };
    return first.output.filter((f) => f.type === 'chunk').map((f) => f.code).join('\n');
  };

  it('ships the closure by chunk name, comments stripped', async () => {
    write({ 'shaders/programs/p.frag': '// the program\n#include <q>\nvoid main() {} /* end */\n', 'shaders/chunks/q.glsl': '/* q\n   two lines */\nfloat q;\n' });
    const code = await bundle('virtual:glsl/programs/p.frag');
    expect(code).toContain(JSON.stringify(stripGlslComments('// the program\n#include <q>\nvoid main() {} /* end */\n')));
    expect(code).toContain(JSON.stringify('\n\nfloat q;\n'));
    expect(code).toContain('"programs/p.frag"');
    expect(code).toContain('"chunks/q.glsl"');
    expect(code).not.toContain('the program');
  });

  it('fails naming the missing include, who includes it, and who imports the record', async () => {
    write({ 'shaders/programs/broken.frag': '#include <absent>\n' });
    await expect(bundle('virtual:glsl/programs/broken.frag')).rejects.toThrow(/chunks\/absent\.glsl, included by programs\/broken\.frag, does not exist.*imported by entry\.js/);
  });

  it('fails on a missing program, and on a name that is not a program', async () => {
    await expect(bundle('virtual:glsl/programs/p.frag,programs/nowhere.vert')).rejects.toThrow(/programs\/nowhere\.vert does not exist/);
    await expect(bundle('virtual:glsl/programs/p.frag,chunks/q.glsl')).rejects.toThrow(/chunks\/q\.glsl is not a program/);
  });
});
