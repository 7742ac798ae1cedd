import { readdirSync, readFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const SRC = resolve(import.meta.dirname, '../../src');

function walk(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? walk(join(dir, e.name)) : [join(dir, e.name)]));
}

const files = walk(SRC).filter((f) => f.endsWith('.ts'));

function importsOf(file: string): string[] {
  const text = readFileSync(file, 'utf8');
  const out: string[] = [];
  for (const m of text.matchAll(/(?:^|\n)\s*(?:import|export)\s[^;]*?from\s+['"]([^'"]+)['"]/g)) out.push(m[1]!);
  for (const m of text.matchAll(/import\(\s*['"]([^'"]+)['"]\s*\)/g)) out.push(m[1]!);
  return out;
}

function layerOf(spec: string, file: string): string {
  if (!spec.startsWith('.')) return spec;
  const abs = resolve(file, '..', spec);
  return relative(SRC, abs).split('/')[0]!;
}

describe('import boundaries (DESIGN.md)', () => {
  it('model, params, mesh and shaderlib import nothing of the browser or the GL', () => {
    const pure = ['model', 'params', 'mesh', 'shaderlib'];
    // packages of pure maths the pure layers may use (DESIGN.md names gl-matrix for matrices)
    const purePackages = ['gl-matrix'];
    for (const f of files) {
      const layer = relative(SRC, f).split('/')[0]!;
      if (!pure.includes(layer)) continue;
      for (const spec of importsOf(f)) {
        const target = layerOf(spec, f);
        expect(pure.includes(target) || purePackages.includes(target), `${relative(SRC, f)} imports ${spec}`).toBe(true);
      }
      const text = readFileSync(f, 'utf8');
      expect(/\b(document|window|WebGL2RenderingContext|HTMLElement)\b/.test(text.replace(/\/\*[\s\S]*?\*\/|\/\/.*$/gm, '').replace(/'[^'\n]*'/g, "''")), `${relative(SRC, f)} uses the DOM`).toBe(false);
    }
  });
  it('nothing imports main.ts, and three is never imported under src/', () => {
    for (const f of files) {
      for (const spec of importsOf(f)) {
        expect(spec === 'three' || spec.startsWith('three/'), `${relative(SRC, f)} imports three`).toBe(false);
        if (spec.startsWith('.')) expect(resolve(f, '..', spec), `${relative(SRC, f)} imports main.ts`).not.toBe(join(SRC, 'main.ts'));
      }
    }
  });
  it('only src/gl touches WebGL2', () => {
    for (const f of files) {
      const rel = relative(SRC, f);
      if (rel.startsWith('gl/')) continue;
      const text = readFileSync(f, 'utf8');
      expect(/getContext\(\s*['"]webgl/.test(text), `${rel} creates a GL context`).toBe(false);
    }
  });
  it('only src/gl creates, deletes or reads back GL objects (every GL object has a wrapper there)', () => {
    // WebGL2's create*/delete* names; readPixels with arguments (GlView.readPixels() takes none)
    const glCall = /\.(?:create|delete)(?:Buffer|Framebuffer|Renderbuffer|Texture|VertexArray|Query|Sampler|Shader|Program|TransformFeedback)\s*\(|\.(?:fenceSync|deleteSync)\s*\(|\.readPixels\s*\(\s*[^)\s]/g;
    // files allowed to hold raw GL calls until they move to src/gl (none now: the shader panel's
    // difference texture became src/gl/texture.ts); a clean file on the list fails
    const pending = new Set<string>();
    const offenders: string[] = [];
    for (const f of files) {
      const rel = relative(SRC, f);
      if (rel.startsWith('gl/')) continue;
      const code = readFileSync(f, 'utf8').replace(/\/\*[\s\S]*?\*\/|\/\/.*$/gm, '');
      const calls = [...code.matchAll(glCall)].map((m) => m[0].replace(/\s*\(.*$/, ''));
      if (pending.has(rel)) expect(calls.length, `${rel} is clean now: take it off the pending list`).toBeGreaterThan(0);
      else if (calls.length) offenders.push(`${rel}: ${[...new Set(calls)].join(', ')}`);
    }
    expect(offenders).toEqual([]);
  });
  it('panels do not import each other (each is its own lazily loaded chunk)', () => {
    for (const f of files) {
      const rel = relative(SRC, f);
      const m = /^panels\/([^/]+)\//.exec(rel);
      if (!m) continue;
      for (const spec of importsOf(f)) {
        if (!spec.startsWith('.')) continue;
        const target = relative(SRC, resolve(f, '..', spec));
        const t = /^panels\/([^/]+)\//.exec(target);
        if (t) expect(t[1], `${rel} imports ${spec}`).toBe(m[1]);
      }
    }
  });
  it('only the composition roots (main.ts, embed.ts) import the panel registry: the shell gets what it needs injected', () => {
    const roots = ['main.ts', 'embed.ts'];
    for (const f of files) {
      const rel = relative(SRC, f);
      if (roots.includes(rel) || rel.startsWith('panels/')) continue;
      for (const spec of importsOf(f)) {
        if (spec.startsWith('.')) expect(relative(SRC, resolve(f, '..', spec)), `${rel} imports ${spec}`).not.toBe('panels/registry.ts');
      }
    }
  });
});
