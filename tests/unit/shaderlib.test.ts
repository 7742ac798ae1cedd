import { readdirSync, readFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { assembleStage, compileErrorFromLog, defineLines, programKey, ShaderCompileError } from '../../src/shaderlib/assemble.ts';
import { surfaceDefines, type SurfaceFeatures } from '../../src/shaderlib/features.ts';
import { evalCondition } from '../../src/shaderlib/preprocess.ts';
import { stripGlslComments } from '../../src/shaderlib/strip.ts';

const SHADERS = resolve(import.meta.dirname, '../../shaders');

function walk(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? walk(join(dir, e.name)) : [join(dir, e.name)]));
}

/** The real chunks from shaders/, by name ("chunks/lambert.glsl"). */
const real = new Map(walk(SHADERS).filter((f) => /\.(glsl|vert|frag)$/.test(f)).map((f) => [relative(SHADERS, f), readFileSync(f, 'utf8')]));
const lookupReal = (n: string): string | undefined => real.get(n);

const lambertScene: SurfaceFeatures = {
  diffuse: true,
  specular: 'none',
  shading: 'phong',
  ambient: false,
  lights: { directional: 1, point: 0, spot: 0 },
  attenuation: false,
  clampNdotL: true,
  precision: 'highp',
  gamma: false,
  projection: 'orthographic',
};

function frag(f: SurfaceFeatures): string {
  return assembleStage({ name: 'surface', entry: 'programs/surface.frag', defines: surfaceDefines(f), lookup: lookupReal }).source;
}

describe('assembler', () => {
  const fake = new Map<string, string>([
    ['programs/a.frag', '#include <b>\n#include <c>\nvoid main() {}\n'],
    ['chunks/b.glsl', '#include <c>\nfloat b() { return c(); }\n'],
    ['chunks/c.glsl', 'float c() { return 1.0; }\n'],
    ['chunks/loop1.glsl', '#include <loop2>\n'],
    ['chunks/loop2.glsl', '#include <loop1>\n'],
    ['programs/loop.frag', '#include <loop1>\n'],
    ['programs/missing.frag', 'void f();\n#include <nowhere>\n'],
    ['programs/version.frag', '#version 300 es\n'],
    ['programs/cond.frag', '#if MODEL == MODEL_A\nfloat a;\n#elif MODEL == MODEL_B\nfloat b;\n#else\nfloat other;\n#endif\n#ifdef USE_X\nfloat x;\n#endif\n'],
  ]);
  const lookup = (n: string): string | undefined => fake.get(n);

  it('puts #version 300 es as the very first bytes, then precision, SHADER_NAME, sorted defines', () => {
    const s = assembleStage({ name: 'demo', entry: 'programs/a.frag', defines: { ZED: 1, ALPHA: true, MID: 'MODEL_B' }, lookup }).source;
    expect(s.startsWith('#version 300 es\n')).toBe(true);
    const lines = s.split('\n');
    expect(lines.slice(1, 7)).toEqual(['precision highp float;', 'precision highp int;', '#define SHADER_NAME demo', '#define ALPHA 1', '#define MID MODEL_B', '#define ZED 1']);
  });
  it('includes each chunk once', () => {
    const s = assembleStage({ name: 'demo', entry: 'programs/a.frag', defines: {}, lookup }).source;
    expect(s.match(/float c\(\)/g)?.length).toBe(1);
    expect(s.indexOf('float c()')).toBeLessThan(s.indexOf('float b()'));
  });
  it('rejects include cycles, missing chunks and #version inside a chunk with a ShaderCompileError', () => {
    expect(() => assembleStage({ name: 'x', entry: 'programs/loop.frag', defines: {}, lookup })).toThrow(/cycle.*loop1.*loop2.*loop1/);
    expect(() => assembleStage({ name: 'x', entry: 'programs/missing.frag', defines: {}, lookup })).toThrow(ShaderCompileError);
    expect(() => assembleStage({ name: 'x', entry: 'programs/missing.frag', defines: {}, lookup })).toThrow(/nowhere/);
    expect(() => assembleStage({ name: 'x', entry: 'programs/version.frag', defines: {}, lookup })).toThrow(/#version/);
  });
  it('keeps only the active #if branches', () => {
    const base = '#define MODEL_A 0\n#define MODEL_B 1\n';
    fake.set('programs/c2.frag', base + fake.get('programs/cond.frag')!);
    const b = assembleStage({ name: 'x', entry: 'programs/c2.frag', defines: { MODEL: 'MODEL_B', USE_X: 1 }, lookup }).source;
    expect(b).toContain('float b;');
    expect(b).not.toContain('float a;');
    expect(b).not.toContain('float other;');
    expect(b).toContain('float x;');
  });
  it('fails on a misspelt model constant instead of taking another branch', () => {
    fake.set('programs/c3.frag', '#define MODEL_A 0\n' + fake.get('programs/cond.frag')!);
    expect(() => assembleStage({ name: 'x', entry: 'programs/c3.frag', defines: { MODEL: 'MODEL_AA' }, lookup })).toThrow(/undefined identifier.*MODEL_AA/);
  });
  it('evaluates #if arithmetic and logic', () => {
    const m = new Map<string, string | null>([['N', '3'], ['M', 'N']]);
    expect(evalCondition('N > 0 && M == 3', m)).toBe(true);
    expect(evalCondition('defined(N) && !defined(Q)', m)).toBe(true);
    expect(evalCondition('(N + 1) * 2 == 8 || 0', m)).toBe(true);
    expect(evalCondition('N < 2', m)).toBe(false);
  });
  it('keys programs by name and sorted defines', () => {
    expect(programKey('surface', { B: 1, A: 2 })).toBe(programKey('surface', { A: 2, B: 1 }));
    expect(programKey('surface', { A: 1 })).not.toBe(programKey('surface', { A: 2 }));
    expect(defineLines({ B: true, A: false })).toEqual(['#define A 0', '#define B 1']);
  });
  it('maps a driver error line back to the chunk file and line', () => {
    const stage = assembleStage({ name: 'demo', entry: 'programs/a.frag', defines: { Z: 1 }, lookup });
    const outLine = stage.source.split('\n').indexOf('float b() { return c(); }') + 1;
    const e = compileErrorFromLog('demo', `ERROR: 0:${outLine}: 'c' : no matching overloaded function found`, stage, lookup);
    expect(e.file).toBe('chunks/b.glsl');
    expect(e.line).toBe(2);
    expect(e.excerptText).toContain('>    2 | float b() { return c(); }');
    expect(e.message).toContain('chunks/b.glsl:2');
  });
});

describe('the real shaders', () => {
  it('a diffuse-only scene compiles no specular code', () => {
    const s = frag(lambertScene);
    for (const word of ['specularTerm', 'specularLobe', 'vec3 specular;', 'u_shininess', 'reflect(', 'exp2', 'SPECULAR_PHONG ==']) expect(s, word).not.toContain(word);
    expect(s).toContain('lambertTerm');
    expect(s).not.toContain('u_pointLight'); // no point lights in this scene
    expect(s).not.toContain('attenuationFactor');
    expect(s).toContain('u_dirLightDirView[NUM_DIR_LIGHTS]');
  });
  it('a Phong scene has the Phong lobe and not Blinn’s halfway vector, and vice versa', () => {
    const p = frag({ ...lambertScene, specular: 'phong' });
    expect(p).toContain('reflect(-L, N)');
    expect(p).not.toContain('Hv');
    const b = frag({ ...lambertScene, specular: 'blinn' });
    expect(b).toContain('Hv');
    expect(b).not.toContain('reflect(-L, N)');
  });
  it('attenuation code only with a point or spot light', () => {
    expect(frag({ ...lambertScene, attenuation: true })).not.toContain('attenuationFactor');
    const withPoint = frag({ ...lambertScene, attenuation: true, lights: { directional: 0, point: 2, spot: 0 } });
    expect(withPoint).toContain('attenuationFactor');
    expect(withPoint).toContain('#define NUM_POINT_LIGHTS 2');
  });
  it('Gouraud lights in the vertex stage, not the fragment stage', () => {
    const g = { ...lambertScene, shading: 'gouraud' as const };
    expect(frag(g)).not.toContain('shadeSurface');
    const v = assembleStage({ name: 'surface', entry: 'programs/surface.vert', defines: surfaceDefines(g), lookup: lookupReal }).source;
    expect(v).toContain('shadeSurface');
  });
  it('light counts are whole numbers, at most eight in all', () => {
    expect(() => surfaceDefines({ ...lambertScene, lights: { directional: 5, point: 4, spot: 0 } })).toThrow();
    expect(() => surfaceDefines({ ...lambertScene, lights: { directional: 1.5, point: 0, spot: 0 } })).toThrow();
  });
});

describe('stripGlslComments (what a build ships)', () => {
  it('removes line and block comments and indentation, and keeps every line, so driver lines still map to the file', () => {
    const src = 'float a; // one\n/* two\n   three */ float b;\n  // only a comment\nfloat c;   \n  \t#if X\n    return  c;\n';
    const out = stripGlslComments(src);
    expect(out).toBe('float a;\n\nfloat b;\n\nfloat c;\n#if X\nreturn  c;\n');
    expect(out.split('\n').length).toBe(src.split('\n').length);
  });

  it('leaves every real chunk assembling to the same code lines, each at the same origin', () => {
    const stripped = (n: string): string | undefined => {
      const s = real.get(n);
      return s === undefined ? undefined : stripGlslComments(s);
    };
    for (const shading of ['flat', 'gouraud', 'phong'] as const) {
      const defines = surfaceDefines({ ...lambertScene, specular: 'blinn', shading, ambient: true, lights: { directional: 2, point: 1, spot: 1 }, attenuation: true });
      for (const entry of ['programs/surface.vert', 'programs/surface.frag']) {
        const a = assembleStage({ name: 'surface', entry, defines, lookup: lookupReal });
        const b = assembleStage({ name: 'surface', entry, defines, lookup: stripped });
        // each line's code (its comment removed) with the file and line it came from; comment-only lines drop out
        const code = (s: typeof a): string[] =>
          s.source
            .split('\n')
            .map((l, i) => ({ at: `${s.origins[i]?.file}:${s.origins[i]?.line}`, text: l.replace(/\/\/.*$/, '').trim() }))
            .filter((l) => l.text.trim() !== '')
            .map((l) => `${l.at} ${l.text}`);
        expect(code(b)).toEqual(code(a));
        expect(b.source).not.toMatch(/\/\//);
        expect(b.source.length).toBeLessThan(a.source.length * 0.8);
      }
    }
  });

  it('may drop indentation: no shader continues a line with a backslash (its next line’s blanks would be code)', () => {
    const continued = [...real].filter(([, text]) => /\\[ \t]*$/m.test(text)).map(([name]) => name);
    expect(continued).toEqual([]);
  });
});
